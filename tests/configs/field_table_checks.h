// Checks of the field tables (configs/fields.h) shared by the section tests of tests/configs/:
// the schema documents exactly a table's keys, every key reads back, a printed default is the
// value applied, and each stated rule is enforced (a value just outside it refused naming its
// field). One statement of each check; the tests hold their own test values.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "configs/config.h"
#include "configs/fields.h"
#include "configs/schema.h"

namespace quadcert::config::testing {

/// Key → value as written in a parameter file (YAML text).
using Values = std::map<std::string, std::string>;

/// A minimal valid scenario: one facm run, a zero disturbance, constant references.
inline const std::string kMinimal = R"(name: minimal
plant: {J: [0.004, 0.004, 0.006], u_max: 0.5}
reference: {channels: [{kind: constant}, {kind: constant}, {kind: constant}]}
disturbance: {kind: zero}
controller: {C1: 3, C2: 1, C3: 15, C4: 1, K1: 5, K2: 1, K3: 2, K4: 0.1, b1: 0.05, m: 99, n: 103}
observer: {A1: 100, A2: 300, k: 100}
initial: {x1: [0, 0, 0.3], x2: 0}
runs: [{controller: facm}]
)";

/// A minimal valid scenario with one fdoacm run (C1 = 3.75, the references' offsets written out).
inline const std::string kMinimalFdoacm =
    "name: t\n"
    "plant: {J: [0.004, 0.004, 0.006], u_max: 0.5}\n"
    "runs: [{controller: fdoacm}]\n"
    "disturbance: {kind: zero}\n"
    "controller: {C1: 3.75, C2: 1, C3: 15, C4: 1, K1: 5, K2: 1, K3: 2, K4: 0.1, b1: 0.05, m: 99, n: 103}\n"
    "observer: {A1: 100, A2: 300, k: 100}\n"
    "initial: {x1: [0, 0, 0.3], x2: 0}\n"
    "reference: {channels: [{kind: constant, offset: 0}, {kind: constant, offset: 0}, {kind: constant, offset: 0}]}\n";

/// The keys of a field table, in its order.
template <class P>
std::vector<std::string> keys_of(const std::vector<Field<P>>& fields) {
  std::vector<std::string> out;
  for (const Field<P>& f : fields) out.push_back(f.doc.key);
  return out;
}

/// The keys of a list of key documents, in its order.
inline std::vector<std::string> keys_of(const std::vector<KeyDoc>& docs) {
  std::vector<std::string> out;
  for (const KeyDoc& d : docs) out.push_back(d.key);
  return out;
}

/// Values just outside a stated rule ("finite, > 0", "finite", "≥ a", ">= a", "> a", "in [a, b]"
/// with ( ) for open ends and b a number or a key's name, each optionally "whole number …" or
/// "finite, ≥ a", "before the end of the horizon"); empty when the rule states no numeric bound.
inline std::vector<std::string> violations(const std::string& rule) {
  const std::string num = "(-?[0-9.]+(?:e-?[0-9]+)?)";
  const std::regex ge("^(?:finite, )?(whole number )?(?:≥|>=) " + num), gt("^> " + num);
  const std::regex in("^(whole number )?in ([\\[(])" + num + ", (-?[0-9.]+(?:e-?[0-9]+)?|[a-z_]+)([\\])])");
  std::smatch m;
  if (rule.rfind("finite, > 0", 0) == 0) return {"0", "-1"};
  if (rule == "finite") return {".inf"};
  if (rule == "before the end of the horizon") return {"1e3"};  // kMinimal's horizon is 10 s
  if (std::regex_search(rule, m, ge)) return {format_value(std::stod(m[2]) - 1)};
  if (std::regex_search(rule, m, gt)) return {m[1], format_value(std::stod(m[1]) - 1)};
  if (!std::regex_search(rule, m, in)) return {};
  const bool whole = m[1].matched;
  const double lo = std::stod(m[3]);
  std::vector<std::string> out;
  if (m[2] == "(") out.push_back(m[3]);
  else out.push_back(format_value(whole || lo <= 0 ? lo - 1 : lo / 2));
  const std::string upper = m[4];
  if (upper[0] == '-' || (upper[0] >= '0' && upper[0] <= '9') || upper[0] == '.') {  // a number, not a key's name
    const double hi = std::stod(upper);
    out.push_back(m[5] == ")" ? upper : format_value(whole ? hi + 1 : hi * 2 + 1));
  }
  return out;
}

