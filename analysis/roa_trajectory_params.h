// The settings of one region-of-attraction run (analysis/roa_trajectory.h): horizon, dwell,
// tolerances, steps. Data only, so that the config layer (`roa:`) can carry them.
#pragma once

#include <string_view>

#include "common/errors.h"

namespace quadcert::analysis::roa {

struct TrajectoryParams {
  /// Length of a run, s (a run that has not decided by then is undecided).
  double horizon = 20.0;
  /// Time the state must stay in the target set before the run counts as converged, s.
  double dwell = 0.0;
  /// Relative tolerance of the step-size control, 1.
  double rtol = 1e-6;
  /// Absolute tolerance of the step-size control, state units.
  double atol = 1e-8;
  /// First trial step, s.
  double initial_step = 1e-3;
  /// Largest step, s (bounds how long a stay in or out of the target set can go unseen).
  double max_step = 0.05;
  /// A step below this is a step-control failure (the run is undecided), s.
  double min_step = 1e-12;
  /// Largest number of accepted steps per run.
  long max_steps = 1'000'000;
  Problems validate(std::string_view prefix = "roa.trajectory") const;
};

}  // namespace quadcert::analysis::roa
