// `quadcert check CONFIG` — validate a parameter file (every section, every problem at once);
// `quadcert check --markdown` — print the format reference (docs/CONFIG.md) from the schema.
#include <iostream>
#include <memory>

#include "apps/commands.h"
#include "apps/config_warnings.h"
#include "apps/exit_codes.h"
#include "configs/config.h"
#include "configs/schema.h"

namespace quadcert::apps {

void add_check(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string config;
    bool markdown = false;
    bool defaults = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("check", "Validate a parameter file: exit 0 (\"ok\" and any warnings) or 2 with every problem");
  sub->add_option("CONFIG", o->config, "YAML parameter file");
  sub->add_flag("--defaults", o->defaults, "also list every default the loader applied");
  sub->add_flag("--markdown", o->markdown, "print the reference of the format (docs/CONFIG.md) and exit");
  sub->callback([o, &result] {
    if (o->markdown) {
      std::cout << config::config_markdown();
      result.code = kExitOk;
      return;
    }
    if (o->config.empty()) throw InputError("CONFIG", "", "required: the parameter file to check");
    const config::Config cfg = config::load_config(o->config);
    print_warnings(cfg, std::cerr);
    if (o->defaults)
      for (const std::string& d : cfg.defaults_applied) std::cout << "default: " << d << "\n";
    std::cout << "ok: " << o->config << " (" << cfg.warnings.size() << " warning" << (cfg.warnings.size() == 1 ? "" : "s") << ", "
              << cfg.defaults_applied.size() << " defaults applied)\n";
    result.code = kExitOk;
  });
}

}  // namespace quadcert::apps
