// `quadcert reach CONFIG [--run NAME] [--out DIR] [--time-limit S]` (docs/proofs/reach.md):
// the validated tube of one run for every start in reach.start's box and every disturbance of
// reach.class, and the rows it proves (reach.json, reach.csv). Exit 0 when every required row is
// proved, 1 when not (undecided), 2 for bad input. The work is studies/reach.h.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "apps/commands.h"
#include "apps/config_warnings.h"
#include "apps/exit_codes.h"
#include "configs/reach_section.h"
#include "reports/formats/output_dir.h"
#include "studies/reach.h"

namespace quadcert::apps {

void add_reach(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string config, run, out = "out/reach";
    double time_limit = 0.0;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("reach", "Prove a reachable tube of one run for every start in a box and every disturbance of a class");
  sub->add_option("CONFIG", o->config, "parameter file (YAML) with an optional reach: section")->required();
  sub->add_option("--run", o->run, "the run analysed: ndi, facm or fdoacm (default reach.run, else the first run)");
  sub->add_option("--out", o->out, "output directory (reach.json, reach.csv)")->capture_default_str();
  sub->add_option("--time-limit", o->time_limit, "wall-time budget in s (default reach.time_limit)");
  sub->callback([o, &result] {
    const config::Config cfg = config::load_config(o->config);
    print_warnings(cfg, std::cerr);
    config::require_attitude_loop(cfg, "reach");
    config::ReachConfig rc = config::read_reach(cfg);
    if (!o->run.empty()) rc.run = o->run;
    if (o->time_limit != 0.0) {
      if (!(o->time_limit > 0.0 && std::isfinite(o->time_limit)))
        throw InputError("--time-limit", format_value(o->time_limit), "must be finite, > 0 (s)");
      rc.study.time_limit = o->time_limit;
    }
    const studies::ReachResult res = studies::run_reach(cfg, rc);  // bad input throws before anything is written
    reports::OutputDir out(o->out, result.run);
    out.write("reach.json", res.json.dump(2) + "\n");
    out.write("reach.csv", res.csv);
    if (!res.attack_csv.empty()) out.write("reach_attack.csv", res.attack_csv);
    out.write("reach_run.csv", res.run_csv);
    out.commit();
    const analysis::ReachStudyResult& st = res.study;
    std::cout << fmt::format("reach: {} — {}{}\n", res.run, st.status == analysis::ReachVerdict::kProved ? "PROVED" : st.status == analysis::ReachVerdict::kRefuted ? "REFUTED" : "UNDECIDED",
                             st.message.empty() ? "" : ": " + st.message);
    for (const analysis::ReachRow& r : st.rows)
      std::cout << fmt::format("  {:<20} {:<9} {:>10}  limit {:<8} {:<5}  attack {:>10}  ratio {}\n", r.id, r.evidence,
                               std::isnan(r.value) ? "—" : fmt::format("{:.4g}", r.value),
                               std::isfinite(r.limit) ? fmt::format("{:.4g}", r.limit) : "—", r.holds ? "holds" : "",
                               std::isnan(r.attack) ? "—" : fmt::format("{:.4g}", r.attack),
                               std::isnan(r.ratio_to_attack) ? "—" : fmt::format("{:.3g}", r.ratio_to_attack));
    if (!st.attack_message.empty()) std::cout << "  " << st.attack_message << "\n";
    std::cerr << fmt::format("reach: tube {} to t = {:.4g} s in {:.1f} s; wrote {}/reach.json, reach.csv, reach_run.csv{} (quadcert report DIR draws them)\n",
                             analysis::to_string(st.tube.status), st.tube.t_reached, st.seconds, o->out,
                             res.attack_csv.empty() ? "" : ", reach_attack.csv");
    for (const std::string& w : res.warnings) std::cerr << "reach: WARNING: " << w << "\n";
    // a member's run outside the proved band is a bug, not a verdict: no result to trust
    result.code = !res.warnings.empty() ? kExitNumerical : st.status == analysis::ReachVerdict::kProved ? kExitOk : kExitConditionFailed;
  });
}

}  // namespace quadcert::apps
