// The `reach:` section of a parameter file (docs/proofs/reach.md, docs/CONFIG.md):
//   reach:
//     run: facm                  # the run analysed ("" : the first run; flag --run)
//     certify: true              # `quadcert certify` adds the tube's rows R.* (required: error, settle, domain)
//     horizon: 10                # s (default simulation.horizon)
//     step: 0.001                # s, the attitude tube's grid step
//     observer_step: 0.0001      # s, the FDO error tube's step (fdoacm)
//     record_every: 10
//     time_limit: 600            # s of wall time
//     band: [0.01, 0.01, 0.01]   # rad, on |x1 − x1d| after settle_by (default metrics.settle_band)
//     settle_by: 5               # s after t0 (default horizon / 2)
//     theta_max: 1.4             # rad, the attitude domain |θ| <= θ̄ < π/2
//     class: {D: [8, 10, 6.6], L: [0.63, 6.3, 1.9]}   # |d| <= D rad/s², |ḋ| <= L rad/s³
//     start: {attitude: [0, 0, 0], rates: [0, 0, 0]}  # half-widths around initial.x1, x2
// Without `class`, the class is the file's disturbance's own bounds over the horizon
// (model::Disturbance::magnitude_bound, rate_bound) — refused when that disturbance jumps (steps
// are outside the class until declared steps are supported).
#pragma once

#include <string>

#include "analysis/reach_study_params.h"
#include "configs/config.h"
#include "configs/fields.h"
#include "configs/schema.h"

namespace quadcert::config {

struct ReachConfig {
  std::string run;  ///< "" = the first run
  analysis::ReachStudyParams study;
  bool class_from_file = false;  ///< true: `class` was derived from the file's disturbance
  bool certify = true;           ///< `quadcert certify` adds the rows R.* (studies/certify.h)
};

/// The keys of reach: itself, in the schema's order (observer_cells, class and start are
/// documented only: read_reach reads those sub-sections on its own). horizon, band and settle_by
/// default to simulation.horizon, metrics.settle_band and horizon / 2 (set by read_reach).
const std::vector<Field<ReachConfig>>& reach_fields();
/// reach.observer_cells: the cell iteration below Theorem 2's level sets (τ in s, time_limit in s).
const std::vector<Field<analysis::ObserverCellParams>>& reach_observer_cells_fields();
/// reach.class: D (rad/s²) and L = ϑ (rad/s³) per axis, both required when the section is given.
const std::vector<Field<analysis::ReachDisturbanceClass>>& reach_class_fields();
/// reach.class.steps: the declared jump times τ_s (s) and the height bound H (rad/s²), both required.
const std::vector<Field<analysis::ReachDisturbanceClass>>& reach_class_steps_fields();
/// reach.start: half-widths of the start box around initial.x1 (rad) and initial.x2 (rad/s).
const std::vector<Field<analysis::ReachStudyParams>>& reach_start_fields();

/// Appends the schema's sections reach, reach.observer_cells, reach.class, reach.class.steps and
/// reach.start (docs/CONFIG.md's order).
void add_reach_schema(std::vector<SectionDoc>& s);

/// Reads and validates cfg.reach (absent: the defaults above). Throws InputError with every problem.
ReachConfig read_reach(const Config& cfg);

}  // namespace quadcert::config
