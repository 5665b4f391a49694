#include "analysis/ulog.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "analysis/ulog_events.h"
#include "common/errors.h"

namespace quadcert::analysis {
namespace {

constexpr std::string_view kMagic{"\x55\x4c\x6f\x67\x01\x12\x35", 7};
constexpr std::string_view kSync{"\x2F\x73\x13\x20\x25\x0C\xBB\x12", 8};
constexpr std::size_t kHeaderSize = 16;
constexpr int kMaxNestingDepth = 16;
constexpr std::size_t kMaxFieldsPerTopic = 65536;
constexpr std::size_t kMaxFieldsTotal = std::size_t{1} << 20;  // all topics together
constexpr std::size_t kMaxFlattenWork = std::size_t{1} << 22;  // nested-type visits per topic
constexpr std::size_t kMaxArraySize = 65535;                   // a message is < 64 KiB
constexpr std::size_t kMaxNameBytesPerTopic = std::size_t{16} << 20;  // flattened field names
constexpr std::size_t kMaxNameBytesTotal = std::size_t{64} << 20;

enum class Prim : std::uint8_t { i8, u8, i16, u16, i32, u32, i64, u64, f32, f64, boolean, ch };
struct PrimInfo {
  std::string_view name;
  Prim prim;
  std::size_t size;
};
constexpr PrimInfo kPrims[] = {
    {"int8_t", Prim::i8, 1},     {"uint8_t", Prim::u8, 1},   {"int16_t", Prim::i16, 2},
    {"uint16_t", Prim::u16, 2},  {"int32_t", Prim::i32, 4},  {"uint32_t", Prim::u32, 4},
    {"int64_t", Prim::i64, 8},   {"uint64_t", Prim::u64, 8}, {"float", Prim::f32, 4},
    {"double", Prim::f64, 8},    {"bool", Prim::boolean, 1}, {"char", Prim::ch, 1},
};
const PrimInfo* find_prim(std::string_view name) {
  for (const auto& p : kPrims)
    if (p.name == name) return &p;
  return nullptr;
}
bool is_integral(Prim p) { return p != Prim::f32 && p != Prim::f64; }

template <class T>
T load(const char* p) {
  static_assert(std::is_trivially_copyable_v<T>);
  char tmp[sizeof(T)];
  std::memcpy(tmp, p, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(tmp, tmp + sizeof(T));
  T v;
  std::memcpy(&v, tmp, sizeof(T));
  return v;
}

double load_prim(const char* p, Prim t) {
  switch (t) {
    case Prim::i8: return load<std::int8_t>(p);
    case Prim::u8: return load<std::uint8_t>(p);
    case Prim::i16: return load<std::int16_t>(p);
    case Prim::u16: return load<std::uint16_t>(p);
    case Prim::i32: return load<std::int32_t>(p);
    case Prim::u32: return load<std::uint32_t>(p);
    case Prim::i64: return static_cast<double>(load<std::int64_t>(p));
    case Prim::u64: return static_cast<double>(load<std::uint64_t>(p));
    case Prim::f32: return load<float>(p);
    case Prim::f64: return load<double>(p);
    case Prim::boolean: return load<std::uint8_t>(p) != 0 ? 1.0 : 0.0;
    case Prim::ch: return load<std::int8_t>(p);
  }
  return 0;
}

std::uint64_t load_timestamp(const char* p, Prim t) {
  switch (t) {
    case Prim::u64: return load<std::uint64_t>(p);
    case Prim::i64: return static_cast<std::uint64_t>(std::max<std::int64_t>(0, load<std::int64_t>(p)));
    default: {
      const double v = load_prim(p, t);
      if (!(v > 0)) return 0;  // also NaN
      return v >= 18446744073709551615.0 ? UINT64_MAX : static_cast<std::uint64_t>(v);
    }
  }
}

/// Python's int/float text of a primitive value (struct.unpack → str()).
std::string prim_text(const char* p, const PrimInfo& info) {
  switch (info.prim) {
    case Prim::i8: return std::to_string(load<std::int8_t>(p));
    case Prim::u8: return std::to_string(load<std::uint8_t>(p));
    case Prim::i16: return std::to_string(load<std::int16_t>(p));
    case Prim::u16: return std::to_string(load<std::uint16_t>(p));
    case Prim::i32: return std::to_string(load<std::int32_t>(p));
    case Prim::u32: return std::to_string(load<std::uint32_t>(p));
    case Prim::i64: return std::to_string(load<std::int64_t>(p));
    case Prim::u64: return std::to_string(load<std::uint64_t>(p));
    case Prim::f32: return python_float_repr(load<float>(p));
    case Prim::f64: return python_float_repr(load<double>(p));
    case Prim::boolean: return load<std::uint8_t>(p) != 0 ? "True" : "False";
    case Prim::ch: return python_bytes_repr(std::string_view(p, 1));
  }
  return {};
}

[[noreturn]] void fail(std::uint64_t offset, std::string rule) {
  throw InputError("ulog", "offset " + std::to_string(offset), std::move(rule));
}

std::string hms(std::uint64_t t_us) {
  // pyulog: int(t/1e6) with the division in double precision
  auto secs = static_cast<std::uint64_t>(static_cast<double>(t_us) / 1e6);
  std::uint64_t m = secs / 60, s = secs % 60, h = m / 60;
  m %= 60;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%llu:%02llu:%02llu", static_cast<unsigned long long>(h),
                static_cast<unsigned long long>(m), static_cast<unsigned long long>(s));
  return buf;
}

const char* level_name_of(int ascii_level) {
  static const char* const names[] = {"EMERGENCY", "ALERT",  "CRITICAL", "ERROR",
                                      "WARNING",   "NOTICE", "INFO",     "DEBUG"};
  if (ascii_level >= '0' && ascii_level <= '7') return names[ascii_level - '0'];
  return "UNKNOWN";
}

struct FormatField {
  std::string type;
  std::size_t array_size = 0;  // 0: scalar (pyulog treats `type[0]` as a scalar too)
  std::string name;
};
struct Format {
  std::vector<FormatField> fields;
};

struct Leaf {
  std::string name;
  const PrimInfo* prim;
  std::size_t offset;
  bool padding;
};

struct Column {
  std::uint32_t offset;
  Prim prim;
};

struct TopicBuild {
  UlogTopic topic;
  std::vector<Column> decode;
  bool has_timestamp = false;
  std::size_t ts_offset = 0;
  Prim ts_prim = Prim::u64;
};

/// The value of an 'I'/'M'/'P'/'Q' message: "type key" and raw value bytes.
struct InfoValue {
  std::string type, key;
  std::string_view raw;
};

class Parser {
 public:
  Parser(std::string_view bytes, const UlogReadOptions& options) : b_(bytes), opt_(options) {}

