// Desired attitude x1d(t) with analytic first and second derivatives (MODEL.md §7).
//
// Per channel one of: sinusoid  a sin(ω t + φ) + c  (the paper's φd = 0.32 sin(1.3t + 0.5π) + 0.3,
// θd = 0.32 sin(1.3t) + 0.5, ψd = 0), constant, or a smoothed step from v0 to v1 starting at t0
// over a ramp of duration T, shaped by the quintic 10s³ − 15s⁴ + 6s⁵ (C² at both ends).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>

#include "common/errors.h"
#include "model/math.h"
#include "model/sampled_reference.h"

namespace quadcert::model {

enum class ReferenceKind { kSinusoid, kConstant, kSmoothStep };
ReferenceKind parse_reference_kind(std::string_view s, std::string_view field);
std::string_view to_string(ReferenceKind k);

/// One channel of the reference.
struct ReferenceChannel {
  ReferenceKind kind = ReferenceKind::kConstant;
  double amplitude = 0.0;  ///< sinusoid: a, rad
  double omega = 0.0;      ///< sinusoid: ω, rad/s
  double phase = 0.0;      ///< sinusoid: φ, rad
  double offset = 0.0;     ///< sinusoid: c; constant: the value, rad
  double from = 0.0;       ///< smooth step: v0, rad
  double to = 0.0;         ///< smooth step: v1, rad
  double start = 0.0;      ///< smooth step: t0, s
  double duration = 1.0;   ///< smooth step: ramp duration T, s
};

struct ReferenceParams {
  /// Channels φd, θd, ψd. Defaults: the paper's reference of Section 4.
  std::array<ReferenceChannel, 3> channel = paper();
  /// Factor on the sinusoid amplitudes and step heights (maneuver margins scale this), 1.
  /// On a sampled reference it scales the deviation from the first sample: c_0 + scale·(x − c_0).
  double scale = 1.0;
  /// A reference replayed from samples (`reference: {kind: log}`, model/sampled_reference.h);
  /// when set, it replaces `channel` on all three axes.
  std::shared_ptr<const SampledReference> sampled;

  /// The paper's desired attitude (Section 4, both scenarios).
  static std::array<ReferenceChannel, 3> paper();
  Problems validate(std::string_view prefix = "reference") const;
};

/// x1d and its derivatives at one time.
struct ReferenceSample {
  Vec3d x1d;    ///< rad
  Vec3d x1d_d;  ///< ẋ1d, rad/s
  Vec3d x1d_dd; ///< ẍ1d, rad/s²
};

/// An upper bound of sup_t |x1d_j(t)| over all t, rad: |c| + |scale·a| (sinusoid; attained when
/// the sine's sign can match c's), |value| (constant), max(|v0|, |v0 + scale(v1 − v0)|) (smooth step),
/// max_k |c_0 + scale(c_k − c_0)| over the control points (sampled; the convex-hull property).
double peak_abs(const ReferenceParams& p, int j);

/// Evaluates x1d(t), ẋ1d(t), ẍ1d(t) analytically.
ReferenceSample evaluate(const ReferenceParams& p, double t);

}  // namespace quadcert::model
