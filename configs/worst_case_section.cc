#include "configs/worst_case_section.h"

#include "common/validate.h"

namespace quadcert::config {

WorstCaseConfig read_worst_case(const Config& cfg) {
  WorstCaseConfig out;
  analysis::WorstCaseParams& p = out.params;
  p.class_from_file = true;  // the class follows the file: keys not given are derived from its disturbance
  p.horizon = cfg.simulation.horizon;
  p.t0 = cfg.simulation.t0;
  YamlReader reader(cfg.text, cfg.path);
  {
    YamlMap m(reader, cfg.worst_case, "worst_case");
    if (m.present()) {
      m.get_choice("controller", out.controller, {"ndi", "facm", "fdoacm", "ccfntsm"});
      std::string obj(analysis::to_string(p.objective.kind));
      if (m.get_choice("objective", obj, analysis::objective_names()))
        p.objective.kind = analysis::parse_objective_kind(obj, "worst_case.objective");
      {
        std::string pm(analysis::to_string(p.objective.peak_method));
        if (m.get_choice("peak_method", pm, {"target", "softmax"}))
          p.objective.peak_method = analysis::parse_peak_method(pm, "worst_case.peak_method");
      }
      {
        std::string me = p.method == analysis::WorstCaseParams::Method::kSlp ? "slp" : "nlp";
        if (m.get_choice("method", me, {"slp", "nlp"}))
          p.method = me == "slp" ? analysis::WorstCaseParams::Method::kSlp : analysis::WorstCaseParams::Method::kNlp;
      }
      m.get("after", p.objective.after);
      m.get("sharpness", p.objective.sharpness);
      m.get("beta", p.objective.beta);
      m.get("saturation_width", p.objective.saturation_width);
      m.get("horizon", p.horizon);
      m.get("dt", p.dt);
      m.get("starts", p.starts);
      m.get("screen", p.screen);
      m.get("jobs", p.jobs);
      long seed = static_cast<long>(p.seed);
      if (m.get("seed", seed)) {
        if (seed < 0) reader.add({"worst_case.seed", std::to_string(seed), "must be >= 0"});
        p.seed = static_cast<std::uint64_t>(seed);
      }
      m.get("max_iter", p.max_iter);
      m.get("tol", p.tol);
      m.get("random_samples", p.random_samples);
      m.get("confirm_rtol", p.confirm_rtol);
      m.get("confirm_atol", p.confirm_atol);
      m.get("threshold", p.threshold);
      m.get("structured", p.structured);
      m.get("global_evals", p.global_evals);
      {
        // every key given replaces the value derived from the file's disturbance
        YamlMap c = m.map("class");
        analysis::ClassSources& g = p.class_given;
        if (c.get("knots", p.disturbance_class.knots)) g.knots = "worst_case.class.knots";
        if (c.get("D", p.disturbance_class.bound)) g.D = "worst_case.class.D";
        if (c.get("rate", p.disturbance_class.rate)) g.rate = "worst_case.class.rate";
        if (c.get("steps", p.disturbance_class.steps)) g.steps = "worst_case.class.steps";
        if (c.get("step_height", p.disturbance_class.step_height)) g.step_height = "worst_case.class.step_height";
        if (c.get("step_times", p.disturbance_class.step_times)) g.step_times = "worst_case.class.step_times";
        c.finish();
      }
      {
        YamlMap in = m.map("inertia");  // the joint worst case over the plant's inertia
        in.get("rel", p.inertia_rel);
        in.finish();
        YamlMap ia = m.map("initial_attitude");  // the initial attitude joins the search
        ia.get("box", p.attitude_box);
        ia.finish();
      }
      {
        YamlMap r = m.map("resim");
        r.get("rtol", p.resim.rtol);
        r.get("atol", p.resim.atol);
        r.get("max_step", p.resim.max_step);
        r.get("dt", p.resim.dt);
        r.finish();
      }
      if (YAML::Node ip = m.raw("ipopt"); ip.IsDefined() && !ip.IsNull()) {
        if (!ip.IsMap()) {
          reader.add(ip, "worst_case.ipopt", "", "must be a mapping of Ipopt option names to values");
        } else {
          for (const auto& kv : ip) {
            if (!kv.first.IsScalar())
              reader.add(kv.first, "worst_case.ipopt", "", "option names must be scalars (an Ipopt option's name)");
            else if (!kv.second.IsScalar())
              reader.add(kv.second, "worst_case.ipopt." + kv.first.Scalar(), "", "must be a scalar");
            else
              p.ipopt_options.emplace_back(kv.first.Scalar(), kv.second.Scalar());
          }
        }
      }
    }
    m.finish();
  }
  Problems ps = reader.problems();
  if (ps.empty()) {
    ps = p.validate("worst_case");
    reader.locate(ps);
  }
  throw_if_any(ps);
  return out;
}

}  // namespace quadcert::config
