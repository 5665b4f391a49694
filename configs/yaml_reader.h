// Typed, schema-checked reading of a YAML parameter file. Collects every problem at once:
// wrong types, non-finite numbers, duplicate keys, unknown keys (with the nearest known key
// suggested), missing required keys — each with its field path, value, rule, line and column.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/errors.h"
#include "model/math.h"

namespace quadcert::config {

class YamlReader;

/// One YAML mapping being read. Keys that were never asked for are reported by finish().
class YamlMap {
 public:
  YamlMap(YamlReader& r, YAML::Node node, std::string path);
  YamlMap(YamlMap&& o) noexcept;
  YamlMap& operator=(YamlMap&&) = delete;
  /// Reports unknown keys (call once after all reads; the destructor calls it too).
  void finish();
  ~YamlMap();

  bool present() const { return node_.IsDefined() && !node_.IsNull(); }
  bool has(const std::string& key) const;
  const std::string& path() const { return path_; }
  /// The reader this mapping reports its problems to (a field's own rule adds its problem here).
  YamlReader& reader() { return r_; }

  // Each get() reads key into dst when present (dst keeps its default otherwise); `required`
  // makes absence a problem. Returns true when a valid value was read.
  bool get(const std::string& key, double& dst, bool required = false);
  bool get(const std::string& key, int& dst, bool required = false);
  bool get(const std::string& key, long& dst, bool required = false);
  bool get(const std::string& key, bool& dst, bool required = false);
  bool get(const std::string& key, std::string& dst, bool required = false);
  /// A 3-vector: a list of 3 numbers, or one number for all three channels.
  bool get(const std::string& key, Vec3d& dst, bool required = false);
  bool get(const std::string& key, std::vector<double>& dst, bool required = false);
  bool get(const std::string& key, std::vector<std::string>& dst, bool required = false);
  /// A string that must be one of `choices`.
  bool get_choice(const std::string& key, std::string& dst, const std::vector<std::string>& choices,
                  bool required = false);
  /// A child mapping (absent: an empty map that reads nothing).
  YamlMap map(const std::string& key, bool required = false);
  /// A child sequence of mappings.
  std::vector<YamlMap> list(const std::string& key, bool required = false);
  /// The raw node (marks the key as known).
  YAML::Node raw(const std::string& key);
  /// Marks `key` as known without reading it.
  void allow(const std::string& key) { used_.insert(key); }

 private:
  std::optional<YAML::Node> fetch(const std::string& key, bool required);
  bool number(const YAML::Node& n, const std::string& field, double& out);
  YamlReader& r_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> used_;
  bool finished_ = false;
};

/// Owns the document and the list of problems.
class YamlReader {
 public:
  /// Parses `text`; a syntax error becomes a problem with line and column.
  YamlReader(const std::string& text, std::string source);
  bool ok_syntax() const { return parsed_; }
  YamlMap root();
  Problems& problems() { return problems_; }
  /// Adds a problem; its value and field are made printable (control bytes and invalid UTF-8
  /// escaped, cut to one short line).
  void add(Problem p);
  void add(const YAML::Node& at, std::string field, std::string value, std::string rule);
  /// The line of a field path read so far (for attaching lines to Params::validate() problems).
  std::map<std::string, std::pair<int, int>>& locations() { return locations_; }
  /// Attaches line/column to problems whose field (or a parent of it) was read from the file.
  void locate(Problems& ps) const;

 private:
  YAML::Node doc_;
  bool parsed_ = false;
  std::string source_;
  Problems problems_;
  std::map<std::string, std::pair<int, int>> locations_;
};

/// Reads a YAML scalar as a finite double: plain decimal notation only (locale-independent);
/// quoted strings, NaN/infinities (.nan, .inf, nan, inf), values beyond a double's range and
/// anything with trailing characters are refused with the rule in `why`.
bool parse_number(const YAML::Node& n, double& out, std::string& why);
/// A node as shown in a Problem's value: the scalar (control bytes escaped, cut at 80
/// characters), "a list of N", "a mapping" or "null".
std::string describe(const YAML::Node& n);

/// Levenshtein distance (for "did you mean" suggestions).
std::size_t edit_distance(const std::string& a, const std::string& b);

/// Appends the problems of `more` (a Params::validate() list) whose field `into` has no problem
/// for yet: the reader's own message for a field stands, validate()'s rule for it is not repeated.
void append_new_fields(Problems& into, Problems more);

}  // namespace quadcert::config
