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

#include "analysis/reach_study.h"
#include "configs/config.h"

namespace quadcert::config {

struct ReachConfig {
  std::string run;  ///< "" = the first run
  analysis::ReachStudyParams study;
  bool class_from_file = false;  ///< true: `class` was derived from the file's disturbance
  bool certify = true;           ///< `quadcert certify` adds the rows R.* (studies/certify.h)
};

/// Reads and validates cfg.reach (absent: the defaults above). Throws InputError with every problem.
ReachConfig read_reach(const Config& cfg);

}  // namespace quadcert::config
