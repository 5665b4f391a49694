// `quadcert worst-case CONFIG [--controller NAME] [--objective NAME] [--knots N] [--starts K]
//                      [--screen M] [--max-iter I] [--jobs N] [--seed S] [--horizon T] [--out DIR]`
//
// Searches the Assumption-1 disturbance class for the worst disturbance (analysis/worst_case.h)
// and writes DIR/worst_case.json, DIR/worst_disturbance.csv (t, d_p, d_q, d_r) and
// DIR/trajectory.csv (the confirmation run, same columns as `simulate`) and DIR/worst_progress.csv
// (what each start maximised, per iteration).
#include <fmt/format.h>

#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "analysis/worst_case.h"
#include "apps/cli_flags.h"
#include "apps/commands.h"
#include "apps/config_warnings.h"
#include "configs/config.h"
#include "apps/exit_codes.h"
#include "apps/worst_case_config.h"
#include "reports/output_dir.h"
#include "reports/resolved_parameters.h"
#include "reports/run_json.h"
#include "reports/trajectory_csv.h"

namespace quadcert::apps {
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
    out += fmt::format("{},{},{},{}\n", t, v[0] + 0.0, v[1] + 0.0, v[2] + 0.0);  // shortest round-trip (reports/csv_number.h)
  }
  return out;
}

}  // namespace

WorstCaseFiles run_worst_case(const config::Config& cfg, const config::WorstCaseConfig& wc,
                              const analysis::ProgressFn& progress) {
  const analysis::WorstCaseParams& p = wc.params;
    const config::RunSpec& run = cfg.run(wc.controller);
    const controllers::ClosedLoopParams loop = cfg.loop_for(run);
    if (progress) progress(fmt::format("worst-case: {} / {}, objective {}, N = {} knots, T = {} s, {} starts from {} screened, {} jobs",
                             cfg.name, run.label, analysis::to_string(p.objective.kind), p.disturbance_class.knots,
                             p.horizon, p.starts, p.screen, p.jobs));
    const auto res = analysis::worst_case(loop, p, progress);
    if (!res.ok) throw NumericalError("worst-case search failed: " + res.message);

    const long m = analysis::steps_per_interval(p.horizon, p.disturbance_class.knots, p.dt);
    const analysis::DisturbanceClass cls(p.disturbance_class, p.t0, p.horizon,
                                         p.horizon / (p.disturbance_class.knots - 1.0) / static_cast<double>(m));
    const auto& dc = p.disturbance_class;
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
  j.update(reports::provenance_json(cfg));  // resolved parameters, revision, defaults, warnings (issue 9)
  WorstCaseFiles f;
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
    for (const auto& s : res.starts) f.progress_csv += i < s.progress.size() ? fmt::format(",{:.10g}", s.progress[i]) : ",";
    f.progress_csv += "\n";
  }
  f.result = res;
  return f;
}

