// `quadcert simulate CONFIG [--controller NAME] [--out DIR] [--dt-out S]`
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "analysis/metrics.h"
#include "apps/cli_flags.h"
#include "apps/commands.h"
#include "apps/config_warnings.h"
#include "configs/config.h"
#include "apps/exit_codes.h"
#include "reports/output_dir.h"
#include "reports/run_json.h"
#include "reports/trajectory_csv.h"

namespace quadcert::apps {

void add_simulate(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string config, controller, out = "out/simulate";
    double dt_out = -1;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("simulate", "Simulate one closed loop of a parameter file");
  sub->add_option("CONFIG", o->config, "YAML parameter file (e.g. configs/paper_s2.yaml)")->required();
  sub->add_option("--controller", o->controller,
                  "which run of the file to simulate: ndi, facm, fdoacm or ccfntsm (default: the first run)");
  sub->add_option("--out", o->out, "output directory (trajectory.csv, summary.json)")->capture_default_str();
  sub->add_option("--dt-out", o->dt_out, "output step in seconds (default: simulation.output_dt, 0.001)")
      ->check(flags::positive());
  sub->callback([o, &result] {
    config::Config cfg = config::load_config(o->config);
    print_warnings(cfg, std::cerr);
    if (!o->controller.empty() && o->controller != "ndi" && o->controller != "facm" && o->controller != "fdoacm" &&
        o->controller != "ccfntsm")
      throw InputError("--controller", o->controller, "must be one of ndi, facm, fdoacm, ccfntsm");
    const config::RunSpec& run = cfg.run(o->controller);
    controllers::SimulationParams sp = cfg.simulation_for(run);
    if (o->dt_out >= 0) {
      if (!(o->dt_out > 0) || o->dt_out > sp.horizon)
        throw InputError("--dt-out", format_value(o->dt_out), "must be > 0 and <= the horizon");
      sp.output_dt = o->dt_out;
    }
    const auto loop = cfg.loop_for(run);
    std::cerr << fmt::format("simulate: {} / {} over {} s\n", cfg.name, run.label, sp.horizon);
    const auto res = controllers::simulate(loop, sp);
    if (!res.ok) throw NumericalError(res.message, res.t_end, res.variable);
    const auto metrics = analysis::compute_metrics(res.records, loop, cfg.metrics);
    nlohmann::json summary = {
        {"config", cfg.path},
        {"config_sha256", cfg.sha256},
        {"version", reports::version()},
        {"scenario", cfg.name},
        {"controller", std::string(controllers::to_string(run.controller))},
        {"label", run.label},
        {"dhat", std::string(controllers::to_string(run.dhat))},
        {"horizon", sp.horizon},
        {"output_dt", sp.output_dt},
        {"integrator", std::string(model::to_string(sp.integrator.kind))},
        {"sampled", loop.sampled.enabled},
        {"settle_band", cfg.metrics.settle_band},
        {"simulation", reports::simulation_status_json(res)},
        {"metrics", reports::metrics_json(metrics)},
    };
    reports::OutputDir out(o->out);
    out.write("trajectory.csv", reports::trajectory_csv(res.records));
    out.write("summary.json", summary.dump(2) + "\n");
    out.commit();
    std::cerr << fmt::format("simulate: wrote {}/trajectory.csv and summary.json ({} rows, {} rhs evaluations)\n",
                             o->out, res.records.size(), res.stats.rhs_evals);
    result.code = kExitOk;
  });
}

}  // namespace quadcert::apps
