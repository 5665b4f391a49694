// The `roa:` section of a parameter file (every key is optional):
//   roa:
//     controller: fdoacm          # the run analysed ("" : the first run)
//     samples: 4096               # N of the 6-D box design
//     slice_samples: 2048         # N of each slice's design
//     seed: 1
//     jobs: 2                     # worker processes (the result does not depend on it)
//     horizon: 6.0                # s, per run
//     dwell: 1.0                  # s in the settle band before a run counts as converged
//     divergence_bound: 1000      # max-norm of the state
//     rtol: 1.0e-6, atol: 1.0e-8, max_step: 0.01
//     box: {lo: [6 numbers], hi: [6 numbers]}   # e_phi e_theta e_psi (rad), p q r (rad/s)
//     slices:                     # default: roll, pitch, roll_pitch (below)
//       - {name: roll, x: e_phi, y: p, x_range: [-1.5, 1.5], y_range: [-20, 20]}
//     disturbance: file          # file (the file's d(t)) | zero (d ≡ 0: the certified estimate applies)
//     alpha: 0.01                 # alpha-shape α (squared radius); absent: 2 × CGAL's optimal α
//     certified: {theta_max: 1.0, directions: 64, times: 16, confirm_samples: 48, grid: 48}
//     cells: {nx: 200, ny: 200, tau: 0.1, gcm_samples: 0, gcm_amplitude: 0}
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/roa_study_params.h"
#include "configs/config.h"
#include "configs/fields.h"
#include "configs/schema.h"

namespace quadcert::config {

using RoaSliceSpec = analysis::roa::SliceSpec;

/// The section: the study's parameters (analysis/roa_study.h) and the run they are about.
/// Defaults (absent keys): the box |e| <= 1.5 rad, |ω| <= 20 rad/s (at ±1 rad, ±10 rad/s every
/// sample of paper_s2's FDOACM loop converged: the boundary lies further out), the slices roll,
/// pitch and roll_pitch.
struct RoaConfig : analysis::roa::QuadrotorRoaStudyParams {
  /// The roa: defaults that differ from the study's: horizon 6 s, dwell 1 s, max_step 0.01 s,
  /// 2 jobs, the cell map's τ = 0.1 s, the slices roll, pitch and roll_pitch.
  RoaConfig();
  std::string controller;  ///< "" = the first run
};

/// The keys of roa: itself, in the schema's order (box, slices, cells, certified and proved are
/// documented only: read_roa reads those sub-sections and the slices list on its own).
const std::vector<Field<RoaConfig>>& roa_fields();
/// roa.proved (its ReachStudyParams come from the reach: section).
const std::vector<Field<analysis::roa::ProvedCellsParams>>& roa_proved_fields();
/// roa.certified: QuadCertifiedParams' θ̄ (rad), directions, times, confirm_samples, and certified_grid.
const std::vector<Field<RoaConfig>>& roa_certified_fields();
/// roa.box: lo and hi, 6 numbers each (e_phi, e_theta, e_psi in rad; p, q, r in rad/s).
const std::vector<Field<RoaConfig>>& roa_box_fields();
/// roa.cells: the cell map's nx, ny, τ (s), gcm_samples and gcm_amplitude (rad/s²).
const std::vector<Field<RoaConfig>>& roa_cells_fields();

/// Appends the schema's sections roa, roa.proved and roa.certified (docs/CONFIG.md's order).
void add_roa_schema(std::vector<SectionDoc>& s);
/// Appends roa.box and roa.cells (docs/CONFIG.md lists them after sweep and tune).
void add_roa_box_cells_schema(std::vector<SectionDoc>& s);

/// Reads and validates cfg.roa (absent: all defaults). Throws InputError with every problem:
/// an empty box or lo >= hi, a box of the wrong size, an unknown slice state, N <= 0, α <= 0, …
RoaConfig read_roa(const Config& cfg);

}  // namespace quadcert::config
