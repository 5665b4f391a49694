// Certification of a scenario's gains (`quadcert certify`, `quadcert reproduce`, the Python
// module): runs every check of proofs_numeric/ on the configured gains and returns the
// certificate rows. configs/certify_section.h reads these settings from a parameter file;
// reports/certificate_json.h writes the rows as certificate.json:
//   {"config", "config_sha256", "version", "certified", "policy": [...],
//    "checks": [{"id", "channel", "form", "value", "margin", "holds", "required", "ref", "note",
//                "latex", "vacuous", "evidence", "ratio_to_simulation"}, ...],
//    "series": [{"check_id", "channel", "title", "y_label", "premise", "evidence",
//                "bound": {"t": [...], "v": [...]}, "simulated": {"t": [...], "v": [...]}}, ...]}
// `value`/`margin` are null when not computable (the note says why). channel "all" marks the
// channel-coupled sound forms of Theorem 1 (one Lyapunov function for all three channels).
// "series" (CertifyResult::series, bound_series.h): the time-bound rows as curves for the report's
// plots — "bound" is the guaranteed staircase envelope (V(t) <= v[k] for t >= t[k], valid under
// the row's premise, with the row's evidence), "simulated" one simulated trajectory's V(t)
// (max-keeping decimation): T1s.settling_comparison (channel "all") and, per channel,
// T2s.time_bound_levels (the run's segment with the largest start) and T2s.time_bound_levels_z0
// (the constant-ḋ run with the latest entry). Older certificates have no "series".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "controllers/scenario.h"
#include "proofs_numeric/bound_series.h"
#include "proofs_numeric/certificate.h"
#include "proofs_numeric/direct_check.h"
#include "proofs_numeric/theorem1.h"
#include "proofs_numeric/theorem1_proof.h"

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

struct CertifyOptions {
  /// --require: replaces the policy of the file when set.
  std::optional<std::vector<std::string>> require;
  /// Overrides the number of direct-check samples (tests use fewer); <= 0: the file's.
  int samples = 0;
};

struct CertifyResult {
  std::vector<Check> checks;
  bool certified = false;
  std::string failed_summary;  ///< "T2s.direct[p] …" of the required checks that fail
  Policy policy;               ///< the policy applied (the file's or --require)
  /// Which runs the theorems were checked on, and whether one was added because the file has
  /// none of the controller the theorem is about (e.g. an NDI-only file).
  std::string runs_note;
  /// The time bounds of T1s.settling_comparison and T2s.time_bound_levels(_z0) as envelope vs
  /// simulated V(t) (bound_series.h), for the report's plots; a row that is not applicable (or
  /// has nothing to converge to) has no series. Each series' evidence is its row's.
  std::vector<BoundSeries> series;
};

/// Runs every check on the scenario's gains. Throws InputError (invalid params, a policy token
/// naming no check, an empty --require list, certify.run naming no run) and NumericalError (a simulation failed, Ipopt could
/// not run).
CertifyResult certify(const controllers::Scenario& scenario, const CertifyParams& params,
                      const CertifyOptions& opts = {});

/// Every check id certify can emit (a --require token must match one of them).
std::vector<std::string> known_check_ids();

}  // namespace quadcert::proofs