  UlogFile run() {
    if (b_.size() > opt_.max_bytes)
      fail(0, "input of " + std::to_string(b_.size()) + " bytes is larger than the limit of " +
                  std::to_string(opt_.max_bytes));
    if (b_.size() < kHeaderSize) fail(b_.size(), "truncated header (a ULog file starts with 16 bytes)");
    if (b_.substr(0, kMagic.size()) != kMagic) fail(0, "bad magic: not a ULog file");
    f_.version = static_cast<std::uint8_t>(b_[7]);
    if (f_.version > 1) warn(7, "unknown file version " + std::to_string(f_.version) + "; reading it anyway");
    f_.start_timestamp = load<std::uint64_t>(b_.data() + 8);
    f_.last_timestamp = f_.start_timestamp;

    std::size_t pos = kHeaderSize;
    std::size_t next_appended = 0;
    while (pos < b_.size()) {
      if (b_.size() - pos < 3) {
        warn(pos, "truncated message header at the end of the file (" + std::to_string(b_.size() - pos) +
                      " bytes left); parsing stopped");
        break;
      }
      const std::size_t msg_size = load<std::uint16_t>(b_.data() + pos);
      const auto type = static_cast<std::uint8_t>(b_[pos + 2]);
      const std::size_t end = pos + 3 + msg_size;
      if (end > b_.size()) {
        warn(pos, "truncated message ('" + type_text(type) + "', " + std::to_string(msg_size) + " bytes, " +
                      std::to_string(b_.size() - pos - 3) + " left); parsing stopped");
        break;
      }
      // appended data (pyulog core.py _load_file): parse up to each offset, then continue there;
      // the message that crosses an offset is dropped
      if (!in_definitions_ && next_appended < appended_.size() && end > appended_[next_appended]) {
        const std::uint64_t target = appended_[next_appended++];
        if (target < pos) {
          warn(pos, "appended data offset " + std::to_string(target) + " lies before this message; ignored");
        } else {
          pos = static_cast<std::size_t>(target);
          continue;
        }
      }
      const std::string_view payload = b_.substr(pos + 3, msg_size);
      if (!handle(type, payload, pos)) {
        // corrupt header: resume after the next sync message, or stop
        const std::size_t sync = b_.find(kSync, pos + 1);
        if (sync == std::string_view::npos) {
          warn(pos, "corrupt message header (type " + std::to_string(type) + ", size " + std::to_string(msg_size) +
                        "); no sync message follows, parsing stopped");
          break;
        }
        warn(pos, "corrupt message header (type " + std::to_string(type) + ", size " + std::to_string(msg_size) +
                      "); resuming after the sync message at offset " + std::to_string(sync));
        pos = sync + kSync.size();
        continue;
      }
      pos = end;
    }
    for (; next_appended < appended_.size(); ++next_appended)
      if (appended_[next_appended] > b_.size())
        warn(b_.size(), "appended data offset " + std::to_string(appended_[next_appended]) +
                            " is beyond the end of the file");
    finish();
    return std::move(f_);
  }

