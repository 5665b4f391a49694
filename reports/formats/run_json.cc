#include "reports/formats/run_json.h"

#include <cmath>

#include "model/math.h"

namespace quadcert::reports {
namespace {
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

std::string version() { return "0.1.0"; }

nlohmann::json metrics_json(const analysis::RunMetrics& m) {
  nlohmann::json out = nlohmann::json::object();
  for (int j = 0; j < 3; ++j) {
    const auto& c = m.channel[static_cast<std::size_t>(j)];
    out[kChannel[j]] = {
        {"settling_time", num(c.settling_time)},
        {"first_entry_time", num(c.first_entry_time)},
        {"overshoot", num(c.overshoot)},
        {"steady_peak_error", num(c.steady_peak_error)},
        {"iae", num(c.iae)},
        {"ise", num(c.ise)},
        {"peak_u", num(c.peak_u)},
        {"peak_u_ratio", num(c.peak_u_ratio)},
        {"time_saturated", num(c.time_saturated)},
        {"last_saturated", num(c.last_saturated)},
        {"peak_lambda1", num(c.peak_lambda1)},
        {"peak_lambda2", num(c.peak_lambda2)},
        {"observer_peak_after", num(c.observer_peak_after)},
        {"observer_rms_after", num(c.observer_rms_after)},
    };
  }
  return out;
}

nlohmann::json simulation_status_json(const controllers::SimulationResult& r) {
  return {{"ok", r.ok},
          {"message", r.message},
          {"t_end", r.t_end},
          {"rhs_evals", r.stats.rhs_evals},
          {"steps", r.stats.steps},
          {"segments", r.stats.segments}};
}

}  // namespace quadcert::reports
