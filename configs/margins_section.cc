#include "configs/margins_section.h"

#include <algorithm>
#include <cmath>

#include "analysis/margin_proof_params.h"
#include "configs/reach_section.h"
#include "common/validate.h"

namespace quadcert::config {
namespace {

const std::string kPos = "finite, > 0";

std::string margin_name(int i) { return std::string(analysis::to_string(static_cast<analysis::MarginKind>(i))); }

}  // namespace

const std::vector<Field<MarginsKeys>>& margins_fields() {
  using P = MarginsKeys;
  // built once: the fields with their own readers, then the table
  static const std::vector<Field<P>> f = [] {
    // entries that name no margin are kept aside: they are reported with the rules (located)
    Field<P> names = documented_field<P>({"margins", "", "", "all 15", "list of margin names (margins.thresholds lists them)",
                                          "which margins `quadcert margins` measures"});
    names.read = [](YamlMap& m, P& p) {
      std::vector<std::string> v;
      if (!m.get("margins", v)) return false;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string field = index_field("margins.margins", static_cast<int>(i));
        try {
          p.config.params.margins.push_back(analysis::parse_margin_kind(v[i], field));
        } catch (const InputError& e) {
          for (const auto& pr : e.problems()) p.unknown_margins.push_back(pr);
        }
      }
      return true;
    };
    // the file names the evidence (a choice); the config holds it typed
    Field<P> evidence = documented_field<P>({"evidence", "", "", "", "simulated | proved (proved needs a reach: section and thresholds on disturbance, manoeuvre, torque_limit only)",
                                             "what the rows M.* of `quadcert certify` rest on: the simulated edge, or the tube's proved edge (evidence proved)"});
    evidence.read = [](YamlMap& m, P& p) {
      std::string s(proofs::to_string(p.config.evidence));
      if (!m.get_choice("evidence", s, {"simulated", "proved"})) return false;
      p.config.evidence = *proofs::parse_check_evidence(s);  // a choice above: always a name
      return true;
    };
    evidence.show = [](const P& p) { return std::string(proofs::to_string(p.config.evidence)); };
    names.show = [](const P& p) {
      std::string s;
      for (const analysis::MarginKind k : p.config.params.margins) s += (s.empty() ? "" : ", ") + std::string(analysis::to_string(k));
      return "[" + s + "]";
    };
    Field<P> proved_rtol = documented_field<P>({"proved_rtol", "1", "", "", "in (0, 1) (only with proved or evidence: proved)",
                                                "bisection tolerance of the proved edge, relative to the margin"});
    proved_rtol.read = [](YamlMap& m, P& p) { return p.proved_rtol_given = m.get("proved_rtol", p.proved_params.rtol); };
    proved_rtol.show = [](const P& p) { return show_value(p.proved_params.rtol); };
    Field<P> proved_max = documented_field<P>({"proved_max_proofs", "1", "", "", "whole number >= 2 (only with proved or evidence: proved)",
                                               "tubes per margin (each as long as `quadcert reach` on the file without its attack)"});
    proved_max.read = [](YamlMap& m, P& p) { return p.proved_max_proofs_given = m.get("proved_max_proofs", p.proved_params.max_proofs); };
    proved_max.show = [](const P& p) { return show_value(p.proved_params.max_proofs); };
    return std::vector<Field<P>>{
        choice_field<P>({"controller", "", "", "the first run", "ndi | facm | fdoacm | ccfntsm (a run of the file)",
                         "the run whose margins are measured (flag --run)"},
                        {"ndi", "facm", "fdoacm", "ccfntsm"}, [](auto& p) -> auto& { return p.config.controller; }),
        names,
        nested_field<P>({"scan_points", "1", "N", "", "whole number in [2, 1000]", "points of the coarse scan before bisection"},
                        [](auto& p) -> auto& { return p.config.params.scan_points; }),
        nested_field<P>({"rtol", "1", "", "", "in [1e-8, 0.5]", "bisection tolerance, relative to the margin"},
                        [](auto& p) -> auto& { return p.config.params.rtol; }),
        nested_field<P>({"jobs", "1", "", "", "whole number in [1, 256]",
                         "worker processes over margins (flag --jobs; the result does not depend on it)"},
                        [](auto& p) -> auto& { return p.config.params.jobs; }),
        documented_field<P>({"spec", "", "", "see margins.spec", "a mapping", "the performance spec every margin is measured against"}),
        documented_field<P>({"resolution", "", "h", "see margins.resolution", "a mapping",
                             "first-failure search grid per margin (analysis/bisection.h step 3)"}),
        nested_field<P>({"refine_near", "1", "", "", "in [0, 1]",
                         "a scan interval is refined to the resolution where the metric comes within this of the spec (metric >= 1 − refine_near at an end)"},
                        [](auto& p) -> auto& { return p.config.params.refine_near; }),
        documented_field<P>({"thresholds", "", "", "none", "a mapping, see margins.thresholds", "gateable rows M.<margin> of `quadcert certify`"}),
        member_field(&P::proved, {"proved", "", "", "", "true | false (true needs a reach: section)",
                                  "also the proved side of every bracket: the largest (torque_limit: smallest) factor at which the reachable tube proves the spec for every disturbance of reach.class and every start of reach.start, by bisection over tubes (analysis/margin_proof.h); disturbance, manoeuvre and torque_limit only, the others say not_supported"}),
        proved_rtol,
        proved_max,
        evidence,
    };
  }();
  return f;
}

