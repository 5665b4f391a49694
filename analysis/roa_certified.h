// Region of attraction, certified inner estimate (ANALYSIS.md §D).
//
// Lyapunov candidate: the quadratic V(x) = eᵀPe, e = x − x*, with P from the Lyapunov equation of
// the linearisation A = ∂f/∂x(t0, x*) (central differences):
//   AᵀP + PA = −Q,   Q ≻ 0 (default I),
// solved as the Kronecker system (I ⊗ Aᵀ + Aᵀ ⊗ I) vec P = −vec Q (Eigen, dense LU); A must be
// Hurwitz. (The theorem's own V is not used here: this is the quadratic from the linear part.)
//
// Level: the largest c with
//   V̇(x) = 2 eᵀ P f(t0, x) < 0   on   {x : V(x) <= c, |e| >= r0}      (r0: the excluded ball),
// i.e. c = inf { V(x) : V̇(x) >= 0, |e|² >= r0² }. That infimum is searched two ways:
//  1. sampling: along `rays` directions d (Sobol points on the sphere, mapped so V(x* + s d) = s²)
//     the first s on a grid of step ds in [s(r0), s_max] with V̇ >= 0 gives the candidate s²;
//  2. Ipopt (single-threaded; MUMPS is not thread-safe), from the best `starts` rays:
//        min_x  V(x)   s.t.  V̇(x) >= 0,   |e|² >= r0²,
//     gradients ∇V = 2Pe, ∇V̇ = 2Pf + 2 J_fᵀ P e with J_f by central differences, L-BFGS Hessian.
// c is the smallest V over all (near-)counterexamples found (a point within 1e-8 of the
// constraints counts: the smaller c, the safer). When no counterexample exists up to s_max,
// c = s_max² and `limited_by_search` is set. Evidence is `sampled` (no counterexample found);
// `prover` is the hook for the interval branch-and-bound of proofs_numeric (being written): when
// set and it returns true, the evidence becomes `proved`.
//
// Confirmation by simulation: `confirm_samples` points uniform in the ellipsoid {V <= c} are run;
// every one must converge. Any that does not (diverged, singular, or undecided within the
// horizon) is a soundness failure: status kSoundnessFailure, which `quadcert roa` maps to exit 1.
// The certificate is for an autonomous system (f evaluated at t0 with w = 0); the sample
// coordinates must be the full state (sample_dim() == dim()).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/roa_sampling.h"
#include "analysis/roa_system.h"
#include "proofs_numeric/certificate.h"

namespace quadcert::analysis::roa {

struct CertifiedParams {
  /// The equilibrium x* (dim() entries).
  std::vector<double> equilibrium;
  /// Q of the Lyapunov equation, dim()² entries row-major (empty: the identity).
  std::vector<double> Q;
  /// Radius r0 of the excluded ball |x − x*| < r0, state units.
  double ball_radius = 1e-3;
  /// Sampling: directions, grid step ds and largest s (V = s²) along each.
  int rays = 512;
  double ds = 1e-3;
  double s_max = 10.0;
  /// Ipopt starts (from the best rays) and its tolerances.
  int starts = 4;
  int max_iter = 200;
  double tol = 1e-10;
  /// Confirmation: points uniform in {V <= c}, their seed, and how they are run.
  int confirm_samples = 2000;
  std::uint64_t seed = 1;
  int jobs = 1;
  TrajectoryParams trajectory;
  /// Hook for a rigorous proof of "V̇ < 0 on {r0 <= |e|, V <= c}" (arguments P, x*, c, r0); it
  /// returns true when proved and may explain in `detail`. Unset: evidence stays `sampled`.
  std::function<bool(const Eigen::MatrixXd&, const Eigen::VectorXd&, double, double, std::string& detail)> prover;
  Problems validate(int dim, std::string_view prefix = "roa.certified") const;
};

enum class CertifiedStatus {
  kCertified,         ///< a level c > 0 was found and every confirmation sample converged
  kNotApplicable,     ///< the linearisation is not Hurwitz, or P is not positive definite
  kSoundnessFailure,  ///< a confirmation sample inside {V <= c} did not converge: a BUG, loudly
};
std::string_view to_string(CertifiedStatus s);

struct CertifiedResult {
  CertifiedStatus status = CertifiedStatus::kNotApplicable;
  std::string message;
  Eigen::MatrixXd A, P;          ///< linearisation and Lyapunov matrix
  Eigen::VectorXd equilibrium;
  double level = 0.0;            ///< c: V < c is the certified set (V <= c up to the excluded ball)
  double level_sampled = 0.0;    ///< best candidate from the ray search (s_max² if none)
  double level_ipopt = 0.0;      ///< best Ipopt counterexample (+∞ if none)
  int ipopt_solved = 0;          ///< Ipopt runs that ended Solve_Succeeded / Acceptable
  bool limited_by_search = false;  ///< no counterexample up to s_max: c = s_max²
  std::vector<double> counterexample;  ///< the point that set c (empty when limited by the search)
  proofs::CheckEvidence evidence = proofs::CheckEvidence::kSampled;  ///< kSampled | kProved (the prover held)
  std::string proof_detail;
  double measure = 0.0;          ///< volume of {V <= c}: unit-ball volume · c^{n/2} / sqrt(det P)
  long confirm_runs = 0;
  std::array<long, kOutcomeCount> confirm_counts{};
  std::vector<double> first_failure;  ///< the first confirmation sample that did not converge
  double wall_seconds = 0.0;
};

/// Solves AᵀP + PA = −Q (A Hurwitz). Exposed for tests.
Eigen::MatrixXd lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

CertifiedResult certified_estimate(const OdeSystem& sys, const CertifiedParams& p);

}  // namespace quadcert::analysis::roa
