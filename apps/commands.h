// Subcommands of `quadcert`. Each add_* registers its CLI11 subcommand; its callback returns an
// exit code through `result` (see exit_codes.h). Errors propagate as InputError/NumericalError
// and main() maps them to one-line messages and exit codes.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>

#include "reports/formats/run_manifest.h"

namespace quadcert::apps {

struct CommandResult {
  int code = 0;
  /// The run context main() builds from the parsed subcommand when it has --out (its name,
  /// --force, the parameter file); the command passes it to its OutputDir (reports/formats/run_manifest.h).
  std::optional<reports::RunContext> run;
};

void add_simulate(CLI::App& app, CommandResult& result);
void add_certify(CLI::App& app, CommandResult& result);
void add_reproduce(CLI::App& app, CommandResult& result);  // cmd_reproduce.cc
void add_report(CLI::App& app, CommandResult& result);     // cmd_report.cc
void add_worst_case(CLI::App& app, CommandResult& result);  // cmd_worst_case.cc
void add_margins(CLI::App& app, CommandResult& result);     // cmd_margins.cc
void add_roa(CLI::App& app, CommandResult& result);         // cmd_roa.cc
void add_check(CLI::App& app, CommandResult& result);       // cmd_check.cc
void add_init(CLI::App& app, CommandResult& result);        // cmd_init.cc
void add_sweep(CLI::App& app, CommandResult& result);       // cmd_sweep.cc
void add_tune(CLI::App& app, CommandResult& result);        // cmd_tune.cc
void add_log(CLI::App& app, CommandResult& result);         // cmd_log.cc
void add_reach(CLI::App& app, CommandResult& result);       // cmd_reach.cc

}  // namespace quadcert::apps
