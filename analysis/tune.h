// Gain tuning against the sound certificate (`quadcert tune`).
//
// The problem. x = the free gains (paths of the file, configs/param_path.h; a path without an
// index is one value shared by the three channels) together with the certificate's own free
// constants that the closed-form rows depend on — Theorem 1's Young weights and Lemma-3 constants
// (ω1, ωb, ω3, ωc, ωl, ωz, d31, d32) and Theorem 2's (P11, r0) per channel — so the search may
// move the Lyapunov certificate with the gains:
//
//   optimise  f(x)                      (the objective, below)
//   s.t.      g_i(x) >= μ · s_i          every entry of the smooth certificate rows (below)
//             lo <= x <= hi               (the tune.free bounds; the constants: [1e-3, 1e3],
//                                          r0 ∈ [1e-3, 1 − 1e-6])
//
// g: the entries whose minima are the rows T1s.h1 and T1s.h2 (theorem1.h, per channel, two
// entries each — the min is split into one constraint per entry, which makes it smooth), T2s.P
// (det P = 2P11 − a1² > 0) and T2s.Pi (λmin of Π_s(r) at r ∈ {r0, 1} for both signs of the
// cross term, which is the exact min over [r0, 1]: proofs_numeric/certificate_functions.h).
// μ = tune.margin; s_i = max(1, |g_i(x_file)|) (relative margins: the entries differ in scale by
// 10⁴).
//
// Method, and why:
//  - Stage 1, smooth (Ipopt): the closed-form rows are smooth functions of x; Ipopt gets their
//    exact gradients from forward-mode AD (Eigen's AutoDiffScalar over the templated row
//    functions of proofs_numeric/certificate_functions.h) and a limited-memory Hessian. Multi-
//    start: start 0 is the file's gains, the others a seeded Sobol design in the log box, run in
//    parallel over --jobs (bit-identical for any jobs).
//  - Random search on the same number of function evaluations as all Ipopt starts together,
//    reported beside it (tune.json "random_search").
//  - Stage 2, outer acceptance loop (derivative-free, because these rows are simulated, sampled or
//    proved on boxes and have no derivatives to give): the Stage-1 solutions in order of objective
//    are re-certified by proofs::certify (the same code path as `quadcert certify`) and simulated
//    on the file's scenario: accepted when certified under the policy, peak |u_j| <=
//    (1 − u_margin)·u_max_j, ISE <= max_ise_ratio · ISE(file's gains) and the `margins:` spec (when
//    the file has one) holds. A rejected candidate is pulled back towards the file's gains
//    (x_file + t(x* − x_file), t halved, `backtracks` times) — the file's gains are the end of that
//    segment, so a file that certifies already always yields an accepted candidate. After the
//    first accepted t < 1, `refine` bisections between t and the rejected 2t move it outward.
//  - Objective "ise" is itself simulated: Stage 1 then minimises the ISE by Nelder–Mead in the
//    log box with the smooth rows as an exact penalty (derivative-free: the ISE has no gain
//    derivative here), then Stage 2 as above.
#pragma once

#include <cstdint>
#include <optional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "common/errors.h"
#include "analysis/tune_params.h"
#include "proofs_numeric/certificate.h"

namespace quadcert::analysis {

/// One constraint of the tune problem, before and after.
struct TuneConstraint {
  std::string id;       ///< the certificate row, e.g. "T1s.h1", "T2s.Pi", "S.authority", "ise"
  std::string channel;  ///< "p", "q", "r", "all"
  std::string entry;    ///< which entry of the row ("e1", "r0,+", …; "" for whole rows)
  double before = 0, after = 0;  ///< margins (>= 0 holds); NaN: not computable
  bool smooth = false;  ///< a Stage-1 constraint (else checked by Stage 2 only)
  proofs::CheckEvidence evidence = proofs::CheckEvidence::kComputed;  ///< the certificate row's
  /// The verdicts, for the rows whose margin is not a number (a certificate row without one,
  /// e.g. S.sampled_data or T2s.residual without a target; a vacuous row is false). Where the
  /// margin is a number, holding is margin >= 0 (holds()).
  bool holds_before = false, holds_after = false;
  bool holds(bool after) const {
    const double m = after ? this->after : before;
    return m == m ? m >= 0 : (after ? holds_after : holds_before);
  }
};

/// One Ipopt start (or the Nelder–Mead run for "ise").
struct TuneStart {
  int index = 0;
  std::string status;  ///< Ipopt's return status
  int iterations = 0, evaluations = 0;
  double objective = 0;  ///< NaN when infeasible
  bool feasible = false;
};

/// One Stage-2 trial.
struct TuneTrial {
  int candidate = 0;  ///< Stage-1 solution (rank by objective)
  double t = 1;       ///< pull-back fraction: x_file + t(x* − x_file)
  bool accepted = false;
  std::string reason;  ///< "" or the first failing acceptance test with its margin
};

struct TuneResult {
  enum class Status {
    kTuned,          ///< an accepted candidate: tuned.yaml certifies (exit 0)
    kNotCertifiable, ///< nothing accepted within the bounds (exit 1; `closest` says how close)
  };
  Status status = Status::kNotCertifiable;
  std::string message;
  TuneObjective objective = TuneObjective::kMargin;
  double objective_before = 0, objective_after = std::numeric_limits<double>::quiet_NaN();  ///< after: NaN when not tuned
  std::vector<TuneVariable> variables;  ///< the free gains
  std::vector<double> gains_before, gains_after;  ///< in `variables` order
  std::vector<TuneConstraint> constraints;
  std::string closest;  ///< kNotCertifiable: the constraint closest to holding, and by how much
  std::vector<TuneStart> starts;
  std::vector<TuneTrial> trials;
  double random_search_best = 0;  ///< best feasible objective of random search (NaN: none)
  int random_search_evaluations = 0;
  double wall_seconds = 0;
  /// certificate_after: of tuned.yaml (empty: no candidate was accepted, nothing to certify)
  std::vector<proofs::Check> certificate_before, certificate_after;
  /// The "after" numbers are of the accepted candidate; NaN (JSON null) when none was accepted.
  double ise_before = 0, ise_after = std::numeric_limits<double>::quiet_NaN();  ///< rad²·s, the file's first run
  double peak_u_before = 0, peak_u_after = std::numeric_limits<double>::quiet_NaN();  ///< max_j peak|u_j|/u_max_j
  std::string tuned_yaml;  ///< the complete tuned parameter file (kTuned; header included)
  std::string source_file;  ///< the file tuned (path as given)
};

// The whole command (parameter file in, TuneResult out: path resolution, Stage 2, tuned.yaml)
// is studies/tune.h's run_tune, beside run_sweep, because it parses candidate files
// (configs/ depends on analysis/, not the other way round).

}  // namespace quadcert::analysis
