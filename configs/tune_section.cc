#include "configs/tune_section.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "configs/param_path.h"
#include "configs/yaml_reader.h"
#include "common/validate.h"

namespace quadcert::config {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Default bounds: the file's value v times [1/4, 4] (two octaves either way).
constexpr double kDefaultFactor = 4.0;

bool is_number(const YAML::Node& n) {
  double v = 0;
  std::string why;
  return n.IsScalar() && parse_number(n, v, why);
}

/// The keys of the file's ccfntsm section whose values are numbers (lists or scalars) — or only
/// the lists when `lists_only`.
std::vector<std::string> ccfntsm_numeric_keys(const YAML::Node& root, bool lists_only) {
  std::vector<std::string> out;
  const YAML::Node& croot = root;
  const YAML::Node c = croot["ccfntsm"];
  if (!c.IsDefined() || !c.IsMap()) return out;
  for (const auto& kv : c) {
    if (!kv.first.IsScalar()) continue;
    const YAML::Node& v = kv.second;
    bool numeric = false;
    if (v.IsSequence() && v.size() > 0) {
      numeric = true;
      for (const auto& e : v) numeric = numeric && is_number(e);
    } else if (!lists_only) {
      numeric = is_number(v);
    }
    if (numeric) out.push_back(kv.first.Scalar());
  }
  return out;
}

/// The problem of a path that is not a gain, or "" when it is one.
std::string not_a_gain(const ParamPath& p, const YAML::Node& root) {
  const std::string allowed =
      "a free path must name a gain: controller.{C1, C2, C3, C4, K1, K2, K3, K4, b1}, observer.{A1, A2, k} or a numeric key of "
      "ccfntsm, optionally with a channel index [0..2]";
  if (p.steps.size() != 2 || p.steps[0].index) return allowed;
  const std::string& sec = p.steps[0].key;
  const std::string& key = p.steps[1].key;
  if (sec == "controller" || sec == "observer") {
    const auto& keys = tune_gain_keys(sec);
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) return allowed + fmt::format(" ('{}' is not a gain)", key);
    return "";
  }
  if (sec == "ccfntsm") {
    const auto keys = ccfntsm_numeric_keys(root, false);
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) return allowed;
    return "";
  }
  return allowed;
}

}  // namespace

const std::vector<std::string>& tune_gain_keys(const std::string& section) {
  static const std::vector<std::string> controller = {"C1", "C2", "C3", "C4", "K1", "K2", "K3", "K4", "b1"};
  static const std::vector<std::string> observer = {"A1", "A2", "k"};
  static const std::vector<std::string> none;
  if (section == "controller") return controller;
  if (section == "observer") return observer;
  return none;
}

std::vector<std::string> default_tune_paths(const Config& cfg, const std::string& run_controller, bool per_channel) {
  const std::string kind = run_controller.empty() && !cfg.runs.empty() ? std::string(controllers::to_string(cfg.runs.front().controller))
                                                                        : run_controller;
  std::vector<std::string> keys;  // "section.key"
  const auto add = [&](const std::string& sec, std::size_t n) {
    const auto& k = tune_gain_keys(sec);
    for (std::size_t i = 0; i < std::min(n, k.size()); ++i) keys.push_back(sec + "." + k[i]);
  };
  if (kind == "ndi") {
    add("controller", 4);  // (14)–(16) with λ ≡ 0: K1..K4, b1 act through λ only
  } else if (kind == "facm") {
    add("controller", 9);
  } else if (kind == "fdoacm") {
    add("controller", 9);
    add("observer", 3);
  } else if (kind == "ccfntsm") {
    for (const auto& k : ccfntsm_numeric_keys(YAML::Load(cfg.text), true)) keys.push_back("ccfntsm." + k);
  }
  if (!per_channel) return keys;
  std::vector<std::string> out;
  for (const auto& k : keys)
    for (int j = 0; j < 3; ++j) out.push_back(fmt::format("{}[{}]", k, j));
  return out;
}

