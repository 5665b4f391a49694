// The schema of the parameter file: sections, their kinds and every key with unit, paper symbol,
// default and rule. The loader uses it to refuse keys that belong to another kind
// (check_kind_keys) and docs/CONFIG.md is generated from it (config_markdown), so the two cannot
// disagree (tests/configs/schema_test.cc compares the checked-in file with the generated one).
#pragma once

#include <string>
#include <vector>

#include "configs/yaml_reader.h"

namespace quadcert::config {

/// One key of a section or of a kind.
struct KeyDoc {
  std::string key;
  std::string unit;     ///< "rad", "N·m", "1" (dimensionless), "" (not a quantity)
  std::string symbol;   ///< the paper's symbol and equation, "" when none
  std::string def;      ///< the default; "required" when the key must be given
  std::string rule;     ///< the rule the value must satisfy
  std::string doc;      ///< one line
};

/// A kind of a section (e.g. disturbance kind `sines`): the keys that only it reads.
struct KindDoc {
  std::string name;
  std::string doc;
  std::vector<KeyDoc> keys;
};

/// A section (a YAML mapping) of the file, by its path ("reference.channels[]").
struct SectionDoc {
  std::string path;
  std::string doc;
  std::string presence;        ///< "required", "optional", or the condition that requires it
  std::vector<KeyDoc> keys;    ///< keys every kind reads (including `kind` itself)
  std::vector<KindDoc> kinds;  ///< empty: the section has no kinds
};

/// Every section of the file, in the order of docs/CONFIG.md.
const std::vector<SectionDoc>& schema();
/// The section `path` of schema(); asserts it exists.
const SectionDoc& section_doc(const std::string& path);

/// Reports (into `r`) every key of `m` that belongs to a kind of section `section` other than
/// `kind`: "is a key of kind X, not of kind Y (kind Y accepts: a, b, c)". Such a key is silently
/// unused otherwise (e.g. `amplitude` on a smooth_step channel).
void check_kind_keys(YamlReader& r, YamlMap& m, const std::string& section, const std::string& kind);

/// The reference of the format, in Markdown (the text of docs/CONFIG.md).
std::string config_markdown();

}  // namespace quadcert::config
