// `quadcert report RUN_DIR`: (re)builds RUN_DIR/index.html from the run's saved JSON and CSV,
// for the output directory of any command (reports/html/run_inputs.h: run.json says which command
// wrote it and lists its files; summary.json, certificate*.json, worst_case.json, margins.json,
// roa.json and sweep.json each add their sections), without re-running anything. A missing or corrupt file
// is an InputError (exit 2) naming it and leaves index.html untouched.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "apps/commands.h"
#include "apps/exit_codes.h"
#include "reports/html/page.h"
#include "reports/formats/output_dir.h"
#include "reports/html/run_inputs.h"

namespace quadcert::apps {

void add_report(CLI::App& app, CommandResult& result) {
  auto dir = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "report", "Write RUN_DIR/index.html from the run's saved JSON/CSV: the --out directory of any command "
                "(simulate, certify, worst-case, margins, roa, sweep, reproduce)");
  sub->add_option("RUN_DIR", *dir, "a directory written by a quadcert command (its run.json lists the files)")->required();
  sub->callback([dir, &result] {
    const reports::RunInputs in = reports::load_run_dir(*dir);
    const std::string html = reports::render_report_html(in);
    reports::OutputDir out(*dir);
    out.write("index.html", html);
    out.commit();
    std::string parts;
    auto part = [&](bool on, const std::string& what) {
      if (on) parts += (parts.empty() ? "" : ", ") + what;
    };
    part(in.has_reproduce_summary(), "the paper's figures and claims");
    part(in.has_simulate_summary(), "the simulation");
    part(!in.certificates.empty(), std::to_string(in.certificates.size()) + " certificate(s)");
    part(in.worst_case.has_value(), "the worst case");
    part(in.margins.has_value(), "the margins");
    part(in.roa.has_value(), "the region of attraction");
    part(in.sweep.has_value(), "the sweep");
    part(in.flight_log.has_value(), "the flight log");
    std::cerr << fmt::format("report: wrote {}/index.html for `{}`: {}\n", *dir, in.command, parts);
    result.code = kExitOk;
  });
}

}  // namespace quadcert::apps
