// The closed loops of MODEL.md §2–§6: plant (7)–(9) with one of ndi, facm, fdoacm, ccfntsm.
//
// State layout (kDim = 24; unused slots stay 0):
//   [0,3) x1  [3,6) x2  [6,9) λ1  [9,12) λ2  [12,15) x̂2  [15,18) d̂ (observer)
//   [18,21) x2d,f  [21,24) ẋ2d,f  (the optional command filter)
// ClosedLoopParams holds the constants; the state is explicit (Drake's System/Context split),
// so Monte-Carlo runs and optimisers share nothing hidden.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "controllers/ccfntsm.h"
#include "controllers/fdo.h"
#include "controllers/gains.h"
#include "controllers/ndi.h"
#include "model/disturbance.h"
#include "model/plant.h"
#include "model/reference.h"
#include "model/saturation.h"

namespace quadcert::controllers {

enum class ControllerKind { kNdi, kFacm, kFdoacm, kCcfntsm };
ControllerKind parse_controller_kind(std::string_view s, std::string_view field);
std::string_view to_string(ControllerKind k);

/// What the control law uses as d̂ in (16) (MODEL.md §4 table).
enum class DisturbanceEstimate {
  kKnown,     ///< the true d(t) (Scenario 1, "disturbance known")
  kZero,      ///< 0 (Scenario 2's FACM, "no observer")
  kObserver,  ///< the observer's estimate: FDO (30)–(31), or super-twisting for ccfntsm
};
DisturbanceEstimate parse_disturbance_estimate(std::string_view s, std::string_view field);
std::string_view to_string(DisturbanceEstimate e);

/// Initial state. Defaults: Section 4 (x1(0) = [0, 0, 0.3]ᵀ rad, everything else 0).
struct InitialState {
  Vec3d x1{0.0, 0.0, 0.3};     ///< rad
  Vec3d x2{0.0, 0.0, 0.0};     ///< rad/s
  Vec3d lambda1{0.0, 0.0, 0.0};  ///< λ1(0), rad
  Vec3d lambda2{0.0, 0.0, 0.0};  ///< λ2(0), rad/s
  std::optional<Vec3d> xhat2;  ///< x̂2(0), rad/s (default: x2(0))
  Vec3d dhat{0.0, 0.0, 0.0};   ///< d̂(0), rad/s²
  Problems validate(std::string_view prefix = "initial") const;
};

/// Sampled-data mode (ANALYSIS.md §A): controller and observer run at rate_hz with zero-order
/// hold on the torque; the plant stays continuous.
struct SampledParams {
  bool enabled = false;     ///< off: the controller is continuous, as in the paper
  double rate_hz = 1000.0;  ///< f_c, Hz
  Problems validate(std::string_view prefix = "simulation.sampled") const;
};

/// Perturbations of the plant against the controller's model, for the robustness margins of
/// ANALYSIS.md §E. Default: none (the plant is the controller's model; bit-identical
/// results). The controller (law, λ, observer) always uses plant.J and its own u1; only the plant
/// part (7)–(8) sees the perturbation:
///   \dot x_2 = B_{J_p}(x_2) + J_p^{-1}\,(k \circ u_1(t-τ)) + d,   J_p = (1+δ)\circ J.
/// The delay is realised by the simulation (controllers/simulation.cc, "input delay"): u_1 = 0
/// before t0 (no torque was applied before the run), so u1(t − τ) jumps at t0 + τ.
struct PlantPerturbation {
  Vec3d effectiveness{1.0, 1.0, 1.0};   ///< k: the plant applies k∘u1 (actuator effectiveness), 1
  Vec3d inertia_factor{1.0, 1.0, 1.0};  ///< 1 + δ: the plant's inertia J_p = (1+δ)∘J, 1
  double input_delay = 0.0;             ///< τ: the plant applies u1(t − τ), s (0: none)
  /// The plant's inertia (1+δ)∘J, kg·m².
  Vec3d plant_J(const Vec3d& J) const { return J.cwiseProduct(inertia_factor); }
  Problems validate(std::string_view prefix = "perturbation") const;
};

/// Every constant of one closed loop.
struct ClosedLoopParams {
  model::PlantParams plant;
  model::ReferenceParams reference;
  model::DisturbanceParams disturbance;
  ControllerKind controller = ControllerKind::kFdoacm;
  DisturbanceEstimate dhat = DisturbanceEstimate::kObserver;
  FacmGains gains;
  CommandFilterParams command_filter;
  FdoParams fdo;
  CcfntsmParams ccfntsm;
  InitialState initial;
  SampledParams sampled;
  PlantPerturbation perturbation;  ///< default: none

