// One field table per scenario section of the parameter file: each key's unit, the paper's
// symbol and equation, its rule and its one-line doc are stated here once, beside how the loader
// reads it into the section's Params and how its value prints. The default is not restated: it
// is the value of a default-constructed Params (the struct's own initialiser), printed.
//
// The table drives
//   - the loader (configs/config.cc reads each section with read_fields),
//   - the schema, hence docs/CONFIG.md and the unknown-key checks (configs/schema.cc),
//   - Config::defaults_applied (the value the loaded Params holds, not a copy of the text),
//   - the Python module's property docstrings (python/module.cc, field_docstring).
// tests/configs/fields_test.cc compares every equation number and unit the Params headers'
// doc comments state against these tables, and checks each rule against the validation.
//
// The analysis sections (certify, worst_case, margins, roa, reach, sweep, tune, log, motors) have
// their tables beside their readers (configs/<section>_section.h), built with the same helpers.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "analysis/metrics_params.h"
#include "common/validate.h"
#include "configs/schema.h"
#include "controllers/ccfntsm.h"
#include "controllers/closed_loop.h"
#include "controllers/fdo.h"
#include "controllers/gains.h"
#include "controllers/simulation.h"
#include "model/integrator_params.h"
#include "model/plant.h"

namespace quadcert::config {

/// A value as it would be written in a parameter file: shortest round-trip numbers, 3-vectors
/// as [p, q, r], booleans as true/false.
std::string show_value(double v);
std::string show_value(int v);
std::string show_value(long v);
std::string show_value(bool v);
std::string show_value(const Vec3d& v);
std::string show_value(const std::vector<double>& v);  ///< [a, b, …]
std::string show_value(const std::string& v);          ///< the text itself

/// One key of a section whose values live in the Params struct P.
template <class P>
struct Field {
  /// key, unit, symbol (paper's symbol and equation), def, rule, doc. def is "required", the
  /// text of a default that is not a value of P (e.g. "x2"), or "" — then the default is
  /// show(P{}).
  KeyDoc doc;
  /// The section's kind that reads the key ("": every kind).
  std::string kind;
  /// Reads the key from `m` into `p` (true: a valid value was read); null for a sub-section,
  /// which the loader reads on its own.
  std::function<bool(YamlMap& m, P& p)> read;
  /// The value held by `p`, as written in a file; null for a sub-section.
  std::function<std::string(const P& p)> show;

