// `quadcert simulate CONFIG [--controller NAME] [--out DIR] [--dt-out S] [--allow-lost-control]`
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "apps/cli_flags.h"
#include "apps/commands.h"
#include "apps/config_warnings.h"
#include "configs/config.h"
#include "apps/exit_codes.h"
#include "reports/formats/output_dir.h"
#include "studies/simulate.h"

namespace quadcert::apps {

void add_simulate(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string config, controller, out = "out/simulate";
    double dt_out = -1;
    bool allow_lost_control = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("simulate", "Simulate one closed loop of a parameter file");
  sub->add_option("CONFIG", o->config, "YAML parameter file (e.g. configs/paper_s2.yaml)")->required();
  sub->add_option("--controller", o->controller,
                  "which run of the file to simulate: ndi, facm, fdoacm or ccfntsm (default: the first run)");
  sub->add_option("--out", o->out, "output directory (trajectory.csv, summary.json)")->capture_default_str();
  sub->add_option("--dt-out", o->dt_out, "output step in seconds (default: simulation.output_dt, 0.001)")
      ->check(flags::positive());
  sub->add_flag("--allow-lost-control", o->allow_lost_control,
               "exit 0 when the run loses control of the attitude (some |x1 - x1d| > pi/2 at the end; exit 1 otherwise)");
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
    std::cerr << fmt::format("simulate: {} / {} over {} s\n", cfg.name, run.label, sp.horizon);
    const studies::SimulateResult res = studies::run_simulate(cfg, run, sp);
    reports::OutputDir out(o->out, result.run);
    out.write("trajectory.csv", res.trajectory_csv);
    out.write("summary.json", res.summary.dump(2) + "\n");
    out.commit();
    std::cerr << fmt::format("simulate: wrote {}/trajectory.csv and summary.json ({} rows, {} rhs evaluations)\n",
                             o->out, res.result.records.size(), res.result.stats.rhs_evals);
    result.code = kExitOk;
    // a tumbling vehicle is the run's result: stated, and exit 1 unless the caller allows it
    using Kind = analysis::ControlStatus::Kind;
    if (res.control.kind == Kind::kNotSettled) std::cerr << "simulate: note: " << res.control.message << "\n";
    if (res.control.kind == Kind::kLostControl) {
      std::cerr << "simulate: LOST CONTROL — " << res.control.message.substr(std::string("lost control: ").size())
                << (o->allow_lost_control ? " (--allow-lost-control: exit 0)" : "; exit 1 (--allow-lost-control to accept)")
                << "\n";
      if (!o->allow_lost_control) result.code = kExitConditionFailed;
    }
  });
}

}  // namespace quadcert::apps