 private:
  static std::string type_text(std::uint8_t type) {
    if (type >= 0x20 && type < 0x7f) return std::string(1, static_cast<char>(type));
    return "\\x" + std::to_string(type);
  }

  void warn(std::uint64_t offset, std::string text) {
    if (f_.warnings.size() < opt_.max_warnings)
      f_.warnings.push_back({offset, std::move(text)});
    else
      ++suppressed_;
  }
  void damaged(std::uint64_t offset, std::string text) {
    f_.corrupt = true;
    warn(offset, std::move(text));
  }

  /// false: a corrupt header (the caller resynchronises)
  bool handle(std::uint8_t type, std::string_view p, std::size_t pos) {
    switch (type) {
      case 'B': flag_bits(p, pos); return true;
      case 'F': format(p, pos); return true;
      case 'I': info(p, pos); return true;
      case 'M': info_multiple(p, pos); return true;
      case 'P': parameter(p, pos); return true;
      case 'Q': default_parameter(p, pos); return true;
      case 'A': in_definitions_ = false; add_subscription(p, pos); return true;
      case 'R':
        // pyulog ignores it; the subscription stays (data that follows still belongs to it)
        if (p.size() < 2) damaged(pos, "remove-subscription message too short");
        return true;
      case 'D': data(p, pos); return true;
      case 'L': in_definitions_ = false; logging(p, pos, false); return true;
      case 'C': in_definitions_ = false; logging(p, pos, true); return true;
      case 'S':
        ++f_.sync_count;
        if (p.size() < kSync.size() || p.substr(0, kSync.size()) != kSync)
          warn(pos, "sync message without the sync bytes");
        return true;
      case 'O':
        if (p.size() < 2) {
          damaged(pos, "dropout message too short");
          return true;
        }
        f_.dropouts.push_back({f_.last_timestamp, load<std::uint16_t>(p.data())});
        return true;
      default:
        // pyulog's _check_packet_corruption: a new message type is skipped, a header that cannot
        // be one is corruption
        if (type == 0 || p.empty() || p.size() > 10000) {
          f_.corrupt = true;
          return false;
        }
        warn(pos, "unknown message type '" + type_text(type) + "' (" + std::to_string(type) + ", " +
                      std::to_string(p.size()) + " bytes) skipped");
        return true;
    }
  }

  void flag_bits(std::string_view p, std::size_t pos) {
    if (pos != kHeaderSize) {
      warn(pos, "flag bits message is not the first message; ignored");
      return;
    }
    if (p.size() < 40) fail(pos, "flag bits message too short (" + std::to_string(p.size()) + " bytes, needs 40)");
    if (p.size() > 40) warn(pos, "flag bits message is longer than expected");
    for (int i = 0; i < 8; ++i) {
      f_.compat_flags[i] = static_cast<std::uint8_t>(p[i]);
      f_.incompat_flags[i] = static_cast<std::uint8_t>(p[8 + i]);
    }
    for (int i = 0; i < 3; ++i) f_.appended_offsets[i] = load<std::uint64_t>(p.data() + 16 + 8 * i);
    for (int i = 0; i < 8; ++i)
      for (int bit = 0; bit < 8; ++bit)
        if ((f_.incompat_flags[i] >> bit) & 1 && !(i == 0 && bit == 0))
          fail(pos, "unknown incompat flag bit " + std::to_string(8 * i + bit) + " (incompat_flags[" +
                        std::to_string(i) + "] bit " + std::to_string(bit) + ") set: cannot parse the log");
    if (f_.incompat_flags[0] & 1)
      for (auto off : f_.appended_offsets)
        if (off != 0) appended_.push_back(off);
  }

