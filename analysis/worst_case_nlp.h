// The worst-case search's local method `nlp` (WorstCaseParams::Method::kNlp): Ipopt on the whole
// discretised problem.
//
// The NLP Ipopt solves for one start:
//
//   minimise_z   f(z) = −s · Σ(z)                 (s = objective_sense: +1 maximise, −1 minimise)
//   subject to   −D_j  ≤ c_{j,i} ≤ D_j            i = 0..N−1, j ∈ {p, q, r}   (|d_j| ≤ D_j)
//                −ϑ_j Δt ≤ c_{j,i+1} − c_{j,i} ≤ ϑ_j Δt   i = 0..N−2           (|ḋ_j| ≤ ϑ_j)
//                −H̄_j ≤ H_{s,j} ≤ H̄_j            s = 0..S−1                    (steps, if any)
//
// where Σ(z) is the smoothed objective of the RK4-discretised closed loop driven by the
// piecewise-linear disturbance with knots c and steps H (analysis/adjoint.h). ∇f comes from the
// discrete adjoint; the constraints are linear with constant Jacobian; the Hessian of the
// Lagrangian is approximated by L-BFGS (limited-memory).
#pragma once

#include <string>

#include <Eigen/Core>

#include "analysis/adjoint.h"
#include "analysis/ipopt_options.h"
#include "analysis/worst_case_start.h"

namespace quadcert::analysis {

/// One Ipopt start from z0 (exposed for tests). `index` only labels the result.
StartResult run_ipopt_start(Rk4Adjoint& adj, const Eigen::VectorXd& z0, int max_iter, double tol, int index,
                            std::string kind, const IpoptOptions& ipopt_options = {});

}  // namespace quadcert::analysis
