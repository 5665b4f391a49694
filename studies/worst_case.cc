#include "studies/worst_case.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "reports/formats/csv_number.h"
#include "reports/formats/resolved_parameters.h"
#include "reports/formats/run_json.h"
#include "reports/formats/trajectory_csv.h"

namespace quadcert::studies {
namespace {

nlohmann::json vec3(const Vec3d& v) { return nlohmann::json::array({v[0], v[1], v[2]}); }

// t, d_p, d_q, d_r at every knot; at a step time two rows, the left and the right limit.
std::string disturbance_csv(const analysis::DisturbanceClass& cls, const Eigen::VectorXd& z) {
  const model::Disturbance d(cls.to_params(z));
  std::vector<std::pair<double, double>> rows;  // (t, hint)
  for (double t : cls.knot_times()) rows.emplace_back(t, t);
  for (double t : cls.step_times()) {
    const double eps = 1e-9 * std::max(1.0, std::abs(t));
    rows.emplace_back(t, t - eps);
    rows.emplace_back(t, t + eps);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && a.second < b.second);
  });
  std::string out = "t,d_p,d_q,d_r\n";
  for (const auto& [t, hint] : rows) {
    const Vec3d v = d.value(t, hint);
    out += fmt::format("{},{},{},{}\n", t, v[0] + 0.0, v[1] + 0.0, v[2] + 0.0);  // shortest round-trip (reports/formats/csv_number.h)
  }
  return out;
}

}  // namespace

