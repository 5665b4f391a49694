// The settings of the certified inner estimate of the region of attraction
// (analysis/roa_quadrotor_certified.h): the ray search and its confirmation (`roa.certified`). Data
// only, so that the config layer can carry them.
#pragma once

#include <cstdint>
#include <string_view>

#include "common/errors.h"

namespace quadcert::analysis::roa {

struct QuadCertifiedParams {
  /// θ̄ of the attitude domain on which ‖A(x1)‖₂ <= a (certify.theta_max's default), rad.
  double theta_max = 1.0;
  /// Ray search: directions on S^5, time points on [t0, t0 + horizon], radial grid steps.
  /// (each direction is used 8 times: with every subset of its e1 entries zeroed).
  int directions = 64;
  int times = 16;
  int radial_steps = 12;
  /// Local random-search iterations around the worst ray.
  int refine = 150;
  /// Time-grid points for max_t |θ_d(t)|.
  int theta_times = 2001;
  /// Confirmation runs uniform in {V <= c}.
  int confirm_samples = 48;
  std::uint64_t seed = 1;
  /// FOR TESTS ONLY: the level used is level_factor · c (a planted unsound level must be caught
  /// by the confirmation). 1 otherwise; roa.json states it when it is not 1.
  double level_factor = 1.0;
  Problems validate(std::string_view prefix = "roa.certified") const;
};

}  // namespace quadcert::analysis::roa
