#include "configs/fields.h"

namespace quadcert::config {

// Shortest round-trip digits with a plain exponent ("1e-6", not to_chars' "1e-06").
std::string show_value(double v) {
  std::string s = format_value(v);
  const std::size_t e = s.find('e');
  if (e == std::string::npos) return s;
  std::size_t d = e + 1;
  std::string sign;
  if (d < s.size() && (s[d] == '-' || s[d] == '+')) {
    if (s[d] == '-') sign = "-";
    ++d;
  }
  while (d + 1 < s.size() && s[d] == '0') ++d;
  return s.substr(0, e + 1) + sign + s.substr(d);
}
std::string show_value(int v) { return std::to_string(v); }
std::string show_value(long v) { return std::to_string(v); }
std::string show_value(bool v) { return v ? "true" : "false"; }
std::string show_value(const std::vector<double>& v) {
  std::string s;
  for (const double x : v) s += (s.empty() ? "" : ", ") + show_value(x);
  return "[" + s + "]";
}
std::string show_value(const std::string& v) { return v; }
std::string show_value(const Vec3d& v) {
  return "[" + format_value(v[0]) + ", " + format_value(v[1]) + ", " + format_value(v[2]) + "]";
}

namespace {

const std::string kPos = "finite, > 0";
const std::string kFin = "finite";
const std::string kV3 = " (a list of 3 numbers [p, q, r], or one number for all three)";
const std::string kBool = "true | false";

}  // namespace

// Units follow from the equations of MODEL.md: in (14) r1 is a rate (rad/s) and sig^α(e1) has
// the unit rad^α, so C2 is rad^(1−α)/s; in (16) the bracket is an acceleration (rad/s²) and
// sig^α(e2) has the unit (rad/s)^α, so C4 is rad^(1−α)·s^(α−2); (12) and (13) likewise for K2
// and K4; b1 λ2 is a rate like λ̇1 (λ2 is in rad/s), so b1 is dimensionless.
const std::vector<Field<model::PlantParams>>& plant_fields() {
  using P = model::PlantParams;
  static const std::vector<Field<P>> f = {
      member_field(&P::J, {"J", "kg·m²", "J = diag(Jx, Jy, Jz), G = J⁻¹ (2)", "required",
                           kPos + ", triangle inequality" + kV3, "principal moments of inertia"}),
      member_field(&P::u_max, {"u_max", "N·m", "u_j,max (9)", "required", kPos + kV3, "torque limits of the saturation"}),
      member_field(&P::cos_theta_min, {"cos_theta_min", "1", "", "", "in [1e-15, 0.5]",
                                       "stop the run when |cos θ| falls below this (A(x1) singular)"}),
  };
  return f;
}

const std::vector<Field<controllers::FacmGains>>& controller_fields() {
  using P = controllers::FacmGains;
  // built once: the fields with their own readers, then the table
  static const std::vector<Field<P>> f = [] {
    Field<P> aux = documented_field<P>(
        {"aux_sign", "", "", "", "error | self", "|λ|^α ∘ sign(e) as printed in (12)–(13), or sig^α(λ)"});
    aux.read = [](YamlMap& m, P& p) {
      std::string s(controllers::to_string(p.aux_sign));
      if (!m.get_choice("aux_sign", s, {"error", "self"})) return false;
      p.aux_sign = controllers::parse_aux_sign(s, "aux_sign");
      return true;
    };
    aux.show = [](const P& p) { return std::string(controllers::to_string(p.aux_sign)); };
    return std::vector<Field<P>>{
        member_field(&P::C1, {"C1", "1/s", "C1 (14)", "required", kPos + kV3, "gain on e1 in the virtual control r1"}),
        member_field(&P::C2, {"C2", "rad^(1−α)/s", "C2 (14)", "required", kPos + kV3, "gain on sig^α(e1) in r1"}),
        member_field(&P::C3, {"C3", "1/s", "C3 (16)", "required", kPos + kV3, "gain on e2 in the control law u"}),
        member_field(&P::C4, {"C4", "rad^(1−α)·s^(α−2)", "C4 (16)", "required", kPos + kV3, "gain on sig^α(e2) in u"}),
        member_field(&P::K1, {"K1", "1/s", "K1 (12)", "required", kPos + kV3, "auxiliary system λ1: gain on λ1"}),
        member_field(&P::K2, {"K2", "rad^(1−α)/s", "K2 (12)", "required", kPos + kV3, "auxiliary system λ1: gain on |λ1|^α"}),
        member_field(&P::K3, {"K3", "1/s", "K3 (13)", "required", kPos + kV3, "auxiliary system λ2: gain on λ2"}),
        member_field(&P::K4, {"K4", "rad^(1−α)·s^(α−2)", "K4 (13)", "required", kPos + kV3,
                              "auxiliary system λ2: gain on |λ2|^α"}),
        member_field(&P::b1, {"b1", "1", "b1 (12)", "required", kPos + kV3, "saturation coupling λ2 → λ̇1"}),
        member_field(&P::m, {"m", "1", "α = m/n", "required", "odd whole numbers, 0 < m < n", "numerator of the exponent α"}),
        member_field(&P::n, {"n", "1", "α = m/n", "required", "odd whole number", "denominator of the exponent α"}),
        aux,
        member_field(&P::guard_eps, {"guard_eps", "rad", "ε", "", kPos, "guard of d/de |e|^α at max(|e|, ε)"}),
        documented_field<P>({"command_filter", "", "", "disabled", "{enabled, omega, zeta}",
                             "2nd-order filter for x2d (see controller.command_filter)"}),
    };
  }();
  return f;
}

const std::vector<Field<controllers::CommandFilterParams>>& command_filter_fields() {
  using P = controllers::CommandFilterParams;
  static const std::vector<Field<P>> f = {
      member_field(&P::enabled, {"enabled", "", "", "", kBool, "use the filter"}),
      member_field(&P::omega, {"omega", "rad/s", "ω", "", kPos, "natural frequency"}),
      member_field(&P::zeta, {"zeta", "1", "ζ", "", kPos, "damping ratio"}),
  };
  return f;
}

// (30)–(31): z1 is a rate error (rad/s), A1 |z1|^{1/2} an acceleration, so A1 is
// (rad/s)^(1/2)/s; A2 tanh(k z1) is the rate of d̂ (rad/s³); k z1 is dimensionless (k in s/rad).
const std::vector<Field<controllers::FdoParams>>& observer_fields() {
  using P = controllers::FdoParams;
  static const std::vector<Field<P>> f = {
      member_field(&P::A1, {"A1", "(rad/s)^(1/2)/s", "A1 (30)", "required", kPos + kV3, "observer gain on |z1|^{1/2}"}),
      member_field(&P::A2, {"A2", "rad/s³", "A2 (31)", "required", kPos + kV3, "observer gain of the d̂ law"}),
      member_field(&P::k, {"k", "s/rad", "k (30)–(31)", "required", kPos + kV3, "slope of tanh(k z1)"}),
      member_field(&P::sqrt_in_dhat, {"sqrt_in_dhat", "", "(31), (46)", "", kBool, "(31), or the d̂ law with |z1|^{1/2} as the printed (46)"}),
  };
  return f;
}

// MODEL.md §6: s = e + β1 sig^γ1(e) + β2 sig^γ2(ė) is an angle (rad); ẍ1* = … − k1 s − k2 sig^ρ(s)
// an angular acceleration (rad/s²).
const std::vector<Field<controllers::CcfntsmParams>>& ccfntsm_fields() {
  using P = controllers::CcfntsmParams;
  static const std::vector<Field<P>> f = {
      member_field(&P::beta1, {"beta1", "rad^(1−γ1)", "β1", "", kPos + kV3, "sliding surface: weight of sig^γ1(e)"}),
      member_field(&P::beta2, {"beta2", "rad^(1−γ2)·s^γ2", "β2", "", kPos + kV3, "sliding surface: weight of sig^γ2(ė)"}),
      member_field(&P::gamma1, {"gamma1", "1", "γ1", "", "γ1 > γ2", "exponent"}),
      member_field(&P::gamma2, {"gamma2", "1", "γ2", "", "1 < γ2 < 2", "exponent"}),
      member_field(&P::k1, {"k1", "1/s²", "k1", "", kPos + kV3, "linear reaching gain"}),
      member_field(&P::k2, {"k2", "rad^(1−ρ)/s²", "k2", "", kPos + kV3, "power reaching gain"}),
      member_field(&P::rho, {"rho", "1", "ρ", "", "0 < ρ < 1", "reaching-law exponent"}),
      member_field(&P::l1, {"l1", "1", "l1", "", kPos, "super-twisting constant (standard 1.5)"}),
      member_field(&P::l2, {"l2", "1", "l2", "", kPos, "super-twisting constant (standard 1.1)"}),
      member_field(&P::L, {"L", "rad/s³", "L", "", kPos + kV3, "bound on |ḋ| used by the observer"}),
  };
  return f;
}

const std::vector<Field<controllers::InitialState>>& initial_fields() {
  using P = controllers::InitialState;
  // built once: the fields with their own readers, then the table
  static const std::vector<Field<P>> f = [] {
    Field<P> xhat2 = documented_field<P>({"xhat2", "rad/s", "x̂2(0)", "x2", kFin + kV3, "observer state"});
    xhat2.read = [](YamlMap& m, P& p) {
      Vec3d v;
      if (!m.get("xhat2", v)) return false;
      p.xhat2 = v;
      return true;
    };
    xhat2.show = [](const P& p) { return show_value(p.xhat2 ? *p.xhat2 : p.x2); };
    return std::vector<Field<P>>{
        member_field(&P::x1, {"x1", "rad", "x1(0) = Θ(0) = [φ, θ, ψ]", "required", kFin + ", |θ| < π/2" + kV3, "initial attitude"}),
        member_field(&P::x2, {"x2", "rad/s", "x2(0) = Ω(0)", "required", kFin + kV3, "initial body rates"}),
        member_field(&P::lambda1, {"lambda1", "rad", "λ1(0)", "", kFin + kV3, "auxiliary state 1"}),
        member_field(&P::lambda2, {"lambda2", "rad/s", "λ2(0)", "", kFin + kV3, "auxiliary state 2"}),
        xhat2,
        member_field(&P::dhat, {"dhat", "rad/s²", "d̂(0)", "", kFin + kV3, "observer estimate"}),
    };
  }();
  return f;
}

const std::vector<Field<controllers::SimulationParams>>& simulation_fields() {
  using P = controllers::SimulationParams;
  static const std::vector<Field<P>> f = {
      member_field(&P::t0, {"t0", "s", "", "", "in [0, 1e6]", "start time"}),
      member_field(&P::horizon, {"horizon", "s", "", "", "in [1e-6, 1e5]", "length of every run"}),
      member_field(&P::output_dt, {"output_dt", "s", "", "", "in [0, 1e3], horizon/output_dt ≤ the row cap",
                                   "output grid of trajectory.csv"}),
      documented_field<P>({"integrator", "", "", "dopri5", "see simulation.integrator", "the integrator of every run"}),
      documented_field<P>({"sampled", "", "", "disabled", "{enabled, rate_hz}", "sampled-data control with zero-order hold"}),
  };
  return f;
}

const std::vector<Field<model::IntegratorParams>>& integrator_fields() {
  using P = model::IntegratorParams;
  // built once: the fields with their own readers, then the table
  static const std::vector<Field<P>> f = [] {
    Field<P> kind = documented_field<P>({"kind", "", "", "", "dopri5 | rk4", "the method"});
    kind.read = [](YamlMap& m, P& p) {
      std::string k(model::to_string(p.kind));
      if (!m.get_choice("kind", k, {"dopri5", "rk4"})) return false;
      p.kind = model::parse_integrator_kind(k, "kind");
      return true;
    };
    kind.show = [](const P& p) { return std::string(model::to_string(p.kind)); };
    Field<P> norm = documented_field<P>({"error_norm", "", "", "", "rms | max", "norm of the scaled error estimate"}, "dopri5");
    norm.read = [](YamlMap& m, P& p) {
      std::string s = p.rms_norm ? "rms" : "max";
      if (!m.get_choice("error_norm", s, {"rms", "max"})) return false;
      p.rms_norm = s == "rms";
      return true;
    };
    norm.show = [](const P& p) { return std::string(p.rms_norm ? "rms" : "max"); };
    // the loader's order (problems are reported in it); the schema groups the keys by kind
    return std::vector<Field<P>>{
        kind,
        member_field(&P::rtol, {"rtol", "1", "", "", "in [1e-14, 0.1]", "relative tolerance"}, "dopri5"),
        member_field(&P::atol, {"atol", "state units", "", "", "in [1e-16, 0.1]", "absolute tolerance"}, "dopri5"),
        member_field(&P::dt, {"dt", "s", "", "", "in [1e-9, 1]", "rk4: the fixed step; dopri5: the first trial step"}),
        member_field(&P::max_step, {"max_step", "s", "", "", "in [0, 1e3]", "largest step (0: no limit)"}, "dopri5"),
        member_field(&P::max_steps, {"max_steps", "1", "", "", "whole number in [1, 2e9], ≥ horizon/step",
                                     "guard against stiffness/chattering"}),
        norm,
    };
  }();
  return f;
}

const std::vector<Field<controllers::SampledParams>>& sampled_fields() {
  using P = controllers::SampledParams;
  static const std::vector<Field<P>> f = {
      member_field(&P::enabled, {"enabled", "", "", "", kBool, "hold the control between samples"}),
      member_field(&P::rate_hz, {"rate_hz", "Hz", "f_c", "", kPos + ", horizon·rate ≤ 1e7", "sampling rate"}),
  };
  return f;
}

const std::vector<Field<analysis::MetricsParams>>& metrics_fields() {
  using P = analysis::MetricsParams;
  static const std::vector<Field<P>> f = {
      member_field(&P::settle_band, {"settle_band", "rad", "", "", kPos, "a channel has settled once |x1 − x1d| stays below this"}),
      member_field(&P::observer_after, {"observer_after", "s", "", "", "≥ 0", "observer errors are measured from this time on"}),
      member_field(&P::steady_after, {"steady_after", "s", "", "", "≥ 0",
                                      "the steady window: steady_peak_error = max |x1 − x1d| from this time on"}),
  };
  return f;
}

}  // namespace quadcert::config
