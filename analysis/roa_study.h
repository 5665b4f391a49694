// The region-of-attraction study of one run of the quadrotor loop (`quadcert roa`, the
// Python module): the 6-D box sampled and its attitude projection hulled (CGAL), then per named
// 2-D slice a sampled estimate with its hulls and a simple (and optionally generalised) cell map
// (SuiteSparse), and the disagreement between the two. Everything is returned; nothing is
// printed or written (studies/roa.h turns the study into roa.json and the CSVs).
//
// What the study is and is not: the sampled sets are "no counterexample among N samples"
// (evidence `sampled`); the cell map is a τ-map from t0 of a time-varying loop with the off-slice
// coordinates projected out (an approximation). The certified inner estimate
// (analysis/roa_quadrotor_certified.h) uses Theorem 1's V: it applies when no saturation, λ ≡ 0
// and z = d − d̂ ≡ 0 (zero disturbance with a consistent observer, or d̂ = d); otherwise its result
// says why not. Each slice reports certified ⊆ sampled-converged (the slice's samples inside
// {V <= c}: every one must have converged) and a grid mask of {V <= c} for the report.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/cell_map.h"
#include "analysis/roa_geometry.h"
#include "analysis/roa_proved.h"
#include "analysis/roa_quadrotor.h"
#include "analysis/roa_quadrotor_certified.h"
#include "analysis/roa_sampling.h"
#include "analysis/roa_study_params.h"
#include "controllers/closed_loop.h"

namespace quadcert::analysis::roa {

struct SliceStudy {
  SliceSpec spec;
  Slice slice;                ///< the sampled slice (base: the file's initial state off the slice)
  SampledParams params;       ///< the box parameters with slice_samples
  SampledResult sampled;
  Hull2 hulls;
  Slice cell_slice;           ///< the cell map's slice (base: zero off the slice, so the target lies in it)
  CellMapResult cells;
  /// Fraction of the slice's samples whose class differs from the cell-map basin of their cell.
  double disagreement = 0.0;
  /// The cell map's warnings (CellMapResult::warnings) and, when disagreement > 10 %, that one.
  std::vector<std::string> warnings;
  /// certified ⊆ sampled-converged: the slice's samples with V <= c, and how many converged.
  /// _failed: diverged, singular, or undecided although the settling bound fits in the horizon.
  long certified_inside = 0, certified_inside_converged = 0, certified_inside_failed = 0;
  /// {V <= c} on a certified_grid² grid of cell centres over the slice (row-major, x fastest);
  /// empty when there is no certified level.
  std::vector<char> certified_mask;
  /// The slice's proved cells (with QuadrotorRoaStudyParams::proved).
  std::optional<ProvedCellsResult> proved;
};

struct QuadrotorRoaStudy {
  SampledResult box;
  Hull3 attitude_hulls;       ///< of the converged box points projected on (e_phi, e_theta, e_psi)
  std::vector<double> base;   ///< the file's initial state as a sample (the slices' base)
  std::vector<SliceStudy> slices;
  QuadCertifiedResult certified;  ///< Theorem 1's V (its status says whether it applies)
  /// The 6-D box's samples with V <= c, and those that failed (as SliceStudy::certified_inside_failed).
  long certified_box_inside = 0, certified_box_failed = 0;
  double certified_v_base = 0.0;  ///< V at the file's initial state (the slices' base): > c means no slice meets the set
  /// Where the box's undecided runs lie and what would decide them (undecided_note), when more
  /// than 10 % of the box is undecided at the horizon; empty otherwise.
  std::string undecided_note;
};

/// The note on a box's undecided runs: the sample coordinate whose outer half (|s_j − centre| >
/// half its half-width) holds the largest share of them — named only when that share is at least
/// 70 % (a uniform spread puts 50 % in any outer half), else "spread over the box" — and, for a
/// named body rate, the time the axis' torque authority needs to stop the box's largest rate,
/// J_jj·max|ω_j| / u_max,j, against the horizon. Empty when at most `fraction` of the box is
/// undecided.
std::string undecided_note(const SampledResult& box, const std::vector<double>& lo, const std::vector<double>& hi,
                           const controllers::ClosedLoopParams& loop, double horizon, double fraction = 0.10);

using RoaProgressFn = std::function<void(const std::string&)>;

/// Runs the study of `loop` (which must be continuous-time: sampled-data control is an
/// InputError, analysis/roa_quadrotor.h). `progress` receives a line before each stage.
/// Throws InputError for invalid parameters.
QuadrotorRoaStudy study_quadrotor_roa(const controllers::ClosedLoopParams& loop, const QuadrotorRoaStudyParams& p,
                                      const RoaProgressFn& progress = {});

}  // namespace quadcert::analysis::roa
