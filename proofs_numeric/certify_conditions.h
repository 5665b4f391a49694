// The certificate's conditions on the gains alone (the cheap certificate): the rows that
// need no simulation, no falsifier and no interval prover — closed-form functions of the gains,
// the plant and the declared disturbance. `certify` emits the same rows (built by the same
// functions below) among the others; `certify_conditions` emits only these, in milliseconds,
// for sweeps over many gain sets. What is left out (everything sampled, simulated or proved) is
// listed in the result, so a sweep never reads "conditions hold" as "certified".
#pragma once

#include <string>
#include <vector>

#include "controllers/scenario.h"
#include "model/disturbance.h"
#include "proofs_numeric/certificate.h"
#include "proofs_numeric/certify.h"
#include "proofs_numeric/theorem1.h"
#include "proofs_numeric/theorem2.h"

namespace quadcert::proofs {

/// The validated parameters certify runs with: the file's `certify:` section, --require in place
/// of its policy, every policy token naming a check, --samples applied. Throws InputError.
CertifyParams resolve_certify_params(const CertifyParams& params, const CertifyOptions& opts);

/// The runs the theorems are checked on: Theorem 1 on the first FACM/FDOACM run (or
/// certify.run's), Theorem 2 on the first FDOACM run with the observer. Index −1: the file has no
/// such run and the synthesised one (FACM with d̂ = d / FDOACM with the observer, the file's loop)
/// is used. Throws InputError when certify.run names no run of the file.
struct CertifiedRuns {
  int t1 = -1, t2 = -1;
  controllers::RunSpec synth1, synth2;
};
CertifiedRuns select_certified_runs(const controllers::Scenario& scenario, const CertifyParams& s);

/// T1.h1 and T1.h2 of one form for channel j: h1 = min{2c1 − k1²ω1 − b1²ωb, 2c3 − k3²ω3},
/// h2 = 2^v min{c2 − k2 n/(m+n) d31^{−m/n}, c4 − k4 n/(m+n) d32^{−m/n}} of Theorem 1 (27).
void t1_gain_rows(std::vector<Check>& out, CheckForm form, int j, const controllers::FacmGains& g,
                  const T1Constants& k, const std::string& extra_note);

/// A1.rate_bound of channel j: |ḋ_j| <= ϑ_j (Assumption 1), failing when d jumps on channel j.
void a1_rate_row(std::vector<Check>& out, int j, double vartheta, const std::vector<model::DisturbanceJump>& jumps,
                 const std::string& kind);

/// T2.P (35) and T2.Pi (34) of the printed Theorem 2 for the best P11.
void t2_printed_gain_rows(std::vector<Check>& out, const std::string& ch, const T2Channel& c, const T2Printed& pr,
                          const std::string& variant);

/// T2s.P, T2s.Pi and T2s.residual of the sound replacement (docs/proofs/theorem2.md). Their
/// premise, the decrease inequality, is T2s.direct (not among these rows).
void t2_sound_gain_rows(std::vector<Check>& out, const std::string& ch, const T2Channel& c, const T2Sound& so,
                        const CertifyParams& s, const std::string& variant);

/// What certify_conditions returns.
struct ConditionsResult {
  std::vector<Check> checks;  ///< the conditions on the gains, policy applied
  /// Every required row present holds. NOT a certificate: the required rows that need a
  /// simulation, a falsifier or the prover are not evaluated (`not_evaluated`).
  bool hold = false;
  std::vector<std::string> not_evaluated;  ///< ids the policy requires that these rows do not include
  Policy policy;
};

/// The rows of certify that are functions of the gains alone (T1.h1/h2 printed, A1.rate_bound,
/// T2.P, T2.Pi, T2s.P, T2s.Pi, T2s.residual, S.sampled_data, S.command_filter, S.other_law),
/// on the same runs certify would pick. Throws InputError as certify does.
ConditionsResult certify_conditions(const controllers::Scenario& scenario, const CertifyParams& params,
                                    const CertifyOptions& opts = {});

}  // namespace quadcert::proofs