const std::vector<Field<analysis::TuneParams>>& tune_fields() {
  using P = analysis::TuneParams;
  // built once: the fields with their own readers, then the table
  static const std::vector<Field<P>> f = [] {
    Field<P> objective = documented_field<P>(
        {"objective", "", "", "", "margin | residual | ise",
         "maximise the smallest relative row margin, minimise T2s's residual bound, or minimise the ISE (flag --objective)"});
    objective.read = [](YamlMap& m, P& p) {
      std::string obj = analysis::to_string(p.objective);
      if (!m.get_choice("objective", obj, analysis::tune_objective_names())) return false;
      p.objective = *analysis::parse_tune_objective(obj);
      return true;
    };
    objective.show = [](const P& p) { return analysis::to_string(p.objective); };
    const Field<P> seed = seed_field<P>({"seed", "1", "", "", "whole number ≥ 0", "seed of the multi-starts and of random search"}, [](auto& p) -> auto& { return p.seed; });
    return std::vector<Field<P>>{
        documented_field<P>({"free", "", "", "every gain of the run's controller (see per_channel)",
                             "list of PATH or {path, lo, hi}: PATH controller.{C1..C4, K1..K4, b1}, observer.{A1, A2, k} or a numeric ccfntsm key, optionally [channel]; "
                             "no path twice or overlapping; 0 < lo < hi, the file's value in [lo, hi]; entries under a shared path equal",
                             "the free gains; bounds default to [v/4, 4v] of the file's value v (flag --free)"}),
        documented_field<P>({"per_channel", "", "", "false", "true | false; only without free",
                             "default free list: shared paths (controller.C1) or one per channel (controller.C1[0], [1], [2])"}),
        objective,
        member_field(&P::margin, {"margin", "1", "μ", "", "in [0, 1)", "every smooth certificate entry >= μ · max(1, |its value at the file's gains|)"}),
        member_field(&P::u_margin, {"u_margin", "1", "", "", "in [0, 1)", "accepted only when peak |u_j| <= (1 − u_margin) · u_max_j"}),
        member_field(&P::max_ise_ratio, {"max_ise_ratio", "1", "", "", "≥ 1", "accepted only when the ISE <= this × the ISE of the file's gains"}),
        member_field(&P::starts, {"starts", "1", "", "", "whole number in [1, 256]", "Ipopt multi-starts (start 0 = the file's gains)"}),
        member_field(&P::max_iter, {"max_iter", "1", "", "", "whole number ≥ 1", "Ipopt iterations per start"}),
        member_field(&P::backtracks, {"backtracks", "1", "", "", "whole number ≥ 0", "pull-backs towards the file's gains per rejected candidate"}),
        member_field(&P::refine, {"refine", "1", "", "", "whole number in [0, 20]",
                                  "bisections between the first accepted pull-back and the rejected one before it"}),
        member_field(&P::candidates, {"candidates", "1", "", "", "whole number ≥ 1", "Stage-1 solutions re-certified by Stage 2"}),
        member_field(&P::ise_evaluations, {"ise_evaluations", "1", "", "", "whole number ≥ 10", "Nelder–Mead simulations of objective ise"}),
        seed,
        member_field(&P::jobs, {"jobs", "1", "", "", "whole number ≥ 1", "parallel multi-starts (flag --jobs; the result does not depend on it)"}),
    };
  }();
  return f;
}

void add_tune_schema(std::vector<SectionDoc>& s) {
  s.push_back({"tune", "settings of `quadcert tune` (analysis/tune.h): the gains searched so that the sound certificate holds with a margin; the flags override them",
               "optional (numerical settings)", key_docs(tune_fields()), {}});
}

