// Proved cells of a region-of-attraction slice: branch and bound over the slice's two
// sample coordinates, each cell's reachable tube (analysis/reach_study.h, docs/proofs/reach.md)
// from every start of the cell (the other coordinates at the slice's base) for every disturbance
// of the class `reach.class`.
//
// A cell C (a box of the two coordinates) is
//   certified — its tube reaches the horizon T, stays in the attitude domain |θ| <= θ̄ < π/2, and
//               has max_j |x1_j − x1d_j| < b (metrics.settle_band) on every recorded step of some
//               interval of length >= the dwell: every start of C converges in the sense the
//               sampled study uses (analysis/roa_trajectory.h), for every member of the class;
//   refuted   — a sample of the slice's design that starts in C diverged or became singular (a
//               simulated trajectory of the file's disturbance that fails: evidence simulated);
//   undecided — neither. An undecided or refuted cell is split in two along its relatively wider
//               side while it is wider than min_width of the slice and tubes remain (max_tubes,
//               time_limit); breadth first, so the budget covers the slice evenly.
// Soundness check (a test forbids it on the shipped loop): a design sample in a certified cell
// that failed is a CONTRADICTION when the file's disturbance is a member of the class (the tube
// covers that run); when it is not a member (Table 1's jumps), such a sample is counted apart
// (`conflicts`), since the two statements are about different disturbances.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/reach_study.h"
#include "analysis/roa_quadrotor.h"
#include "analysis/roa_sampling.h"
#include "analysis/roa_proved_params.h"

namespace quadcert::analysis::roa {

enum class CellVerdict { kCertified, kRefuted, kUndecided };
std::string_view to_string(CellVerdict v);

struct ProvedCell {
  std::array<double, 2> lo{}, hi{};  ///< in the slice's two coordinates
  CellVerdict verdict = CellVerdict::kUndecided;
  std::string why;  ///< the tube's reason when not certified, or the refuting sample
  bool tube_run = false;  ///< false: the budget ran out before this cell's tube
};

/// Whether the proved cells were computed at all.
enum class ProvedCellsStatus {
  kOk,             ///< the cells were proved (or not) one by one
  kNotApplicable,  ///< the tube refuses the loop; the message says why
};
/// "ok", "not_applicable" (the names roa.json writes).
std::string_view to_string(ProvedCellsStatus s);
/// The status named `s`; nullopt when `s` names none.
std::optional<ProvedCellsStatus> parse_proved_cells_status(std::string_view s);

struct ProvedCellsResult {
  ProvedCellsStatus status = ProvedCellsStatus::kOk;
  std::string message;
  std::vector<ProvedCell> cells;  ///< the leaves of the partition (they tile the slice)
  /// Area fractions of the slice.
  double certified = 0.0, refuted = 0.0, undecided = 0.0;
  /// The slice's design: converged samples (fraction), and the certified area over it.
  double sampled_converged = 0.0;
  int tubes = 0;
  double seconds = 0.0;
  bool budget_exhausted = false;  ///< max_tubes or time_limit stopped the subdivision
  bool comparable = false;        ///< the file's disturbance (the samples') is a member of the class
  std::string class_note;
  long contradictions = 0;        ///< failed samples in certified cells, the disturbance a member (a bug)
  long conflicts = 0;             ///< the same with the file's disturbance outside the class
  long converged_in_refuted = 0;  ///< converged samples in refuted cells (mixed cells at min_width)
};

/// The proved cells of `slice` (its axes, ranges and base, sample coordinates of
/// analysis/roa_quadrotor.h) of the loop `sys.loop()` on [t0, t0 + horizon]; `samples` is the
/// slice's sampled result (points in the slice's coordinates). Throws InputError for invalid `p`;
/// a loop the tube does not support is status not_applicable.
ProvedCellsResult prove_slice_cells(const QuadrotorSystem& sys, const Slice& slice, const SampledResult& samples,
                                    double horizon, double settle_band, double dwell, const ProvedCellsParams& p);

}  // namespace quadcert::analysis::roa
