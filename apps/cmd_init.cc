// `quadcert init [--airframe NAME] [--force] FILE` — write a complete, commented starter file.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "apps/commands.h"
#include "apps/exit_codes.h"
#include "configs/starter.h"
#include "common/errors.h"

namespace quadcert::apps {

void add_init(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string file, airframe = "paper";
    bool force = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("init", "Write a complete, commented starter parameter file that passes `check`");
  sub->add_option("FILE", o->file, "the file to write")->required();
  std::string names;
  for (const std::string& a : config::starter_airframes()) names += (names.empty() ? "" : ", ") + a;
  sub->add_option("--airframe", o->airframe, "the airframe's values: " + names)->capture_default_str();
  sub->add_flag("--force", o->force, "overwrite FILE when it exists");
  sub->callback([o, &result] {
    const std::string text = config::starter_config(o->airframe);  // unknown airframe: exit 2 first
    std::error_code ec;
    if (std::filesystem::exists(o->file, ec) && !o->force)
      throw InputError("FILE", o->file, "exists; pass --force to overwrite it");
    const std::string tmp = o->file + ".tmp";
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out << text;
      if (!out.flush()) throw InputError("FILE", o->file, "cannot be written");
    }
    std::filesystem::rename(tmp, o->file, ec);
    if (ec) throw InputError("FILE", o->file, "cannot be written: " + ec.message());
    std::cerr << "init: wrote " << o->file << " (airframe " << o->airframe << "); next: quadcert check " << o->file << "\n";
    result.code = kExitOk;
  });
}

}  // namespace quadcert::apps