std::vector<analysis::TuneVariable> resolve_tune_free(const Config& cfg, const std::vector<TuneFreeSpec>& specs,
                                                      const std::string& field, Problems& problems, bool indexed) {
  const YAML::Node root = YAML::Load(cfg.text);
  std::vector<analysis::TuneVariable> out;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const TuneFreeSpec& s = specs[i];
    const std::string at = indexed ? index_field(field, static_cast<int>(i)) : field;
    const auto bad = [&](const std::string& rule) { problems.push_back({at, s.path, rule}); };
    Problems local;
    const ParamPath p = parse_param_path(s.path, at, local);
    if (!local.empty()) {
      for (auto& q : local) problems.push_back({at, s.path, q.rule});
      continue;
    }
    if (const std::string why = not_a_gain(p, root); !why.empty()) {
      bad(why);
      continue;
    }
    const auto values = numeric_values(root, p, local);
    if (!values) {
      for (auto& q : local) problems.push_back({at, s.path, q.rule});
      continue;
    }
    const std::vector<double>& v = *values;
    if (std::any_of(v.begin(), v.end(), [&](double x) { return x != v.front(); })) {
      std::string list;
      for (double x : v) list += (list.empty() ? "" : ", ") + format_value(x);
      bad(fmt::format("entries differ ([{}]): give per-channel paths or per_channel: true", list));
      continue;
    }
    analysis::TuneVariable tv;
    tv.path = s.path;
    tv.file_value = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    const bool lo_given = !std::isnan(s.lo), hi_given = !std::isnan(s.hi);
    if (tv.file_value == 0 && !(lo_given && hi_given)) {
      bad("the file's value is 0, so the default bounds [v/4, 4v] are empty: give both lo and hi");
      continue;
    }
    if (tv.file_value < 0 && !(lo_given && hi_given)) {
      bad(fmt::format("the file's value {} is negative, but gains are positive: fix the file or give both lo and hi",
                      format_value(tv.file_value)));
      continue;
    }
    tv.lo = lo_given ? s.lo : tv.file_value / kDefaultFactor;
    tv.hi = hi_given ? s.hi : tv.file_value * kDefaultFactor;
    out.push_back(tv);
  }
  return out;
}

