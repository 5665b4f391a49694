#include "configs/yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <exception>
#include <cmath>
#include <limits>

#include "common/validate.h"

namespace quadcert::config {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1])) ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

namespace {
bool iequals(const std::string& a, const char* b) {
  std::size_t i = 0;
  for (; i < a.size() && b[i]; ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return i == a.size() && !b[i];
}

// Makes a text printable on one terminal line: control bytes and bytes that are not part of valid
// UTF-8 escaped as \xNN (valid UTF-8, e.g. "θ", is kept), cut after `max` bytes of output.
std::string printable(const std::string& s, std::size_t max = 80) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  std::size_t i = 0;
  while (i < s.size() && out.size() < max) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    bool ok = len > 0 && i + len <= s.size() && !(len == 1 && (c < 0x20 || c == 0x7f));
    for (std::size_t k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(s[i + k]) & 0xc0) == 0x80;
    if (ok && len == 2) ok = c >= 0xc2;  // no overlong 2-byte forms
    if (ok) {
      out.append(s, i, len);
      i += len;
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
      ++i;
    }
  }
  if (i < s.size()) out += "...";
  return out;
}
}  // namespace

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined()) return "";
  switch (n.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar: return printable(n.Scalar());
    case YAML::NodeType::Sequence: return "a list of " + std::to_string(n.size());
    case YAML::NodeType::Map: return "a mapping";
    default: return "";
  }
}

bool parse_number(const YAML::Node& n, double& out, std::string& why) {
  if (!n.IsDefined() || n.IsNull()) {
    why = "must be a number (it is empty)";
    return false;
  }
  if (!n.IsScalar()) {
    why = "must be a number";
    return false;
  }
  const std::string& tag = n.Tag();
  if (tag == "!" || tag == "tag:yaml.org,2002:str") {
    why = "must be a number, not a quoted string";
    return false;
  }
  std::string s = n.Scalar();
  for (const char* special : {".nan", ".inf", "+.inf", "-.inf", "nan", "+nan", "-nan", "inf", "+inf", "-inf",
                              "infinity", "+infinity", "-infinity"}) {
    if (iequals(s, special)) {
      why = "must be a finite number (NaN and infinities are not allowed)";
      return false;
    }
  }
  std::size_t start = (!s.empty() && s[0] == '+') ? 1 : 0;
  if (start == 1 && start < s.size() && (s[start] == '+' || s[start] == '-')) start = s.size();  // "+-1"
  double v = 0;
  const char* b = s.data() + start;
  const char* e = s.data() + s.size();
  const auto res = start < s.size() ? std::from_chars(b, e, v, std::chars_format::general)
                                    : std::from_chars_result{b, std::errc::invalid_argument};
  if (res.ec == std::errc::result_out_of_range) {
    why = "must be a finite number within the range of a double (about 1e-308 to 1.8e308 in magnitude)";
    return false;
  }
  if (res.ec != std::errc() || res.ptr != e) {
    why = "must be a number";
    return false;
  }
  if (!std::isfinite(v)) {
    why = "must be a finite number (NaN and infinities are not allowed)";
    return false;
  }
  out = v;
  return true;
}

namespace {
// yaml-cpp 0.7 accepts a quoted scalar that is still open at the end of the file (it takes the
// rest of the file as the string). Every quoted scalar's closing quote is checked here; the first
// unterminated one is returned (nullopt: all closed). Each collection is visited once (aliases
// share their anchor's position), so the walk is linear in the file.
std::optional<YAML::Mark> unterminated_quote(const YAML::Node& doc, const std::string& text) {
  std::vector<YAML::Node> pending{doc};
  std::set<int> seen;
  while (!pending.empty()) {
    YAML::Node n = pending.back();
    pending.pop_back();
    if (!n.IsDefined()) continue;
    if (n.IsScalar()) {
      const int pos = n.Mark().pos;
      if (n.Tag() != "!" || pos < 0 || static_cast<std::size_t>(pos) >= text.size()) continue;
      const char q = text[static_cast<std::size_t>(pos)];
      if (q != '"' && q != '\'') continue;
      std::size_t i = static_cast<std::size_t>(pos) + 1;
      bool closed = false;
      while (i < text.size() && !closed) {
        if (q == '"' && text[i] == '\\') i += 2;
        else if (q == '\'' && text[i] == '\'' && i + 1 < text.size() && text[i + 1] == '\'') i += 2;
        else if (text[i] == q) closed = true;
        else ++i;
      }
      if (!closed) return n.Mark();
      continue;
    }
    if (!seen.insert(n.Mark().pos).second) continue;
    if (n.IsSequence()) {
      for (const auto& e : n) pending.push_back(e);
    } else if (n.IsMap()) {
      for (const auto& kv : n) {
        pending.push_back(kv.first);
        pending.push_back(kv.second);
      }
    }
  }
  return std::nullopt;
}
}  // namespace

