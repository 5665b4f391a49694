#include "analysis/ulog_events.h"

#include <lzma.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "common/errors.h"

namespace quadcert::analysis {
namespace {

using Json = nlohmann::ordered_json;  // Python dicts keep insertion order; so does this

enum class ArgType { u8, i8, u16, i16, u32, i32, u64, i64, f32 };
struct ArgTypeInfo {
  std::string_view name;
  ArgType type;
  std::size_t size;
};
constexpr ArgTypeInfo kArgTypes[] = {
    {"uint8_t", ArgType::u8, 1},   {"int8_t", ArgType::i8, 1},   {"uint16_t", ArgType::u16, 2},
    {"int16_t", ArgType::i16, 2},  {"uint32_t", ArgType::u32, 4}, {"int32_t", ArgType::i32, 4},
    {"uint64_t", ArgType::u64, 8}, {"int64_t", ArgType::i64, 8}, {"float", ArgType::f32, 4},
};
const ArgTypeInfo* find_arg_type(std::string_view name) {
  for (const auto& t : kArgTypes)
    if (t.name == name) return &t;
  return nullptr;
}

struct Enum {
  const ArgTypeInfo* base = nullptr;
  bool is_bitfield = false;
  std::string separator = "|";
  std::vector<std::pair<std::int64_t, std::string>> entries;  // (value, description), JSON order
};

struct EventDef {
  std::string group;
  std::string message;
  std::vector<std::string> arg_types;  // as written ("uint8_t", "px4::navigation_mode_t", "mode_t")
  std::string ns;
};

/// One argument value: integer, float, or (for an enum) its display text.
struct Value {
  bool is_float = false;
  bool is_text = false;
  std::int64_t i = 0;
  std::uint64_t u = 0;
  bool is_unsigned = false;
  double f = 0;
  std::string text;
};

std::string to_text(const Value& v) {
  if (v.is_text) return v.text;
  if (v.is_float) return python_float_repr(v.f);
  return v.is_unsigned ? std::to_string(v.u) : std::to_string(v.i);
}

double to_double(const Value& v) {
  if (v.is_float) return v.f;
  return v.is_unsigned ? static_cast<double>(v.u) : static_cast<double>(v.i);
}

template <class T>
T load_le(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;  // the event arguments are little-endian, as every supported host
}

Value unpack(const ArgTypeInfo& t, const std::uint8_t* p) {
  Value v;
  switch (t.type) {
    case ArgType::u8: v.is_unsigned = true; v.u = load_le<std::uint8_t>(p); break;
    case ArgType::i8: v.i = load_le<std::int8_t>(p); break;
    case ArgType::u16: v.is_unsigned = true; v.u = load_le<std::uint16_t>(p); break;
    case ArgType::i16: v.i = load_le<std::int16_t>(p); break;
    case ArgType::u32: v.is_unsigned = true; v.u = load_le<std::uint32_t>(p); break;
    case ArgType::i32: v.i = load_le<std::int32_t>(p); break;
    case ArgType::u64: v.is_unsigned = true; v.u = load_le<std::uint64_t>(p); break;
    case ArgType::i64: v.i = load_le<std::int64_t>(p); break;
    case ArgType::f32: v.is_float = true; v.f = load_le<float>(p); break;
  }
  return v;
}

bool py_isspace(char c) {
  return c == ' ' || (c >= '\t' && c <= '\r') || (c >= '\x1c' && c <= '\x1f');
}

/// double → integer without undefined behaviour: NaN → 0, out of range → the nearest bound.
template <class T>
T clamp_to(double v) {
  if (!(v == v)) return 0;
  if (v <= static_cast<double>(std::numeric_limits<T>::min())) return std::numeric_limits<T>::min();
  if (v >= static_cast<double>(std::numeric_limits<T>::max())) return std::numeric_limits<T>::max();
  return static_cast<T>(v);
}

bool lower_alpha(char c) { return c >= 'a' && c <= 'z'; }
bool digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

std::string xz_decompress(std::string_view data, std::size_t max_output) {
  lzma_stream strm = LZMA_STREAM_INIT;
  if (lzma_stream_decoder(&strm, std::uint64_t{256} << 20, LZMA_CONCATENATED) != LZMA_OK)
    throw InputError("xz", "", "cannot initialise the decoder");
  std::string out;
  strm.next_in = reinterpret_cast<const std::uint8_t*>(data.data());
  strm.avail_in = data.size();
  std::uint8_t buf[1 << 15];
  lzma_ret ret = LZMA_OK;
  while (true) {
    strm.next_out = buf;
    strm.avail_out = sizeof buf;
    ret = lzma_code(&strm, LZMA_FINISH);
    const std::size_t produced = sizeof buf - strm.avail_out;
    if (out.size() + produced > max_output) {
      lzma_end(&strm);
      throw InputError("xz", "", "decompressed data larger than " + std::to_string(max_output) + " bytes");
    }
    out.append(reinterpret_cast<const char*>(buf), produced);
    if (ret == LZMA_STREAM_END) break;
    if (ret != LZMA_OK) {
      lzma_end(&strm);
      throw InputError("xz", "error " + std::to_string(static_cast<int>(ret)), "not a valid .xz stream");
    }
    if (produced == 0 && strm.avail_in == 0) {
      lzma_end(&strm);
      throw InputError("xz", "", "truncated .xz stream");
    }
  }
  lzma_end(&strm);
  return out;
}

struct UlogEventDefinitions::Impl {
  std::unordered_map<std::uint32_t, EventDef> events;
  std::unordered_map<std::string, Enum> enums;  // "namespace::name"

