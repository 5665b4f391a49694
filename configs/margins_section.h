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
//
// Each key is stated once, in the field tables below (configs/fields.h): they drive the reader
// (read_margins), the schema (add_margins_schema, motors_schema; docs/CONFIG.md) and the printed
// defaults (the values of default-constructed structs).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/attainable_moments_params.h"
#include "analysis/margin_checks_params.h"
#include "analysis/margin_proof_params.h"
#include "analysis/margins_params.h"
#include "configs/config.h"
#include "configs/fields.h"
#include "configs/schema.h"
#include "proofs_numeric/certificate.h"

namespace quadcert::config {

struct MarginsConfig {
  std::string controller;           ///< "" = the first run
  analysis::MarginsParams params;
  analysis::MarginThresholds thresholds;  ///< margins.thresholds (none: certify has no M rows)
  std::optional<analysis::MotorsParams> motors;  ///< absent: no motor-level analysis
  /// Evidence of the rows M.* of certify (margins.evidence): kSimulated (the simulated edge) or
  /// kProved (the reachable tube's proved edge, analysis/margin_proof.h; needs a reach: section).
  proofs::CheckEvidence evidence = proofs::CheckEvidence::kSimulated;
};

/// The keys of the `margins:` mapping itself as the file states them, before read_margins joins
/// them with the reach: section (margins.proved needs its class and start box).
struct MarginsKeys {
  /// controller, evidence and params.{margins, scan_points, rtol, jobs, refine_near}.
  MarginsConfig config;
  bool proved = false;                         ///< margins.proved
  analysis::ProvedMarginParams proved_params;  ///< margins.proved_rtol (1), margins.proved_max_proofs (1)
  bool proved_rtol_given = false;              ///< the file states margins.proved_rtol
  bool proved_max_proofs_given = false;        ///< the file states margins.proved_max_proofs
  Problems unknown_margins;                    ///< entries of margins.margins that name no margin
};

/// `margins:`: controller, margins, scan_points, rtol, jobs, refine_near, proved, proved_rtol,
/// proved_max_proofs, evidence; spec, resolution and thresholds are sub-sections (documented
/// only, read by read_margins with the tables below).
const std::vector<Field<MarginsKeys>>& margins_fields();
/// `margins.resolution`: one key per margin (MarginKind order), the grid step h of its
/// first-failure refinement in the margin's unit (analysis/margins.h, MarginsParams::resolution).
const std::vector<Field<analysis::MarginsParams>>& margin_resolution_fields();
/// `margins.spec`: the performance spec (analysis/margins.h, MarginSpec): E (rad), t_e (s),
/// b (rad), t_s (s), ε_div (rad), the step budget.
const std::vector<Field<analysis::MarginSpec>>& margin_spec_fields();
/// `margins.thresholds`: one key per margin (MarginKind order), the threshold τ of row
/// M.<margin> in the margin's unit (analysis/margin_checks.h); a key left out has no row.
const std::vector<Field<analysis::MarginThresholds>>& margin_threshold_fields();
/// `motors:` (analysis/attainable_moments.h, MotorsParams): mixer, l (m), c_τ (m), T_min (N),
/// T_max (N), m (kg), g (m/s²), source.
const std::vector<Field<analysis::MotorsParams>>& motors_fields();

/// Pushes the schema's sections margins, margins.resolution, margins.spec, margins.thresholds
/// (in that order), their keys from the tables above.
void add_margins_schema(std::vector<SectionDoc>& s);
/// The schema's section `motors` (keys from motors_fields(); add_log_schema pushes it after log).
SectionDoc motors_schema();

/// Reads and validates cfg.margins and cfg.motors (absent: defaults / no motors). Throws
/// InputError with every problem of both sections, with line and column.
MarginsConfig read_margins(const Config& cfg);

/// Turns the proved side on (margins.proved: true) for `mc` read from `cfg`: the tube's class and
/// start box from cfg's reach: section. Throws InputError naming `field` (e.g. "--proved") when
/// the file has no reach: section.
void enable_proved_margins(const Config& cfg, MarginsConfig& mc, const std::string& field);

}  // namespace quadcert::config
