// quadcert: certify the gains of a quadrotor attitude controller before flight.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <new>

#include "apps/cli_flags.h"
#include "apps/commands.h"
#include "apps/exit_codes.h"
#include "apps/interrupt.h"
#include "configs/config.h"
#include "common/errors.h"
#include "reports/formats/output_dir.h"
#include "reports/formats/build_info.h"
#include "reports/formats/run_manifest.h"

int main(int argc, char** argv) {
  using namespace quadcert;
  apps::interrupt::install(argc, argv);  // first: before any thread exists (see interrupt.h)
  CLI::App app{
      "quadcert — simulate, certify and stress-test the NDI + FDO + anti-saturation attitude controller of\n"
      "Zhang, Li, Zhang, Appl. Sci. 2024, 14, 3639.\n"
      "Exit codes: 0 ok, 1 a required condition fails, 2 bad input, 3 numerical failure, 130 interrupted."};
  app.set_version_flag("--version", fmt::format("quadcert {} (git {})", reports::tool_version(), reports::git_revision()));
  app.require_subcommand(1);
  apps::CommandResult result;
  apps::add_simulate(app, result);
  apps::add_certify(app, result);
  apps::add_reproduce(app, result);
  apps::add_report(app, result);
  apps::add_worst_case(app, result);
  apps::add_margins(app, result);
  apps::add_roa(app, result);
  apps::add_check(app, result);
  apps::add_init(app, result);
  apps::add_sweep(app, result);
  apps::add_tune(app, result);
  apps::add_log(app, result);
  apps::add_reach(app, result);
  // every --out is checked while the command line is parsed, before anything runs; a command with
  // --out also gets --force and the run context (reports/formats/run_manifest.h: one run directory, one
  // run), checked against an explicit --out as soon as the subcommand is parsed
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (CLI::Option* out = sub->get_option_no_throw("--out")) {
      out->check(apps::flags::output_dir());
      auto force = std::make_shared<bool>(false);
      sub->add_flag("--force", *force, "replace the results of another command in --out (each run directory holds one run)");
      sub->parse_complete_callback([sub, out, force, &result] {
        reports::RunContext ctx{sub->get_name(), *force, {}, {}};
        if (const CLI::Option* c = sub->get_option_no_throw("CONFIG"); c && c->count() > 0) {
          ctx.config = c->results().front();
          std::error_code ec;
          if (std::filesystem::is_regular_file(ctx.config, ec))  // (an unreadable file is the command's error)
            ctx.config_sha256 = config::sha256_hex(reports::read_text_file(ctx.config));
        }
        result.run = ctx;
        if (*force || out->count() == 0) return;  // the default --out is checked when it is opened
        const std::string dir = out->results().front();
        if (const std::string why = reports::check_run_dir(dir, sub->get_name(), ctx.config); !why.empty())
          throw InputError("--out", dir, why);
      });
    }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << " (see --help)\n";
    return apps::kExitBadInput;
  } catch (const InputError& e) {
    if (e.problems().size() <= 1) {
      std::cerr << "error: " << e.what() << "\n";
    } else {
      constexpr std::size_t kShown = 50;
      std::cerr << "error: " << e.problems().size() << " problems in the input:\n";
      for (std::size_t i = 0; i < e.problems().size() && i < kShown; ++i) std::cerr << "  " << e.problems()[i].str() << "\n";
      if (e.problems().size() > kShown) std::cerr << "  ... and " << e.problems().size() - kShown << " more\n";
    }
    return apps::kExitBadInput;
  } catch (const NumericalError& e) {
    std::cerr << "error: numerical failure: " << e.what() << "\n";
    return apps::kExitNumerical;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: numerical failure: out of memory (reduce the horizon, output rate or search size)\n";
    return apps::kExitNumerical;
  } catch (const std::exception& e) {
    std::cerr << "error: internal: " << e.what() << "\n";
    return apps::kExitNumerical;
  }
  return result.code;
}
