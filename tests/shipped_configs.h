// The shipped parameter files (configs/<name>.yaml) as the tests read them: their text, ending
// with a newline so that a test can append a section, and the parsed Config.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "configs/config.h"

namespace quadcert::testing {

/// The text of configs/<name>.yaml ("paper_s2"), ending with '\n'; throws when it cannot be read.
inline std::string shipped_config_text(const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(QUADCERT_SOURCE_DIR) / "configs" / (name + ".yaml");
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  if (!s.empty() && s.back() != '\n') s += '\n';
  return s;
}

/// configs/<name>.yaml parsed (source name "<name>.yaml").
inline config::Config shipped_config(const std::string& name) {
  return config::parse_config(shipped_config_text(name), name + ".yaml");
}

}  // namespace quadcert::testing