// one key per margin: the grid step of the first-failure refinement (analysis/margins.h)
const std::vector<Field<analysis::MarginsParams>>& margin_resolution_fields() {
  using P = analysis::MarginsParams;
  static const std::vector<Field<P>> f = [] {
    std::vector<Field<P>> out;
    for (int i = 0; i < analysis::kMarginKinds; ++i) {
      const auto k = static_cast<analysis::MarginKind>(i);
      const analysis::BisectionParams b = analysis::default_scan(k);
      const auto j = static_cast<std::size_t>(i);
      out.push_back(nested_field<P>({margin_name(i), std::string(analysis::margin_unit(k)), "h", "",
                                     "in [0, " + format_value(std::abs(b.limit - b.start)) + ") (0: no refinement)",
                                     "grid step of the first-failure search of " + std::string(analysis::margin_description(k))},
                                    [j](auto& p) -> auto& { return p.resolution[j]; }));
    }
    return out;
  }();
  return f;
}

const std::vector<Field<analysis::MarginSpec>>& margin_spec_fields() {
  using P = analysis::MarginSpec;
  static const std::vector<Field<P>> f = {
      member_field(&P::error_enabled, {"error", "", "", "", "true | false", "check the error bound (at least one of error and settle)"}),
      member_field(&P::error_bound, {"error_bound", "rad", "E", "", kPos, "bound on |x1 − x1d| from error_after on"}),
      member_field(&P::error_after, {"error_after", "s", "t_e", "", "≥ 0", "start of the error bound"}),
      member_field(&P::settle_enabled, {"settle", "", "", "", "true | false", "check settling"}),
      member_field(&P::settle_band, {"settle_band", "rad", "b", "", kPos, "settling band on |x1 − x1d|"}),
      member_field(&P::settle_by, {"settle_by", "s", "t_s", "", "≥ 0", "the error stays in the band from this time on"}),
      // the default is stated as π/2 (the struct's 1.5707963267948966)
      member_field(&P::divergence_bound, {"divergence_bound", "rad", "ε_div", "π/2", kPos + ", > error_bound",
                                          "|x1 − x1d| beyond this anywhere = diverged (the run stops)"}),
      member_field(&P::max_steps, {"max_steps", "1", "", "", "whole number in [100, 2e9]", "step budget per simulation (exhausted = fails)"}),
  };
  return f;
}

// one key per margin (analysis/margins.h), its rule the range its default scan explores
const std::vector<Field<analysis::MarginThresholds>>& margin_threshold_fields() {
  using P = analysis::MarginThresholds;
  static const std::vector<Field<P>> f = [] {
    std::vector<Field<P>> out;
    for (int i = 0; i < analysis::kMarginKinds; ++i) {
      const auto k = static_cast<analysis::MarginKind>(i);
      const analysis::BisectionParams b = analysis::default_scan(k);
      const double lo = std::min(b.start, b.limit), hi = std::max(b.start, b.limit);
      Field<P> t = documented_field<P>({margin_name(i), std::string(analysis::margin_unit(k)), "τ", "none (no row)",
                                        "in [" + format_value(lo) + ", " + format_value(hi) + "] (the scan's range); " +
                                            (analysis::smaller_is_better(k) ? "holds iff margin ≤ τ" : "holds iff margin ≥ τ"),
                                        std::string(analysis::margin_description(k))});
      const auto j = static_cast<std::size_t>(i);
      t.read = [j](YamlMap& m, P& p) {
        double v = 0;
        if (!m.get(margin_name(static_cast<int>(j)), v)) return false;
        p.value[j] = v;
        return true;
      };
      t.show = [j](const P& p) { return p.value[j] ? show_value(*p.value[j]) : std::string(); };
      out.push_back(std::move(t));
    }
    return out;
  }();
  return f;
}

