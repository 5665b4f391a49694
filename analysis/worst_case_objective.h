// The objectives of the worst-case disturbance search (ANALYSIS.md §C), on a time grid t_k.
//
// Each objective reads one 3-vector signal r_k per grid point (templated, so that automatic
// differentiation sees it) and aggregates the r_k into
//   - an exact value E (what is reported), and
//   - a smooth value Σ (what the optimiser sees), with ∂Σ/∂r_k for the adjoint.
// Only grid points with t_k ≥ `after` count. Trapezoid weights w_k on that window.
//
//  kind                    signal r_k            E                               Σ (smooth)
//  peak_error              x1 − x1d (rad)        max_{k,j} |r_kj|                (1/β) log Σ_{k,j,±} exp(±β r_kj)
//  ise                     x1 − x1d (rad)        Σ_k w_k |r_k|²  (rad²·s)        = E (already smooth)
//  peak_observer_error     d − d̂_obs (rad/s²)    max_{k,j} |r_kj|                log-sum-exp as peak_error
//  time_saturated          u (N·m, commanded)    Σ_k w_k Σ_j [|u_j| > ū_j] (s)   Σ_k w_k Σ_j σ((|u_j| − ū_j)/(δ ū_j))
//  min_saturation_margin   u (N·m, commanded)    min_{k,j} (1 − |u_j|/ū_j)       −(1/β) log Σ exp(−β (1 − |u_j|/ū_j))
//
// The log-sum-exp is an upper bound of the max (lower bound of the min) that is tight to within
// log(#points near the peak)/β; β = κ/scale (ObjectiveParams). σ is the logistic function; δ its relative width. The search
// maximises every objective except min_saturation_margin, which it minimises (sense = −1).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "controllers/closed_loop.h"
#include "common/errors.h"
#include "analysis/worst_case_objective_params.h"

namespace quadcert::analysis {

/// The signal r of `kind` from the loop's signals at (t, x) with true disturbance d.
template <class S>
Vec3<S> objective_signal(ObjectiveKind kind, const controllers::Signals<S>& sig, const S* x,
                         const model::ReferenceSample& ref, const Vec3<S>& d) {
  using controllers::slot::kDhat;
  switch (kind) {
    case ObjectiveKind::kPeakError:
    case ObjectiveKind::kIse:
      return Vec3<S>(x[0] - ref.x1d[0], x[1] - ref.x1d[1], x[2] - ref.x1d[2]);
    case ObjectiveKind::kPeakObserverError:
      return Vec3<S>(d[0] - x[kDhat], d[1] - x[kDhat + 1], d[2] - x[kDhat + 2]);
    case ObjectiveKind::kTimeSaturated:
    case ObjectiveKind::kMinSaturationMargin:
      return sig.u;
  }
  return Vec3<S>::Zero();
}

/// Result of aggregating the signals.
struct Aggregate {
  double exact = 0.0;   ///< E
  double smooth = 0.0;  ///< Σ
  /// ∂Σ/∂r_k, one row per grid point (filled when requested).
  std::vector<Vec3d> d_smooth;
  /// Grid index where |E| is attained (peaks and margins; −1 for integrals).
  long argmax = -1;
};

/// Aggregates signals r[k] at times t[k] (equally spaced or not; trapezoid weights).
Aggregate aggregate(const ObjectiveParams& p, const Vec3d& u_max, const std::vector<double>& t,
                    const std::vector<Vec3d>& r, bool with_gradient);

}  // namespace quadcert::analysis
