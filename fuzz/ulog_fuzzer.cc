// libFuzzer target for the ULog reader (analysis/ulog.h, docs/ROBUSTNESS.md "Fuzzing").
//
// Any input must either parse or be refused with InputError; any other exception, a crash, a
// sanitizer report, a hang or unbounded memory is a bug. What a parse returns must be consistent
// (every column as long as its topic, warnings within the input), and the text outputs must be
// producible from it. Run by scripts/fuzz.sh with slices of tests/data/ulog/*.ulg as seeds.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "analysis/ulog.h"
#include "common/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const quadcert::analysis::UlogFile f = quadcert::analysis::parse_ulog(bytes);
    for (const auto& t : f.topics) {
      if (t.columns.size() != t.field_names.size() || t.field_types.size() != t.field_names.size()) {
        std::fprintf(stderr, "topic %s: %zu columns for %zu names\n", t.name.c_str(), t.columns.size(),
                     t.field_names.size());
        std::abort();
      }
      for (const auto& c : t.columns)
        if (c.size() != t.size()) {
          std::fprintf(stderr, "topic %s: a column of %zu values for %zu messages\n", t.name.c_str(), c.size(),
                       t.size());
          std::abort();
        }
    }
    for (const auto& w : f.warnings)
      if (w.offset > size || w.text.empty()) {
        std::fprintf(stderr, "warning at offset %llu of %zu: %s\n", static_cast<unsigned long long>(w.offset),
                     size, w.text.c_str());
        std::abort();
      }
    (void)quadcert::analysis::messages_text(f);
    (void)quadcert::analysis::info_text(f, true);
  } catch (const quadcert::InputError& e) {
    if (e.problems().empty() || e.problems()[0].field.empty() || e.problems()[0].rule.empty()) {
      std::fprintf(stderr, "malformed InputError: %s\n", e.what());
      std::abort();
    }
  }
  // any other exception escapes and libFuzzer reports it as a crash
  return 0;
}