const std::vector<Field<analysis::MotorsParams>>& motors_fields() {
  using P = analysis::MotorsParams;
  static const std::vector<Field<P>> f = {
      // the name is checked by validate() with the others
      nested_field<P>({"mixer", "", "", "required", "quad_x | quad_plus", "rotor layout"}, [](auto& p) -> auto& { return p.mixer; }),
      member_field(&P::arm_length, {"arm_length", "m", "l", "required", kPos, "centre to rotor axis"}),
      member_field(&P::yaw_coefficient, {"yaw_coefficient", "m", "c_τ", "required", "finite, ≥ 0", "yaw reaction torque per unit thrust"}),
      member_field(&P::thrust_min, {"thrust_min", "N", "T_min", "", "≥ 0, ≤ thrust_max", "smallest thrust per rotor"}),
      member_field(&P::thrust_max, {"thrust_max", "N", "T_max", "required", kPos, "largest thrust per rotor"}),
      member_field(&P::mass, {"mass", "kg", "m", "required", kPos + ", hover thrust m g in [4 T_min, 4 T_max]",
                              "mass, for the hover collective thrust"}),
      member_field(&P::gravity, {"gravity", "m/s²", "g", "", kPos, "gravitational acceleration"}),
      // the default (empty text) is written "" so that the table shows it
      nested_field<P>({"source", "", "", "\"\"", "", "where the numbers come from"}, [](auto& p) -> auto& { return p.source; }),
  };
  return f;
}

void add_margins_schema(std::vector<SectionDoc>& s) {
  s.push_back({"margins", "settings of `quadcert margins` (analysis/margins.h, docs/PERFORMANCE.md) and of the margin rows M.* of `quadcert certify`",
               "optional", key_docs(margins_fields()), {}});
  s.push_back({"margins.resolution", "the first-failure refinement per margin: every scan interval up to the first failure whose metric comes within margins.refine_near of the spec is scanned on a grid of this step, so a narrow failing spike between scan points is found (Scenario 2's input delay first fails at 18.75 ms, below the 21.1 ms a coarse scan and bisection find); up to 100 grid points past the first failure are run too, and a pass after it marks the margin non_monotone",
               "optional", key_docs(margin_resolution_fields()), {}});
  s.push_back({"margins.spec", "the performance spec: error bound after a time and/or settling by a time, and no divergence", "optional",
               key_docs(margin_spec_fields()), {}});
  s.push_back({"margins.thresholds", "thresholds of the certificate rows M.<margin> (measured with margins.spec, evidence simulated); a row exists for each margin given here and is required when certify.require (or --require) names it, e.g. M.disturbance or M.*",
               "optional", key_docs(margin_threshold_fields()), {}});
}

SectionDoc motors_schema() {
  return {"motors", "rotor layout for the attainable moment set of `quadcert margins` (configs/airframes/)", "optional",
          key_docs(motors_fields()), {}};
}

namespace {

// A key of margins.thresholds that names no margin: the rule lists the names (the key is then
// allowed, so it is not reported again as unknown).
void report_unknown_thresholds(YamlReader& reader, const YAML::Node& margins, YamlMap& t) {
  const YAML::Node tn = margins.IsMap() ? margins["thresholds"] : YAML::Node();
  if (!tn || !tn.IsMap()) return;
  for (const auto& kv : tn) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
    bool known = false;
    for (int i = 0; i < analysis::kMarginKinds; ++i) known = known || key == margin_name(i);
    if (known || key.empty()) continue;
    std::string names;
    for (int i = 0; i < analysis::kMarginKinds; ++i) names += (names.empty() ? "" : ", ") + margin_name(i);
    reader.add(kv.first, join_field("margins.thresholds", key), describe(kv.second), "is not a margin (margins: " + names + ")");
    t.allow(key);
  }
}