/// `v` as a YAML flow mapping {key: value, …}.
inline std::string flow(const Values& v) {
  std::string t;
  for (const auto& [k, x] : v) t += (t.empty() ? "" : ", ") + k + ": " + x;
  return "{" + t + "}";
}

/// `base` with each entry of the mapping `section` set in the (dotted, nested) section `path`,
/// beside the keys the section has there.
inline std::string with_section(const std::string& path, const YAML::Node& section, const std::string& base = kMinimal) {
  YAML::Node root = YAML::Load(base);
  YAML::Node n = root;
  for (std::size_t a = 0, b; a <= path.size(); a = b + 1) {  // "simulation.sampled": nested maps
    b = std::min(path.find('.', a), path.size());
    n.reset(n[path.substr(a, b - a)]);
  }
  for (const auto& kv : section) n[kv.first.as<std::string>()] = kv.second;
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

/// The problems (InputError::what) `load()` throws; "" when it returns.
template <class Load>
std::string load_error(Load&& load) {
  try {
    (void)load();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// Every value just outside a rule of `fields` (violations) and each of `more` for its key is
/// refused naming `path`.key: `error(key, value)` is the problems text of an input with that one
/// value ("" when accepted); `checked` counts the values. Returns the printable keys without a
/// numeric rule (nor a value in `more`).
template <class P, class Error>
std::vector<KeyDoc> check_rules(const std::vector<Field<P>>& fields, const std::string& path, Error&& error,
                                int& checked, const std::map<std::string, std::vector<std::string>>& more = {}) {
  std::vector<KeyDoc> unbounded;
  for (const Field<P>& f : fields) {
    if (!f.show) continue;
    std::vector<std::string> bad = violations(f.doc.rule);
    if (const auto it = more.find(f.doc.key); it != more.end()) bad.insert(bad.end(), it->second.begin(), it->second.end());
    if (bad.empty()) unbounded.push_back(f.doc);
    const std::string field = path + "." + f.doc.key;
    for (const std::string& v : bad) {
      const std::string err = error(f.doc.key, v);
      EXPECT_FALSE(err.empty()) << field << " = " << v << " was accepted; the rule is " << f.doc.rule;
      EXPECT_THAT(err, ::testing::HasSubstr(field)) << field << " = " << v << " (rule " << f.doc.rule << "): " << err;
      ++checked;
    }
  }
  return unbounded;
}

/// The schema documents exactly the table's keys at `path`, each with the table's unit, symbol,
/// default, rule and doc.
template <class P>
void expect_schema_keys(const std::string& path, const std::vector<Field<P>>& fields) {
  const std::vector<KeyDoc> mine = key_docs(fields);
  const SectionDoc& d = section_doc(path);
  EXPECT_EQ(keys_of(d.keys), keys_of(mine)) << path;
  ASSERT_EQ(d.keys.size(), mine.size()) << path;
  for (std::size_t i = 0; i < mine.size(); ++i) {
    EXPECT_EQ(d.keys[i].key, mine[i].key) << path;
    EXPECT_EQ(d.keys[i].unit, mine[i].unit) << path << "." << mine[i].key;
    EXPECT_EQ(d.keys[i].symbol, mine[i].symbol) << path << "." << mine[i].key;
    EXPECT_EQ(d.keys[i].def, mine[i].def) << path << "." << mine[i].key;
    EXPECT_EQ(d.keys[i].rule, mine[i].rule) << path << "." << mine[i].key;
    EXPECT_EQ(d.keys[i].doc, mine[i].doc) << path << "." << mine[i].key;
  }
}

/// Sections pushed by a section's add_*_schema are the schema's: doc, presence, no kinds, and each
/// key's unit, symbol, doc, rule and default.
inline void expect_pushed_sections_match(const std::vector<SectionDoc>& mine) {
  for (const SectionDoc& d : mine) {
    const SectionDoc& s = section_doc(d.path);
    EXPECT_EQ(d.doc, s.doc);
    EXPECT_EQ(d.presence, s.presence);
    EXPECT_TRUE(d.kinds.empty() && s.kinds.empty()) << d.path;
    ASSERT_EQ(d.keys.size(), s.keys.size()) << d.path;
    for (std::size_t i = 0; i < d.keys.size(); ++i) {
      EXPECT_EQ(d.keys[i].unit, s.keys[i].unit) << d.path << "." << d.keys[i].key;
      EXPECT_EQ(d.keys[i].symbol, s.keys[i].symbol) << d.path << "." << d.keys[i].key;
      EXPECT_EQ(d.keys[i].doc, s.keys[i].doc) << d.path << "." << d.keys[i].key;
      EXPECT_EQ(d.keys[i].rule, s.keys[i].rule) << d.path << "." << d.keys[i].key;
      EXPECT_EQ(d.keys[i].def, s.keys[i].def) << d.path << "." << d.keys[i].key;
    }
  }
}

/// Every printable key of `fields` has a value in `given` that `read` (read from a file with those
/// values) holds, and that value is neither the printed default nor the value of P{}.
template <class P>
void expect_read_back(const std::string& path, const std::vector<Field<P>>& fields, const Values& given, const P& read) {
  for (const Field<P>& f : fields) {
    if (!f.show) continue;
    const auto it = given.find(f.doc.key);
    ASSERT_NE(it, given.end()) << path << "." << f.doc.key << " has no test value";
    EXPECT_EQ(f.show(read), it->second) << path << "." << f.doc.key;
    EXPECT_NE(it->second, f.default_text()) << path << "." << f.doc.key << ": the test value is the default";
    EXPECT_NE(it->second, f.show(P{})) << path << "." << f.doc.key << ": the test value is the default";
  }
}

/// Each default the table prints from the struct (the schema's at `path`) is the value of P{} and
/// the value `dflt` (read from a file without the keys) holds.
template <class P>
void expect_defaults(const std::string& path, const std::vector<Field<P>>& fields, const P& dflt) {
  const SectionDoc& doc = section_doc(path);
  const std::vector<KeyDoc> docs = key_docs(fields);
  ASSERT_EQ(docs.size(), fields.size()) << path;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (!fields[i].show || !fields[i].doc.def.empty()) continue;
    EXPECT_EQ(docs[i].def, fields[i].show(P{})) << path << "." << docs[i].key;
    EXPECT_EQ(docs[i].def, fields[i].show(dflt)) << path << "." << docs[i].key;
    for (const KeyDoc& d : doc.keys) {
      if (d.key == docs[i].key) {
        EXPECT_EQ(d.def, fields[i].show(dflt)) << path << "." << docs[i].key;
      }
    }
  }
}

/// The table at `path`: its schema keys, every key read back from `given` into `read`, and its
/// printed defaults the values `dflt` (read without the keys) holds.
template <class P>
void check_table(const std::string& path, const std::vector<Field<P>>& fields, const Values& given, const P& read,
                 const P& dflt) {
  expect_schema_keys(path, fields);
  expect_read_back(path, fields, given, read);
  expect_defaults(path, fields, dflt);
}

/// A value breaking key's rule: the line `yaml` of the section is refused naming `field`.
struct RuleCase {
  std::string key, yaml, field;
};

/// Checks every case on `base` + "section:\n  yaml" (refused, a problem naming its field); returns
/// the keys covered.
inline std::set<std::string> expect_refused(const std::string& base, const std::string& section,
                                            const std::vector<RuleCase>& cases) {
  std::set<std::string> covered;
  for (const RuleCase& c : cases) {
    covered.insert(c.key);
    try {
      (void)parse_config(base + section + ":\n  " + c.yaml + "\n", "s2.yaml");
      ADD_FAILURE() << c.yaml << " was accepted";
    } catch (const InputError& e) {
      std::vector<std::string> fields;
      for (const Problem& p : e.problems()) fields.push_back(p.field);
      EXPECT_THAT(fields, ::testing::Contains(c.field)) << c.yaml << ": " << e.what();
    }
  }
  return covered;
}

/// Every key of `docs` with a unit (a quantity: not a choice, not a sub-section) has a rule case.
inline void expect_covered(const std::set<std::string>& covered, const std::vector<KeyDoc>& docs, const std::string& path) {
  for (const KeyDoc& d : docs) {
    if (!d.unit.empty()) {
      EXPECT_TRUE(covered.count(d.key)) << path << "." << d.key << " has no rule case";
    }
  }
}

}  // namespace quadcert::config::testing
