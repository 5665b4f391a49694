// quadcert: certify the gains of a quadrotor attitude controller before flight.
#include <CLI/CLI.hpp>
#include <iostream>
#include <new>

#include "apps/cli_flags.h"
#include "apps/commands.h"
#include "apps/exit_codes.h"
#include "apps/interrupt.h"
#include "model/errors.h"

int main(int argc, char** argv) {
  using namespace quadcert;
  apps::interrupt::install(argc, argv);  // first: before any thread exists (see interrupt.h)
  CLI::App app{
      "quadcert — simulate, certify and stress-test the NDI + FDO + anti-saturation attitude controller of\n"
      "Zhang, Li, Zhang, Appl. Sci. 2024, 14, 3639.\n"
      "Exit codes: 0 ok, 1 a required condition fails, 2 bad input, 3 numerical failure, 130 interrupted."};
  app.require_subcommand(1);
  apps::CommandResult result;
  apps::add_simulate(app, result);
  apps::add_certify(app, result);
  apps::add_reproduce(app, result);
  apps::add_report(app, result);
  apps::add_worst_case(app, result);
  apps::add_margins(app, result);
  apps::add_check(app, result);
  apps::add_init(app, result);
  // every --out is checked while the command line is parsed, before anything runs
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (CLI::Option* out = sub->get_option_no_throw("--out")) out->check(apps::flags::output_dir());
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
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