YamlReader::YamlReader(const std::string& text, std::string source) : source_(std::move(source)) {
  try {
    doc_ = YAML::Load(text);
    parsed_ = true;
  } catch (const YAML::ParserException& e) {
    Problem p{"(file)", "", "YAML syntax error: " + e.msg};
    p.line = e.mark.line + 1;
    p.column = e.mark.column + 1;
    problems_.push_back(p);
  } catch (const YAML::Exception& e) {
    problems_.push_back({"(file)", "", std::string("YAML error: ") + e.what()});
  }
  if (parsed_) {
    if (const auto m = unterminated_quote(doc_, text)) {
      Problem p{"(file)", "", "YAML syntax error: a quoted string is never closed"};
      p.line = m->line + 1;
      p.column = m->column + 1;
      problems_.push_back(p);
      parsed_ = false;
    }
  }
  if (parsed_ && !(doc_.IsMap() || doc_.IsNull())) {
    add(doc_, "(file)", "", "the parameter file must be a YAML mapping of sections");
    parsed_ = false;
  }
  if (parsed_ && doc_.IsNull()) {
    problems_.push_back({"(file)", "", "the parameter file is empty"});
    parsed_ = false;
  }
}

YamlMap YamlReader::root() { return YamlMap(*this, parsed_ ? doc_ : YAML::Node(), ""); }

void YamlReader::add(Problem p) {
  // values and keys come from the file: whatever bytes it holds, a message stays one short,
  // printable line
  p.value = printable(p.value);
  p.field = printable(p.field, 160);
  problems_.push_back(std::move(p));
}

void YamlReader::add(const YAML::Node& at, std::string field, std::string value, std::string rule) {
  Problem p{printable(field, 160), printable(value), std::move(rule)};
  if (at.IsDefined() && at.Mark().line >= 0) {
    p.line = at.Mark().line + 1;
    p.column = at.Mark().column + 1;
  }
  problems_.push_back(std::move(p));
}

void YamlReader::locate(Problems& ps) const {
  for (Problem& p : ps) {
    if (p.line > 0) continue;
    std::string f = p.field;
    while (!f.empty()) {
      auto it = locations_.find(f);
      if (it != locations_.end()) {
        p.line = it->second.first;
        p.column = it->second.second;
        break;
      }
      const auto cut = f.find_last_of(".[");
      if (cut == std::string::npos) break;
      f = f.substr(0, cut);
    }
  }
}

YamlMap::YamlMap(YamlReader& r, YAML::Node node, std::string path) : r_(r), node_(node), path_(std::move(path)) {
  if (!node_.IsDefined() || node_.IsNull()) return;
  if (!node_.IsMap()) {
    r_.add(node_, path_.empty() ? "(file)" : path_, describe(node_), "must be a mapping of keys to values");
    node_ = YAML::Node();
    return;
  }
  // yaml-cpp keeps every entry of a mapping, duplicates included, in its iteration order
  // (node[key] would silently return the first): compare them here.
  std::map<std::string, int> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      r_.add(kv.first, join_field(path_, "(key)"), describe(kv.first), "a key must be a plain string");
      continue;
    }
    const std::string k = kv.first.Scalar();
    const int line = kv.first.Mark().line + 1;
    const auto [it, fresh] = seen.emplace(k, line);
    if (!fresh)
      r_.add(kv.first, join_field(path_, k.empty() ? "\"\"" : k), "",
             "duplicate key (first given on line " + std::to_string(it->second) + ")");
  }
}

YamlMap::YamlMap(YamlMap&& o) noexcept
    : r_(o.r_), node_(o.node_), path_(std::move(o.path_)), used_(std::move(o.used_)), finished_(o.finished_) {
  o.finished_ = true;  // the moved-from map reports nothing
}