  void format(std::string_view p, std::size_t pos) {
    const std::size_t colon = p.find(':');
    if (colon == std::string_view::npos) {
      damaged(pos, "format message without ':'");
      return;
    }
    std::string name(p.substr(0, colon));
    std::string_view rest = p.substr(colon + 1);
    rest = rest.substr(0, rest.find(':'));  // pyulog: split(':')[1]
    Format fmt;
    while (!rest.empty()) {
      const std::size_t semi = rest.find(';');
      std::string_view item = rest.substr(0, semi);
      rest = semi == std::string_view::npos ? std::string_view{} : rest.substr(semi + 1);
      if (item.empty()) continue;
      const std::size_t space = item.find(' ');
      if (space == std::string_view::npos) {
        damaged(pos, "format '" + name + "': field '" + std::string(item) + "' has no name");
        return;
      }
      std::string_view type = item.substr(0, space);
      std::string_view fname = item.substr(space + 1);
      fname = fname.substr(0, fname.find(' '));
      FormatField field;
      field.name = std::string(fname);
      const std::size_t lb = type.find('[');
      if (lb == std::string_view::npos) {
        field.type = std::string(type);
      } else {
        const std::size_t rb = type.find(']', lb);
        std::string_view digits = type.substr(lb + 1, rb == std::string_view::npos ? 0 : rb - lb - 1);
        std::size_t n = 0;
        auto res = std::from_chars(digits.data(), digits.data() + digits.size(), n);
        if (rb == std::string_view::npos || digits.empty() || res.ec != std::errc{} ||
            res.ptr != digits.data() + digits.size() || n > kMaxArraySize) {
          damaged(pos, "format '" + name + "': bad array size in '" + std::string(type) + "'");
          return;
        }
        field.type = std::string(type.substr(0, lb));
        field.array_size = n;
      }
      fmt.fields.push_back(std::move(field));
    }
    formats_[name] = std::move(fmt);
  }

  std::optional<InfoValue> info_value(std::string_view p, std::size_t pos, const char* what) {
    if (p.empty()) {
      damaged(pos, std::string(what) + " message too short");
      return std::nullopt;
    }
    const std::size_t key_len = static_cast<std::uint8_t>(p[0]);
    if (1 + key_len > p.size()) {
      damaged(pos, std::string(what) + " message: key length " + std::to_string(key_len) + " exceeds the message");
      return std::nullopt;
    }
    std::string_view type_key = p.substr(1, key_len);
    const std::size_t space = type_key.find(' ');
    if (space == std::string_view::npos) {
      damaged(pos, std::string(what) + " message: key '" + std::string(type_key) + "' has no type");
      return std::nullopt;
    }
    InfoValue v;
    v.type = std::string(type_key.substr(0, space));
    std::string_view key = type_key.substr(space + 1);
    v.key = std::string(key.substr(0, key.find(' ')));
    v.raw = p.substr(1 + key_len);
    return v;
  }

  /// A numeric value of a 'P'/'Q' message (int32_t or float normally).
  std::optional<UlogParameter> parameter_value(const InfoValue& v, std::size_t pos) {
    const PrimInfo* prim = find_prim(v.type);
    if (prim == nullptr || prim->prim == Prim::ch || v.raw.size() != prim->size) {
      damaged(pos, "parameter '" + v.key + "': type '" + v.type + "' with " + std::to_string(v.raw.size()) +
                       " value bytes is not a number");
      return std::nullopt;
    }
    return UlogParameter{v.key, is_integral(prim->prim), load_prim(v.raw.data(), prim->prim)};
  }

  void info(std::string_view p, std::size_t pos) {
    auto v = info_value(p, pos, "info");
    if (!v) return;
    std::string text;
    if (v->type.rfind("char[", 0) == 0) {
      text = std::string(v->raw);
    } else if (const PrimInfo* prim = find_prim(v->type)) {
      if (v->raw.size() != prim->size) {
        damaged(pos, "info '" + v->key + "': " + std::to_string(v->raw.size()) + " bytes for type " + v->type);
        return;
      }
      text = prim_text(v->raw.data(), *prim);
    } else {
      text = python_bytes_repr(v->raw);
    }
    f_.info[v->key] = std::move(text);
    f_.info_types[v->key] = v->type;
  }

  void info_multiple(std::string_view p, std::size_t pos) {
    if (p.empty()) {
      damaged(pos, "info multiple message too short");
      return;
    }
    const bool continued = p[0] != 0;
    auto v = info_value(p.substr(1), pos, "info multiple");
    if (!v) return;
    auto it = f_.info_multiple.find(v->key);
    if (it == f_.info_multiple.end()) {
      f_.info_multiple[v->key] = {{std::string(v->raw)}};
      f_.info_multiple_types[v->key] = v->type;
    } else if (continued && !it->second.empty()) {
      it->second.back().emplace_back(v->raw);
    } else {
      it->second.push_back({std::string(v->raw)});
    }
  }

  void parameter(std::string_view p, std::size_t pos) {
    auto v = info_value(p, pos, "parameter");
    if (!v) return;
    auto param = parameter_value(*v, pos);
    if (!param) return;
    if (in_definitions_) {
      auto [it, inserted] = param_index_.emplace(param->name, f_.parameters.size());
      if (inserted)
        f_.parameters.push_back(std::move(*param));
      else
        f_.parameters[it->second] = std::move(*param);
    } else {
      f_.changed_parameters.push_back({f_.last_timestamp, std::move(*param)});
    }
  }

