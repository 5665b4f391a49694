// Reproducible members of the disturbance class that the worst-case search screens, starts from
// and samples at random.
//
// Sample i of stream `stream` under `seed` depends on (seed, stream, i) only — never on which
// process draws it or in what order — so screening and random search are identical for any
// number of worker processes.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "analysis/disturbance_class.h"

namespace quadcert::analysis {

/// Streams of class samples: the screen (start points) and the random-search baseline.
inline constexpr std::uint64_t kStartStream = 1, kRandomStream = 2;

/// SplitMix64 of (seed, stream, i): independent, reproducible seeds for sample i of a stream.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream, std::uint64_t i);

/// Sample i of a stream: even i a bang-bang member (DisturbanceClass::bang_bang), odd i a random
/// walk (DisturbanceClass::random_walk), each from its own generator seeded by mix_seed().
Eigen::VectorXd class_sample(const DisturbanceClass& cls, std::uint64_t seed, std::uint64_t stream, std::uint64_t i);

/// The family name of sample i ("bang_bang" or "random_walk").
const char* class_sample_kind(std::uint64_t i);

/// Structured members of the class: the disturbances a control engineer tries first.
/// Every channel j gets the same shape f(t) scaled to its own D_j, ϑ_j, times a sign s_j; the 8
/// sign patterns s ∈ {±1}³ are all enumerated. Shapes (t measured from t0, T the horizon):
///  - "ramp":      −D until t_s, then up at the rate limit ϑ to +D, held; t_s = T·p/8, p = 0..7;
///  - "triangle":  amplitude A ∈ {D, D/2, D/4}, slopes ±ϑ (period 4A/ϑ), phase ∈ {0, ¼, ½, ¾} period;
///  - "trapezoid": ±D with ramps at ±ϑ (rise time R = 2D/ϑ) and holds H ∈ {R/2, 2R} at each bound,
///                 phase ∈ {0, ¼, ½, ¾} period;
///  - "sine":      A sin(ω t + φ) with A ω = ϑ (the rate bound), ω = k ϑ/D for k ∈ {1, 1.5, 2, 3, 4, 6}
///                 (so A = D/k ≤ D), φ ∈ {0, π/2, π, 3π/2}.
/// Each is sampled at the knots (a chord of a curve with |slope| ≤ ϑ has |slope| ≤ ϑ, so the
/// member lies in the class; repair() removes round-off); step heights, if any, are s_j H̄_j.
/// 416 members in all, in a fixed order.
struct StructuredMember {
  const char* family;   ///< "ramp", "triangle", "trapezoid" or "sine"
  Eigen::VectorXd z;
};
int structured_count();
StructuredMember structured_member(const DisturbanceClass& cls, int m);
/// The family of member m without building it.
const char* structured_family(int m);
/// The sign pattern of member m (bit j set: channel j negated), 0..7.
int structured_pattern(int m);

}  // namespace quadcert::analysis
