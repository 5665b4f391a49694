// `quadcert margins CONFIG [--run NAME] [--out DIR] [--jobs N]`: the saturation
// profile, the 15 scale margins and (with a `motors:` section) the attainable moment set of one
// run. Writes margins.json, scans/<margin>.csv (every evaluation: value, metric, pass, phase),
// edges/<margin>.csv (the trajectory at the passing end of each bracket, every 10th output row)
// and, with motors, torque_distance.csv — all atomically (reports/formats/output_dir.h). The files are
// made by studies/margins.h (shared with `quadcert reproduce`).
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "apps/cli_flags.h"
#include "apps/commands.h"
#include "apps/config_warnings.h"
#include "configs/config.h"
#include "apps/exit_codes.h"
#include "configs/margins_section.h"
#include "studies/margins.h"
#include "reports/formats/output_dir.h"

namespace quadcert::apps {

void add_margins(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string config, run, out = "out/margins";
    int jobs = -1;
    bool proved = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("margins", "Saturation profile, scale margins by bisection and the motor-level attainable moment set");
  sub->add_option("CONFIG", o->config, "YAML parameter file (its margins: and motors: sections)")->required();
  sub->add_option("--run", o->run, "run (controller) to analyse: ndi, facm, fdoacm or ccfntsm (default: margins.controller, else the first run)");
  sub->add_option("--jobs", o->jobs, "worker processes over margins (default: margins.jobs); the result does not depend on it")
      ->check(flags::integer(1, 256));
  sub->add_option("--out", o->out, "output directory")->capture_default_str();
  sub->add_flag("--proved", o->proved,
                "also the proved side of every bracket (as margins.proved: true): the reachable tube of the file's reach: "
                "section, by bisection over tubes (disturbance, manoeuvre, torque_limit)");
  sub->callback([o, &result] {
    const config::Config cfg = config::load_config(o->config);
    print_warnings(cfg, std::cerr);
    config::MarginsConfig mc = config::read_margins(cfg);
    if (!o->run.empty()) {
      if (o->run != "ndi" && o->run != "facm" && o->run != "fdoacm" && o->run != "ccfntsm")
        throw InputError("--run", o->run, "must be one of ndi, facm, fdoacm, ccfntsm");
      mc.controller = o->run;
    }
    if (o->jobs != -1) mc.params.jobs = o->jobs;
    if (o->proved) config::enable_proved_margins(cfg, mc, "--proved");
    (void)cfg.run(mc.controller);  // a run that does not exist: exit 2 before the output directory is made
    reports::OutputDir out(o->out, result.run);  // created (and checked) before the long run
    const studies::MarginsResult mf = studies::run_margins(cfg, mc);  // studies/margins.h
    for (const auto& [name, text] : mf.files) out.write(name, text);
    out.commit();
    std::cerr << mf.summary;
    std::cerr << fmt::format("margins: {} simulations in {:.2f} s; wrote {}/margins.json\n", mf.result.simulations,
                             mf.wall_s, o->out);
    result.code = kExitOk;
    // A tube that proves the spec where a member of its own class fails in simulation is a bug in
    // one of the two: said, and the exit is not 0.
    for (const auto& m : mf.result.margins)
      if (m.proved && m.proved->status == analysis::ProvedEdgeStatus::kContradiction) {
        std::cerr << "margins: CONTRADICTION: " << analysis::to_string(m.kind) << ": " << m.proved->message << "\n";
        result.code = kExitNumerical;
      }
  });
}

}  // namespace quadcert::apps