void add_worst_case(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string config, controller, objective, peak_method, method, out = "out/worst-case";
    int knots = -1, starts = -1, screen = -1, max_iter = -1, jobs = -1;
    long seed = -1;
    double horizon = -1;
    double fail_above = std::numeric_limits<double>::quiet_NaN();
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "worst-case", "Search the Assumption-1 disturbance class for the worst disturbance (Ipopt, exact adjoint gradients)");
  sub->add_option("CONFIG", o->config, "YAML parameter file (its worst_case: section)")->required();
  sub->add_option("--controller", o->controller, "run to stress: ndi, facm, fdoacm or ccfntsm (default: worst_case.controller, else the first run)");
  sub->add_option("--objective", o->objective,
                  "peak_error, ise, peak_observer_error, time_saturated or min_saturation_margin (default: worst_case.objective)");
  sub->add_option("--method", o->method,
                  "how each start climbs: slp (sequential LPs solved by Ipopt, Frank-Wolfe steps) or nlp (Ipopt on the "
                  "whole NLP, L-BFGS) (default: worst_case.method, slp)")
      ->check(CLI::IsMember({"slp", "nlp"}));
  sub->add_option("--peak-method", o->peak_method,
                  "what Ipopt maximises for a peak objective: target (the start's peak: time, channel, sign) or "
                  "softmax (log-sum-exp over the window) (default: worst_case.peak_method, target)")
      ->check(CLI::IsMember({"target", "softmax"}));
  sub->add_option("--knots", o->knots, "knots per channel N (default: worst_case.class.knots)")
      ->check(flags::integer(2, 100000));
  sub->add_option("--starts", o->starts, "Ipopt starts (default: worst_case.starts)")
      ->check(flags::integer(1, 10000));
  sub->add_option("--screen", o->screen, "class samples screened for the start points (default: worst_case.screen)")
      ->check(flags::integer(0, 1000000));
  sub->add_option("--max-iter", o->max_iter, "Ipopt iterations per start (default: worst_case.max_iter)")
      ->check(flags::integer(0, 100000));
  sub->add_option("--jobs", o->jobs, "worker processes (default: worst_case.jobs); the result does not depend on it")
      ->check(flags::integer(1, 1024));
  sub->add_option("--seed", o->seed, "seed of the start points and of the random search (default: worst_case.seed)")
      ->check(flags::integer(0, std::numeric_limits<long>::max()));
  sub->add_option("--horizon", o->horizon, "horizon T in seconds (default: worst_case.horizon, else simulation.horizon)")
      ->check(flags::positive());
  sub->add_option("--fail-above", o->fail_above,
                  "CI gate: exit 1 when the worst case is worse than X (above X; below X for min_saturation_margin) "
                  "(default: worst_case.threshold, else no gate)");
  sub->add_option("--out", o->out, "output directory")->capture_default_str();
  sub->callback([o, &result] {
    const config::Config cfg = config::load_config(o->config);
    print_warnings(cfg, std::cerr);
    config::WorstCaseConfig wc = config::read_worst_case(cfg);
    analysis::WorstCaseParams& p = wc.params;
    if (!o->controller.empty()) {
      if (o->controller != "ndi" && o->controller != "facm" && o->controller != "fdoacm" && o->controller != "ccfntsm")
        throw InputError("--controller", o->controller, "must be one of ndi, facm, fdoacm, ccfntsm");
      wc.controller = o->controller;
    }
    if (!o->objective.empty()) p.objective.kind = analysis::parse_objective_kind(o->objective, "--objective");
    if (!o->method.empty())
      p.method = o->method == "slp" ? analysis::WorstCaseParams::Method::kSlp : analysis::WorstCaseParams::Method::kNlp;
    if (!o->peak_method.empty()) p.objective.peak_method = analysis::parse_peak_method(o->peak_method, "--peak-method");
    Problems flags;
    auto flag_int = [&](const char* name, int v, int lo, int hi, int& dst) {
      if (v == -1) return;
      if (v < lo || v > hi) flags.push_back({name, std::to_string(v), fmt::format("must be in [{}, {}]", lo, hi)});
      else dst = v;
    };
    flag_int("--knots", o->knots, 2, 100000, p.disturbance_class.knots);
    flag_int("--starts", o->starts, 1, 10000, p.starts);
    flag_int("--screen", o->screen, 0, 1000000, p.screen);
    flag_int("--max-iter", o->max_iter, 0, 100000, p.max_iter);
    flag_int("--jobs", o->jobs, 1, 1024, p.jobs);
    if (o->seed != -1) {
      if (o->seed < 0) flags.push_back({"--seed", std::to_string(o->seed), "must be >= 0"});
      else p.seed = static_cast<std::uint64_t>(o->seed);
    }
    if (o->horizon != -1) p.horizon = o->horizon;
    if (!std::isnan(o->fail_above)) p.threshold = o->fail_above;
    throw_if_any(flags);
    throw_if_any(p.validate("worst_case"));

    const WorstCaseFiles files = run_worst_case(cfg, wc, [](const std::string& s) { std::cerr << s << "\n"; });
    const auto& res = files.result;
    reports::OutputDir out(o->out);
    out.write("worst_case.json", files.json.dump(2) + "\n");
    out.write("worst_disturbance.csv", files.disturbance_csv);
    out.write("trajectory.csv", files.trajectory_csv);
    out.write("worst_progress.csv", files.progress_csv);
    out.commit();
    std::string vs = analysis::random_search_verdict(res.objective, res.random_search_best,
                                                     analysis::objective_sense(p.objective.kind));
    if (vs.empty()) vs = "no comparison";
    std::cerr << fmt::format("worst-case: {} = {:.6g} {} (re-simulated {:.6g}), random search {:.6g} ({}); winner's status {}: {}\n",
                             analysis::to_string(p.objective.kind), res.objective, analysis::objective_unit(p.objective.kind),
                             res.objective_true, res.random_search_best, vs, res.ipopt_status, res.ipopt_status_message);
    std::cerr << (res.confirmed ? std::string("worst-case: verdict confirmed")
                                : "worst-case: verdict INCONCLUSIVE: " + res.inconclusive_reason)
              << " (" << res.optimality << ")"
              << fmt::format("; wrote {}/worst_case.json, worst_disturbance.csv, trajectory.csv, worst_progress.csv\n", o->out);
    result.code = kExitOk;
    if (res.threshold_exceeded) {
      std::cerr << fmt::format("worst-case: FAIL: {} = {:.6g} {} is worse than the threshold {:.6g} (--fail-above / worst_case.threshold)\n",
                               analysis::to_string(p.objective.kind), res.threshold_value,
                               analysis::objective_unit(p.objective.kind), p.threshold);
      result.code = kExitConditionFailed;
    }
  });
}

}  // namespace quadcert::apps
