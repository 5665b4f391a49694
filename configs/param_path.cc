#include "configs/param_path.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>

#include "common/check.h"
#include "configs/yaml_reader.h"

namespace quadcert::config {
namespace {

bool is_number(const YAML::Node& n) {
  if (!n.IsScalar()) return false;
  double v = 0;
  return YAML::convert<double>::decode(n, v) && std::isfinite(v);
}

std::string prefix_text(const ParamPath& p, std::size_t upto) {
  std::string s;
  for (std::size_t i = 0; i < upto && i < p.steps.size(); ++i) {
    s += (i ? "." : "") + p.steps[i].key;
    if (p.steps[i].index) s += "[" + std::to_string(*p.steps[i].index) + "]";
  }
  return s;
}

std::string keys_of(const YAML::Node& m, const std::string& missing) {
  std::string list, suggestion;
  std::size_t best = std::string::npos;
  for (const auto& kv : m) {
    if (!kv.first.IsScalar()) continue;  // a mapping or sequence as a key names nothing a path can reach
    const std::string k = kv.first.Scalar();
    list += (list.empty() ? "" : ", ") + k;
    if (const std::size_t d = edit_distance(k, missing); d < best) {
      best = d;
      suggestion = k;
    }
  }
  std::string out = list.empty() ? "(none)" : list;
  if (!suggestion.empty() && best <= std::max<std::size_t>(2, missing.size() / 3))
    out += "; did you mean '" + suggestion + "'?";
  return out;
}

}  // namespace

ParamPath parse_param_path(const std::string& text, const std::string& field, Problems& problems) {
  ParamPath p{text, {}};
  std::size_t i = 0;
  auto bad = [&](const std::string& why) {
    problems.push_back({field, text, why});
    p.steps.clear();
    return p;
  };
  if (text.empty()) return bad("must name a parameter, e.g. controller.C1[0]");
  while (i < text.size()) {
    PathStep s;
    while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_')) s.key += text[i++];
    if (s.key.empty()) return bad(fmt::format("a key is expected at character {} (keys are letters, digits, '_')", i + 1));
    if (i < text.size() && text[i] == '[') {
      const std::size_t close = text.find(']', i);
      if (close == std::string::npos) return bad("'[' without ']'");
      const std::string idx = text.substr(i + 1, close - i - 1);
      if (idx.empty() || idx.find_first_not_of("0123456789") != std::string::npos || idx.size() > 6)
        return bad("the index in [" + idx + "] must be a non-negative integer");
      s.index = std::stoul(idx);
      i = close + 1;
    }
    p.steps.push_back(s);
    if (i < text.size()) {
      if (text[i] != '.') return bad(fmt::format("'.' or '[' expected at character {}", i + 1));
      if (++i == text.size()) return bad("ends with '.'");
    }
  }
  return p;
}

std::optional<std::vector<double>> numeric_values(const YAML::Node& root, const ParamPath& path, Problems& problems) {
  if (path.steps.empty()) return std::nullopt;  // a syntax problem was reported already
  YAML::Node cur = YAML::Clone(root);
  for (std::size_t i = 0; i < path.steps.size(); ++i) {
    const PathStep& s = path.steps[i];
    const std::string at = prefix_text(path, i);
    if (!cur.IsMap()) {
      problems.push_back({path.text, "", fmt::format("'{}' is not a section with keys, so '{}' cannot be inside it", at, s.key)});
      return std::nullopt;
    }
    const YAML::Node& ccur = cur;  // const access: a missing key is not created
    const YAML::Node next = ccur[s.key];
    if (!next.IsDefined()) {
      problems.push_back({path.text, "",
                          fmt::format("{} has no key '{}' in this file (its keys: {}); sweep and tune vary only what the "
                                      "file sets — add the key to the file first",
                                      at.empty() ? "the file" : "'" + at + "'", s.key, keys_of(cur, s.key))});
      return std::nullopt;
    }
    YAML::Node n;
    n.reset(next);
    if (s.index) {
      if (!n.IsSequence()) {
        problems.push_back({path.text, "", fmt::format("'{}' is not a list, so it has no entry [{}]", prefix_text(path, i) + (i ? "." : "") + s.key, *s.index)});
        return std::nullopt;
      }
      if (*s.index >= n.size()) {
        problems.push_back({path.text, "", fmt::format("index {} is out of range: '{}' has {} entries", *s.index, s.key, n.size())});
        return std::nullopt;
      }
      const YAML::Node& cn = n;
      n.reset(cn[*s.index]);
    }
    cur.reset(n);
  }
  std::vector<double> out;
  if (is_number(cur)) {
    out.push_back(cur.as<double>());
  } else if (cur.IsSequence() && cur.size() > 0) {
    for (const auto& e : cur) {
      if (!is_number(e)) {
        out.clear();
        break;
      }
      out.push_back(e.as<double>());
    }
  }
  if (out.empty()) {
    problems.push_back({path.text, "", "is not a number or a list of numbers (only numeric parameters can be varied)"});
    return std::nullopt;
  }
  return out;
}

void set_numeric(YAML::Node root, const ParamPath& path, double value) {
  YAML::Node cur;
  cur.reset(root);
  for (const PathStep& s : path.steps) {
    YAML::Node next = cur[s.key];
    QUADCERT_DEMAND(next.IsDefined(), "a resolved path exists in the file it was resolved against");
    if (s.index) next.reset(next[*s.index]);
    cur.reset(next);
  }
  const std::string text = fmt::format("{}", value + 0.0);  // shortest text that reads back to `value`
  if (cur.IsSequence()) {
    for (std::size_t k = 0; k < cur.size(); ++k) cur[k] = text;
  } else {
    cur = text;
  }
}

std::string with_values(const YAML::Node& root, const std::vector<ParamPath>& paths, const std::vector<double>& values) {
  QUADCERT_DEMAND(paths.size() == values.size(), "one value per path");
  YAML::Node copy = YAML::Clone(root);
  for (std::size_t i = 0; i < paths.size(); ++i) set_numeric(copy, paths[i], values[i]);
  YAML::Emitter out;
  out << copy;
  return std::string(out.c_str()) + "\n";
}

}  // namespace quadcert::config
