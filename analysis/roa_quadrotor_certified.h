// Region of attraction of the quadrotor loop, certified inner estimate with Theorem 1's V
// (derivation and caveats: docs/proofs/roa_certified.md).
//
// V(e) = \sum_j ½e_{1,j}^2 + ½e_{2,j}^2,  e_1 = x_1 − x_{1d} − λ_1,  e_2 = x_2 − x_{2d} − λ_2  (10)–(11), (18).
// On the set where no torque saturates (|u_j| < u_{max,j}, so Δu = 0 in (13)) and λ(t0) = 0, λ ≡ 0
// (the solution the loop's integrator computes: the right-hand side of (12)–(13) is exactly 0 at
// λ = 0). With the observer error z = d − d̂ ≡ 0 (d ≡ 0 and d̂(0) = 0, x̂2(0) = x2(0); or d̂ = d
// known) the true field gives (docs/proofs/roa_certified.md §1)
//   \dot V = −Σ_j(C_{1j}e_{1j}^2 + C_{2j}|e_{1j}|^{1+α} + C_{3j}e_{2j}^2 + C_{4j}|e_{2j}|^{1+α}) + e_1^T A(x_1) e_2
//         \le −h_1 V − h_2 V^v,
//   h_1 = 2μ,  μ = λ_min([[c_1, −a/2], [−a/2, c_3]]),  h_2 = 2^v \min(c_2, c_4),  v = (1+α)/2,
// c_i = min_j C_{ij}, a = ‖A‖ bound on |θ| ≤ θ̄ (proofs::a_norm). This is Theorem 1's sound form
// (proofs_numeric/theorem1.h) at λ = 0, z = 0 with the λ- and z-Young terms absent (they vanish
// exactly) and ω_c chosen optimally (the 2×2 eigenvalue).
//
// Level c: the largest c such that for every t in [t0, t0 + horizon] and every e with V(e) <= c:
//   |θ| <= θ_lim := min(θ̄, acos(cos_theta_min))  and  |u_j(t, e)| < u_{max,j} (λ = 0, z = 0).
// The attitude part is exact given max_t |θ_d(t)| (V >= ½e_{1θ}^2): c_θ = ½(θ_lim − max_t|θ_d|)^2,
// max_t on a time grid. The torque part is searched: rays e = r·w (w Sobol/Box–Muller on S^5) at
// grid times (and the same with e1 entries zeroed), the first r with |u_j| >= u_max by a radial grid and bisection, then a local random
// search around the worst (t, w). c = min(c_θ, c_torque). Evidence `sampled` (no counterexample
// found; the interval prover of proofs_numeric has no enclosure of the NDI torque (16) with ẋ2d).
// Then from V(t0) <= c: V non-increasing, V(t) <= comparison bound, V < ½ band^2 (so every
// |e_{1j}| < band) by t_settle (Yu et al. 2005 closed form), all while t <= t0 + horizon.
//
// Confirmation: `confirm_samples` points uniform in {V <= c} at t0 run on the true loop
// (QuadrotorSystem, the same classification); a diverged or singular run, or an undecided one when
// t_settle + dwell <= horizon, is a soundness failure (status kSoundnessFailure → exit 1).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/roa_certified.h"
#include "analysis/roa_quadrotor.h"
#include "analysis/roa_sampling.h"
#include "analysis/roa_quadrotor_certified_params.h"
#include "proofs_numeric/certificate.h"

namespace quadcert::analysis::roa {

struct QuadCertifiedResult {
  CertifiedStatus status = CertifiedStatus::kNotApplicable;
  std::string reason;           ///< why not applicable / the soundness failure / the summary
  double h1 = 0, h2 = 0, v = 0, a = 0, theta_max = 0, theta_lim = 0;
  double theta_d_max = 0;       ///< max_t |θ_d(t)| on the grid, rad
  double level = 0;             ///< c (level_factor applied)
  double level_theta = 0;       ///< c_θ
  double level_torque = 0;      ///< c_torque (c_θ when no torque counterexample below it)
  std::string limited_by;       ///< "attitude" | "torque"
  std::vector<double> counterexample;  ///< (t, e1[3], e2[3], channel) that set c_torque (empty: none)
  double V_res = 0;             ///< residual level (0: z ≡ 0, no Ξ)
  double settle_level = 0;      ///< ½ band²
  double t_settle = 0;          ///< bound on the time to V < settle_level from V = c, s
  proofs::CheckEvidence evidence = proofs::CheckEvidence::kSampled;  ///< always kSampled (no enclosure of the NDI torque)
  long evaluations = 0;         ///< torque evaluations of the search
  long confirm_runs = 0;
  std::array<long, kOutcomeCount> confirm_counts{};
  long confirm_failures = 0;
  std::vector<double> first_failure;  ///< the sample (6) of the first failure
  double wall_seconds = 0;
};

/// V of a sample s = (e_φ, e_θ, e_ψ, p, q, r) at t0 (λ = 0: e2 = x2 − x2d(t0, x1)).
double theorem_v_of_sample(const controllers::ClosedLoopParams& loop, double t0, const double* s);

/// The commanded torque (16) at time t and error (e1, e2) with λ = 0, z = 0 (d̂ = d(t)).
Vec3d certified_torque(const controllers::ClosedLoopParams& loop, double t, const Vec3d& e1, const Vec3d& e2);

/// The estimate for the loop of `sys` (its disturbance is the loop's); `trajectory` and `jobs`
/// as the study's runs. Never throws for an inapplicable loop: the reason is in the result.
QuadCertifiedResult quadrotor_certified(const QuadrotorSystem& sys, const QuadrotorRoaParams& sp,
                                        const TrajectoryParams& trajectory, int jobs, const QuadCertifiedParams& p);

}  // namespace quadcert::analysis::roa
