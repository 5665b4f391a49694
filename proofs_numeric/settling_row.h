// The certificate row of a Theorem-1 settling bound compared with the simulation (certify.cc's
// T1.settling_bound, T1s.settling_bound), and the grading rule for bounds contradicted by the
// simulation: a bound the simulation contradicts fails (holds = false, evidence
// refuted) and is never graded vacuous, even when the initial state is inside the residual set
// (then the bound claims T = 0, and a run that leaves the set and re-enters later, or never
// re-enters, contradicts it).
#pragma once

#include <string>
#include <vector>

#include "controllers/simulation.h"
#include "proofs_numeric/certificate.h"
#include "proofs_numeric/lemmas.h"

namespace quadcert::proofs {

/// V1 = ½‖e1‖² + ½‖e2‖² of channel j, or of all three channels (j < 0), at a record.
double v1_of(const controllers::Record& r, int j);

/// The Lemma-4 bound T (from V0 = V1 at the first record) against the simulated time after which
/// V1 stays inside V <= max(V_res, 1e-6·V0):
///   T \ge T_{sim} holds; T < T_sim (or the run still outside at the horizon while T < horizon)
///   is CONTRADICTED: holds = false, evidence refuted, vacuous = false;
///   V0 <= V_res with the bound not contradicted is VACUOUS: it holds trivially (holds = true, the
///   best case; it measures no convergence time).
/// margin = T − T_sim (T − horizon when the run never settles).
Check settling_check(const std::string& id, const std::string& ch, CheckForm form, const PracticalBound& b,
                     const std::vector<controllers::Record>& recs, int j, double horizon, const std::string& latex);

/// A row whose bound the simulation contradicts fails, not vacuous: holds = false, vacuous = false,
/// evidence refuted (the note already says CONTRADICTED). Every bound-vs-simulation row of certify
/// goes through this.
void grade_contradicted(Check& c);

}  // namespace quadcert::proofs
