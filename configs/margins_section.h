// The `margins:` and `motors:` sections of a parameter file (issue 13). Keys:
//   margins:
//     controller: fdoacm            # the run (default: the first)
//     margins: [disturbance, ...]   # which (default: all 15, analysis/margins.h)
//     thresholds: {disturbance: 1.5, sampling_period: 0.002}   # rows M.<margin> of certify
//                                   # (analysis/margin_checks.h; required when certify.require names them)
//     scan_points: 16
//     rtol: 0.002
//     jobs: 2
//     spec: {error_bound: 0.05, error_after: 2.0, settle: false, settle_band: 0.01, settle_by: 5.0,
//            divergence_bound: 1.5707963, max_steps: 500000}
//   motors: {mixer: quad_x, arm_length, yaw_coefficient, thrust_min, thrust_max, mass, gravity, source}
#pragma once

#include <optional>
#include <string>

#include "analysis/attainable_moments.h"
#include "analysis/margin_checks.h"
#include "analysis/margins.h"
#include "configs/config.h"

namespace quadcert::config {

struct MarginsConfig {
  std::string controller;           ///< "" = the first run
  analysis::MarginsParams params;
  analysis::MarginThresholds thresholds;  ///< margins.thresholds (none: certify has no M rows)
  std::optional<analysis::MotorsParams> motors;  ///< absent: no motor-level analysis
};

/// Reads and validates cfg.margins and cfg.motors (absent: defaults / no motors). Throws
/// InputError with every problem of both sections, with line and column.
MarginsConfig read_margins(const Config& cfg);

}  // namespace quadcert::config
