// The smooth stage of `quadcert tune`: a small dense NLP
//
//   \min_{y}\ f(y) \quad\text{s.t.}\quad g_i(y) \ge 0\ (i = 1..m),\qquad lo \le y \le hi,
//
// solved by Ipopt (MUMPS, limited-memory Hessian: the problem supplies exact first derivatives by
// forward-mode AD — Eigen's AutoDiffScalar — and no second derivatives) from several starts, and
// the same problem sampled by random search on the same number of evaluations, for comparison.
// The problem is generic: analysis/tune_problem.h builds the certificate's; the tests build toys
// with known optima.
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace quadcert::analysis::tune {

using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;

/// f and g at y. Both instantiations come from one templated functor (make_problem), so the
/// double evaluation and the derivatives describe the same function.
struct SmoothProblem {
  int n = 0, m = 0;
  std::vector<double> lo, hi;                ///< bounds on y (finite)
  std::vector<std::string> constraint_names;  ///< m names
  std::function<void(const std::vector<double>&, double&, std::vector<double>&)> eval;
  std::function<void(const std::vector<AD>&, AD&, std::vector<AD>&)> eval_ad;
  /// The same in long double: the tests' central differences of badly scaled rows (Π_s has
  /// entries of 1e9 beside a λmin of order 1) need its extra 11 bits.
  std::function<void(const std::vector<long double>&, long double&, std::vector<long double>&)> eval_ld;
};

/// Wraps `F`, a functor with `template <class T> void operator()(const std::vector<T>& y, T& f,
/// std::vector<T>& g) const` (g has size m on entry).
template <class F>
SmoothProblem make_problem(int n, int m, std::vector<double> lo, std::vector<double> hi,
                           std::vector<std::string> names, F f) {
  SmoothProblem p;
  p.n = n;
  p.m = m;
  p.lo = std::move(lo);
  p.hi = std::move(hi);
  p.constraint_names = std::move(names);
  p.eval = [f](const std::vector<double>& y, double& v, std::vector<double>& g) { f(y, v, g); };
  p.eval_ad = [f](const std::vector<AD>& y, AD& v, std::vector<AD>& g) { f(y, v, g); };
  p.eval_ld = [f](const std::vector<long double>& y, long double& v, std::vector<long double>& g) { f(y, v, g); };
  return p;
}

/// Feasibility tolerance on every g_i (the problems are scaled so that g is of order 1).
inline constexpr double kFeasibilityTol = 1e-7;

struct SmoothSolution {
  std::vector<double> y;
  double f = 0;
  double worst_g = 0;  ///< min_i g_i(y): >= −kFeasibilityTol is feasible
  bool feasible = false;
  std::string status;  ///< Ipopt's return status name ("random_search" for that)
  int iterations = 0;
  int evaluations = 0;  ///< evaluations of f and g (each counted once per point)
};

struct SolveParams {
  int max_iter = 200;
  double tol = 1e-8;
};

/// One Ipopt run from y0 (clipped into the bounds). Never throws for numerical trouble: the
/// status says what happened and `feasible` is computed at the returned point.
SmoothSolution solve_smooth(const SmoothProblem& p, const std::vector<double>& y0, const SolveParams& s = {});

/// solve_smooth from every start, on `jobs` forked workers (common/process_for.h); results in
/// start order and bit-identical for every jobs.
std::vector<SmoothSolution> solve_multistart(const SmoothProblem& p, const std::vector<std::vector<double>>& starts,
                                             const SolveParams& s, int jobs);

/// `count` uniform points in the box (std::mt19937_64, seeded); the best feasible one (feasible =
/// false and f = NaN when none is).
SmoothSolution random_search(const SmoothProblem& p, int count, std::uint64_t seed);

/// Starts for solve_multistart: y_file first, then count − 1 points of a scrambled Sobol design
/// in the box (analysis/roa_sampling.h).
std::vector<std::vector<double>> tune_starts(const SmoothProblem& p, const std::vector<double>& y_file, int count,
                                             std::uint64_t seed);

}  // namespace quadcert::analysis::tune