  void default_parameter(std::string_view p, std::size_t pos) {
    if (p.empty()) {
      damaged(pos, "default parameter message too short");
      return;
    }
    const int types = static_cast<std::uint8_t>(p[0]);
    auto v = info_value(p.substr(1), pos, "default parameter");
    if (!v) return;
    auto param = parameter_value(*v, pos);
    if (!param) return;
    f_.default_parameters.push_back({param->name, types, param->is_integer, param->value});
  }

  void flatten(const std::string& prefix, const std::string& type_name, int depth, std::vector<Leaf>& out,
               std::size_t& offset, std::size_t& work, std::size_t& name_bytes,
               std::vector<const std::string*>& stack, std::size_t pos, const std::string& topic) {
    if (++work > kMaxFlattenWork) fail(pos, "format of '" + topic + "' is too complex (nested arrays)");
    auto it = formats_.find(type_name);
    if (it == formats_.end()) {
      if (depth == 0) fail(pos, "subscription to '" + topic + "', whose format is not defined");
      fail(pos, "format of '" + topic + "' references the undefined type '" + type_name + "'");
    }
    for (const std::string* s : stack)
      if (*s == type_name) fail(pos, "recursion in nested formats: '" + type_name + "' contains itself");
    if (depth >= kMaxNestingDepth)
      fail(pos, "format of '" + topic + "' is nested deeper than " + std::to_string(kMaxNestingDepth) + " levels");
    stack.push_back(&it->first);
    for (const FormatField& field : it->second.fields) {
      if (++work > kMaxFlattenWork) fail(pos, "format of '" + topic + "' is too complex (nested arrays)");
      const bool array = field.array_size > 0;
      const std::size_t n = array ? field.array_size : 1;
      if (const PrimInfo* prim = find_prim(field.type)) {
        if (out.size() + n > kMaxFieldsPerTopic)
          fail(pos, "format of '" + topic + "' has more than " + std::to_string(kMaxFieldsPerTopic) + " fields");
        const bool padding = field.name.rfind("_padding", 0) == 0;
        // a long name in a long array would otherwise make gigabytes of names from a few bytes
        name_bytes += n * (prefix.size() + field.name.size() + 8);
        if (name_bytes > kMaxNameBytesPerTopic)
          fail(pos, "format of '" + topic + "' has more than " + std::to_string(kMaxNameBytesPerTopic >> 20) +
                        " MiB of field names");
        for (std::size_t i = 0; i < n; ++i) {
          std::string name = prefix + field.name;
          if (array) name += "[" + std::to_string(i) + "]";
          out.push_back({std::move(name), prim, offset, padding});
          offset += prim->size;
        }
      } else {
        for (std::size_t i = 0; i < n; ++i) {
          std::string sub = prefix + field.name;
          if (array) sub += "[" + std::to_string(i) + "]";
          sub += ".";
          flatten(sub, field.type, depth + 1, out, offset, work, name_bytes, stack, pos, topic);
        }
      }
    }
    stack.pop_back();
  }

  void add_subscription(std::string_view p, std::size_t pos) {
    if (p.size() < 3) {
      damaged(pos, "add-subscription message too short");
      return;
    }
    const int multi_id = static_cast<std::uint8_t>(p[0]);
    const std::uint16_t msg_id = load<std::uint16_t>(p.data() + 1);
    std::string name(p.substr(3));
    auto key = std::make_pair(name, multi_id);
    auto found = topic_index_.find(key);
    if (found != topic_index_.end()) {
      subs_[msg_id] = found->second;
      return;
    }
    std::vector<Leaf> leaves;
    std::size_t offset = 0, work = 0, name_bytes = 0;
    std::vector<const std::string*> stack;
    try {
      flatten("", name, 0, leaves, offset, work, name_bytes, stack, pos, name);
    } catch (const InputError& e) {
      if (!f_.corrupt) throw;
      // after damage was found, a broken subscription is more likely garbage than the file's
      warn(pos, std::string("subscription ignored in a damaged part of the file: ") + e.what());
      subs_.erase(msg_id);
      return;
    }
    // every topic counts as at least one field: the number of topics is bounded too
    const std::size_t fields = std::max<std::size_t>(1, leaves.size());
    if (total_fields_ + fields > kMaxFieldsTotal || total_name_bytes_ + name_bytes > kMaxNameBytesTotal) {
      subs_.erase(msg_id);
      warn(pos, "subscription to '" + name + "' ignored: more than " + std::to_string(kMaxFieldsTotal) +
                    " fields or " + std::to_string(kMaxNameBytesTotal >> 20) + " MiB of field names in all topics");
      return;
    }
    total_fields_ += fields;
    total_name_bytes_ += name_bytes;
    TopicBuild t;
    t.topic.name = name;
    t.topic.multi_id = multi_id;
    t.topic.struct_size = offset;
    std::size_t kept = leaves.size();
    while (kept > 0 && leaves[kept - 1].name.rfind("_padding", 0) == 0) --kept;  // pyulog drops these
    t.topic.message_size = kept > 0 ? leaves[kept - 1].offset + leaves[kept - 1].prim->size : 0;
    for (std::size_t i = 0; i < kept; ++i) {
      const Leaf& leaf = leaves[i];
      if (!t.has_timestamp && leaf.name == "timestamp") {
        t.has_timestamp = true;
        t.ts_offset = leaf.offset;
        t.ts_prim = leaf.prim->prim;
      }
      if (leaf.padding) continue;
      t.topic.field_names.push_back(leaf.name);
      t.topic.field_types.emplace_back(leaf.prim->name);
      t.decode.push_back({static_cast<std::uint32_t>(leaf.offset), leaf.prim->prim});
    }
    t.topic.columns.resize(t.decode.size());
    if (!t.has_timestamp) warn(pos, "topic '" + name + "' has no timestamp field; its timestamps are 0");
    const std::size_t index = builds_.size();
    builds_.push_back(std::move(t));
    topic_index_.emplace(std::move(key), index);
    subs_[msg_id] = index;
  }

