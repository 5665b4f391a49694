// Validated reachable tubes of ẋ = f(t, x, w), x(t0) ∈ X0 (a box), w(t) ∈ W (a box), t ∈ [t0, T]
// (docs/proofs/reach.md states the method and proves it sound).
//
// The tube is a sequence of steps [t_k, t_{k+1}]; each step carries `over`, a box that contains
// x(t) of EVERY solution for EVERY t in the step (not only at grid points), and `end`, a box that
// contains x(t_{k+1}). "Every solution" means: every absolutely continuous x with x(t0) ∈ X0 and
// ẋ(t) = f(t, x(t), w(t)) for almost every t, for every measurable w with w(t) ∈ W, that stays in
// the declared invariant box (a constraint of the class: e.g. |d| ≤ D while ḋ is the input).
//
// One step (reach.md §2):
//   1. a-priori enclosure: a box B̃ with X_k + [0, h]·F([t_k, t_{k+1}], B̃ ∩ Inv, W) ⊂ int B̃ —
//      then every solution stays in B = B̃ ∩ Inv over the whole step (first-exit argument);
//   2. faces: for each component i a slope a_i with a_i < inf{f_i(t, x, w) : t in the step,
//      x ∈ B, x_i ∈ R_i(a_i), w ∈ W}, R_i(a) = hull(lo X_i, lo X_i + h a) ∩ B_i, gives the barrier
//      x_i(t) ≥ lo X_i + (t − t_k) a_i on the step (and the mirror image for the upper side).
//      Evaluating f_i with x_i pinned to the face, not over all of B_i, is what lets the tube
//      contract where the field does (ẋ = −x shrinks the box at rate 1);
//   3. the end box is the barriers at t_{k+1}, the over-step box their extremes, both ∩ B ∩ Inv;
//      `refinements` repeats 2–3 with the over-step box as B (it is an enclosure too, tighter).
// All arithmetic is proofs::Interval (outward rounding; libm results widened by kLibmUlps), so
// F must be an inclusion function of f built from those operations.
//
// The method is first order: the local excess is O(h²) and the tube converges to the exact
// interval hull at rate O(h) for systems whose box embedding is exact (Metzler linear systems,
// decoupled scalar ones). Where the field rotates the box (an oscillator), the box embedding
// wraps and the tube grows like exp(μ∞ t) (μ∞ the ∞-logarithmic norm of the box embedding);
// coordinates are the system's choice — write f in coordinates that make it contract
// (reach.md §3).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/errors.h"
#include "proofs_numeric/interval.h"