  /// True when the law has the auxiliary system λ (facm, fdoacm).
  bool has_aux() const { return controller == ControllerKind::kFacm || controller == ControllerKind::kFdoacm; }
  Problems validate() const;
};

inline constexpr int kStateDim = 24;
using State = std::array<double, kStateDim>;
namespace slot {
inline constexpr int kX1 = 0, kX2 = 3, kLambda1 = 6, kLambda2 = 9, kXhat2 = 12, kDhat = 15, kX2df = 18,
                     kX2dfDot = 21;
}
/// "phi", "p", "lambda1_phi", … for error messages and CSV extras.
std::string_view state_name(int i);

/// The instantaneous signals of the loop (what a run records).
template <class S>
struct Signals {
  Vec3<S> x1_dot;     ///< A(x1) x2 of (7), rad/s
  Vec3<S> e1, e2;     ///< (10)–(11) (ccfntsm: e = x1 − x1d, ė)
  Vec3<S> x2d;        ///< virtual control used in (16), rad/s
  Vec3<S> u, u1;      ///< commanded and applied torque, N·m
  Vec3<S> dhat_used;  ///< the d̂ of (16), rad/s²
};

/// The initial state vector for `p` (computes the command-filter start from x2d(0)).
State initial_state(const ClosedLoopParams& p, double t0);

/// Evaluates the control law at (t, x) with true disturbance d: fills `sig` and the time
/// derivatives of the controller's own states (λ, observer, filter) into `ctrl_dot` (slots 6..23;
/// the plant slots are left untouched). Templated on the scalar for automatic differentiation.
template <class S>
void control_law(const ClosedLoopParams& p, const model::ReferenceSample& ref, const S* x, const Vec3<S>& d,
                 Signals<S>& sig, S* ctrl_dot) {
  using V = Vec3<S>;
  auto get = [&](int at) { return V(x[at], x[at + 1], x[at + 2]); };
  auto put = [&](int at, const V& v) {
    ctrl_dot[at] = v[0];
    ctrl_dot[at + 1] = v[1];
    ctrl_dot[at + 2] = v[2];
  };
  for (int i = slot::kLambda1; i < kStateDim; ++i) ctrl_dot[i] = S(0);
  const V x1 = get(slot::kX1), x2 = get(slot::kX2);
  const V xhat2 = get(slot::kXhat2), dhat_obs = get(slot::kDhat);
  switch (p.dhat) {
    case DisturbanceEstimate::kKnown: sig.dhat_used = d; break;
    case DisturbanceEstimate::kZero: sig.dhat_used = V::Zero(); break;
    case DisturbanceEstimate::kObserver: sig.dhat_used = dhat_obs; break;
  }
  if (p.controller == ControllerKind::kCcfntsm) {
    CcfntsmTerms<S> t;
    ccfntsm_law(p.ccfntsm, p.plant.J, x1, x2, ref, sig.dhat_used, t);
    sig.x1_dot = t.x1_dot;
    sig.e1 = t.e;
    sig.e2 = t.e_dot;
    sig.x2d = V::Zero();
    sig.u = t.u;
  } else {
    const bool aux = p.has_aux();
    const V lambda1 = aux ? get(slot::kLambda1) : V::Zero();
    const V lambda2 = aux ? get(slot::kLambda2) : V::Zero();
    NdiTerms<S> t;
    virtual_control(p.gains, x1, x2, lambda1, lambda2, aux, ref, t);
    V x2d = t.x2d, x2d_dot = t.x2d_dot;
    if (p.command_filter.enabled) {
      const V xf = get(slot::kX2df), xf_dot = get(slot::kX2dfDot);
      const double w = p.command_filter.omega, z = p.command_filter.zeta;
      put(slot::kX2df, xf_dot);
      put(slot::kX2dfDot, (w * w) * (t.x2d - xf) - (2.0 * z * w) * xf_dot);
      x2d = xf;
      x2d_dot = xf_dot;
    }
    torque_law(p.gains, p.plant.J, x2, lambda2, x2d, x2d_dot, sig.dhat_used, t);
    sig.x1_dot = t.x1_dot;
    sig.e1 = t.e1;
    sig.e2 = t.e2;
    sig.x2d = x2d;
    sig.u = t.u;
    if (aux) {
      put(slot::kLambda1, t.lambda1_dot);
      const V u1 = model::saturate(t.u, p.plant.u_max);
      V G_du;
      for (int j = 0; j < 3; ++j) G_du[j] = (u1[j] - t.u[j]) / p.plant.J[j];
      put(slot::kLambda2, lambda2_dot(p.gains, lambda2, t.e2, G_du));
    }
  }
  sig.u1 = model::saturate(sig.u, p.plant.u_max);
  if (p.dhat == DisturbanceEstimate::kObserver) {
    V model_accel = model::B(p.plant.J, x2);
    for (int j = 0; j < 3; ++j) model_accel[j] += sig.u1[j] / p.plant.J[j];
    V xd, dd;
    if (p.controller == ControllerKind::kCcfntsm)
      super_twisting_rhs(p.ccfntsm, x2, xhat2, dhat_obs, model_accel, xd, dd);
    else
      fdo_rhs(p.fdo, x2, xhat2, dhat_obs, model_accel, xd, dd);
    put(slot::kXhat2, xd);
    put(slot::kDhat, dd);
  }
}

/// The plant slots of ẋ, (7)–(8) with the perturbation of `p`: x1_dot = A(x1)x2 and
/// \dot x_2 = B_{J_p}(x_2) + J_p^{-1}(k∘u1_applied) + d (u1_applied: the torque the plant receives).
template <class S>
void plant_part(const ClosedLoopParams& p, const S* x, const Vec3<S>& x1_dot, const Vec3<S>& u1_applied,
                const Vec3<S>& d, S* xdot) {
  const Vec3<S> x2(x[3], x[4], x[5]);
  const Vec3d Jp = p.perturbation.plant_J(p.plant.J);
  const Vec3<S> b = model::B(Jp, x2);
  for (int j = 0; j < 3; ++j) {
    xdot[slot::kX1 + j] = x1_dot[j];
    xdot[slot::kX2 + j] = b[j] + (p.perturbation.effectiveness[j] * u1_applied[j]) / Jp[j] + d[j];
  }
}

/// The full continuous-time vector field ẋ = f(t, x, d) of the closed loop (no sampling, no input
/// delay: the simulation handles those).
template <class S>
void closed_loop_rhs(const ClosedLoopParams& p, const model::ReferenceSample& ref, const S* x, const Vec3<S>& d,
                     S* xdot, Signals<S>* sig_out = nullptr) {
  Signals<S> sig;
  control_law(p, ref, x, d, sig, xdot);
  // plant (7)–(8); A(x1)x2 was computed by the law already
  plant_part(p, x, sig.x1_dot, sig.u1, d, xdot);
  if (sig_out) *sig_out = sig;
}

}  // namespace quadcert::controllers
