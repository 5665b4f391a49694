// The settings of the sampled region-of-attraction estimate (analysis/roa_sampling.h): design size,
// seed, workers, and how each run is integrated. Data only, so that the config layer (`roa:`) can
// carry them.
#pragma once

#include <cstdint>
#include <string_view>

#include "analysis/roa_trajectory_params.h"
#include "common/errors.h"

namespace quadcert::analysis::roa {

struct SampledParams {
  /// Number of design points N.
  int samples = 4096;
  /// Seed of the digital shift.
  std::uint64_t seed = 1;
  /// Forked worker processes (common/process_for.h; the result does not depend on it).
  int jobs = 1;
  /// How each run is integrated and classified.
  TrajectoryParams trajectory;
  Problems validate(std::string_view prefix = "roa") const;
};

}  // namespace quadcert::analysis::roa
