// A desired attitude replayed from samples (a flight log's attitude setpoint): x1d(t) as a uniform
// cubic B-spline whose control points are the samples (B-spline approximation, not interpolation).
//
//   x1d(t) = \sum_k c_k B_3((t - t_k)/h),   t_k = t_0 + k h,   k = 0 .. N-1,
//
// with B_3 the centred cardinal cubic B-spline (support [-2, 2]) and the end control points repeated
// three times beyond each end. Why this form (docs/log.md):
//  - C² in t, with ẋ1d and ẍ1d analytic — the NDI law (14)–(16) needs both (MODEL.md §7);
//  - no overshoot: x1d(t) is a convex combination of four consecutive c_k, so
//    min_k c_k <= x1d(t) <= max_k c_k (the bound peak_abs() returns is exact for the control polygon);
//  - it smooths a logged step over ±2h (a setpoint step becomes a C² ramp of duration 4h) without lag.
// Evaluation uses Eigen's Spline module (unsupported/Eigen/Splines).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/errors.h"
#include "model/math.h"

namespace quadcert::model {

struct SampledReferenceParams {
  /// Time of the first control point, s (the replay's t = 0 is the log's `from`).
  double t0 = 0.0;
  /// Spacing h of the control points, s.
  double h = 0.02;
  /// Control points c_k = [φd, θd, ψd] (rad), one per grid time t0 + k h; at least 2.
  std::vector<Vec3d> points;
  /// Where the samples came from (file and topic), for the outputs.
  std::string source;

  Problems validate(std::string_view prefix = "reference") const;
};

/// The spline built from SampledReferenceParams (immutable; share it between copies of a loop).
class SampledReference {
 public:
  /// Throws InputError (every problem of params.validate()).
  explicit SampledReference(SampledReferenceParams params);
  ~SampledReference();
  SampledReference(const SampledReference&) = delete;
  SampledReference& operator=(const SampledReference&) = delete;

  const SampledReferenceParams& params() const { return p_; }
  /// x1d, ẋ1d, ẍ1d at t. The end control points are repeated beyond the ends, so x1d is constant
  /// (c_0, resp. c_{N−1}) with zero derivatives for t <= t0 − h and t >= t_end + h: C² everywhere.
  void evaluate(double t, Vec3d& x, Vec3d& xd, Vec3d& xdd) const;
  /// max_k |c_k,j| (1 + 16ε): an upper bound of sup_t |x1d_j(t)| (the convex-hull property, widened
  /// by the rounding of the evaluation).
  double peak_abs(int j) const;
  /// The end of the samples, s.
  double t_end() const;

 private:
  struct Impl;
  SampledReferenceParams p_;
  std::unique_ptr<Impl> impl_;
};

/// 1 + 16ε: the widening of the convex-hull bound for the evaluation's rounding.
extern const double kHullRounding;

}  // namespace quadcert::model
