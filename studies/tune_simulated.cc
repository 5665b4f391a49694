#include "studies/tune_simulated.h"

#include <algorithm>
#include <cmath>

#include "analysis/metrics.h"
#include "common/nelder_mead.h"

namespace quadcert::studies {
namespace {
/// The cost of a point that is not simulated (a smooth row fails, the file is refused or the run
/// stops): above every simulated cost (v is at most ~10³ for any run that finishes).
constexpr double kRefused = 1e6;
}  // namespace

SimulatedSearch simulated_search(const SimulatedSearchInputs& in, const analysis::TuneParams& params,
                                 const std::vector<double>& start, SimulatedGoal goal) {
  const auto& free = params.free;
  auto gains_at = [&](const std::vector<double>& lg) {
    std::vector<double> g(lg.size());
    for (std::size_t i = 0; i < lg.size(); ++i) g[i] = std::clamp(std::exp(lg[i]), free[i].lo, free[i].hi);
    return g;
  };
  SimulatedSearch out;
  double last_violation = 0;
  bool last_simulated = false;
  auto cost = [&](const std::vector<double>& lg) -> double {
    ++out.evaluations;
    const std::vector<double> g = gains_at(lg);
    std::vector<double> y = in.y_constants;
    std::size_t slot = 0;
    for (std::size_t v = 0; v < free.size(); ++v)
      if (analysis::tune::gain_slot(free[v].path)) y[slot++] = std::log(g[v]);
    double penalty = 0;
    for (const auto& [name, m] : in.cp->margins_at(y)) penalty += std::max(0.0, params.margin - m);
    last_simulated = false;
    if (!(penalty == 0)) return kRefused * (1.0 + (std::isfinite(penalty) ? penalty : 1e3));
    ++out.simulations;
    try {
      const config::Config pc = config::parse_config(config::with_values(in.root, in.paths, g), in.cfg->path);
      const auto& run = pc.runs.front();
      const auto mr = analysis::simulate_with_metrics(pc.loop_for(run), pc.simulation_for(run), pc.metrics);
      if (!mr.result.ok) return kRefused;
      double ise = 0, peak = 0;
      for (const auto& c : mr.metrics.channel) {
        ise += c.ise;
        peak = std::max(peak, c.peak_u_ratio);
      }
      const double v = std::max(0.0, peak / (1.0 - params.u_margin) - 1.0) +
                       std::max(0.0, ise / (params.max_ise_ratio * in.ise_file) - 1.0);
      const double c = (goal == SimulatedGoal::kIse ? ise / in.ise_file : 0.0) + 1e2 * v;
      last_violation = v;  // read back for the point NM returns (below)
      last_simulated = true;
      return c;
    } catch (const InputError&) {
      return kRefused;
    } catch (const NumericalError&) {
      return kRefused;
    }
  };
  std::vector<double> lg0;
  for (std::size_t i = 0; i < start.size(); ++i) lg0.push_back(std::log(std::clamp(start[i], free[i].lo, free[i].hi)));
  NelderMeadParams nm;
  nm.max_evals = params.ise_evaluations;
  nm.initial_step = 0.3;  // ≈ ×1.35 per edge in each gain: the box is [v/4, 4v] by default
  nm.restarts = 1;
  const auto res = nelder_mead(cost, lg0, nm);
  out.gains = gains_at(res.x);
  const int evals = out.evaluations, sims = out.simulations;
  out.cost = cost(res.x);  // re-evaluated: sets last_violation / last_simulated for this point
  out.violation = last_simulated ? last_violation : INFINITY;
  out.evaluations = evals;
  out.simulations = sims;
  return out;
}

}  // namespace quadcert::studies
