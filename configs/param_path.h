// A numeric parameter of a parameter file named by its path (`quadcert sweep --param`):
//   controller.C1        every entry of a numeric list (a value given for it sets all entries)
//   controller.C1[0]     one entry of a list (0-based)
//   plant.J[2]           likewise
//   observer.k           a scalar
//   reference.channels[1].amplitude   a key inside a list of mappings
// Paths are resolved on the file's YAML tree, so every numeric key of every section is reachable
// without a table of names; the swept file is then parsed and validated by config::parse_config
// like any other, so a value that breaks a rule is refused with that rule.
//
// A path must name a node that exists in the file (a key the file omits would otherwise be
// silently defaulted by the loader and the sweep would vary nothing), and that node must be a
// number or a list of numbers. The error names the path, the part that does not resolve, and the
// keys that exist there (with "did you mean" for a near miss).
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "common/errors.h"

namespace quadcert::config {

/// One step of a path: a mapping key, optionally followed by a list index.
struct PathStep {
  std::string key;
  std::optional<std::size_t> index;
};

struct ParamPath {
  std::string text;             ///< as written, e.g. "controller.C1[0]"
  std::vector<PathStep> steps;  ///< parsed
};

/// Parses `text` (syntax only). Problems are reported for `field` (e.g. "--param").
ParamPath parse_param_path(const std::string& text, const std::string& field, Problems& problems);

/// The numbers at `path` in `root` (one for a scalar or an indexed entry, all entries for a
/// list). Appends a problem (field = the path) and returns nothing when the path does not
/// resolve to a number or a list of numbers.
std::optional<std::vector<double>> numeric_values(const YAML::Node& root, const ParamPath& path, Problems& problems);

/// Sets the number(s) at `path` of `root` to `value` (every entry of a list). The path must have
/// resolved with numeric_values(); asserts otherwise.
void set_numeric(YAML::Node root, const ParamPath& path, double value);

/// The YAML text of `root` with `value` set at every path of `paths` (values[i] at paths[i]).
std::string with_values(const YAML::Node& root, const std::vector<ParamPath>& paths, const std::vector<double>& values);

}  // namespace quadcert::config
