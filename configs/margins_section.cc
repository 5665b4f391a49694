#include "configs/margins_section.h"

#include "analysis/margin_proof.h"
#include "configs/reach_section.h"
#include "common/validate.h"

namespace quadcert::config {

MarginsConfig read_margins(const Config& cfg) {
  MarginsConfig out;
  Problems names_bad;  // unknown margin names (located with the rules below)
  bool proved = false, rtol_given = false, max_given = false;
  analysis::ProvedMarginParams proved_params;
  analysis::MarginsParams& p = out.params;
  YamlReader reader(cfg.text, cfg.path);
  {
    YamlMap m(reader, cfg.margins, "margins");
    if (m.present()) {
      m.get_choice("controller", out.controller, {"ndi", "facm", "fdoacm", "ccfntsm"});
      std::vector<std::string> names;
      if (m.get("margins", names))
        for (std::size_t i = 0; i < names.size(); ++i) {
          const std::string field = index_field("margins.margins", static_cast<int>(i));
          try {
            p.margins.push_back(analysis::parse_margin_kind(names[i], field));
          } catch (const InputError& e) {
            for (const auto& pr : e.problems()) names_bad.push_back(pr);
          }
        }
      m.get("scan_points", p.scan_points);
      m.get("rtol", p.rtol);
      m.get("jobs", p.jobs);
      m.get("refine_near", p.refine_near);
      m.get("proved", proved);
      rtol_given = m.get("proved_rtol", proved_params.rtol);
      max_given = m.get("proved_max_proofs", proved_params.max_proofs);
      m.get_choice("evidence", out.evidence, {"simulated", "proved"});
      YamlMap res = m.map("resolution");
      for (int i = 0; i < analysis::kMarginKinds; ++i)
        res.get(std::string(analysis::to_string(static_cast<analysis::MarginKind>(i))), p.resolution[static_cast<std::size_t>(i)]);
      res.finish();
      YamlMap s = m.map("spec");
      s.get("error", p.spec.error_enabled);
      s.get("error_bound", p.spec.error_bound);
      s.get("error_after", p.spec.error_after);
      s.get("settle", p.spec.settle_enabled);
      s.get("settle_band", p.spec.settle_band);
      s.get("settle_by", p.spec.settle_by);
      s.get("divergence_bound", p.spec.divergence_bound);
      s.get("max_steps", p.spec.max_steps);
      s.finish();
      YamlMap t = m.map("thresholds");
      if (const YAML::Node tn = cfg.margins.IsMap() ? cfg.margins["thresholds"] : YAML::Node(); tn && tn.IsMap())
        for (const auto& kv : tn) {  // a key that names no margin: the rule lists the names
          const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
          bool known = false;
          for (int i = 0; i < analysis::kMarginKinds; ++i)
            known = known || key == analysis::to_string(static_cast<analysis::MarginKind>(i));
          if (known || key.empty()) continue;
          std::string names;
          for (int i = 0; i < analysis::kMarginKinds; ++i)
            names += (names.empty() ? "" : ", ") + std::string(analysis::to_string(static_cast<analysis::MarginKind>(i)));
          reader.add(kv.first, join_field("margins.thresholds", key), describe(kv.second), "is not a margin (margins: " + names + ")");
          t.allow(key);
        }
      for (int i = 0; i < analysis::kMarginKinds; ++i) {
        double v = 0;
        if (t.get(std::string(analysis::to_string(static_cast<analysis::MarginKind>(i))), v))
          out.thresholds.value[static_cast<std::size_t>(i)] = v;
      }
      t.finish();
    }
    m.finish();
  }
  {
    YamlMap m(reader, cfg.motors, "motors");
    if (m.present()) {
      analysis::MotorsParams mo;
      m.get("mixer", mo.mixer, true);  // the name is checked by validate() with the others
      m.get("arm_length", mo.arm_length, true);
      m.get("yaw_coefficient", mo.yaw_coefficient, true);
      m.get("thrust_min", mo.thrust_min);
      m.get("thrust_max", mo.thrust_max, true);
      m.get("mass", mo.mass, true);
      m.get("gravity", mo.gravity);
      m.get("source", mo.source);
      out.motors = mo;
    }
    m.finish();
  }
  // every problem at once: the reader's (types, unknown keys, names) and the rules of both
  // sections (a field the reader already rejected kept its default and is not reported twice)
  Problems ps = reader.problems();
  Problems rules = names_bad;
  // The proved side (analysis/margin_proof.h) proves with the reach: section's class and start box.
  const bool want_proved = proved || out.evidence == "proved";
  if (!want_proved && (rtol_given || max_given))
    rules.push_back({rtol_given ? "margins.proved_rtol" : "margins.proved_max_proofs", "",
                     "is used only with margins.proved: true or margins.evidence: proved"});
  if (want_proved) {
    const bool has_reach = cfg.reach.IsDefined() && !cfg.reach.IsNull();
    if (!has_reach) {
      rules.push_back({proved ? "margins.proved" : "margins.evidence", proved ? "true" : "proved",
                       "needs a reach: section (the disturbance class and the start box the tube proves, docs/proofs/reach.md)"});
    } else {
      proved_params.reach = read_reach(cfg).study;  // throws with the reach section's own problems
      p.proved = proved_params;
    }
  }
  if (out.evidence == "proved")
    for (const analysis::MarginKind k : out.thresholds.kinds())
      if (const std::string why = analysis::proved_margin_unsupported(k); !why.empty())
        rules.push_back({join_field("margins.thresholds", analysis::to_string(k)), "",
                         "cannot have evidence proved (margins.evidence: proved): " + why +
                             "; drop the threshold or use margins.evidence: simulated"});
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
