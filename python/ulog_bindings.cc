// quadcert._quadcert.read_ulog (analysis/ulog.h): a PX4 ULog file as plain Python objects, every
// topic's columns as NumPy arrays in the column's own type (timestamp uint64, float32 fields as
// float32, …) — what pyulog's ULog.data_list holds. The pure-Python quadcert.ULog wraps it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <string>

#include "analysis/ulog.h"
#include "python/bindings.h"

namespace py = pybind11;

namespace quadcert::python {
namespace {

template <class T>
py::array column_as(const std::vector<double>& c) {
  py::array_t<T> a(static_cast<py::ssize_t>(c.size()));
  auto m = a.template mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < static_cast<py::ssize_t>(c.size()); ++i) m(i) = static_cast<T>(c[static_cast<std::size_t>(i)]);
  return a;
}

py::array typed_column(const std::string& type, const std::vector<double>& c) {
  if (type == "float") return column_as<float>(c);
  if (type == "double") return column_as<double>(c);
  if (type == "int8_t" || type == "char") return column_as<std::int8_t>(c);
  if (type == "uint8_t") return column_as<std::uint8_t>(c);
  if (type == "bool") return column_as<bool>(c);
  if (type == "int16_t") return column_as<std::int16_t>(c);
  if (type == "uint16_t") return column_as<std::uint16_t>(c);
  if (type == "int32_t") return column_as<std::int32_t>(c);
  if (type == "uint32_t") return column_as<std::uint32_t>(c);
  if (type == "int64_t") return column_as<std::int64_t>(c);
  if (type == "uint64_t") return column_as<std::uint64_t>(c);
  return column_as<double>(c);
}

py::dict ulog_dict(const analysis::UlogFile& f) {
  py::list topics;
  for (const auto& t : f.topics) {
    py::dict data;
    for (std::size_t i = 0; i < t.field_names.size(); ++i) {
      if (t.field_names[i] == "timestamp") {
        py::array_t<std::uint64_t> a(static_cast<py::ssize_t>(t.timestamp.size()));
        std::copy(t.timestamp.begin(), t.timestamp.end(), a.mutable_data());
        data["timestamp"] = a;
      } else {
        data[py::str(t.field_names[i])] = typed_column(t.field_types[i], t.columns[i]);
      }
    }
    py::dict d;
    d["name"] = t.name;
    d["multi_id"] = t.multi_id;
    d["data"] = data;
    d["field_types"] = t.field_types;
    d["field_names"] = t.field_names;
    d["message_size"] = t.message_size;
    d["timestamps_monotone"] = t.timestamps_monotone;
    topics.append(d);
  }
  auto messages = [](const std::vector<analysis::UlogMessage>& ms) {
    py::list l;
    for (const auto& m : ms) l.append(py::make_tuple(m.timestamp, m.level, m.level_name, m.text, m.tag));
    return l;
  };
  py::dict params, defaults;
  for (const auto& p : f.parameters) params[py::str(p.name)] = p.is_integer ? py::object(py::int_(static_cast<long long>(p.value))) : py::object(py::float_(p.value));
  py::list changed, dropouts, warnings, defs;
  for (const auto& c : f.changed_parameters) changed.append(py::make_tuple(c.timestamp, c.parameter.name, c.parameter.value));
  for (const auto& d : f.dropouts) dropouts.append(py::make_tuple(d.timestamp, d.duration_ms));
  for (const auto& w : f.warnings) warnings.append(py::make_tuple(w.offset, w.text));
  for (const auto& d : f.default_parameters) defs.append(py::make_tuple(d.name, d.default_types, d.value));
  py::dict info;
  for (const auto& [k, v] : f.info) info[py::str(k)] = v;
  py::dict multi;
  for (const auto& [k, lists] : f.info_multiple) {
    py::list outer;
    for (const auto& l : lists) {
      py::list inner;
      for (const auto& item : l) inner.append(py::bytes(item));
      outer.append(inner);
    }
    multi[py::str(k)] = outer;
  }
  py::dict out;
  out["version"] = f.version;
  out["start_timestamp"] = f.start_timestamp;
  out["last_timestamp"] = f.last_timestamp;
  out["topics"] = topics;
  out["info"] = info;
  out["info_multiple"] = multi;
  out["parameters"] = params;
  out["changed_parameters"] = changed;
  out["default_parameters"] = defs;
  out["messages"] = messages(f.messages);
  out["events"] = messages(f.events);
  out["dropouts"] = dropouts;
  out["warnings"] = warnings;
  out["corrupt"] = f.corrupt;
  return out;
}

}  // namespace

void bind_ulog(py::module_& mod) {
  mod.def(
      "read_ulog",
      [](const std::string& path) {
        analysis::UlogFile f;
        {
          py::gil_scoped_release release;
          f = analysis::read_ulog(path);
        }
        return ulog_dict(f);
      },
      py::arg("path"), "reads a PX4 ULog file (analysis/ulog.h); raises quadcert.InputError when it cannot be read");
}

}  // namespace quadcert::python
