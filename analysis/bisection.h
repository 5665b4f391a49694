// The edge of a pass/fail specification along one scalar parameter (ANALYSIS.md §E):
// a coarse scan first, then bisection to a stated tolerance.
//
// Given pass(v) with pass(v_0) expected (v_0 = `start`, the nominal value), the margin is the
// first failing value met when v moves from v_0 towards `limit`:
//   v^* = \inf \{ v \text{ beyond } v_0 : \neg pass(v) \}.
// 1. Scan: v_0 and N points v_1 … v_N between `first` and `limit` (geometric or linear),
//    all evaluated (in parallel on `jobs` forked workers, common/process_for.h; the result
//    does not depend on it).
// 2. The first failing scan point v_f and the passing v_{f−1} bracket the edge; any later scan
//    point that passes again is reported (status kNonMonotone): the margin stays the FIRST
//    failing scale, never a later edge that a bisection over [v_0, limit] might find.
// 3. First-failure refinement (resolution h > 0): a metric with narrow spikes (the input delay
//    of Scenario 2: spikes about every 0.5 ms of delay, 0.1 ms wide, first failure at 18.75 ms
//    under a coarse edge at 21.1 ms) hides failures between scan points. Walking the scan
//    intervals [v_{i−1}, v_i], i <= f, from the nominal side, each interval whose metric comes
//    within `near` of the spec at either end (max(m_{i−1}, m_i) >= 1 − near) or whose far end
//    fails is scanned on a linear grid of step <= h. The first failing grid point is the new
//    v_f (the point before it the new v_{f−1}); up to `after_failure` more points of that
//    interval's grid are evaluated too, so a pass just after the first failure is seen and
//    reported (kNonMonotone; later coarse scan points that pass are reported too). Statement:
//    no point of those grids below the edge fails; a failure narrower than h, or inside an
//    interval whose end metrics stay below 1 − near, can still be missed (evidence: simulated).
// 4. Bisection on [v_{f−1}, v_f] (geometric midpoints on a geometric scan) until
//    |v_fail − v_pass| <= rtol·|v_pass| + atol. The margin value reported is v_pass (the spec
//    is met there); the bracket is [v_pass, v_fail]. Within the final bracket the spec is
//    assumed monotone: a pass/fail alternation finer than the scan step (or h) is not seen.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "common/errors.h"
#include "analysis/bisection_params.h"

namespace quadcert::wire {
struct Writer;
struct Reader;
}  // namespace quadcert::wire

namespace quadcert::analysis {

/// One evaluation of the spec at a value.
struct Evaluation {
  bool pass = false;
  double metric = 0.0;  ///< the spec's ratio (<= 1 passes; +inf: diverged), for scan plots
  std::string why;      ///< why it failed ("" when it passed)
};
using Evaluator = std::function<Evaluation(double)>;

struct ScanPoint {
  double value;
  Evaluation eval;
};

enum class EdgeStatus {
  kFound,         ///< an edge bracketed and bisected; the spec is monotone on the scan
  kNonMonotone,   ///< as kFound (the FIRST failing scale), but later scan points pass again
  kNoEdge,        ///< every scan point passes: the margin is beyond `limit` (value = limit)
  kNominalFails,  ///< the spec fails at `start` already (value NaN)
};
std::string_view to_string(EdgeStatus s);

struct EdgeResult {
  EdgeStatus status = EdgeStatus::kFound;
  std::string message;
  double value = 0.0;          ///< v_pass (the spec holds there), or limit / NaN (see status)
  double passing = 0.0;        ///< bracket end where the spec holds
  double failing = 0.0;        ///< bracket end where it fails (NaN without an edge)
  double tolerance = 0.0;      ///< the stopping rule's tolerance at the end, units of v
  int evaluations = 0;         ///< evaluations used (scan + bisection)
  std::vector<ScanPoint> scan;       ///< start and the N scan points, in scan order
  std::vector<ScanPoint> refinement; ///< the first-failure refinement's grid points, in order
  double resolution = 0.0;           ///< h used (0: no refinement)
  bool refinement_truncated = false; ///< max_refinement stopped it (the message says so)
  std::vector<ScanPoint> bisection;  ///< the bisection midpoints, in order
  std::vector<double> passes_again;  ///< scan values beyond the first failing one that pass
};

/// The scan grid of `p` (start first).
std::vector<double> scan_grid(const BisectionParams& p);

/// Finds the edge of `f` along `p`. `jobs` forked workers evaluate the scan (process_for: f's
/// value must depend on its argument only); the result is identical for every `jobs`. Throws
/// InputError when `p` is invalid; with jobs > 1, NumericalError when f throws.
EdgeResult find_edge(const Evaluator& f, const BisectionParams& p, int jobs = 1);

/// Bit-exact transport of an evaluation and of a whole edge result between processes (wire.h).
void encode(const Evaluation& e, wire::Writer& w);
Evaluation decode_evaluation(wire::Reader& r);
void encode(const EdgeResult& e, wire::Writer& w);
EdgeResult decode_edge(wire::Reader& r);

}  // namespace quadcert::analysis