namespace quadcert::analysis {

using proofs::IBox;
using proofs::Interval;

/// An inclusion function of f: dx ⊇ {f(t, x, w) : t ∈ t_box, x ∈ x_box, w ∈ w_box}.
using IntervalField = std::function<void(const Interval& t, std::span<const Interval> x,
                                         std::span<const Interval> w, std::span<Interval> dx)>;

/// The system of a reachability problem (constant; the tube is the mutable part).
struct ReachSystem {
  int dim = 0;                     ///< n, the number of states
  IntervalField f;                 ///< the right-hand side, in interval arithmetic
  IBox W;                          ///< the input box (m = W.size(); may be empty)
  IBox invariant;                  ///< a box every solution of the class stays in (empty: none)
  std::vector<std::string> names;  ///< one name per state (for messages); default x0, x1, …
  /// Problems with the dimensions, the boxes (lo <= hi, finite) and a missing f.
  Problems validate(std::string_view prefix = "reach.system") const;
  /// The name of state i.
  std::string name(int i) const;
};

/// Step and stopping settings.
struct ReachParams {
  double t0 = 0.0;                 ///< start time, s
  double T = 1.0;                  ///< end time, s (> t0)
  double h = 1e-3;                 ///< grid step, s: the tube has one `over` box per grid step
  int max_halvings = 12;           ///< a grid step may be split into up to 2^max_halvings substeps
  int apriori_iterations = 8;      ///< attempts to find the a-priori box of a substep
  double apriori_inflation = 0.1;  ///< relative growth of the a-priori box per attempt
  int face_iterations = 4;         ///< fixed-point iterations of each face slope
  int refinements = 1;             ///< extra face passes with the over-step box as B
  /// Per-state width above which the tube counts as blown up (empty: +∞ for every state).
  std::vector<double> max_width;
  double time_limit_s = std::numeric_limits<double>::infinity();  ///< wall-time budget, s
  /// Record one `over`/`end` box per this many grid steps (the hull of the steps between):
  /// 1 keeps every step.
  int record_every = 1;
  /// Problems (field, value, rule) of every setting; `dim` checks max_width's size.
  Problems validate(int dim, std::string_view prefix = "reach") const;
};

/// One recorded piece of the tube.
struct ReachStep {
  double t_lo = 0.0, t_hi = 0.0;  ///< the time span, s
  IBox over;                      ///< contains x(t) for every solution and every t ∈ [t_lo, t_hi]
  IBox end;                       ///< contains x(t_hi) for every solution
};

enum class ReachStatus {
  kComplete,   ///< the tube reaches T
  kUndecided,  ///< it stops early: blow-up, no a-priori box, time limit (see message)
};
std::string_view to_string(ReachStatus s);

struct ReachResult {
  ReachStatus status = ReachStatus::kComplete;
  std::string message;       ///< "" when complete; else what stopped it, when and where
  double t_reached = 0.0;    ///< the tube is valid on [t0, t_reached], s
  int failed_component = -1; ///< the state that blew up or had no a-priori box (−1: none)
  std::vector<ReachStep> steps;
  std::int64_t substeps = 0;        ///< accepted substeps
  std::int64_t field_evaluations = 0;
  /// The over-step box at time t (the hull of the steps whose span contains t); empty when t is
  /// outside [t0, t_reached].
  IBox at(double t) const;
  /// The hull of the over-step boxes of every step that meets [t_lo, t_hi] (an enclosure of x(t)
  /// for all t in the span); empty when the span is not inside [t0, t_reached].
  IBox hull_over(double t_lo, double t_hi) const;
  /// True when the state x at time t lies in the tube; else `component` (if given) is the first
  /// state outside (−1 when t is outside the tube's span).
  bool contains(double t, std::span<const double> x, int* component = nullptr) const;
};

/// The tube of `sys` from X0 over [p.t0, p.T]. Throws InputError for invalid `sys`, `X0` or `p`
/// (X0 must have sys.dim entries and lie in the invariant box); every numerical outcome is a result.
/// Calls interruption_point() after every substep.
ReachResult reach(const ReachSystem& sys, const IBox& X0, const ReachParams& p);

/// Splits X0 into `parts[i]` equal pieces along state i (parts.size() == dim, 1 = no split), runs
/// reach() on each piece and returns the union tube (per recorded step the hull of the pieces'
/// boxes); the status is the worst piece's, its message names the piece.
ReachResult reach_split(const ReachSystem& sys, const IBox& X0, std::span<const int> parts, const ReachParams& p);

/// ∂f/∂x enclosed: J (row-major n×n) ⊇ {∂f/∂x(t, x, w) : t ∈ t_box, x ∈ x_box, w ∈ w_box}.
using IntervalJacobian = std::function<void(const Interval& t, std::span<const Interval> x,
                                            std::span<const Interval> w, std::span<Interval> J)>;

/// The tube of `sys` from X0 by an affine (Lohner) representation x ∈ c + Q·R (c a point, Q an
/// orthonormal frame re-chosen every substep, R a box; reach.md §3): the spread of X is mapped by an
/// enclosure of the flow's Jacobian Φ ∈ I + h·J(B)·Φ_B, the centre's solutions (and the input) by
/// the box step of reach(). It removes the wrapping of rotating fields (an oscillator, the
/// observer's error dynamics) that the box embedding cannot avoid; it costs O(n³) per substep.
/// `jac` must enclose ∂f/∂x over the boxes it gets; the same settings and result as reach().
ReachResult reach_affine(const ReachSystem& sys, const IntervalJacobian& jac, const IBox& X0, const ReachParams& p);

// ---- For methods built on the engine (reach_affine here, reach_taylor in reach_taylor.h) ----

/// A set c + Q·R: c a point, Q a float matrix (exact as stored), R a box.
struct AffineSet {
  Eigen::VectorXd c;
  Eigen::MatrixXd Q;
  IBox R;
  /// An enclosure of the set as a box.
  IBox hull() const;
  /// The box X as c = mid X, Q = I, R = X − c.
  static AffineSet from_box(const IBox& X);
};
/// Replaces `s` by an enclosure of {C + A(x − c) : x ∈ s} (A row-major n×n, C a box) in a new frame:
/// with `parallelepiped`, mid(A)·Q itself while it is well conditioned (no wrapping for a linear
/// map; right when A is thin, as the Taylor method's is), else the orthonormal factor of Lohner's
/// QR with sorting (reach.md §3). False when the frame's inverse cannot be enclosed.
bool affine_map(AffineSet& s, const IBox& C, std::span<const Interval> A, bool parallelepiped = false);
/// One box step (reach.md §2) from X over [t, t_next]: `over` and `end` as in ReachStep. False
/// (with `component`) when no a-priori box was found.
bool box_step(const ReachSystem& sys, const ReachParams& p, double t, double t_next, const IBox& X, IBox& over,
              IBox& end, std::int64_t& evals, int& component);
/// One substep of a method: fills `over`/`end` for [t, t_next] and moves the method's own state,
/// or returns false (with `component`) so that the grid loop halves the step.
using ReachAdvance = std::function<bool(double t, double t_next, IBox& over, IBox& end, int& component,
                                        std::int64_t& field_evaluations)>;
/// The grid loop every method shares (step halving, blow-up and time limits, recording) around
/// `advance`; validates the inputs as reach() does.
ReachResult reach_with(const ReachSystem& sys, const IBox& X0, const ReachParams& p, const ReachAdvance& advance);

/// Adapts a system whose right-hand side is a member template
///   template <class S> void rhs(const S& t, std::span<const S> x, std::span<const S> w, std::span<S> dx) const
/// — the same code runs on doubles (simulation) and on Intervals (the tube). `sys` must outlive
/// the field.
template <class System>
IntervalField interval_field(const System& sys) {
  return [&sys](const Interval& t, std::span<const Interval> x, std::span<const Interval> w, std::span<Interval> dx) {
    sys.template rhs<Interval>(t, x, w, dx);
  };
}

}  // namespace quadcert::analysis
