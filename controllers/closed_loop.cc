#include "controllers/closed_loop.h"

#include "common/validate.h"

namespace quadcert::controllers {

ControllerKind parse_controller_kind(std::string_view s, std::string_view field) {
  if (s == "ndi") return ControllerKind::kNdi;
  if (s == "facm") return ControllerKind::kFacm;
  if (s == "fdoacm") return ControllerKind::kFdoacm;
  if (s == "ccfntsm") return ControllerKind::kCcfntsm;
  throw InputError(std::string(field), std::string(s), "must be one of ndi, facm, fdoacm, ccfntsm");
}

std::string_view to_string(ControllerKind k) {
  switch (k) {
    case ControllerKind::kNdi: return "ndi";
    case ControllerKind::kFacm: return "facm";
    case ControllerKind::kFdoacm: return "fdoacm";
    case ControllerKind::kCcfntsm: return "ccfntsm";
  }
  return "?";
}

DisturbanceEstimate parse_disturbance_estimate(std::string_view s, std::string_view field) {
  if (s == "known") return DisturbanceEstimate::kKnown;
  if (s == "zero") return DisturbanceEstimate::kZero;
  if (s == "observer") return DisturbanceEstimate::kObserver;
  throw InputError(std::string(field), std::string(s), "must be one of known, zero, observer");
}

std::string_view to_string(DisturbanceEstimate e) {
  switch (e) {
    case DisturbanceEstimate::kKnown: return "known";
    case DisturbanceEstimate::kZero: return "zero";
    case DisturbanceEstimate::kObserver: return "observer";
  }
  return "?";
}

Problems InitialState::validate(std::string_view prefix) const {
  Problems out;
  check_finite(out, join_field(prefix, "x1"), x1);
  check_finite(out, join_field(prefix, "x2"), x2);
  check_finite(out, join_field(prefix, "lambda1"), lambda1);
  check_finite(out, join_field(prefix, "lambda2"), lambda2);
  if (xhat2) check_finite(out, join_field(prefix, "xhat2"), *xhat2);
  check_finite(out, join_field(prefix, "dhat"), dhat);
  if (std::isfinite(x1[1]) && std::cos(x1[1]) < 1e-3)
    out.push_back({index_field(join_field(prefix, "x1"), 1), format_value(x1[1]),
                   "theta(0) must lie in (-pi/2, pi/2) with cos(theta) >= 1e-3 (Euler singularity)"});
  return out;
}

Problems SampledParams::validate(std::string_view prefix) const {
  Problems out;
  check_range(out, join_field(prefix, "rate_hz"), rate_hz, 1.0, 1e6);
  return out;
}

Problems PlantPerturbation::validate(std::string_view prefix) const {
  Problems out;
  for (int j = 0; j < 3; ++j) {
    check_range(out, index_field(join_field(prefix, "effectiveness"), j), effectiveness[j], 0.0, 1e3);
    check_range(out, index_field(join_field(prefix, "inertia_factor"), j), inertia_factor[j], 1e-3, 1e3);
  }
  check_range(out, join_field(prefix, "input_delay"), input_delay, 0.0, 10.0);
  return out;
}

Problems ClosedLoopParams::validate() const {
  Problems out;
  auto add = [&](Problems more) { out.insert(out.end(), more.begin(), more.end()); };
  add(plant.validate("plant"));
  add(reference.validate("reference"));
  add(disturbance.validate("disturbance"));
  add(gains.validate("controller"));
  add(command_filter.validate("controller.command_filter"));
  add(fdo.validate("observer"));
  add(ccfntsm.validate("ccfntsm"));
  add(initial.validate("initial"));
  add(sampled.validate("simulation.sampled"));
  add(perturbation.validate("perturbation"));
  if (sampled.enabled && perturbation.input_delay > 0)
    out.push_back({"perturbation.input_delay", format_value(perturbation.input_delay),
                   "an input delay with sampled-data control is not supported (use one or the other)"});
  if (controller == ControllerKind::kFdoacm && dhat != DisturbanceEstimate::kObserver)
    out.push_back({"dhat", std::string(to_string(dhat)), "fdoacm uses its observer: dhat must be observer"});
  if (controller == ControllerKind::kCcfntsm && command_filter.enabled)
    out.push_back({"controller.command_filter.enabled", "true", "the command filter applies to the NDI family only"});
  return out;
}

std::string_view state_name(int i) {
  static constexpr const char* names[kStateDim] = {
      "phi", "theta", "psi", "p", "q", "r",
      "lambda1_phi", "lambda1_theta", "lambda1_psi", "lambda2_p", "lambda2_q", "lambda2_r",
      "xhat2_p", "xhat2_q", "xhat2_r", "dhat_p", "dhat_q", "dhat_r",
      "x2d_f_p", "x2d_f_q", "x2d_f_r", "x2d_f_dot_p", "x2d_f_dot_q", "x2d_f_dot_r"};
  return (i >= 0 && i < kStateDim) ? names[i] : "?";
}

State initial_state(const ClosedLoopParams& p, double t0) {
  State x{};
  auto put = [&](int at, const Vec3d& v) {
    for (int j = 0; j < 3; ++j) x[static_cast<std::size_t>(at + j)] = v[j];
  };
  put(slot::kX1, p.initial.x1);
  put(slot::kX2, p.initial.x2);
  if (p.has_aux()) {
    put(slot::kLambda1, p.initial.lambda1);
    put(slot::kLambda2, p.initial.lambda2);
  }
  if (p.dhat == DisturbanceEstimate::kObserver) {
    put(slot::kXhat2, p.initial.xhat2.value_or(p.initial.x2));
    put(slot::kDhat, p.initial.dhat);
  }
  if (p.command_filter.enabled && p.controller != ControllerKind::kCcfntsm) {
    // start the filter at the analytic x2d(t0), at rest
    NdiTerms<double> t;
    const auto ref = model::evaluate(p.reference, t0);
    virtual_control(p.gains, p.initial.x1, p.initial.x2, p.has_aux() ? p.initial.lambda1 : Vec3d::Zero(),
                    p.has_aux() ? p.initial.lambda2 : Vec3d::Zero(), p.has_aux(), ref, t);
    put(slot::kX2df, t.x2d);
  }
  return x;
}

}  // namespace quadcert::controllers