  bool required() const { return doc.def == "required"; }
  /// What docs/CONFIG.md states as the default.
  std::string default_text() const {
    if (!doc.def.empty()) return doc.def;
    return show ? show(P{}) : std::string();
  }
};

/// A key read into `P::*member` with YamlMap::get.
template <class P, class T>
Field<P> member_field(T P::*member, KeyDoc doc, std::string kind = "") {
  Field<P> f;
  f.doc = std::move(doc);
  f.kind = std::move(kind);
  const std::string key = f.doc.key;
  const bool required = f.required();
  f.read = [key, member, required](YamlMap& m, P& p) { return m.get(key, p.*member, required); };
  f.show = [member](const P& p) { return show_value(p.*member); };
  return f;
}

/// A key read with YamlMap::get into `at(p)`, a nested member of P: `at` is a generic lambda
/// returning a reference ([](auto& p) -> auto& { return p.study.horizon; }), so one accessor
/// serves the reader and, on a const P, the printer. `required`: YamlMap::get's flag.
template <class P, class At>
Field<P> nested_field(KeyDoc doc, At at, bool required) {
  Field<P> f;
  f.doc = std::move(doc);
  const std::string key = f.doc.key;
  f.read = [key, required, at](YamlMap& m, P& p) { return m.get(key, at(p), required); };
  f.show = [at](const P& p) { return show_value(at(p)); };
  return f;
}
/// As above, required when the doc's default is "required".
template <class P, class At>
Field<P> nested_field(KeyDoc doc, At at) {
  const bool required = doc.def == "required";
  return nested_field<P>(std::move(doc), at, required);
}

/// A text key whose value must be one of `choices`, read into the string `at(p)`.
template <class P, class At>
Field<P> choice_field(KeyDoc doc, std::vector<std::string> choices, At at) {
  Field<P> f;
  f.doc = std::move(doc);
  const std::string key = f.doc.key;
  f.read = [key, choices, at](YamlMap& m, P& p) { return m.get_choice(key, at(p), choices); };
  f.show = [at](const P& p) { return at(p); };
  return f;
}

/// A seed read into the unsigned `at(p)`: a negative value is refused ("must be >= 0", the
/// field named) where it is read, not wrapped.
template <class P, class At>
Field<P> seed_field(KeyDoc doc, At at) {
  Field<P> f;
  f.doc = std::move(doc);
  const std::string key = f.doc.key;
  f.read = [key, at](YamlMap& m, P& p) {
    long v = static_cast<long>(at(p));
    if (!m.get(key, v)) return false;
    if (v < 0) {
      m.reader().add({join_field(m.path(), key), std::to_string(v), "must be >= 0"});
      return false;
    }
    at(p) = static_cast<std::remove_reference_t<decltype(at(p))>>(v);
    return true;
  };
  f.show = [at](const P& p) { return std::to_string(at(p)); };
  return f;
}

/// A sub-section or a key with its own reader: documented only.
template <class P>
Field<P> documented_field(KeyDoc doc, std::string kind = "") {
  Field<P> f;
  f.doc = std::move(doc);
  f.kind = std::move(kind);
  return f;
}

const std::vector<Field<model::PlantParams>>& plant_fields();
const std::vector<Field<controllers::FacmGains>>& controller_fields();
const std::vector<Field<controllers::CommandFilterParams>>& command_filter_fields();
const std::vector<Field<controllers::FdoParams>>& observer_fields();
const std::vector<Field<controllers::CcfntsmParams>>& ccfntsm_fields();
const std::vector<Field<controllers::InitialState>>& initial_fields();
const std::vector<Field<controllers::SimulationParams>>& simulation_fields();
/// simulation.integrator (and runs[].integrator, fig3.integrator): `kind` first; the keys of
/// kind dopri5 carry kind "dopri5".
const std::vector<Field<model::IntegratorParams>>& integrator_fields();
const std::vector<Field<controllers::SampledParams>>& sampled_fields();
const std::vector<Field<analysis::MetricsParams>>& metrics_fields();

/// Reads every field of `fields` that has a reader, in the table's order (the order problems
/// are reported in); a key the file leaves out keeps the value `p` holds.
template <class P>
void read_fields(const std::vector<Field<P>>& fields, YamlMap& m, P& p) {
  for (const Field<P>& f : fields)
    if (f.read) f.read(m, p);
}

/// The schema's key documents of the fields of kind `kind` ("": the keys every kind reads).
template <class P>
std::vector<KeyDoc> key_docs(const std::vector<Field<P>>& fields, const std::string& kind = "") {
  std::vector<KeyDoc> out;
  for (const Field<P>& f : fields)
    if (f.kind == kind) {
      KeyDoc d = f.doc;
      d.def = f.default_text();
      out.push_back(std::move(d));
    }
  return out;
}

/// The value `p` holds for `key` as written in a file; "" when the table has no such printable key.
template <class P>
std::string field_value(const std::vector<Field<P>>& fields, const std::string& key, const P& p) {
  for (const Field<P>& f : fields)
    if (f.doc.key == key && f.show) return f.show(p);
  return {};
}

/// The Python property docstring of `key`: "doc, symbol, unit" from the table (stable storage).
template <class P>
const char* field_docstring(const std::vector<Field<P>>& fields, const std::string& key) {
  for (const Field<P>& f : fields)
    if (f.doc.key == key) {
      static std::vector<std::unique_ptr<std::string>> texts;  // the module's lifetime
      std::string t = f.doc.doc;
      if (!f.doc.symbol.empty()) t += "; " + f.doc.symbol;
      if (!f.doc.unit.empty()) t += "; unit " + f.doc.unit;
      texts.push_back(std::make_unique<std::string>(std::move(t)));
      return texts.back()->c_str();
    }
  return "";
}

}  // namespace quadcert::config
