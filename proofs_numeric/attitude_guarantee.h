// What a certificate guarantees about the attitude, in the pilot's terms (a certificate
// whose only guarantee is |(e1, e2)| <= 1.33 rad says nothing a pilot can use, and certify must
// say so). One sentence for the first line of `certify`'s output, certificate.json and the
// report, from the certificate's own rows.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "proofs_numeric/certificate.h"

namespace quadcert::proofs {

struct AttitudeGuarantee {
  /// Theorem 1 (sound form): eventually V <= V_res, so |x1_j − x1d_j| <= |e1_j| + |λ1_j|
  /// <= \sqrt{2 V_res} + λ̄1 by (10) (NaN: T1s.residual not applicable).
  double theorem1 = 0;
  std::optional<CheckEvidence> theorem1_evidence;  ///< T1s.residual's evidence (sampled: Δ from the run); none: no row
  /// The reachable tube (R.peak_error, per channel p, q, r; empty without reach rows): sup
  /// |x1_j − x1d_j| after `tube_after` s over every start and disturbance of the class — the
  /// rows' values when the tube was completed (proved, or refuted: the band was too tight, the
  /// bound holds), NaN when it stopped (not_applicable).
  std::vector<double> tube;
  std::optional<CheckEvidence> tube_evidence;  ///< proved once an R.peak_error row bounds the error; none: no tube
  std::string tube_after;  ///< "t = 2 s" (from the rows' claim)
  double band = 0;         ///< metrics.settle_band, rad: the file's own spec band to compare with
  std::string text;        ///< the sentence
};

/// The guarantee of `checks` (a certificate), with λ̄1 = certify.box_lambda1 (the bound on |λ1|
/// the Theorem 1 proof assumes) and the file's settle band.
AttitudeGuarantee attitude_guarantee(const std::vector<Check>& checks, double lambda1_bound, double band);

/// The row G.attitude_band (form sound, so the default policy requires it): the guarantee fits
/// the file's spec band (the verdict must be about what the gains guarantee, not about
/// where the run starts),
///   \sup_{t \ge T}|x_{1,j}(t) − x_{1d,j}(t)| \le b_j \quad j = p, q, r,
/// with the best bound the certificate has: the reachable tube's R.peak_error[j] when the tube
/// was completed (evidence proved: every start and disturbance of the class, T = reach.settle_by,
/// b_j = the row's band), else Theorem 1's \sqrt{2V_{res}} + λ̄1 from T1s.residual (evidence that
/// row's, T = "eventually", b = metrics.settle_band). value = the largest bound (rad), margin =
/// min_j (b_j − bound_j); not_applicable (fails) when neither bound exists. A failing row's hint
/// says whether any gain can fix it (λ̄1 alone at or above the band: no).
Check attitude_band_row(const std::vector<Check>& checks, double lambda1_bound, double band);

}  // namespace quadcert::proofs
