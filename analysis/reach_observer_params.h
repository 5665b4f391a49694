// The data of the reachable tube's disturbance class and of the observer's cell iteration
// (analysis/reach_observer.h): the `reach.class` and `reach.observer_cells` settings. Data only, so
// that the config layer can carry them.
#pragma once

#include <string_view>
#include <utility>
#include <vector>

#include "common/errors.h"
#include "model/math.h"

namespace quadcert::analysis {

/// The disturbance class the tube covers: |d_j| <= D_j at every time, |ḋ_j| <= L_j between the
/// declared step times, and at each declared time τ_s a jump of at most the step height:
/// |d_j(τ_s⁺) − d_j(τ_s⁻)| <= H_j (Table 1's kind; without declared times, Assumption 1's class).
struct ReachDisturbanceClass {
  ReachDisturbanceClass() = default;
  ReachDisturbanceClass(const Vec3d& D_, const Vec3d& L_, std::vector<double> times = {}, const Vec3d& height = Vec3d::Zero())
      : D(D_), L(L_), step_times(std::move(times)), step_height(height) {}
  Vec3d D = Vec3d::Zero();  ///< magnitude bound, rad/s²
  Vec3d L = Vec3d::Zero();  ///< rate bound between the step times, rad/s³
  std::vector<double> step_times;  ///< declared jump times τ_s, s (strictly increasing; empty: no jump)
  Vec3d step_height = Vec3d::Zero();  ///< H_j: bound on each jump's height, rad/s²
  Problems validate(std::string_view prefix = "reach.class") const;
  /// The declared times in the open interval (t0, t1), in order.
  std::vector<double> steps_in(double t0, double t1) const;
};

/// Settings of the cell iteration (observer_cell_bound).
struct ObserverCellParams {
  int cells = 32;             ///< cells per axis of each grid, 1
  double tau = 4e-3;          ///< period of the time-τ map, s (about a seventh of the observer's 36-ms turn)
  int substeps = 8;           ///< box-method grid steps per period, 1
  int max_periods = 400;      ///< periods iterated at most, 1
  int max_grids = 40;         ///< grids at most, 1
  double shrink = 0.8;        ///< regrid when an invariant set's hull spans at most this fraction of the grid on an axis, 1
  double time_limit = 120.0;  ///< wall-time budget per channel, s
  Problems validate(std::string_view prefix = "reach.observer_cells") const;
};

}  // namespace quadcert::analysis
