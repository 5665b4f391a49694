// Direct check of a claimed inequality f(y) <= 0 on a box of y (MODEL.md §8 (b)): the
// "violation" f is evaluated on the TRUE vector field by the caller (theorem1.h, theorem2.h);
// this file only maximises it. Two stages:
//   1. uniform (and, per coordinate on request, log-uniform) random samples of the box;
//   2. Ipopt, started from the `starts` worst samples, solves
//        \f$\max_{y}\ f(y)\quad \text{s.t.}\ lo \le y \le hi,\ g(y) \ge 0\ (\text{optional})\f$
//      (as min −f; gradients by central differences, limited-memory Hessian, MUMPS).
// The result is a falsifier, not a proof: "holds" means no point with f > tolerance was found.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "common/errors.h"
#include "proofs_numeric/direct_check_params.h"

namespace quadcert::proofs {

/// The box of the check.
struct Box {
  std::vector<std::string> names;  ///< one per coordinate (for "where" in reports)
  std::vector<double> lo, hi;      ///< bounds, lo <= hi (lo == hi fixes a coordinate)
  /// Coordinates sampled log-uniformly in |y| (sign uniform), for ones whose small values matter
  /// (e.g. z1 near 0 in Theorem 2). Must have lo = −hi then.
  std::vector<bool> log_scale;
  double log_min = 1e-12;  ///< smallest |y| of the log-uniform sampling
  std::size_t size() const { return names.size(); }
  Problems validate(const std::string& prefix) const;
};

/// kVacuous: no sample satisfied the constraint g >= 0 (the constrained part of the box is empty
/// or too thin to sample), so nothing was checked.
enum class DirectStatus { kHolds, kViolated, kVacuous, kNumericalFailure };

struct DirectCheckResult {
  DirectStatus status = DirectStatus::kNumericalFailure;
  double worst = 0.0;            ///< max f found
  std::vector<double> argmax;    ///< where
  double worst_sampled = 0.0;    ///< max f over the samples alone
  int samples = 0;               ///< evaluated samples (feasible ones)
  int ipopt_runs = 0;
  int ipopt_failures = 0;        ///< runs that ended in a hard error status
  int ipopt_unconverged = 0;     ///< runs that stopped without converging (iteration limit, …)
  /// Two runs (a start and its restart from the best point) reached the same maximum within
  /// 1e-6 + 1e-3·|max|: the reported maximum is a converged local maximum, not a stopped iterate.
  bool agreed = false;
  std::string message;           ///< Ipopt statuses seen, and why it failed if it did
  /// "name=value, ..." of argmax.
  std::string where(const std::vector<std::string>& names) const;
};

using Objective = std::function<double(const std::vector<double>&)>;

/// Maximises f over the box (with g(y) >= 0 when `constraint` is set). Non-finite values of f at
/// sample points are numerical failures (status kNumericalFailure with the point in `message`).
DirectCheckResult maximise_violation(const Objective& f, const Box& box, const DirectCheckParams& p,
                                     const Objective& constraint = {});

/// One-line text of an Ipopt ApplicationReturnStatus value.
std::string ipopt_status_text(int status);

}  // namespace quadcert::proofs
