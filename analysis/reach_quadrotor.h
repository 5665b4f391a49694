// The quadrotor closed loop of MODEL.md §2–§4 as a system of the tube engine
// (analysis/reach_engine.h), in the error coordinates where the inversion cancels exactly
// (docs/proofs/reach.md §4).
//
// Tube state (n = 15), per channel j ∈ {p, q, r}:
//   [0,3) e1 = x1 − x1d − λ1                                 (10), rad
//   [3,6) λ1                                                  (12), rad
//   [6,9) ẽ2 = x2 − x̃2d − λ2,  x̃2d = A⁻¹(x1)(ẋ1d − C1 e1 − C2 σ_ε(e1)),  rad/s
//   [9,12) λ2                                                 (13), rad/s
//   [12,15) d, the disturbance as a state: ḋ = w ∈ [−L, L], |d| ≤ D (the invariant box), rad/s²
// σ_ε is the antiderivative of the guarded derivative the law uses for ẋ2d (MODEL.md §4:
// σ_ε' = α max(|e|, ε)^{α−1}, σ_ε(0) = 0), so x̃2d is differentiated EXACTLY by the law's ẋ2d and
// the guard slab |e1| < ε needs no exclusion; the law's own e2 = ẽ2 + A⁻¹C2 (sig^α(e1) − σ_ε(e1))
// differs from ẽ2 by at most (1 − α)ε^α·|A⁻¹C2|.
// The error dynamics (reach.md §4; Δu = sat(u) − u cancels from ẽ2 when the auxiliary system is on):
//   ė1 = −C1 e1 − C2 σ_ε(e1) − λ̇1 + A(x1)(λ2 + ẽ2)
//   dẽ2/dt = −C3 e2 − C4 sig^α(e2) + (d − d̂) − λ̇2 + G Δu − \dot{A⁻¹}(x1) C2 (sig^α(e1) − σ_ε(e1))
// with λ ≡ 0 for ndi; u (16) is evaluated in full for Δu and for the torque bound.
//
// Supported today: ndi, facm and fdoacm with d̂ known, zero or the FDO (its error tube computed
// apart, analysis/reach_observer.h), continuous control, the plant equal to the controller's model.
// ccfntsm, sampled-data control, plant perturbations and sampled references are refused with the
// reason (reach.md §5 says what they need).
#pragma once

#include <array>
#include <memory>
#include <span>

#include "analysis/reach_engine.h"
#include "analysis/reach_observer.h"
#include "controllers/closed_loop.h"

namespace quadcert::analysis {

inline constexpr int kReachLoopDim = 15;
namespace reach_slot {
inline constexpr int kE1 = 0, kLambda1 = 3, kE2 = 6, kLambda2 = 9, kD = 12;
}

/// Enclosures of the loop's signals over a box of the tube (for the derived bands).
struct ReachLoopSignals {
  std::array<Interval, 3> attitude_error;  ///< x1 − x1d = e1 + λ1, rad
  std::array<Interval, 3> x1;              ///< Euler angles, rad
  std::array<Interval, 3> x2;              ///< body rates, rad/s
  std::array<Interval, 3> u;               ///< commanded torque (16), N·m
  std::array<Interval, 3> e2;              ///< the law's e2 (11), rad/s
};

class QuadrotorReachLoop {
 public:
  /// Throws InputError naming the field when `p` is outside what the tube supports (see above)
  /// or `cls` is invalid. fdoacm with its observer needs a bound on the observer's error
  /// (`observer`): d − d̂ is then enclosed by it at every time.
  QuadrotorReachLoop(const controllers::ClosedLoopParams& p, const ReachDisturbanceClass& cls,
                     std::shared_ptr<const ObserverErrorBound> observer = nullptr);

  /// The engine's system (the field refers to *this: keep the object alive).
  ReachSystem system() const;
  /// The rhs in interval arithmetic (reach_engine.h's IntervalField); w = ḋ.
  void rhs(const Interval& t, std::span<const Interval> x, std::span<const Interval> w, std::span<Interval> dx) const;
  /// The tube state of the closed-loop state x (controllers/closed_loop.h layout) at time t with
  /// disturbance d (doubles: for tests and for mapping simulated runs into the tube's coordinates).
  std::array<double, kReachLoopDim> to_error(double t, const controllers::State& x, const Vec3d& d) const;
  /// An enclosure of the tube states of every closed-loop state with x1 ∈ x1_box, x2 ∈ x2_box,
  /// λ ∈ the boxes and d ∈ d_box at time t (the initial box of the tube).
  IBox error_box(double t, const std::array<Interval, 3>& x1_box, const std::array<Interval, 3>& x2_box,
                 const std::array<Interval, 3>& lambda1_box, const std::array<Interval, 3>& lambda2_box,
                 const std::array<Interval, 3>& d_box) const;
  /// The loop's signals over the tube box x during the time span t.
  ReachLoopSignals signals(const Interval& t, std::span<const Interval> x) const;

  const controllers::ClosedLoopParams& params() const { return p_; }
  const ReachDisturbanceClass& disturbance_class() const { return cls_; }

 private:
  controllers::ClosedLoopParams p_;
  ReachDisturbanceClass cls_;
  std::shared_ptr<const ObserverErrorBound> observer_;
};

/// x1d, ẋ1d, ẍ1d enclosed over the time span t (sinusoid, constant and smooth-step channels).
struct ReferenceEnclosure {
  std::array<Interval, 3> x1d, x1d_d, x1d_dd;
};
/// Throws InputError for a sampled reference (not supported by the tube yet).
ReferenceEnclosure reference_enclosure(const model::ReferenceParams& p, const Interval& t);

}  // namespace quadcert::analysis