YamlMap::~YamlMap() {
  // While an exception unwinds, the keys not read yet are not "unknown": report nothing.
  if (!finished_ && std::uncaught_exceptions() == 0) finish();
}

void YamlMap::finish() {
  finished_ = true;
  if (!present()) return;
  std::vector<std::string> known(used_.begin(), used_.end());
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) continue;  // reported by the constructor
    const std::string k = kv.first.Scalar();
    if (used_.count(k)) continue;
    std::string rule = "unknown key";
    if (k.empty()) {  // e.g. a line "!" (a tag on an empty key): name it, the field must not be empty
      r_.add(kv.first, join_field(path_, "\"\""), "", "unknown key (an empty key)");
      continue;
    }
    std::size_t best = std::numeric_limits<std::size_t>::max();
    std::string sugg;
    for (const std::string& c : known) {
      const std::size_t dist = edit_distance(k, c);
      if (dist < best) { best = dist; sugg = c; }
    }
    if (!sugg.empty() && best <= std::max<std::size_t>(2, k.size() / 3)) rule += " (did you mean '" + sugg + "'?)";
    r_.add(kv.first, join_field(path_, k), "", rule);
  }
}

bool YamlMap::has(const std::string& key) const { return present() && node_[key].IsDefined() && !node_[key].IsNull(); }

std::optional<YAML::Node> YamlMap::fetch(const std::string& key, bool required) {
  used_.insert(key);
  if (!present() || !node_[key].IsDefined() || node_[key].IsNull()) {
    // the keys of an absent section are not reported one by one (the section itself is, when required)
    if (required && present()) r_.add(node_, join_field(path_, key), "", "required key is missing");
    return std::nullopt;
  }
  YAML::Node n = node_[key];
  r_.locations()[join_field(path_, key)] = {n.Mark().line + 1, n.Mark().column + 1};
  return n;
}

bool YamlMap::number(const YAML::Node& n, const std::string& field, double& out) {
  std::string why;
  if (parse_number(n, out, why)) return true;
  r_.add(n, field, describe(n), why);
  return false;
}

bool YamlMap::get(const std::string& key, double& dst, bool required) {
  auto n = fetch(key, required);
  if (!n) return false;
  return number(*n, join_field(path_, key), dst);
}

bool YamlMap::get(const std::string& key, long& dst, bool required) {
  auto n = fetch(key, required);
  if (!n) return false;
  const std::string f = join_field(path_, key);
  double v;
  if (!number(*n, f, v)) return false;
  if (v != std::floor(v) || std::abs(v) > 9e15) {  // 9e15 < 2^53: every whole number is exact
    r_.add(*n, f, n->Scalar(), "must be a whole number");
    return false;
  }
  dst = static_cast<long>(v);
  return true;
}

bool YamlMap::get(const std::string& key, int& dst, bool required) {
  long v = dst;
  if (!get(key, v, required)) return false;
  // (through a const node: operator[] on a mutable null node would turn it into a map, and the
  // absent section would then count as present)
  const YAML::Node& cn = node_;
  const YAML::Node n = cn[key];
  if (v > std::numeric_limits<int>::max() || v < std::numeric_limits<int>::min()) {
    r_.add(n, join_field(path_, key), std::to_string(v), "is out of range for an integer");
    return false;
  }
  dst = static_cast<int>(v);
  return true;
}

bool YamlMap::get(const std::string& key, bool& dst, bool required) {
  auto n = fetch(key, required);
  if (!n) return false;
  const std::string s = n->IsScalar() ? n->Scalar() : "";
  if (s == "true" || s == "True" || s == "yes" || s == "on") { dst = true; return true; }
  if (s == "false" || s == "False" || s == "no" || s == "off") { dst = false; return true; }
  r_.add(*n, join_field(path_, key), describe(*n), "must be true or false");
  return false;
}

bool YamlMap::get(const std::string& key, std::string& dst, bool required) {
  auto n = fetch(key, required);
  if (!n) return false;
  if (!n->IsScalar()) {
    r_.add(*n, join_field(path_, key), describe(*n), "must be a string");
    return false;
  }
  dst = n->Scalar();
  return true;
}