  void data(std::string_view p, std::size_t pos) {
    if (p.size() < 2) {
      damaged(pos, "data message too short");
      return;
    }
    const std::uint16_t msg_id = load<std::uint16_t>(p.data());
    auto it = subs_.find(msg_id);
    if (it == subs_.end()) {
      f_.corrupt = true;
      if (missing_ids_.insert(msg_id).second)
        warn(pos, "data message for msg_id " + std::to_string(msg_id) + " without a subscription");
      return;
    }
    TopicBuild& t = builds_[it->second];
    const std::size_t n = p.size() - 2;
    if (n < t.topic.message_size || n > t.topic.struct_size) {
      damaged(pos, "data message of " + std::to_string(n) + " bytes for '" + t.topic.name + "' (format: " +
                       std::to_string(t.topic.message_size) + " bytes); skipped");
      return;
    }
    const char* d = p.data() + 2;
    for (std::size_t i = 0; i < t.decode.size(); ++i)
      t.topic.columns[i].push_back(load_prim(d + t.decode[i].offset, t.decode[i].prim));
    const std::uint64_t ts = t.has_timestamp ? load_timestamp(d + t.ts_offset, t.ts_prim) : 0;
    if (!t.topic.timestamp.empty() && ts < t.topic.timestamp.back()) t.topic.timestamps_monotone = false;
    t.topic.timestamp.push_back(ts);
    if (ts > f_.last_timestamp) f_.last_timestamp = ts;
  }

  void logging(std::string_view p, std::size_t pos, bool tagged) {
    const std::size_t head = tagged ? 11 : 9;
    if (p.size() < head) {
      damaged(pos, std::string(tagged ? "tagged " : "") + "logged-string message too short");
      return;
    }
    UlogMessage m;
    const int level = static_cast<std::uint8_t>(p[0]);
    m.level = level >= '0' && level <= '7' ? level - '0' : level;
    m.level_name = level_name_of(level);
    if (tagged) {
      m.tag = load<std::uint16_t>(p.data() + 1);
      m.timestamp = load<std::uint64_t>(p.data() + 3);
    } else {
      m.timestamp = load<std::uint64_t>(p.data() + 1);
    }
    m.text = std::string(p.substr(head));
    f_.messages.push_back(std::move(m));
  }

  void finish() {
    f_.topics.reserve(topic_index_.size());
    for (auto& [key, index] : topic_index_) f_.topics.push_back(std::move(builds_[index].topic));
    if (suppressed_ > 0)
      f_.warnings.push_back({b_.size(), std::to_string(suppressed_) + " further warnings suppressed"});
  }

