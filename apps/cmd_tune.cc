// `quadcert tune CONFIG [--objective NAME] [--free LIST] [--out DIR] [--jobs N]`: finds
// gains that pass the sound certificate with the best objective (studies/tune.h; the method is
// stated in analysis/tune.h). Writes tuned.yaml (only when tuned), tune.json and the trajectory
// CSVs atomically; `quadcert report DIR` renders them. Exit 0: tuned.yaml certifies (re-certified by proofs::certify); 1: no certifiable
// gains within the bounds (the closest constraint is printed); 2: bad input; 3: numerical failure.
#include <cmath>
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "apps/cli_flags.h"
#include "apps/commands.h"
#include "apps/config_warnings.h"
#include "apps/exit_codes.h"
#include "configs/config.h"
#include "configs/tune_section.h"
#include "reports/formats/output_dir.h"
#include "studies/tune.h"
#include "reports/formats/tune_outputs.h"
#include "proofs_numeric/certificate.h"

namespace quadcert::apps {

void add_tune(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string config, out = "out/tune", objective, free;
    int jobs = 1;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("tune", "Find gains that pass the sound certificate with the best objective");
  sub->add_option("CONFIG", o->config, "YAML parameter file (its tune: section; the flags override it)")->required();
  CLI::Option* f_obj = sub->add_option("--objective", o->objective,
                                       "margin (largest smallest relative margin of the certificate's closed-form rows), "
                                       "residual (smallest observer ultimate bound) or ise (tracking ISE, simulated) "
                                       "(tune.objective)");
  CLI::Option* f_free = sub->add_option("--free", o->free,
                                        "comma-separated gain paths to tune, e.g. controller.C1,observer.A1[0] "
                                        "(tune.free; bounds default to [v/4, 4v])");
  CLI::Option* f_jobs = sub->add_option("--jobs", o->jobs, "parallel Ipopt starts (tune.jobs); results do not depend on it")
                            ->check(flags::integer(1, 256));
  sub->add_option("--out", o->out, "output directory (tuned.yaml, tune.json, tune_before.csv, tune_after.csv; `quadcert report DIR` renders them)")->capture_default_str();
  sub->callback([=, &result] {
    const config::Config cfg = config::load_config(o->config);
    print_warnings(cfg, std::cerr);
    config::TuneOverrides ov;  // the flags are keys of the section, validated with it
    if (f_obj->count()) ov.objective = o->objective;
    if (f_free->count()) ov.free = proofs::split_list(o->free);
    if (f_jobs->count()) ov.jobs = o->jobs;
    const analysis::TuneParams params = config::read_tune(cfg, ov);
    reports::OutputDir dir(o->out, result.run);  // created (and checked) before the long run
    std::cerr << fmt::format("tune: {} free gain(s) of {}, objective {}, {} start(s) on {} process(es)\n", params.free.size(),
                             cfg.name, analysis::to_string(params.objective), params.starts, params.jobs);
    const studies::TuneResult tr = studies::run_tune(cfg, params);
    const analysis::TuneResult& r = tr.result;
    reports::stage_tune_outputs(dir, tr.result, tr.trajectories);
    dir.commit();
    for (std::size_t i = 0; i < r.variables.size() && !r.gains_after.empty(); ++i)
      std::cerr << fmt::format("tune:   {:<22} {:>10.5g} -> {:<10.5g} [{:.4g}, {:.4g}]\n", r.variables[i].path,
                               r.gains_before[i], r.gains_after[i], r.variables[i].lo, r.variables[i].hi);
    const std::string after = std::isfinite(r.objective_after) ? fmt::format(" -> {:.6g}", r.objective_after)
                                                                 : " (no candidate accepted)";
    const std::string random_best = std::isfinite(r.random_search_best) ? fmt::format("{:.6g}", r.random_search_best)
                                                                         : std::string("none feasible");
    std::cerr << fmt::format("tune: objective {} {:.6g}{}; random search on {} evaluations: {}; {:.1f} s\n",
                             analysis::to_string(r.objective), r.objective_before, after,
                             r.random_search_evaluations, random_best, r.wall_seconds);
    if (r.status == analysis::TuneResult::Status::kTuned) {
      std::cerr << fmt::format("tune: {}\ntune: wrote {}/tuned.yaml (certified: `quadcert certify {}/tuned.yaml` exits 0)\n",
                               r.message, o->out, o->out);
      result.code = kExitOk;
    } else {
      std::cerr << fmt::format("tune: NOT CERTIFIABLE — {}\ntune: wrote {}/tune.json (`quadcert report {}` shows it)\n",
                               r.message, o->out, o->out);
      result.code = kExitConditionFailed;
    }
  });
}

}  // namespace quadcert::apps
