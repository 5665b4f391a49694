// `quadcert report RUN_DIR`: rebuilds RUN_DIR/index.html from the run's saved JSON and CSV
// (summary.json, the CSVs it names, certificate*.json, worst_case.json), without re-running
// anything. A missing or corrupt file is an InputError (exit 2) and leaves index.html untouched.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "apps/commands.h"
#include "apps/exit_codes.h"
#include "reports/html_report.h"
#include "reports/output_dir.h"
#include "reports/run_inputs.h"

namespace quadcert::apps {

void add_report(CLI::App& app, CommandResult& result) {
  auto dir = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "report", "Rebuild RUN_DIR/index.html from the run's saved CSV/JSON (adds certificate*.json, worst_case.json if present)");
  sub->add_option("RUN_DIR", *dir, "a directory written by `quadcert reproduce`")->required();
  sub->callback([dir, &result] {
    const reports::RunInputs in = reports::load_run_dir(*dir);
    const std::string html = reports::render_report_html(in);
    reports::OutputDir out(*dir);
    out.write("index.html", html);
    out.commit();
    std::cerr << fmt::format("report: wrote {}/index.html ({} certificate file(s), worst case {})\n", *dir,
                             in.certificates.size(), in.worst_case ? "included" : "not run");
    result.code = kExitOk;
  });
}

}  // namespace quadcert::apps
