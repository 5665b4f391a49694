// Reproducible members of the disturbance class that the worst-case search screens, starts from
// and samples at random (split from worst_case.cc, issue 10).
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

}  // namespace quadcert::analysis