  // Value of argument `idx` as libevents' argument_display_value shows it.
  std::string display(const Value& raw, const Enum* e) const {
    if (e == nullptr) return to_text(raw);
    const std::int64_t value = raw.is_unsigned ? static_cast<std::int64_t>(raw.u) : raw.i;
    if (e->is_bitfield) {
      std::string out;
      bool had_bit = false;
      const std::size_t bits = e->base->size * 8;
      for (std::size_t i = 0; i < bits; ++i) {
        const std::uint64_t bit = std::uint64_t{1} << i;
        if (!(static_cast<std::uint64_t>(value) & bit)) continue;
        if (had_bit) out += e->separator;
        bool found = false;
        for (const auto& [v, desc] : e->entries)
          if (static_cast<std::uint64_t>(v) == bit) {
            out += desc;
            found = true;
            break;
          }
        if (!found) out += "(unknown: " + std::to_string(value) + ")";
        had_bit = true;
      }
      return out;
    }
    for (const auto& [v, desc] : e->entries)
      if (v == value) return desc;
    return "(unknown: " + std::to_string(value) + ")";
  }

  // libevents' _process_message (python) / parser.cpp: escapes, tags, arguments, trimmed.
  static std::string process(std::string msg, const std::vector<Value>& values, const std::vector<const Enum*>& enums,
                             const Impl& self, std::string_view profile) {
    std::size_t i = 0;
    while (i < msg.size()) {
      const char c = msg[i];
      if (c == '\\') {
        msg.erase(i, 1);
        i += 1;
        continue;
      }
      if (c == '<') {
        // ^<([a-z]+)(?: ([a-z]+)="([^"]*)")?>(.)
        std::size_t j = i + 1;
        while (j < msg.size() && lower_alpha(msg[j])) ++j;
        if (j == i + 1) {
          i += 1;
          continue;
        }
        const std::string tag = msg.substr(i + 1, j - i - 1);
        std::optional<std::string> attr_value;
        std::size_t k = j;
        if (k < msg.size() && msg[k] == ' ') {
          std::size_t a = k + 1;
          while (a < msg.size() && lower_alpha(msg[a])) ++a;
          if (a > k + 1 && a + 1 < msg.size() && msg[a] == '=' && msg[a + 1] == '"') {
            const std::size_t close = msg.find('"', a + 2);
            if (close != std::string::npos) {
              attr_value = msg.substr(a + 2, close - a - 2);
              k = close + 1;
            }
          }
        }
        if (k >= msg.size() || msg[k] != '>' || k + 1 >= msg.size()) {
          i += 1;
          continue;
        }
        const std::size_t content_start = k + 1;
        const std::string end_tag = "</" + tag + ">";
        const std::size_t end_idx = msg.find(end_tag, content_start);
        if (end_idx == std::string::npos) {
          i += 1;
          continue;
        }
        std::string content = msg.substr(content_start, end_idx - content_start);
        std::size_t skip = 0;
        if (tag == "profile") {
          const std::string p = attr_value.value_or("");
          const bool remove = !p.empty() && p[0] == '!' ? profile == std::string_view(p).substr(1) : profile != p;
          if (remove) content.clear();
        } else if (tag == "a" || tag == "param") {
          skip = content.size();  // url / parameter formatters: the content as it is
        } else {
          content.clear();  // unknown tag: dropped with its content
        }
        msg = msg.substr(0, i) + content + msg.substr(end_idx + end_tag.size());
        i += skip;
        continue;
      }
      if (c == '{') {
        const std::size_t close = msg.find('}', i);
        if (close == std::string::npos) {
          i += 1;
          continue;
        }
        // ^(\d+)(?::(?:\.(\d+))?)?(m|m_v|m/s|m\^2|C)?$
        const std::string arg = msg.substr(i + 1, close - i - 1);
        std::size_t a = 0;
        while (a < arg.size() && digit(arg[a])) ++a;
        bool ok = a > 0 && a <= 9;
        int precision = -1;
        std::size_t b = a;
        if (ok && b < arg.size() && arg[b] == ':') {
          ++b;
          if (b < arg.size() && arg[b] == '.') {
            std::size_t d = b + 1;
            while (d < arg.size() && digit(arg[d])) ++d;
            if (d == b + 1 || d - b - 1 > 3) {
              ok = false;
            } else {
              precision = std::stoi(arg.substr(b + 1, d - b - 1));
              b = d;
            }
          }
        }
        std::string unit = ok ? arg.substr(b) : "";
        if (ok && !(unit.empty() || unit == "m" || unit == "m_v" || unit == "m/s" || unit == "m^2" || unit == "C"))
          ok = false;
        if (!ok) {
          i += 1;
          continue;
        }
        const long idx = std::stol(arg.substr(0, a)) - 1;
        if (idx < 0 || static_cast<std::size_t>(idx) >= values.size()) {
          i += 1;
          continue;
        }
        const Value& v = values[static_cast<std::size_t>(idx)];
        const Enum* e = enums[static_cast<std::size_t>(idx)];
        std::string text;
        if (precision >= 0 && e == nullptr) {
          char buf[512];
          std::snprintf(buf, sizeof buf, "%.*f", precision, to_double(v));
          text = buf;
        } else {
          text = self.display(v, e);
        }
        if (!unit.empty()) text += " " + (unit == "m_v" ? std::string("m") : unit);
        msg = msg.substr(0, i) + text + msg.substr(close + 1);
        i += text.size();
        continue;
      }
      i += 1;
    }
    std::size_t first = 0, last = msg.size();
    while (first < last && py_isspace(msg[first])) ++first;
    while (last > first && py_isspace(msg[last - 1])) --last;
    return msg.substr(first, last - first);
  }
};

UlogEventDefinitions::UlogEventDefinitions() : impl_(std::make_unique<Impl>()) {}
UlogEventDefinitions::~UlogEventDefinitions() = default;
UlogEventDefinitions::UlogEventDefinitions(UlogEventDefinitions&&) noexcept = default;
UlogEventDefinitions& UlogEventDefinitions::operator=(UlogEventDefinitions&&) noexcept = default;

std::size_t UlogEventDefinitions::size() const { return impl_->events.size(); }

UlogEventDefinitions UlogEventDefinitions::parse(std::string_view json_or_xz) {
  std::string text;
  if (json_or_xz.substr(0, 6) == std::string_view("\xFD" "7zXZ\0", 6)) {
    text = xz_decompress(json_or_xz);
    json_or_xz = text;
  }
  Json j = Json::parse(json_or_xz.begin(), json_or_xz.end(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError("events", "", "not valid JSON");
  const Json* version = j.contains("version") ? &j["version"] : nullptr;
  if (version == nullptr || !version->is_number() || version->get<double>() < 1)
    throw InputError("events", "", "unexpected version (needs libevents JSON of version >= 1)");
  UlogEventDefinitions defs;
  Impl& impl = *defs.impl_;
  try {
    if (!j.contains("components") || !j["components"].is_object()) return defs;
    for (auto& [comp_key, comp] : j["components"].items()) {
      if (!comp.is_object()) continue;
      long comp_id = 0;
      auto res = std::from_chars(comp_key.data(), comp_key.data() + comp_key.size(), comp_id);
      if (res.ec != std::errc{} || comp_id < 0 || comp_id > 255) continue;
      const std::string ns = comp.value("namespace", "");
      if (comp.contains("enums") && comp["enums"].is_object()) {
        for (auto& [enum_name, ej] : comp["enums"].items()) {
          if (!ej.is_object()) continue;
          Enum e;
          e.base = find_arg_type(ej.value("type", ""));
          if (e.base == nullptr || e.base->type == ArgType::f32) continue;
          e.is_bitfield = ej.value("is_bitfield", false);
          e.separator = ej.value("separator", "|");
          if (ej.contains("entries") && ej["entries"].is_object())
            for (auto& [value_key, entry] : ej["entries"].items()) {
              std::int64_t v = 0;
              auto r = std::from_chars(value_key.data(), value_key.data() + value_key.size(), v);
              if (r.ec != std::errc{} || !entry.is_object()) continue;
              e.entries.emplace_back(v, entry.value("description", ""));
            }
          impl.enums[ns + "::" + enum_name] = std::move(e);
        }
      }
      if (!comp.contains("event_groups") || !comp["event_groups"].is_object()) continue;
      for (auto& [group_name, group] : comp["event_groups"].items()) {
        if (!group.is_object() || !group.contains("events") || !group["events"].is_object()) continue;
        for (auto& [sub_key, ev] : group["events"].items()) {
          long sub_id = 0;
          auto r = std::from_chars(sub_key.data(), sub_key.data() + sub_key.size(), sub_id);
          if (r.ec != std::errc{} || sub_id < 0 || sub_id > 0xffffff || !ev.is_object()) continue;
          const auto id = static_cast<std::uint32_t>((comp_id << 24) | sub_id);
          if (impl.events.count(id)) continue;  // the first group that defines it wins (libevents)
          EventDef def;
          def.group = group_name;
          def.ns = ns;
          def.message = ev.value("message", "");
          if (ev.contains("arguments") && ev["arguments"].is_array())
            for (auto& arg : ev["arguments"])
              def.arg_types.push_back(arg.is_object() ? arg.value("type", "") : "");
          impl.events.emplace(id, std::move(def));
        }
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError("events", "", std::string("malformed event definitions: ") + e.what());
  }
  return defs;
}

std::optional<UlogEvent> UlogEventDefinitions::decode(std::uint32_t id, const std::uint8_t* args,
                                                      std::size_t n_args, std::string_view profile) const {
  auto it = impl_->events.find(id);
  if (it == impl_->events.end()) return std::nullopt;
  const EventDef& def = it->second;
  std::vector<Value> values;
  std::vector<const Enum*> enums;
  std::size_t offset = 0;
  for (const std::string& type : def.arg_types) {
    const Enum* e = nullptr;
    const ArgTypeInfo* base = find_arg_type(type);
    if (base == nullptr) {
      auto en = impl_->enums.find(type.find("::") != std::string::npos ? type : def.ns + "::" + type);
      if (en == impl_->enums.end()) return std::nullopt;
      e = &en->second;
      base = e->base;
    }
    if (offset + base->size > n_args) return std::nullopt;
    values.push_back(unpack(*base, args + offset));
    enums.push_back(e);
    offset += base->size;
  }
  return UlogEvent{def.group, Impl::process(def.message, values, enums, *impl_, profile)};
}

std::string embedded_event_definitions(const UlogFile& f) {
  auto multi = f.info_multiple.find("metadata_events");
  auto hash = f.info.find("metadata_events_sha256");
  if (multi == f.info_multiple.end() || hash == f.info.end() || multi->second.empty()) return {};
  const std::string& h = hash->second;
  if (h.empty() || h.size() > 64 ||
      !std::all_of(h.begin(), h.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)); }))
    return {};
  std::string compressed;
  for (const std::string& part : multi->second.front()) compressed += part;
  return xz_decompress(compressed);
}

std::vector<UlogMessage> decode_ulog_events(UlogFile& f, const UlogEventDefinitions* defaults) {
  static const char* const kLevels[] = {"EMERGENCY", "ALERT", "CRITICAL", "ERROR", "WARNING",
                                        "NOTICE",    "INFO",  "DEBUG",    "PROTOCOL", "DISABLED"};
  std::vector<UlogMessage> out;
  const UlogTopic* ev = f.topic("event");
  if (ev == nullptr || ev->size() == 0) return out;
  const std::vector<double>* ids = ev->column("id");
  const std::vector<double>* levels = ev->column("log_levels");
  if (ids == nullptr || levels == nullptr) {
    f.warnings.push_back({0, "topic 'event' has no id / log_levels field; events not decoded"});
    return out;
  }
  std::vector<const std::vector<double>*> args;
  for (std::size_t i = 0;; ++i) {
    const std::vector<double>* c = ev->column("arguments[" + std::to_string(i) + "]");
    if (c == nullptr) break;
    args.push_back(c);
  }
  UlogEventDefinitions embedded;
  const UlogEventDefinitions* parser = defaults;
  try {
    std::string json = embedded_event_definitions(f);
    if (!json.empty()) {
      embedded = UlogEventDefinitions::parse(json);
      parser = &embedded;
    }
  } catch (const InputError& e) {
    // pyulog: "Failed to get event parser" and no events at all
    f.warnings.push_back({0, std::string("event definitions in the log cannot be read: ") + e.what()});
    return out;
  }
  std::vector<std::uint8_t> bytes(args.size());
  for (std::size_t k = 0; k < ev->size(); ++k) {
    const int level = (clamp_to<std::uint8_t>((*levels)[k]) >> 4) & 0xf;
    if (level >= 8) continue;
    for (std::size_t i = 0; i < args.size(); ++i) bytes[i] = clamp_to<std::uint8_t>((*args[i])[k]);
    const auto id = clamp_to<std::uint32_t>((*ids)[k]);
    UlogMessage m;
    m.timestamp = ev->timestamp[k];
    m.level = level;
    m.level_name = kLevels[level];
    std::optional<UlogEvent> e;
    if (parser != nullptr) e = parser->decode(id, bytes.data(), bytes.size());
    if (!e) {
      m.text = "[Unknown event with ID " + std::to_string(id) + "]";
    } else if (e->group == "default") {
      m.text = std::move(e->message);
    } else {
      continue;  // only the default group is shown
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace quadcert::analysis
