// `quadcert roa CONFIG [--run NAME] [--samples N] [--out DIR] [--jobs N] [--seed S]`:
// region of attraction of one run of the file — sampled (6-D box and named 2-D slices, CGAL hulls)
// and cell mapping per slice, side by side, with the inclusion check cell map vs sampled
// (studies::run_roa over analysis::roa::study_quadrotor_roa). Writes roa.json,
// roa_samples.csv, roa_slice_<slice>.csv (x, y, outcome code, t_converge) and
// roa_cells_<slice>.csv atomically (reports/formats/output_dir.h).
#include <fmt/format.h>

#include <iostream>
#include <limits>
#include <memory>

#include "apps/cli_flags.h"
#include "apps/commands.h"
#include "apps/config_warnings.h"
#include "apps/exit_codes.h"
#include "configs/config.h"
#include "configs/roa_section.h"
#include "reports/formats/output_dir.h"
#include "studies/roa.h"

namespace quadcert::apps {

void add_roa(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string config, run, out = "out/roa";
    int samples = -1, jobs = -1;
    long seed = -1;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("roa", "Region of attraction of a run: sampled (CGAL hulls) and cell mapping, per slice");
  sub->add_option("CONFIG", o->config, "YAML parameter file (its roa: section)")->required();
  sub->add_option("--run", o->run, "run (controller) analysed: ndi, facm, fdoacm or ccfntsm (default: roa.controller, else the first)");
  sub->add_option("--samples", o->samples, "N of the 6-D box design (default: roa.samples)")->check(flags::integer(1, 100000000));
  sub->add_option("--jobs", o->jobs, "worker processes (default: roa.jobs); the result does not depend on it")
      ->check(flags::integer(1, 1024));
  sub->add_option("--seed", o->seed, "seed of the designs (default: roa.seed)")
      ->check(flags::integer(0, std::numeric_limits<long>::max()));
  sub->add_option("--out", o->out, "output directory")->capture_default_str();
  sub->callback([o, &result] {
    const config::Config cfg = config::load_config(o->config);
    print_warnings(cfg, std::cerr);
    config::RoaConfig rc = config::read_roa(cfg);
    if (!o->run.empty()) rc.controller = o->run;
    if (o->samples > 0) rc.box_params.samples = o->samples;
    if (o->jobs > 0) rc.box_params.jobs = rc.cells.jobs = o->jobs;
    if (o->seed >= 0) rc.box_params.seed = rc.cells.seed = static_cast<std::uint64_t>(o->seed);
    reports::OutputDir dir(o->out, result.run);  // created (and checked) before the long run
    const std::string who = cfg.name + " / " + cfg.run(rc.controller).label;
    const studies::RoaResult r =
        studies::run_roa(cfg, rc, [&](const std::string& line) { std::cerr << "roa: " << who << ": " << line << "\n"; });
    dir.write("roa_samples.csv", r.samples_csv);
    for (const auto& [name, text] : r.cell_csvs) dir.write(name, text);
    for (const auto& [name, text] : r.slice_csvs) dir.write(name, text);
    dir.write("roa.json", r.json.dump(2) + "\n");
    dir.commit();
    const auto& c = r.study.box.counts;
    const std::string apart = c[2] > 0 ? fmt::format(" ({} of them start outside the Euler chart, cos θ0 < plant.cos_theta_min)",
                                                     r.study.box.singular_at_start)
                                       : std::string();
    std::cerr << fmt::format("roa: box: {} converged, {} diverged, {} singular{}, {} undecided of {} (sampled); wrote {}\n", c[0],
                             c[1], c[2], apart, c[3], r.study.box.outcome.size(), o->out);
    if (!r.study.undecided_note.empty()) std::cerr << "roa: NOTE: box: " << r.study.undecided_note << "\n";
    bool contradiction = false;
    for (const auto& sl : r.study.slices) {
      for (const std::string& w : sl.warnings) std::cerr << "roa: WARNING: slice " << sl.spec.name << ": cell map: " << w << "\n";
      if (!sl.proved) continue;
      std::cerr << "roa: slice " << sl.spec.name << ": proved cells: "
                << (sl.proved->status == analysis::roa::ProvedCellsStatus::kOk ? "" : std::string(analysis::roa::to_string(sl.proved->status)) + ": ") << sl.proved->message << "\n";
      contradiction = contradiction || sl.proved->contradictions > 0;
    }
    const auto& cert = r.study.certified;
    std::cerr << "roa: certified (theorem-1 V): " << analysis::roa::to_string(cert.status) << ": " << cert.reason << "\n";
    if (cert.status == analysis::roa::CertifiedStatus::kSoundnessFailure) {
      std::cerr << "roa: *** SOUNDNESS FAILURE of the certified estimate: a run inside the certified set did not converge ***\n";
      result.code = kExitConditionFailed;
      return;
    }
    result.code = kExitOk;
    if (contradiction) {  // a certified cell holds a failed run of a member of its class: a bug
      std::cerr << "roa: *** CONTRADICTION: a proved cell holds a sample that failed ***\n";
      result.code = kExitNumerical;
    }
  });
}

}  // namespace quadcert::apps
