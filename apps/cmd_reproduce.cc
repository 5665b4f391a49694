// `quadcert reproduce [--out DIR] [--jobs N] [--configs DIR] [--worst-case M] [--margins M] [--roa M]`:
// everything of the paper's Section 4 (Scenario 1, Scenario 2, Fig. 3), the claims of MODEL.md §7
// checked, both gain sets certified, Scenario 2's worst case, margins and ROA, and the HTML report.
// The work is studies::run_reproduce (studies/reproduce.h, which lists the files); this maps the flags
// and prints its progress lines on stderr.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "apps/cli_flags.h"
#include "apps/commands.h"
#include "apps/exit_codes.h"
#include "studies/paper/data_dirs.h"
#include "reports/formats/output_dir.h"
#include "studies/reproduce.h"

namespace quadcert::apps {

void add_reproduce(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string out = "out/reproduce", configs;
    studies::ReproduceOptions lib;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "reproduce",
      "Reproduce the paper's Section 4 (Scenario 1, Scenario 2, Fig. 3), check its claims and write the HTML report");
  sub->add_option("--out", o->out, "output directory (index.html, summary.json, CSVs)")->capture_default_str();
  sub->add_option("--jobs", o->lib.jobs, "worker processes for the simulations and analyses (results do not depend on it)")
      ->capture_default_str()
      ->check(flags::integer(1, 64));
  sub->add_option("--configs", o->configs,
                  "directory holding paper_s1.yaml, paper_s2.yaml, paper_fig3.yaml (default: the installed "
                  "<prefix>/share/quadcert/configs next to this executable, else the source tree's, else ./configs)");
  sub->add_option("--worst-case", o->lib.worst_case,
                  "worst-case disturbance search on Scenario 2: config (paper_s2.yaml's worst_case: settings; a few "
                  "seconds with the default SLP method), quick (2 starts x 15 iterations) or none")
      ->capture_default_str()
      ->check(CLI::IsMember({"quick", "config", "none"}));
  sub->add_option("--margins", o->lib.margins,
                  "margins of Scenario 2 (studies/margins.h, as `quadcert margins`): config (paper_s2.yaml's "
                  "margins: section, with the proved edges of its reach: section; about 2 min on 2 cores) or none")
      ->capture_default_str()
      ->check(CLI::IsMember({"config", "none"}));
  sub->add_option("--roa", o->lib.roa,
                  "region of attraction of Scenario 2's FDOACM run (studies/roa.h, as `quadcert roa`): quick "
                  "(paper_s2.yaml's roa: settings at 2,048 box samples, 512 per slice, 100 x 100 cells), config "
                  "(the section as it is) or none")
      ->capture_default_str()
      ->check(CLI::IsMember({"quick", "config", "none"}));
  sub->callback([o, &result] {
    studies::ReproduceOptions opts = o->lib;
    opts.configs_dir = o->configs.empty() ? studies::paper_configs_dir().string() : o->configs;
    opts.out_label = o->out;
    reports::OutputDir out(o->out, result.run);  // refused (exit 2) before the work, written all or nothing after it
    const studies::ReproduceResult r =
        studies::run_reproduce(opts, [](const std::string& line) { std::cerr << "reproduce: " << line << '\n'; });
    studies::write_reproduce(r, out);
    std::cerr << fmt::format("reproduce: wrote {} files to {}/ (index.html) in {:.1f} s\n", r.files.size(), o->out,
                             r.wall_s);
    result.code = kExitOk;
  });
}

}  // namespace quadcert::apps
