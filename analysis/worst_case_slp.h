// The worst-case search's local method `slp` (WorstCaseParams::Method::kSlp, the default):
// sequential linear programming over the disturbance class.
//
// At z_k, with s = objective_sense (+1 maximise, −1 minimise):
//   (peak objectives, PeakMethod::kTarget) aim Σ at the current peak (t*, j*, sign);
//   g = s ∇Σ(z_k) by the adjoint (analysis/adjoint.h);
//   y = argmax_{y ∈ class} gᵀy                                   (an LP over the class, Ipopt)
//   z_{k+1} = z_k + α (y − z_k), the first α ∈ {1, ½, ¼, ⅛} with s Σ(z_{k+1}) > s Σ(z_k)
// (Frank–Wolfe with backtracking); stop when no α improves (a local optimum over the class),
// when the gain is below tol·|Σ|, or after max_iter iterations.
#pragma once

#include <string>

#include <Eigen/Core>

#include "analysis/adjoint.h"
#include "analysis/ipopt_options.h"
#include "analysis/worst_case_start.h"

namespace quadcert::analysis {

/// One SLP start from z0 (WorstCaseParams::Method::kSlp; exposed for tests).
StartResult run_slp_start(Rk4Adjoint& adj, const Eigen::VectorXd& z0, int max_iter, double tol, int index,
                          std::string kind, const IpoptOptions& ipopt_options = {});

/// max_y cᵀy over the class (|c_{j,i}| ≤ D_j, |c_{j,i+1} − c_{j,i}| ≤ ϑ_j Δt, |H| ≤ H̄), solved by
/// Ipopt as an LP (the user's ipopt_options applied after the built-in LP options). Returns false
/// when Ipopt does not report success.
/// `status`: Ipopt's ApplicationReturnStatus name (or ZERO_GRADIENT / NONFINITE_GRADIENT /
/// Invalid_Option); `message` (optional): the same as a sentence.
bool class_lp(const DisturbanceClass& cls, const Eigen::VectorXd& c, Eigen::VectorXd& y, std::string& status,
              const IpoptOptions& ipopt_options = {}, std::string* message = nullptr);

}  // namespace quadcert::analysis