analysis::TuneParams read_tune(const Config& cfg, const std::string& run_controller) {
  analysis::TuneParams p;
  YamlReader reader(cfg.text, cfg.path);
  std::vector<TuneFreeSpec> specs;
  bool free_given = false, fn_empty = false, per_channel = false, per_channel_given = false;
  Problems free_problems;
  {
    YamlMap m(reader, cfg.tune, "tune");
    if (m.present()) {
      if (YAML::Node fn = m.raw("free"); fn.IsDefined() && !fn.IsNull()) {
        free_given = true;
        fn_empty = fn.IsSequence() && fn.size() == 0;
        if (!fn.IsSequence()) {
          reader.add(fn, "tune.free", describe(fn), "must be a list of gain paths or {path, lo, hi} mappings");
        } else {
          for (std::size_t i = 0; i < fn.size(); ++i) {
            const YAML::Node e = fn[i];
            const std::string at = index_field("tune.free", static_cast<int>(i));
            reader.locations()[at] = {e.Mark().line + 1, e.Mark().column + 1};
            TuneFreeSpec s{"", kNaN, kNaN};
            if (e.IsScalar()) {
              s.path = e.Scalar();
              if (s.path.empty()) reader.add(e, at, "\"\"", "must name a gain of the file, e.g. controller.C1");
            } else if (e.IsMap()) {
              YamlMap im(reader, e, at);
              if (im.get("path", s.path, true) && s.path.empty())
                reader.add(e, join_field(at, "path"), "\"\"", "must name a gain of the file, e.g. controller.C1");
              double lo = kNaN, hi = kNaN;
              if (im.get("lo", lo)) s.lo = lo;
              if (im.get("hi", hi)) s.hi = hi;
              im.finish();
            } else {
              reader.add(e, at, describe(e), "must be a gain path or a mapping {path, lo, hi}");
            }
            specs.push_back(s);
          }
        }
      }
      per_channel_given = m.get("per_channel", per_channel);
      read_fields(tune_fields(), m, p);
    }
    m.finish();
  }
  if (free_given && per_channel_given)
    free_problems.push_back({"tune.per_channel", per_channel ? "true" : "false",
                             "shapes the default free list only: drop it, or write the per-channel paths in tune.free"});
  // the variables' rules (bounds, duplicates) are TuneParams::validate's, on the items that
  // resolved; `item[k]` is the file's index of p.free[k], so every field names the file's item
  std::vector<std::size_t> item;
  if (free_given) {
    std::vector<TuneFreeSpec> readable;  // an item without a path was reported by the reader
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < specs.size(); ++i)
      if (!specs[i].path.empty()) {
        readable.push_back(specs[i]);
        index.push_back(i);
      }
    for (std::size_t k = 0; k < readable.size(); ++k) {
      Problems fp;
      auto v = resolve_tune_free(cfg, {readable[k]}, index_field("tune.free", static_cast<int>(index[k])), fp, false);
      free_problems.insert(free_problems.end(), fp.begin(), fp.end());
      for (auto& tv : v) {
        p.free.push_back(tv);
        item.push_back(index[k]);
      }
    }
    if (fn_empty) free_problems.push_back({"tune.free", "[]", "must list at least one gain (omit it for every gain of the run)"});
  } else {
    std::vector<TuneFreeSpec> d;
    for (const auto& path : default_tune_paths(cfg, run_controller, per_channel)) d.push_back({path, kNaN, kNaN});
    if (d.empty())
      free_problems.push_back({"tune.free", "", fmt::format("the run '{}' has no default gains: list them in tune.free",
                                                             run_controller.empty() ? "first" : run_controller)});
    p.free = resolve_tune_free(cfg, d, "tune.free", free_problems, false);
  }
  // every problem at once: the reader's (types, unknown keys), the paths', and the rules of the
  // values (a field the reader already rejected kept its default and is not reported twice)
  Problems ps = reader.problems();
  Problems rules = free_problems;
  for (Problem q : p.validate("tune")) {
    if (free_given)
      for (std::size_t k = 0; k < item.size(); ++k) {
        const std::string from = index_field("tune.free", static_cast<int>(k));
        if (q.field.rfind(from, 0) == 0 && (q.field.size() == from.size() || q.field[from.size()] == '.')) {
          q.field = index_field("tune.free", static_cast<int>(item[k])) + q.field.substr(from.size());
          break;
        }
      }
    if (free_given && q.rule.find("tune.free[") != std::string::npos)  // "also tune.free[k]" in the duplicate rules
      for (std::size_t k = item.size(); k-- > 0;) {
        const std::string from = index_field("tune.free", static_cast<int>(k)), to = index_field("tune.free", static_cast<int>(item[k]));
        for (auto pos = q.rule.find(from); pos != std::string::npos; pos = q.rule.find(from, pos + to.size())) q.rule.replace(pos, from.size(), to);
      }
    rules.push_back(std::move(q));
  }
  reader.locate(rules);
  append_new_fields(ps, std::move(rules));
  throw_if_any(ps);
  return p;
}

analysis::TuneParams read_tune(const Config& cfg, const TuneOverrides& o) {
  Config c = cfg;
  YAML::Node section = cfg.tune && cfg.tune.IsMap() ? YAML::Clone(cfg.tune) : YAML::Node(YAML::NodeType::Map);
  if (o.objective) section["objective"] = *o.objective;
  if (o.free) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const auto& p : *o.free) list.push_back(p);
    section["free"] = list;
  }
  if (o.jobs) section["jobs"] = *o.jobs;
  c.tune = section;
  return read_tune(c, std::string(controllers::to_string(cfg.runs.front().controller)));
}

}  // namespace quadcert::config
