// The `margins:` and `motors:` sections of a parameter file. Keys:
//   margins:
//     controller: fdoacm            # the run (default: the first)
//     margins: [disturbance, ...]   # which (default: all 15, analysis/margins.h)
//     thresholds: {disturbance: 1.5, sampling_period: 0.002}   # rows M.<margin> of certify
//                                   # (analysis/margin_checks.h; required when certify.require names them)
//     scan_points: 16
//     rtol: 0.002
//     jobs: 2
//     proved: true                  # also the tube's proved edge of every margin (needs reach:)
//     proved_rtol: 0.01             # its bisection tolerance; proved_max_proofs: 10 tubes per margin
//     evidence: proved              # rows M.* take the proved edge (default: simulated)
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
  /// Evidence of the rows M.* of certify: "simulated" (the simulated edge) or "proved" (the
  /// reachable tube's proved edge, analysis/margin_proof.h; needs a reach: section).
  std::string evidence = "simulated";
};

/// Reads and validates cfg.margins and cfg.motors (absent: defaults / no motors). Throws
/// InputError with every problem of both sections, with line and column.
MarginsConfig read_margins(const Config& cfg);

/// Turns the proved side on (margins.proved: true) for `mc` read from `cfg`: the tube's class and
/// start box from cfg's reach: section. Throws InputError naming `field` (e.g. "--proved") when
/// the file has no reach: section.
void enable_proved_margins(const Config& cfg, MarginsConfig& mc, const std::string& field);

}  // namespace quadcert::config