  std::string_view b_;
  const UlogReadOptions& opt_;
  UlogFile f_;
  bool in_definitions_ = true;
  std::vector<std::uint64_t> appended_;
  std::map<std::string, Format> formats_;
  std::vector<TopicBuild> builds_;
  std::map<std::pair<std::string, int>, std::size_t> topic_index_;  // sorted: (name, multi_id)
  std::unordered_map<std::uint16_t, std::size_t> subs_;             // msg_id → builds_
  std::unordered_set<std::uint16_t> missing_ids_;
  std::unordered_map<std::string, std::size_t> param_index_;
  std::size_t total_fields_ = 0;
  std::size_t total_name_bytes_ = 0;
  std::size_t suppressed_ = 0;
};

std::string repr_common(std::string_view s, bool bytes) {
  const bool has_single = s.find('\'') != std::string_view::npos;
  const bool has_double = s.find('"') != std::string_view::npos;
  const char quote = has_single && !has_double ? '"' : '\'';
  std::string out;
  out.reserve(s.size() + 3);
  if (bytes) out += 'b';
  out += quote;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == quote || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (u < 0x20 || u == 0x7f || (bytes && u >= 0x80)) {
      static const char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  out += quote;
  return out;
}

}  // namespace

std::string python_float_repr(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == 0) return std::signbit(v) ? "-0.0" : "0.0";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  std::string_view sci(buf, static_cast<std::size_t>(res.ptr - buf));
  bool negative = sci.front() == '-';
  if (negative) sci.remove_prefix(1);
  const std::size_t e = sci.find('e');
  std::string digits;
  for (char c : sci.substr(0, e))
    if (c != '.') digits += c;
  int exp10 = 0;
  std::string_view es = sci.substr(e + 1);
  if (!es.empty() && es.front() == '+') es.remove_prefix(1);
  std::from_chars(es.data(), es.data() + es.size(), exp10);
  const int decpt = exp10 + 1;  // digits d1 d2 … represent 0.d1d2… × 10^decpt
  std::string out = negative ? "-" : "";
  if (decpt > -4 && decpt <= 16) {
    if (decpt <= 0) {
      out += "0." + std::string(static_cast<std::size_t>(-decpt), '0') + digits;
    } else if (static_cast<std::size_t>(decpt) >= digits.size()) {
      out += digits + std::string(static_cast<std::size_t>(decpt) - digits.size(), '0') + ".0";
    } else {
      out += digits.substr(0, static_cast<std::size_t>(decpt)) + "." + digits.substr(static_cast<std::size_t>(decpt));
    }
  } else {
    out += digits.substr(0, 1);
    if (digits.size() > 1) out += "." + digits.substr(1);
    char ebuf[16];
    const int x = decpt - 1;
    std::snprintf(ebuf, sizeof ebuf, "e%c%02d", x < 0 ? '-' : '+', x < 0 ? -x : x);
    out += ebuf;
  }
  return out;
}

std::string python_str_repr(std::string_view s) { return repr_common(s, false); }
std::string python_bytes_repr(std::string_view s) { return repr_common(s, true); }

const std::vector<double>* UlogTopic::column(std::string_view field) const {
  for (std::size_t i = 0; i < field_names.size() && i < columns.size(); ++i)
    if (field_names[i] == field) return &columns[i];
  return nullptr;
}

const UlogTopic* UlogFile::topic(std::string_view name, int multi_id) const {
  auto it = std::lower_bound(topics.begin(), topics.end(), std::make_pair(name, multi_id),
                             [](const UlogTopic& t, const std::pair<std::string_view, int>& k) {
                               return std::tie(t.name, t.multi_id) < std::make_tuple(std::string(k.first), k.second);
                             });
  if (it != topics.end() && it->name == name && it->multi_id == multi_id) return &*it;
  return nullptr;
}

std::optional<double> UlogFile::parameter(std::string_view name) const {
  for (const auto& p : parameters)
    if (p.name == name) return p.value;
  return std::nullopt;
}

UlogFile parse_ulog(std::string_view bytes, const UlogReadOptions& options) {
  UlogFile f = Parser(bytes, options).run();
  if (options.decode_events) {
    std::optional<UlogEventDefinitions> defaults;
    const UlogTopic* ev = f.topic("event");
    if (!options.default_event_definitions.empty() && ev != nullptr && ev->size() > 0)
      defaults = UlogEventDefinitions::parse(options.default_event_definitions);
    f.events = decode_ulog_events(f, defaults ? &*defaults : nullptr);
  }
  return f;
}

UlogFile read_ulog(const std::string& path, const UlogReadOptions& options) {
  // a device or a FIFO has no end to read to: only regular files are logs
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "", "is not a regular file (a directory, device or pipe is not a ULog file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot be opened");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw InputError(path, "", "cannot be read");
  if (static_cast<std::uint64_t>(size) > options.max_bytes)
    throw InputError(path, std::to_string(size) + " bytes", "larger than the limit of " +
                                                                 std::to_string(options.max_bytes) + " bytes");
  in.seekg(0, std::ios::beg);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in.read(bytes.data(), size)) throw InputError(path, "", "cannot be read");
  return parse_ulog(bytes, options);
}

std::string messages_text(const UlogFile& f) {
  struct Line {
    std::uint64_t t;
    const std::string* level;
    const std::string* text;
  };
  std::vector<Line> lines;
  auto sys = f.info.find("sys_name");
  const bool px4 = sys != f.info.end() && sys->second == "PX4";
  if (px4)
    for (const auto& e : f.events) lines.push_back({e.timestamp, &e.level_name, &e.text});
  for (const auto& m : f.messages) {
    if (m.tag != -1) continue;  // pyulog's ulog_messages prints the untagged ones only
    if (px4 && !m.text.empty() && m.text.back() == '\t') continue;
    lines.push_back({m.timestamp, &m.level_name, &m.text});
  }
  if (px4) std::stable_sort(lines.begin(), lines.end(), [](const Line& a, const Line& b) { return a.t < b.t; });
  std::string out;
  for (const auto& l : lines) out += hms(l.t) + " " + *l.level + ": " + *l.text + "\n";
  return out;
}

