// The settings of the worst-case search's disturbance class (analysis/disturbance_class.h): knots,
// bounds, steps, inertia and attitude boxes (`worst_case.class`). Data only, so that the config
// layer can carry them.
#pragma once

#include <string_view>
#include <vector>

#include "common/errors.h"
#include "model/math.h"

namespace quadcert::analysis {

struct DisturbanceClassParams {
  /// N: knots per channel (≥ 2), spread evenly over [t0, t0 + T].
  int knots = 50;
  /// D_j: bound on |d_j(t)|, rad/s².
  Vec3d bound{10.0, 10.0, 10.0};
  /// ϑ_j: bound on |ḋ_j(t)| (Assumption 1), rad/s³. Default 2π.
  Vec3d rate{6.283185307179586, 6.283185307179586, 6.283185307179586};
  /// S: number of optional steps (0: the class of Assumption 1 only).
  int steps = 0;
  /// H̄_j: bound on the height of each step, rad/s².
  Vec3d step_height{0.0, 0.0, 0.0};
  /// Step times τ_s, s (empty: S times spread evenly in (t0, t0 + T)). Snapped onto the grid.
  std::vector<double> step_times;
  /// ρ: the plant's inertia is free in J_j(1 ± ρ) per axis (0: the nominal plant only), 1.
  /// Set from worst_case.inertia.rel (WorstCaseParams::inertia_rel).
  double inertia_rel = 0.0;
  /// a: the initial attitude is free in x1(t0) ± a per axis (0: the file's x1(t0) only), rad.
  /// Set from worst_case.initial_attitude.box (WorstCaseParams::attitude_box).
  double attitude_box = 0.0;

  Problems validate(std::string_view prefix = "worst_case.class") const;
};

}  // namespace quadcert::analysis
