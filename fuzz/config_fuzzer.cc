// libFuzzer target for the parameter-file loader (docs/ROBUSTNESS.md, "Fuzzing").
//
// Any input must either load or be refused with InputError; any other exception, a crash, a
// sanitizer report, a hang or unbounded memory is a bug. Built with clang when
// QUADCERT_FUZZ=ON (fuzz/CMakeLists.txt); run by scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "configs/config.h"
#include "common/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const quadcert::config::Config c = quadcert::config::parse_config(text, "fuzz.yaml");
    // a loaded config must satisfy what the loader promises
    if (c.runs.empty() || c.name.empty()) {
      std::fprintf(stderr, "parse_config accepted a config without runs or name\n");
      std::abort();
    }
    for (const auto& r : c.runs) (void)c.loop_for(r).validate();
  } catch (const quadcert::InputError& e) {
    if (e.problems().empty()) {
      std::fprintf(stderr, "InputError without problems\n");
      std::abort();
    }
    for (const auto& p : e.problems()) {
      if (p.field.empty() || p.rule.empty() || p.value.size() > 200) {
        std::fprintf(stderr, "malformed problem: %s\n", p.str().c_str());
        std::abort();
      }
    }
  }
  // any other exception escapes and libFuzzer reports it as a crash
  return 0;
}