std::string info_text(const UlogFile& f, bool verbose) {
  std::string out;
  if (f.corrupt) out += "Warning: file has data corruption(s)\n";
  out += "Logging start time: " + hms(f.start_timestamp) +
         ", duration: " + hms(f.last_timestamp >= f.start_timestamp ? f.last_timestamp - f.start_timestamp : 0) + "\n";
  if (f.dropouts.empty()) {
    out += "No Dropouts\n";
  } else {
    std::uint64_t sum = 0, mx = 0;
    for (const auto& d : f.dropouts) {
      sum += d.duration_ms;
      mx = std::max<std::uint64_t>(mx, d.duration_ms);
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "Dropouts: count: %zu, total duration: %.1f s, max: %llu ms, mean: %llu ms\n",
                  f.dropouts.size(), static_cast<double>(sum) / 1000.0, static_cast<unsigned long long>(mx),
                  static_cast<unsigned long long>(sum / f.dropouts.size()));
    out += buf;
  }
  auto ver = f.info.find("ver_sw_release");
  if (ver != f.info.end()) {
    long long val = 0;
    auto res = std::from_chars(ver->second.data(), ver->second.data() + ver->second.size(), val);
    if (res.ec == std::errc{} && res.ptr == ver->second.data() + ver->second.size()) {
      const long long type = val & 0xff;
      if (type >= 64) {
        const char* type_str = type < 128 ? " (alpha)" : type < 192 ? " (beta)" : type < 255 ? " (RC)" : "";
        out += "SW Version: v" + std::to_string((val >> 24) & 0xff) + "." + std::to_string((val >> 16) & 0xff) + "." +
               std::to_string((val >> 8) & 0xff) + type_str + "\n";
      }
    }
  }
  out += "Info Messages:\n";
  for (const auto& [k, v] : f.info)
    if (verbose || k.rfind("perf_", 0) != 0) out += " " + k + ": " + v + "\n";
  if (!f.info_multiple.empty()) {
    if (verbose) {
      out += "Info Multiple Messages:\n";
      for (const auto& [k, lists] : f.info_multiple) {
        auto type_it = f.info_multiple_types.find(k);
        const std::string type = type_it == f.info_multiple_types.end() ? "" : type_it->second;
        const PrimInfo* prim = find_prim(type);
        out += " " + k + ": [";
        for (std::size_t i = 0; i < lists.size(); ++i) {
          if (i) out += ", ";
          out += "[";
          for (std::size_t j = 0; j < lists[i].size(); ++j) {
            if (j) out += ", ";
            const std::string& item = lists[i][j];
            if (type.rfind("char[", 0) == 0)
              out += python_str_repr(item);
            else if (prim != nullptr && item.size() == prim->size)
              out += prim->prim == Prim::ch ? python_bytes_repr(item) : prim_text(item.data(), *prim);
            else
              out += python_bytes_repr(item);
          }
          out += "]";
        }
        out += "]\n";
      }
    } else {
      out += "Info Multiple Messages: ";
      bool first = true;
      for (const auto& [k, lists] : f.info_multiple) {
        if (!first) out += ", ";
        first = false;
        out += "[" + k + ": " + std::to_string(lists.size()) + "]";
      }
      out += "\n";
    }
  }
  out += "\n";
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-41s %-7s, %-10s\n", "Name (multi id, message size in bytes)",
                "number of data points", "total bytes");
  out += buf;
  // pyulog: only topics with data, sorted by name + str(multi_id)
  std::vector<const UlogTopic*> sorted;
  for (const auto& t : f.topics)
    if (t.size() > 0) sorted.push_back(&t);
  std::stable_sort(sorted.begin(), sorted.end(), [](const UlogTopic* a, const UlogTopic* b) {
    return a->name + std::to_string(a->multi_id) < b->name + std::to_string(b->multi_id);
  });
  for (const UlogTopic* t : sorted) {
    const std::string name_id =
        t->name + " (" + std::to_string(t->multi_id) + ", " + std::to_string(t->message_size) + ")";
    std::string line = " " + name_id;
    if (name_id.size() < 40) line += std::string(40 - name_id.size(), ' ');
    std::snprintf(buf, sizeof buf, " %7zu %10zu\n", t->size(), t->message_size * t->size());
    out += line + buf;
  }
  return out;
}

}  // namespace quadcert::analysis
