// The settings of the reachable-tube study (analysis/reach_study.h): the `reach:` section of a
// parameter file (configs/reach_section.h reads it). Data only, so that the config layer can carry
// them. controllers/simulation.h is included for SimulationParams (the loop's own run), the same
// settings type the parameter file's `simulation:` section fills.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "analysis/reach_observer_params.h"
#include "common/errors.h"
#include "controllers/simulation.h"
#include "model/math.h"

namespace quadcert::analysis {

struct ReachStudyParams {
  /// |d_j| <= D_j, |ḋ_j| <= L_j between the declared steps, jumps <= H_j at them (rad/s², rad/s³).
  ReachDisturbanceClass disturbance;
  Vec3d start_attitude = Vec3d::Zero();     ///< half-widths of the start box around initial.x1, rad
  Vec3d start_rates = Vec3d::Zero();        ///< half-widths around initial.x2, rad/s
  double t0 = 0.0;                          ///< start time, s (the file's simulation.t0)
  double horizon = 10.0;                    ///< T − t0, s
  double step = 1e-3;                       ///< h of the attitude tube, s
  /// fdoacm: how d − d̂ is bounded (reach_observer.h) — "cells" (Theorem 2's proved level sets,
  /// then the cell iteration below them; the default), "levels" (the level sets alone) or "tube"
  /// (the observer's own affine tube, tight but short-lived, reach.md §5).
  std::string observer_bound = "cells";
  ObserverCellParams observer_cells;        ///< settings of the cell iteration ("cells")
  double observer_step = 1e-4;              ///< h of the observer's error tube ("tube"), s
  int record_every = 10;                    ///< grid steps per recorded box
  double time_limit = 600.0;                ///< wall-time budget, s
  Vec3d band{0.01, 0.01, 0.01};             ///< spec band on |x1_j − x1d_j| after settle_by, rad
  double settle_by = 5.0;                   ///< the spec time, s (< horizon)
  double theta_max = 1.4;                   ///< attitude domain |θ| <= θ̄ < π/2, rad
  /// Also run the worst-case search (analysis/worst_case.h, objective peak_error after settle_by)
  /// in the same class: its confirmed trajectory gives each row a lower bound (`attack`) beside
  /// the proved upper bound, and a trajectory outside the tube would be a contradiction.
  bool attack = true;
  int attack_knots = 50;                    ///< knots per channel of the attack's class, 1
  /// The loop's own run against the tube: when set, the study simulates the loop with these
  /// settings (t0 and horizon replaced by the study's) and, when its disturbance is a member of
  /// the class, checks its attitude error against the proved band at every record. A record
  /// outside is a contradiction (a bug in the tube or the simulator), and the status is then
  /// undecided. Not a key of the file: configs/reach_section.cc sets the file's simulation
  /// settings of the chosen run. Empty: no own run.
  std::optional<controllers::SimulationParams> own_run;
  /// Every problem (field, value, rule), fields prefixed by `prefix`.
  Problems validate(std::string_view prefix = "reach") const;
};

}  // namespace quadcert::analysis
