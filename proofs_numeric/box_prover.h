// Interval branch-and-bound on a box (docs/proofs/prover.md).
//
// prove_nonpositive: decide the claim
//   \max_{y \in S} f(y) \le 0,   S = \{ y \in B : g_i(y) \le 0\ \forall i \}
// from an interval extension F of f (F(X) ⊇ f(X) for every sub-box X, interval.h) and of the
// constraints g_i. Each box X taken from a queue (largest upper bound of F first) is
//   * certified if sup F(X) <= 0, or discarded if inf G_i(X) > 0 for some i (X ∩ S = ∅);
//   * refuting if at its midpoint m (a point of S: sup G_i(m) <= 0) inf F([m, m]) > 0 — a
//     verified violation, reported with m;
//   * otherwise bisected at the midpoint of one coordinate: the one with the largest
//     |∂f/∂y_i|·w_i when a gradient enclosure is given (the "smear" rule), else the widest
//     relative to the starting box.
// With a gradient enclosure the centred (mean-value) form
//   F_c(X) = F(m) + \sum_i \nabla_i F(X)\,(X_i - m_i)
// is intersected with F(X) (it is tighter on small boxes, where F(X) overestimates by O(w)
// and F_c by O(w²)). The budget is a count of boxes evaluated (not seconds), so every result
// is deterministic. Evidence: proved (every box certified or discarded), refuted (a point),
// undecided (the budget ran out, or a box reached max_depth; the undecided volume fraction and
// the worst box are reported). An f that touches 0 on S (max f = 0) is never proved.
//
// bound_maximum: a rigorous upper bound of max_{y∈S} f(y) (Moore–Skelboe best-first search):
// the largest upper bound over the boxes left, together with a verified lower bound (f at a
// point of S, in interval arithmetic); stops when the two are within the tolerance or the
// budget is used.
#pragma once

#include <functional>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/errors.h"
#include "proofs_numeric/interval.h"

namespace quadcert::proofs {

/// An interval extension: F(X) ⊇ {f(y) : y ∈ X}.
using IntervalFn = std::function<Interval(std::span<const Interval>)>;
/// A gradient enclosure: grad[i] ⊇ {∂f/∂y_i(y) : y ∈ X} (may be unbounded where f is not smooth).
using GradientFn = std::function<void(std::span<const Interval>, std::span<Interval> grad)>;

enum class Evidence { kProved, kRefuted, kUndecided };
std::string_view evidence_name(Evidence e);

struct ProverProblem {
  IntervalFn f;                         ///< interval extension of f (required)
  GradientFn gradient;                  ///< optional: enables the centred form and the smear rule
  std::vector<IntervalFn> constraints;  ///< S = {g_i <= 0}; empty: S = the box
};

struct ProverParams {
  long max_boxes = 200000;  ///< budget: boxes evaluated, 1
  int max_depth = 80;       ///< bisections of one box before it is left undecided, 1
  /// Points tried first (e.g. the falsifier's worst point): a verified violation there refutes.
  std::vector<std::vector<double>> seeds;
  Problems validate(std::string_view prefix) const;
};

struct ProverResult {
  Evidence evidence = Evidence::kUndecided;
  long boxes = 0;                   ///< boxes evaluated
  int depth = 0;                    ///< largest bisection depth reached
  double undecided_fraction = 0.0;  ///< volume of the boxes left / volume of the box (0 if proved)
  IBox worst_box;                   ///< undecided: the box left with the largest sup F
  double worst_upper = 0.0;         ///< sup F on worst_box (an upper bound of max f on S if undecided)
  std::vector<double> point;        ///< refuted: a point of S with f > 0
  double point_lower = 0.0;         ///< refuted: inf F([point, point]) > 0
  /// proved: a rigorous upper bound of max f on S — the largest sup F over the certified boxes
  /// (<= 0; −inf when S is empty). What is proved is max f <= proved_upper, so a certificate row
  /// reports this, not a falsifier's sampled maximum.
  double proved_upper = -std::numeric_limits<double>::infinity();
  std::string message;
};

/// Decide max_{y∈S} f(y) <= 0 on `box` (see the file comment). Throws InputError on bad params
/// or a seed outside the box.
ProverResult prove_nonpositive(const ProverProblem& problem, const IBox& box, const ProverParams& params);

struct MaxParams {
  long max_boxes = 200000;  ///< budget: boxes evaluated, 1
  int max_depth = 80;       ///< bisections of one box, 1
  double abs_tol = 1e-9;    ///< stop when upper − lower <= abs_tol + rel_tol·|upper|, f's unit
  double rel_tol = 1e-3;    ///< 1
  Problems validate(std::string_view prefix) const;
};

struct MaxResult {
  bool empty = false;          ///< S ∩ box was shown empty (no bound: upper = −∞)
  double upper = 0.0;          ///< rigorous: max_{S} f <= upper
  double lower = 0.0;          ///< f(argmax) >= lower, verified at a point of S (−∞ if none found)
  std::vector<double> argmax;  ///< that point
  long boxes = 0;
  bool converged = false;      ///< the tolerance was met (else the budget ran out)
  IBox worst_box;              ///< the box whose sup F is `upper`
  std::string message;
};
MaxResult bound_maximum(const ProverProblem& problem, const IBox& box, const MaxParams& params);

}  // namespace quadcert::proofs