bool YamlMap::get_choice(const std::string& key, std::string& dst, const std::vector<std::string>& choices,
                         bool required) {
  std::string v;
  const auto n = node_.IsDefined() ? node_[key] : YAML::Node();
  if (!get(key, v, required)) return false;
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    std::string rule = "must be one of " + list;
    std::size_t best = std::numeric_limits<std::size_t>::max();
    std::string sugg;
    for (const auto& c : choices)
      if (const std::size_t d = edit_distance(v, c); d < best) { best = d; sugg = c; }
    if (!sugg.empty() && best <= std::max<std::size_t>(2, v.size() / 3)) rule += " (did you mean '" + sugg + "'?)";
    r_.add(n, join_field(path_, key), v, rule);
    return false;
  }
  dst = v;
  return true;
}

bool YamlMap::get(const std::string& key, Vec3d& dst, bool required) {
  auto n = fetch(key, required);
  if (!n) return false;
  const std::string f = join_field(path_, key);
  if (n->IsScalar()) {
    double v;
    if (!number(*n, f, v)) return false;
    dst = Vec3d::Constant(v);
    return true;
  }
  if (!n->IsSequence() || n->size() != 3) {
    r_.add(*n, f, describe(*n), "must be a number or a list of 3 numbers [p, q, r]");
    return false;
  }
  Vec3d v;
  bool ok = true;
  for (int j = 0; j < 3; ++j) {
    const YAML::Node e = (*n)[static_cast<std::size_t>(j)];
    r_.locations()[index_field(f, j)] = {e.Mark().line + 1, e.Mark().column + 1};  // range rules point at the element
    ok = number(e, index_field(f, j), v[j]) && ok;
  }
  if (ok) dst = v;
  return ok;
}

bool YamlMap::get(const std::string& key, std::vector<double>& dst, bool required) {
  auto n = fetch(key, required);
  if (!n) return false;
  const std::string f = join_field(path_, key);
  if (!n->IsSequence()) {
    r_.add(*n, f, describe(*n), "must be a list of numbers");
    return false;
  }
  std::vector<double> v(n->size());
  bool ok = true;
  for (std::size_t i = 0; i < n->size(); ++i) {
    const std::string fi = index_field(f, static_cast<int>(i));
    r_.locations()[fi] = {(*n)[i].Mark().line + 1, (*n)[i].Mark().column + 1};
    ok = number((*n)[i], fi, v[i]) && ok;
  }
  if (ok) dst = v;
  return ok;
}

bool YamlMap::get(const std::string& key, std::vector<std::string>& dst, bool required) {
  auto n = fetch(key, required);
  if (!n) return false;
  const std::string f = join_field(path_, key);
  if (n->IsScalar()) {
    dst = {n->Scalar()};
    return true;
  }
  if (!n->IsSequence()) {
    r_.add(*n, f, describe(*n), "must be a list of strings");
    return false;
  }
  std::vector<std::string> v;
  for (std::size_t i = 0; i < n->size(); ++i) {
    if (!(*n)[i].IsScalar()) {
      r_.add((*n)[i], index_field(f, static_cast<int>(i)), describe((*n)[i]), "must be a string");
      return false;
    }
    v.push_back((*n)[i].Scalar());
  }
  dst = v;
  return true;
}

YamlMap YamlMap::map(const std::string& key, bool required) {
  auto n = fetch(key, required);
  return YamlMap(r_, n ? *n : YAML::Node(), join_field(path_, key));
}

std::vector<YamlMap> YamlMap::list(const std::string& key, bool required) {
  std::vector<YamlMap> out;
  auto n = fetch(key, required);
  if (!n) return out;
  const std::string f = join_field(path_, key);
  if (!n->IsSequence()) {
    r_.add(*n, f, describe(*n), "must be a list");
    return out;
  }
  for (std::size_t i = 0; i < n->size(); ++i) {
    const std::string fi = index_field(f, static_cast<int>(i));
    r_.locations()[fi] = {(*n)[i].Mark().line + 1, (*n)[i].Mark().column + 1};
    out.emplace_back(r_, (*n)[i], fi);
  }
  return out;
}

YAML::Node YamlMap::raw(const std::string& key) {
  auto n = fetch(key, false);
  return n ? *n : YAML::Node();
}

void append_new_fields(Problems& into, Problems more) {
  for (auto& r : more) {
    bool dup = false;
    for (const auto& q : into) dup = dup || q.field == r.field;
    if (!dup) into.push_back(std::move(r));
  }
}

}  // namespace quadcert::config
