// The sound Theorem-1 rows of the certificate (docs/proofs/theorem1.md), one family of
// proofs_numeric/certify.cc: T1s.domain, T1s.h1, T1s.h2, T1s.residual, T1s.settling_bound; the
// comparison-lemma rows T1s.settling_comparison and T1s.exponential_phase with their envelope
// plot; T1s.direct (the falsifier and the interval proof of the premise); T1s.invariant_domain.
// t1_sound_rows() appends them in the certificate's order; its steps are public so that each is
// tested on its own (tests/proofs_numeric/certify_t1_sound_test.cc).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "controllers/closed_loop.h"
#include "controllers/simulation.h"
#include "proofs_numeric/bound_series.h"
#include "proofs_numeric/certificate.h"
#include "proofs_numeric/certify.h"
#include "proofs_numeric/certify_hints.h"
#include "proofs_numeric/comparison_bound.h"
#include "proofs_numeric/theorem1.h"
#include "proofs_numeric/theorem1_proof.h"

namespace quadcert::proofs {

/// What the sound Theorem-1 rows take from certify(): its resolved settings and the Theorem-1 run.
/// Non-owning: every reference outlives the call.
struct T1SoundInputs {
  const CertifyParams& s;                           ///< certify's resolved settings
  const controllers::ClosedLoopParams& loop;        ///< the run's loop (gains, reference)
  const controllers::ClosedLoopParams& analysis;    ///< t1_analysis_loop(loop): the field (27) is checked on
  const std::vector<controllers::Record>& records;  ///< the simulated run
  bool with_z = false;                              ///< the law uses d̂ ≠ d (z = d − d̂ enters Ξ)
  double t0 = 0, horizon = 0;                       ///< the run's start and length, s
  std::string run_note;                             ///< " (trajectory: <label>)", for the plot's title
};

/// Step 1, what the premise (27)-sound is built from. θ = min(θ̄, certify.box.theta), rad;
/// a = ‖A(x1)‖₂ bound on |θ| <= θ̄; the run's sup |θ| (rad) and sup |d − d̂| per channel (rad/s²);
/// V0 = V(0) of V = Σ_j(½e1_j² + ½e2_j²), rad²; the sound constants that minimise V_res·max(1, T/horizon).
struct T1SoundBasis {
  double theta = 0, a = 1, max_theta = 0;
  Vec3d zmax = Vec3d::Zero();
  double V0 = 0;
  T1Optimum opt;
};
T1SoundBasis t1s_basis(const T1SoundInputs& in);

/// Step 2: appends T1s.domain (simulated), T1s.h1, T1s.h2, T1s.residual (sampled) and
/// T1s.settling_bound (Lemma 4), in that order.
void t1s_premise_rows(const T1SoundInputs& in, const T1SoundBasis& b, std::vector<Check>& checks);

/// Step 3: the interval proof of the premise (proofs_numeric/theorem1_proof.h, theorem1.md §8) on
/// {V_res <= V <= c_top}, c_top = max(V0, V_res), with the box's λ bounds and the run's |d − d̂|.
struct T1PremiseProof {
  T1ProofResult result;  ///< the prover's answer (its message says "not run: …" when degenerate)
  bool attempted = false;   ///< the prover ran (the bound applies, h1 > 0, V_res > 0, not degenerate)
  bool degenerate = false;  ///< V0 <= V_res: the set is the single level V = V_res, not run
  bool proved = false;      ///< proved, the run stays in the proved set and step (i)'s identity holds
  double c_top = 0;         ///< the top of the proved set, rad²
  double identity = std::numeric_limits<double>::quiet_NaN();  ///< step (i): largest relative residual
  std::string scope;        ///< why the proved set covers the run (or does not)
};
T1PremiseProof t1s_prove_premise(const T1SoundInputs& in, const T1SoundBasis& b);

/// Step 4: one comparison-lemma row: the validated time `cb` to reach V <= target against the
/// simulated entry. Contradicted by the run → fails; V0 <= target → vacuous (holds trivially, the
/// best case); the run leaving |θ| <= θ̄ → fails; not applicable without h1, h2 > 0 or a validated cb.
Check t1s_bound_row(const T1SoundInputs& in, const T1SoundBasis& b, const T1PremiseProof& pf, const std::string& id,
                    const ComparisonBound& cb, double target, const std::string& what, const std::string& latex);

/// Step 4 for both rows: appends T1s.settling_comparison and T1s.exponential_phase (always two
/// rows) and, when the first applies and V0 > V_res, its envelope to `series`.
void t1s_comparison_rows(const T1SoundInputs& in, const T1SoundBasis& b, const T1PremiseProof& pf,
                         std::vector<Check>& checks, std::vector<BoundSeries>& series);

/// Step 5: T1s.direct, the falsifier of (27)-sound on the true loop; with the premise proved its
/// value is the proved bound, and its note says what the proof excludes.
Check t1s_direct_row(const T1SoundInputs& in, const T1SoundBasis& b, const T1PremiseProof& pf);

/// Every sound Theorem-1 row, appended in the certificate's order; a refuted T1s.direct makes the
/// rows resting on it (residual, settling, comparison, exponential phase) say nothing. Fills the
/// hints' T1s fields.
void t1_sound_rows(const T1SoundInputs& in, std::vector<Check>& checks, std::vector<BoundSeries>& series,
                   HintContext& hints);

}  // namespace quadcert::proofs