// The proved side (analysis/margin_proof.h) proves with the reach: section's class and start box:
// its settings without it, and it without a reach: section, are refused. Sets
// keys.config.params.proved when it is asked for and the file has a reach: section.
void proved_rules(const Config& cfg, MarginsKeys& keys, Problems& rules) {
  const bool want_proved = keys.proved || keys.config.evidence == proofs::CheckEvidence::kProved;
  if (!want_proved && (keys.proved_rtol_given || keys.proved_max_proofs_given))
    rules.push_back({keys.proved_rtol_given ? "margins.proved_rtol" : "margins.proved_max_proofs", "",
                     "is used only with margins.proved: true or margins.evidence: proved"});
  if (want_proved) {
    const bool has_reach = cfg.reach.IsDefined() && !cfg.reach.IsNull();
    if (!has_reach) {
      rules.push_back({keys.proved ? "margins.proved" : "margins.evidence", keys.proved ? "true" : "proved",
                       "needs a reach: section (the disturbance class and the start box the tube proves, docs/proofs/reach.md)"});
    } else {
      keys.proved_params.reach = read_reach(cfg).study;  // throws with the reach section's own problems
      keys.config.params.proved = keys.proved_params;
    }
  }
  if (keys.config.evidence == proofs::CheckEvidence::kProved)
    for (const analysis::MarginKind k : keys.config.thresholds.kinds())
      if (const std::string why = analysis::proved_margin_unsupported(k); !why.empty())
        rules.push_back({join_field("margins.thresholds", analysis::to_string(k)), "",
                         "cannot have evidence proved (margins.evidence: proved): " + why +
                             "; drop the threshold or use margins.evidence: simulated"});
}

}  // namespace

MarginsConfig read_margins(const Config& cfg) {
  MarginsKeys keys;
  MarginsConfig& out = keys.config;
  analysis::MarginsParams& p = out.params;
  YamlReader reader(cfg.text, cfg.path);
  {
    YamlMap m(reader, cfg.margins, "margins");
    if (m.present()) {
      read_fields(margins_fields(), m, keys);
      YamlMap res = m.map("resolution");
      read_fields(margin_resolution_fields(), res, p);
      res.finish();
      YamlMap s = m.map("spec");
      read_fields(margin_spec_fields(), s, p.spec);
      s.finish();
      YamlMap t = m.map("thresholds");
      report_unknown_thresholds(reader, cfg.margins, t);
      read_fields(margin_threshold_fields(), t, out.thresholds);
      t.finish();
    }
    m.finish();
  }
  {
    YamlMap m(reader, cfg.motors, "motors");
    if (m.present()) {
      analysis::MotorsParams mo;
      read_fields(motors_fields(), m, mo);
      out.motors = mo;
    }
    m.finish();
  }
  // every problem at once: the reader's (types, unknown keys, names) and the rules of both
  // sections (a field the reader already rejected kept its default and is not reported twice)
  Problems ps = reader.problems();
  Problems rules = keys.unknown_margins;  // unknown margin names (located with the rules)
  proved_rules(cfg, keys, rules);
  const Problems mrules = p.validate("margins");
  rules.insert(rules.end(), mrules.begin(), mrules.end());
  const Problems trules = out.thresholds.validate(p, "margins.thresholds");
  rules.insert(rules.end(), trules.begin(), trules.end());
  if (out.motors) {
    const Problems more = out.motors->validate("motors");
    rules.insert(rules.end(), more.begin(), more.end());
  }
  reader.locate(rules);
  append_new_fields(ps, std::move(rules));
  throw_if_any(ps);
  return out;
}

void enable_proved_margins(const Config& cfg, MarginsConfig& mc, const std::string& field) {
  if (mc.params.proved) return;
  if (!(cfg.reach.IsDefined() && !cfg.reach.IsNull()))
    throw InputError(field, "", "needs a reach: section (the disturbance class and the start box the tube proves, docs/proofs/reach.md)");
  analysis::ProvedMarginParams pp;
  pp.reach = read_reach(cfg).study;
  mc.params.proved = pp;
}

}  // namespace quadcert::config
