// The settings of certification (proofs_numeric/certify.h): the `certify:` section of a parameter
// file (configs/certify_section.h reads it). Data only, so that the config layer can carry it.
#pragma once

#include <string>

#include "common/errors.h"
#include "proofs_numeric/certificate_params.h"
#include "proofs_numeric/direct_check_params.h"
#include "proofs_numeric/theorem1_proof_params.h"

namespace quadcert::proofs {

/// The `certify:` section of the parameter file (every field optional).
struct CertifyParams {
  Policy policy;  ///< `require:` list (default: ["sound"])
  std::string run;        ///< controller whose trajectory gives Δ for Theorem 1 (default: first with λ)
  double d31 = 1.0;       ///< d31 of the printed form (Lemma 3), 1
  double d32 = 1.0;       ///< d32 of the printed form, 1
  double lemma4_theta = 0.5;  ///< θ ∈ (0, 1) of the Lemma-4 bound, 1
  double theta_max = 1.0;     ///< θ̄ of the sound Theorem 1 domain |θ| <= θ̄, rad (< π/2)
  // Theorem 1 direct-check box (x1 is sampled directly; e1 = x1 − x1d(t) − λ1):
  double box_phi = 0.8;      ///< |φ| <= box_phi, rad
  double box_theta = 1.0;    ///< |θ| <= box_theta, rad (the sound check uses min(box_theta, θ̄))
  double box_psi = 3.1416;   ///< |ψ| <= box_psi, rad
  double box_e2 = 3.0;       ///< |e2_j| <= box_e2, rad/s
  double box_lambda1 = 0.2;  ///< |λ1_j| <= box_lambda1, rad
  double box_lambda2 = 2.0;  ///< |λ2_j| <= box_lambda2, rad/s
  // Theorem 2:
  double p11_min = 0.0;      ///< P11 search range, lower end (raised to just above a1²/2), 1
  double p11_max_factor = 100.0;  ///< upper end = p11_max_factor · a1², 1
  double z2_target = 0.0;    ///< sound T2: required ultimate bound on |d − d̂|, rad/s² (0: none)
  /// T2s.time_bound_z0: the observer error (32)–(33) is also simulated from the non-trivial start
  /// z1 = 0, V_FDO(0) = t2_start_factor·V_b (the paper's runs start inside V <= V_b), 1
  double t2_start_factor = 4.0;
  double box_z1 = 0.5;       ///< |z1| <= box_z1 in the T2 direct check, rad/s
  double box_z2 = 50.0;      ///< |z2| <= box_z2, rad/s²
  DirectCheckParams direct;  ///< samples, starts, seed, max_iter, tolerance
  /// The interval proof of T1s.direct's premise (proofs_numeric/theorem1_proof.h): margin η, budget.
  T1ProofParams t1_proof;
  Problems validate(const std::string& prefix = "certify") const;
};

}  // namespace quadcert::proofs
