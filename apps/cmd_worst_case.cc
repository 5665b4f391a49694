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

#include "analysis/worst_case.h"
#include "apps/cli_flags.h"
#include "apps/commands.h"
#include "apps/config_warnings.h"
#include "configs/config.h"
#include "apps/exit_codes.h"
#include "reports/formats/output_dir.h"
#include "studies/worst_case.h"

namespace quadcert::apps {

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
    if (o->knots != -1) p.class_given.knots = "--knots";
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

    const studies::WorstCaseResult files = studies::run_worst_case(cfg, wc, [](const std::string& s) { std::cerr << s << "\n"; });
    const auto& res = files.result;
    reports::OutputDir out(o->out, result.run);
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
