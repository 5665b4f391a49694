// Total disturbance d(t) of (8), rad/s² (an angular acceleration, MODEL.md §2 and §7).
//
// Kinds: zero; constant; the paper's Table 1 (with the sign option for the lost operator of
// d_p and d_r); piecewise-linear knots (the worst-case search's class, ANALYSIS.md §C); sums of
// sines. Bounded steps may be added to any kind. Every kind reports its discontinuities (so the
// integrator steps exactly onto them) and its analytic bounds |d| <= D and |ḋ| <= ϑ (Assumption 1).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "common/errors.h"
#include "model/math.h"

namespace quadcert::model {

enum class DisturbanceKind { kZero, kConstant, kTable1, kKnots, kSines };

/// Parses "zero" | "constant" | "table1" | "knots" | "sines"; throws InputError otherwise.
DisturbanceKind parse_disturbance_kind(std::string_view s, std::string_view field);
std::string_view to_string(DisturbanceKind k);

/// One term a sin(ω t + φ) of a sum of sines, on one channel.
struct SineTerm {
  int channel = 0;         ///< 0, 1, 2 for p, q, r
  double amplitude = 0.0;  ///< a, rad/s²
  double omega = 1.0;      ///< ω, rad/s
  double phase = 0.0;      ///< φ, rad
};

/// A step added at time `time`: d jumps by `height` (rad/s²). Breaks Assumption 1.
struct DisturbanceStep {
  double time = 0.0;  ///< s
  Vec3d height = Vec3d::Zero();
};

struct DisturbanceParams {
  /// Which family d(t) belongs to.
  DisturbanceKind kind = DisturbanceKind::kZero;
  /// Factor applied to the whole d(t) (disturbance margins scale this), 1.
  double scale = 1.0;
  /// kConstant: the constant value, rad/s².
  Vec3d constant = Vec3d::Zero();
  /// kTable1: sign of the operator lost between 6 and the sine in d_p and d_r (MODEL.md §7,
  /// [choice]); −1 (default) reads "6 − 2 sin(0.1πt)", +1 reads "6 + 2 sin(0.1πt)".
  double table1_sign = -1.0;
  /// kKnots: knot times t_0 < … < t_{N−1}, s; d is linear between knots, held beyond the ends.
  std::vector<double> knot_times;
  /// kKnots: knot values, one Vec3d (rad/s²) per knot time.
  std::vector<Vec3d> knot_values;
  /// kSines: constant offset, rad/s².
  Vec3d sine_offset = Vec3d::Zero();
  /// kSines: the terms.
  std::vector<SineTerm> sines;
  /// Steps added to any kind.
  std::vector<DisturbanceStep> steps;

  Problems validate(std::string_view prefix = "disturbance") const;
};

/// A discontinuity of d at `time` with jump d(t+) − d(t−).
struct DisturbanceJump {
  double time;
  Vec3d size;
};

/// Evaluates a DisturbanceParams. Immutable; cheap to copy.
class Disturbance {
 public:
  Disturbance() = default;
  explicit Disturbance(DisturbanceParams params);

  const DisturbanceParams& params() const { return p_; }

  /// d(t). `piece_hint` is any time strictly inside the current integration segment; it selects
  /// the piece of a piecewise definition, so that at a switch time the segment's own side is used.
  Vec3d value(double t, double piece_hint) const;
  Vec3d value(double t) const { return value(t, t); }
  /// ḋ(t) of the piece selected by `piece_hint` (jumps excluded), rad/s³.
  Vec3d rate(double t, double piece_hint) const;
  Vec3d rate(double t) const { return rate(t, t); }

  /// Times in (t0, t1) where d or ḋ is discontinuous, sorted (integrators step onto them).
  std::vector<double> breakpoints(double t0, double t1) const;
  /// Discontinuities of d itself in (t0, t1], with their sizes.
  std::vector<DisturbanceJump> jumps(double t0, double t1) const;
  /// Analytic sup_{t∈[t0,t1]} |d_j(t)| (exact for every kind but sums of several sines, where the
  /// triangle-inequality bound is used), rad/s².
  Vec3d magnitude_bound(double t0, double t1) const;
  /// Analytic sup |ḋ_j| over [t0, t1] between jumps (ϑ of Assumption 1; exact for single sines,
  /// knots and Table 1; the triangle-inequality bound for sums of sines), rad/s³.
  Vec3d rate_bound(double t0, double t1) const;

 private:
  DisturbanceParams p_;
};

}  // namespace quadcert::model
