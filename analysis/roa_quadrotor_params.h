// The settings of the quadrotor loop as a region-of-attraction system (analysis/roa_quadrotor.h)
// and the names of its six sample coordinates. Data only, so that the config layer (`roa:`) can
// carry them and check slice names.
#pragma once

#include <array>
#include <string_view>

#include "common/errors.h"

namespace quadcert::analysis::roa {

struct QuadrotorRoaParams {
  /// Tracking-error band of "converged", rad (metrics.settle_band).
  double settle_band = 0.01;
  /// Max-norm of the 24-entry state beyond which a run has diverged (rad, rad/s, …).
  double divergence_bound = 1e3;
  /// Start time t0, s (simulation.t0).
  double t0 = 0.0;
  /// Longest run that will be asked for, s (the disturbance's breakpoints are listed up to t0 + this).
  double horizon = 20.0;
  Problems validate(std::string_view prefix = "roa") const;
};

/// Names of the six sample coordinates, in order: "e_phi", "e_theta", "e_psi", "p", "q", "r".
const std::array<std::string_view, 6>& quadrotor_sample_names();
/// Index of a sample coordinate by name (−1 if unknown).
int quadrotor_sample_index(std::string_view name);

}  // namespace quadcert::analysis::roa