WorstCaseResult run_worst_case(const config::Config& cfg, const config::WorstCaseConfig& wc,
                              const analysis::ProgressFn& progress) {
  const analysis::WorstCaseParams& p = wc.params;
    const config::RunSpec& run = cfg.run(wc.controller);
    const controllers::ClosedLoopParams loop = cfg.loop_for(run);
    if (progress) progress(fmt::format("worst-case: {} / {}, objective {}, N = {} knots, T = {} s, {} starts from {} screened, {} jobs",
                             cfg.name, run.label, analysis::to_string(p.objective.kind), p.disturbance_class.knots,
                             p.horizon, p.starts, p.screen, p.jobs));
    const auto res = analysis::worst_case(loop, p, progress);
    if (!res.ok) throw NumericalError("worst-case search failed: " + res.message);

    const auto& dc = res.disturbance_class;  // the class searched (derived from the file where no key is given)
    const long m = analysis::steps_per_interval(p.horizon, dc.knots, p.dt);
    const analysis::DisturbanceClass cls(dc, p.t0, p.horizon, p.horizon / (dc.knots - 1.0) / static_cast<double>(m));
    const auto& src = res.class_source;
    nlohmann::json klass = {
        {"kind", "piecewise_linear_knots"},
        {"knots", dc.knots},
        {"knot_spacing", cls.knot_spacing()},
        {"t0", p.t0},
        {"horizon", p.horizon},
        {"D", vec3(dc.bound)},
        {"rate", vec3(dc.rate)},
        {"steps", dc.steps},
        {"step_height", vec3(dc.step_height)},
        {"step_times", cls.step_times()},
        {"breaks_assumption1", res.breaks_assumption1},
        {"source", {{"knots", src.knots}, {"D", src.D}, {"rate", src.rate}, {"steps", src.steps},
                    {"step_height", src.step_height}, {"step_times", src.step_times}}},
        {"source_rule", "each field is 'derived from disturbance' (the file's own disturbance over the horizon: "
                        "sup |d_j|, sup |d'_j| between jumps, its jumps as steps with the largest |height| per axis) "
                        "unless a key sets it (worst_case.class.<key>); docs/worst_case.md"},
        {"note", res.breaks_assumption1
                     ? "the class includes steps: |d'| is unbounded at a step, so Assumption 1 does NOT hold"
                     : "every member satisfies Assumption 1: |d_j| <= D_j and |d'_j| <= rate_j on [t0, t0 + T]"},
    };
    nlohmann::json starts = nlohmann::json::array();
    for (const auto& s : res.starts)
      starts.push_back({{"index", s.index}, {"sample", s.sample}, {"kind", s.kind}, {"ok", s.ok}, {"succeeded", s.succeeded}, {"status", s.status},
                        {"status_message", s.status_message},
                        {"iterations", s.iterations}, {"start_objective", s.start_exact}, {"objective", s.exact},
                        {"objective_smooth", s.smooth}, {"simulations", s.simulations}, {"gradients", s.gradients},
                        {"wall_s", s.wall_s}, {"progress", s.progress},
                        {"target_time", std::isfinite(s.target_time) ? nlohmann::json(s.target_time) : nlohmann::json(nullptr)},
                        {"target_channel", s.target_channel}});
    nlohmann::json families = nlohmann::json::array();
    for (const auto& f : res.families)
      families.push_back({{"family", f.family}, {"members", f.members},
                          {"best", std::isfinite(f.best) ? nlohmann::json(f.best) : nlohmann::json(nullptr)},
                          {"best_sample", f.best_sample}});
    const double sim_mean = res.simulations > res.screen_simulations && res.sim_seconds > 0
                                ? res.sim_seconds / static_cast<double>(res.simulations - res.screen_simulations)
                                : 0.0;
    const double grad_mean = res.gradients > 0 ? res.grad_seconds / static_cast<double>(res.gradients) : 0.0;
    const double sense = analysis::objective_sense(p.objective.kind);
    // win / tie (|relative margin| < 1 %) / loss, by the rule the HTML report uses too
    const std::string verdict = analysis::random_search_verdict(res.objective, res.random_search_best, sense);
    nlohmann::json j = {
        {"config", cfg.path},
        {"config_sha256", cfg.sha256},
        {"version", reports::version()},
        {"scenario", cfg.name},
        {"controller", std::string(controllers::to_string(run.controller))},
        {"label", run.label},
        {"objective_name", std::string(analysis::to_string(p.objective.kind))},
        {"objective_unit", std::string(analysis::objective_unit(p.objective.kind))},
        {"sense", sense > 0 ? "maximise" : "minimise"},
        {"after", p.objective.after},
        {"sharpness", p.objective.sharpness},
        {"peak_method", std::string(analysis::to_string(p.objective.peak_method))},
        {"method", p.method == analysis::WorstCaseParams::Method::kSlp ? "slp" : "nlp"},
        {"objective", res.objective},
        {"objective_smooth", res.objective_smooth},
        {"objective_true", res.objective_true},
        {"start_objective", res.start_objective},
        {"confirmed", res.confirmed},
        {"verdict", res.confirmed ? "confirmed" : "inconclusive"},
        {"inconclusive", !res.confirmed},
        {"inconclusive_reason", res.confirmed ? nlohmann::json(nullptr) : nlohmann::json(res.inconclusive_reason)},
        {"confirmation", res.message},
        {"optimality", res.optimality},
        {"strategies_agree", res.strategies_agree},
        {"optimality_rule", "'two strategies agree' iff the local search (from the screen) and the independent random "
                            "search tie within random_search_tie_band; otherwise 'local optimum'. Either way a lower "
                            "bound of the worst case over the class, not a proof."},
        {"families", families},
        {"threshold", std::isnan(p.threshold) ? nlohmann::json(nullptr) : nlohmann::json(p.threshold)},
        {"threshold_value", std::isnan(res.threshold_value) ? nlohmann::json(nullptr) : nlohmann::json(res.threshold_value)},
        {"threshold_exceeded", res.threshold_exceeded},
        {"warnings", res.warnings},
        {"file_disturbance", {{"D", vec3(res.file_bound)}, {"rate", vec3(res.file_rate)}, {"steps", res.file_jumps},
                              {"breaks_assumption1", res.file_jumps > 0}}},
        {"structured_screen", p.structured},
        {"confirmation_rule",
         "confirmed iff |objective_true - objective| <= confirm_rtol * |objective| + confirm_atol (dopri5 re-simulation "
         "vs the optimiser's RK4 value) AND at least one start succeeded (Ipopt Solve_Succeeded or "
         "Solved_To_Acceptable_Level, or SLP_CONVERGED)"},
        {"resimulation_agrees", res.resim_agrees},
        {"any_start_succeeded", res.any_succeeded},
        {"confirm_rtol", p.confirm_rtol},
        {"confirm_atol", p.confirm_atol},
        {"ipopt_status", res.ipopt_status},
        {"ipopt_status_message", res.ipopt_status_message},
        {"iterations", res.iterations},
        {"iterations_total", res.iterations_total},
        {"simulations", res.simulations},
        {"screen_simulations", res.screen_simulations},
        {"gradients", res.gradients},
        {"random_search_best", res.random_search_best},
        {"random_search_simulations", res.random_search_simulations},
        {"ipopt_vs_random_search", verdict.empty() ? nlohmann::json(nullptr) : nlohmann::json(verdict)},
        {"random_search_tie_band", analysis::kRandomSearchTie},
        {"ipopt_over_random_search",
         std::isfinite(res.random_search_best) && res.random_search_best != 0
             ? nlohmann::json(sense * (res.objective - res.random_search_best) / std::abs(res.random_search_best))
             : nlohmann::json(nullptr)},
        {"breaks_assumption1", res.breaks_assumption1},
        {"class", klass},
        {"inertia", p.inertia_rel > 0
                        ? nlohmann::json{{"rel", p.inertia_rel},
                                         {"nominal", vec3(loop.plant.J)},
                                         {"worst", vec3(res.worst_inertia)},
                                         {"worst_factor", vec3(res.worst_inertia_factor)},
                                         {"at_bound", {res.inertia_at_bound[0], res.inertia_at_bound[1], res.inertia_at_bound[2]}},
                                         {"note", "the plant's inertia J_p in J(1 +- rel) per axis is a decision variable; the "
                                                  "controller and observer keep the nominal J"}}
                        : nlohmann::json(nullptr)},
        {"initial_attitude", p.attitude_box > 0
                                 ? nlohmann::json{{"box", p.attitude_box},
                                                  {"nominal", vec3(loop.initial.x1)},
                                                  {"worst", vec3(res.worst_initial_attitude)},
                                                  {"at_bound", {res.attitude_at_bound[0], res.attitude_at_bound[1], res.attitude_at_bound[2]}}}
                                 : nlohmann::json(nullptr)},
        {"seed", p.seed},
        {"starts_requested", p.starts},
        {"screen", p.screen},
        {"max_iter", p.max_iter},
        {"discretisation", {{"method", "rk4"}, {"h", res.grid_h}, {"steps", res.grid_steps}}},
        {"resimulation",
         {{"method", "dopri5"}, {"rtol", p.resim.rtol}, {"atol", p.resim.atol}, {"ok", res.resim.ok},
          {"message", res.resim.message}, {"rhs_evals", res.resim.stats.rhs_evals}, {"steps", res.resim.stats.steps}}},
        {"cost",
         {{"simulation_s", sim_mean}, {"gradient_s", grad_mean},
          {"gradient_cost_ratio", sim_mean > 0 ? grad_mean / sim_mean : 0.0},
          {"note", "gradient_s is one adjoint sweep after a cached forward run; ratio = gradient_s / simulation_s"}}},
        {"wall_s", res.wall_s},
        {"ipopt_wall_s", res.ipopt_wall_s},
        {"random_wall_s", res.random_wall_s},
        {"winner", res.winner},
        {"progress", res.progress},
        {"starts", starts},
        {"worst_disturbance_knots", std::vector<double>(res.z.data(), res.z.data() + res.z.size())},
    };
  j.update(reports::provenance_json(cfg));  // resolved parameters, revision, defaults, warnings
  WorstCaseResult f;
  f.json = std::move(j);
  f.disturbance_csv = disturbance_csv(cls, res.z);
  f.trajectory_csv = reports::trajectory_csv(res.resim.records);
  std::size_t longest = 0;
  f.progress_csv = "iteration";
  for (const auto& s : res.starts) {
    f.progress_csv += fmt::format(",start{}", s.index);
    longest = std::max(longest, s.progress.size());
  }
  f.progress_csv += "\n";
  for (std::size_t i = 0; i < longest; ++i) {
    f.progress_csv += std::to_string(i);
    for (const auto& s : res.starts) f.progress_csv += i < s.progress.size() ? "," + reports::csv_number(s.progress[i]) : ",";
    f.progress_csv += "\n";
  }
  f.result = res;
  return f;
}

}  // namespace quadcert::studies
