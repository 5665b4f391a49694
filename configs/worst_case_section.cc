#include "configs/worst_case_section.h"

#include "common/validate.h"

namespace quadcert::config {
namespace {

using P = analysis::WorstCaseParams;

const std::string kPos = "finite, > 0";
const std::string kV3 = " (a list of 3 numbers [p, q, r], or one number for all three)";

// A key of worst_case.class: read into disturbance_class.*member; given, it is recorded in
// class_given.*given (it then replaces the value derived from the file's disturbance).
template <class T>
Field<P> class_field(T analysis::DisturbanceClassParams::*member, std::string analysis::ClassSources::*given, KeyDoc doc) {
  Field<P> f = documented_field<P>(std::move(doc));
  const std::string key = f.doc.key;
  f.read = [key, member, given](YamlMap& m, P& p) {
    if (!m.get(key, p.disturbance_class.*member)) return false;
    p.class_given.*given = "worst_case.class." + key;
    return true;
  };
  f.show = [member](const P& p) { return show_value(p.disturbance_class.*member); };
  return f;
}

Field<P> objective_field() {
  Field<P> f = documented_field<P>({"objective", "", "", "",
                                    "peak_error | ise | peak_observer_error | time_saturated | min_saturation_margin",
                                    "what is maximised (min_saturation_margin: minimised)"});
  f.read = [](YamlMap& m, P& p) {
    std::string obj(analysis::to_string(p.objective.kind));
    if (!m.get_choice("objective", obj, analysis::objective_names())) return false;
    p.objective.kind = analysis::parse_objective_kind(obj, "worst_case.objective");
    return true;
  };
  f.show = [](const P& p) { return std::string(analysis::to_string(p.objective.kind)); };
  return f;
}

Field<P> method_field() {
  Field<P> f = documented_field<P>(
      {"method", "", "", "", "slp | nlp", "slp: sequential LPs (Frank–Wolfe steps); nlp: Ipopt on the whole NLP"});
  f.read = [](YamlMap& m, P& p) {
    std::string me = p.method == P::Method::kSlp ? "slp" : "nlp";
    if (!m.get_choice("method", me, {"slp", "nlp"})) return false;
    p.method = me == "slp" ? P::Method::kSlp : P::Method::kNlp;
    return true;
  };
  f.show = [](const P& p) { return std::string(p.method == P::Method::kSlp ? "slp" : "nlp"); };
  return f;
}

Field<P> peak_method_field() {
  Field<P> f = documented_field<P>(
      {"peak_method", "", "", "", "target | softmax", "peaks: the error at the start's peak time, or log-sum-exp"});
  f.read = [](YamlMap& m, P& p) {
    std::string pm(analysis::to_string(p.objective.peak_method));
    if (!m.get_choice("peak_method", pm, {"target", "softmax"})) return false;
    p.objective.peak_method = analysis::parse_peak_method(pm, "worst_case.peak_method");
    return true;
  };
  f.show = [](const P& p) { return std::string(analysis::to_string(p.objective.peak_method)); };
  return f;
}

// worst_case.ipopt: a mapping of Ipopt option names to scalar values (validated by
// WorstCaseParams::validate against Ipopt's registry).
void read_ipopt(YamlReader& reader, YamlMap& m, P& p) {
  const YAML::Node ip = m.raw("ipopt");
  if (!ip.IsDefined() || ip.IsNull()) return;
  if (!ip.IsMap()) {
    reader.add(ip, "worst_case.ipopt", "", "must be a mapping of Ipopt option names to values");
    return;
  }
  for (const auto& kv : ip) {
    if (!kv.first.IsScalar())
      reader.add(kv.first, "worst_case.ipopt", "", "option names must be scalars (an Ipopt option's name)");
    else if (!kv.second.IsScalar())
      reader.add(kv.second, "worst_case.ipopt." + kv.first.Scalar(), "", "must be a scalar");
    else
      p.ipopt_options.emplace_back(kv.first.Scalar(), kv.second.Scalar());
  }
}

}  // namespace

const std::vector<Field<P>>& worst_case_fields() {
  static const std::vector<Field<P>> f = {
      documented_field<P>({"controller", "", "", "the first run of the file", "ndi | facm | fdoacm | ccfntsm",
                           "the run stressed (flag --controller)"}),
      objective_field(),
      method_field(),
      peak_method_field(),
      nested_field<P>({"after", "s", "", "", "before the end of the horizon", "only t ≥ after counts"}, [](auto& p) -> auto& { return p.objective.after; }),
      nested_field<P>({"sharpness", "1", "κ", "", kPos, "the soft maximum uses β = κ / (objective at the start)"}, [](auto& p) -> auto& { return p.objective.sharpness; }),
      nested_field<P>({"beta", "1", "β", "0 (from sharpness)", "≥ 0", "fixed β of the soft maximum"}, [](auto& p) -> auto& { return p.objective.beta; }),
      nested_field<P>({"saturation_width", "1 (ratio to u_max)", "δ", "", kPos, "logistic width of time_saturated"}, [](auto& p) -> auto& { return p.objective.saturation_width; }),
      member_field(&P::horizon, {"horizon", "s", "T", "simulation.horizon", "in [1e-3, 1e4]", "horizon of the search"}),
      member_field(&P::dt, {"dt", "s", "", "", "in [1e-6, 1], horizon/dt < 1e7", "largest RK4 step inside the optimiser"}),
      member_field(&P::starts, {"starts", "1", "", "", "whole number in [1, 10000]", "Ipopt starts (the best screened samples)"}),
      member_field(&P::screen, {"screen", "1", "", "", "whole number in [0, 1e6]", "class samples simulated to choose the starts"}),
      member_field(&P::structured, {"structured", "", "", "", "true | false",
                                    "also screen ramps, triangle/trapezoid waves, sinusoids at the rate bound"}),
      member_field(&P::global_evals, {"global_evals", "1", "", "", "whole number in [0, 100000]",
                                      "simulations of the global stage (0: none)"}),
      member_field(&P::jobs, {"jobs", "1", "", "", "whole number in [1, 1024]", "worker processes (the result does not depend on it)"}),
      seed_field<P>({"seed", "1", "", "", "whole number ≥ 0", "seed of every random choice"},
                    [](auto& p) -> auto& { return p.seed; }),
      member_field(&P::max_iter, {"max_iter", "1", "", "", "whole number in [0, 100000]", "SLP (slp) or Ipopt (nlp) iterations per start"}),
      member_field(&P::tol, {"tol", "1", "", "", "in [1e-14, 1]", "Ipopt tol (objective scaled to largest partial 1)"}),
      member_field(&P::random_samples, {"random_samples", "1", "", "", "whole number ≥ -1",
                                        "random-search baseline: 0 = as many simulations as Ipopt used"}),
      member_field(&P::confirm_rtol, {"confirm_rtol", "1", "", "", "in [0, 1]",
                                      "|E_dopri5 − E_rk4| ≤ confirm_rtol·|E_rk4| + confirm_atol, else inconclusive"}),
      member_field(&P::confirm_atol, {"confirm_atol", "objective unit", "", "", "in [0, 1e6]", "see confirm_rtol"}),
      member_field(&P::threshold, {"threshold", "objective unit", "", "absent (no gate)", "finite",
                                   "CI gate: exit 1 when the worst case exceeds it (flag --fail-above)"}),
      documented_field<P>({"class", "", "", "see worst_case.class", "see worst_case.class", "the disturbance class searched"}),
      documented_field<P>({"resim", "", "", "see worst_case.resim", "see worst_case.resim", "the confirmation run (dopri5)"}),
      documented_field<P>({"inertia", "", "", "absent (nominal plant)", "see worst_case.inertia", "joint worst case over the plant's inertia"}),
      documented_field<P>({"initial_attitude", "", "", "absent (the file's x1(t0))", "see worst_case.initial_attitude",
                           "joint worst case over the initial attitude"}),
      documented_field<P>({"ipopt", "", "", "none", "a mapping of Ipopt option names to scalars", "extra Ipopt options"}),
  };
  return f;
}

const std::vector<Field<P>>& worst_case_class_fields() {
  using C = analysis::DisturbanceClassParams;
  using G = analysis::ClassSources;
  static const std::vector<Field<P>> f = {
      class_field(&C::knots, &G::knots, {"knots", "1", "N", "", "whole number in [2, 100000]", "knots per channel, evenly over the horizon"}),
      class_field(&C::bound, &G::D, {"D", "rad/s²", "D_j", "derived: sup |d_j| of `disturbance`", kPos + kV3,
                                     "bound on |d_j(t)| (a derived 0 is refused: give it)"}),
      class_field(&C::rate, &G::rate, {"rate", "rad/s³", "ϑ_j (Assumption 1)", "derived: sup |ḋ_j| of `disturbance`", kPos + kV3,
                                       "bound on |ḋ_j(t)| (a derived 0, e.g. a constant disturbance, is refused: give it)"}),
      class_field(&C::steps, &G::steps, {"steps", "1", "S", "derived: the jumps of `disturbance`", "whole number in [0, 1000]",
                                         "optional steps (they break Assumption 1; reported as such); the three step keys are derived together or not at all"}),
      class_field(&C::step_height, &G::step_height, {"step_height", "rad/s²", "H̄_j", "derived: largest jump per axis (else [0, 0, 0])",
                                                     "≥ 0" + kV3, "bound on each step's height"}),
      class_field(&C::step_times, &G::step_times, {"step_times", "s", "τ_s", "derived: the jump times (else S times spread evenly)",
                                                   "S times inside the horizon", "step times (snapped onto the grid)"}),
  };
  return f;
}

const std::vector<Field<P>>& worst_case_inertia_fields() {
  static const std::vector<Field<P>> f = {
      member_field(&P::inertia_rel, {"rel", "1", "ρ", "0 (nominal plant)", "in [0, 0.9]",
                                     "relative half-width of the box per axis (0.1: ±10 %)"}),
  };
  return f;
}

const std::vector<Field<P>>& worst_case_initial_attitude_fields() {
  static const std::vector<Field<P>> f = {
      member_field(&P::attitude_box, {"box", "rad", "", "0 (the file's x1(t0))", "in [0, 1]", "half-width of the box per axis"}),
  };
  return f;
}

const std::vector<Field<P>>& worst_case_resim_fields() {
  static const std::vector<Field<P>> f = {
      nested_field<P>({"rtol", "1", "", "", "in [1e-14, 0.1]", "relative tolerance"}, [](auto& p) -> auto& { return p.resim.rtol; }),
      nested_field<P>({"atol", "state units", "", "", "in [1e-16, 0.1]", "absolute tolerance"}, [](auto& p) -> auto& { return p.resim.atol; }),
      nested_field<P>({"max_step", "s", "", "", "in [0, 1e3]", "largest step"}, [](auto& p) -> auto& { return p.resim.max_step; }),
      nested_field<P>({"dt", "s", "", "", "in [1e-9, 1]", "first trial step"}, [](auto& p) -> auto& { return p.resim.dt; }),
  };
  return f;
}

WorstCaseConfig read_worst_case(const Config& cfg) {
  WorstCaseConfig out;
  P& p = out.params;
  p.class_from_file = true;  // the class follows the file: keys not given are derived from its disturbance
  p.horizon = cfg.simulation.horizon;
  p.t0 = cfg.simulation.t0;
  YamlReader reader(cfg.text, cfg.path);
  {
    YamlMap m(reader, cfg.worst_case, "worst_case");
    if (m.present()) {
      m.get_choice("controller", out.controller, {"ndi", "facm", "fdoacm", "ccfntsm"});  // not a WorstCaseParams key
      read_fields(worst_case_fields(), m, p);
      {
        // every key given replaces the value derived from the file's disturbance
        YamlMap c = m.map("class");
        read_fields(worst_case_class_fields(), c, p);
        c.finish();
      }
      {
        YamlMap in = m.map("inertia");  // the joint worst case over the plant's inertia
        read_fields(worst_case_inertia_fields(), in, p);
        in.finish();
        YamlMap ia = m.map("initial_attitude");  // the initial attitude joins the search
        read_fields(worst_case_initial_attitude_fields(), ia, p);
        ia.finish();
      }
      {
        YamlMap r = m.map("resim");
        read_fields(worst_case_resim_fields(), r, p);
        r.finish();
      }
      read_ipopt(reader, m, p);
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

void add_worst_case_schema(std::vector<SectionDoc>& s) {
  s.push_back({"worst_case", "settings of `quadcert worst-case` (analysis/worst_case.h, docs/worst_case.md)",
               "optional (numerical settings)", key_docs(worst_case_fields()), {}});
  s.push_back({"worst_case.class", "the class of Assumption 1 per channel: |d_j| ≤ D_j, |ḋ_j| ≤ ϑ_j, piecewise linear on N knots; "
               "a key left out is derived from the file's own disturbance over the horizon (analysis/class_from_file.h)",
               "optional", key_docs(worst_case_class_fields()), {}});
  s.push_back({"worst_case.inertia", "the plant's inertia as decision variables beside the disturbance: J_p,j ∈ J_j(1 ± rel); the controller and observer keep J",
               "optional", key_docs(worst_case_inertia_fields()), {}});
  s.push_back({"worst_case.initial_attitude", "the initial attitude as decision variables: x1_j(t0) ∈ initial.x1_j ± box (not with the command filter)",
               "optional", key_docs(worst_case_initial_attitude_fields()), {}});
  s.push_back({"worst_case.resim", "the dopri5 re-simulation confirming the worst case", "optional",
               key_docs(worst_case_resim_fields()), {}});
}

}  // namespace quadcert::config
