// Margins as certificate rows, so that margins are gateable: `certify.require` (and
// `--require`) may name rows M.<margin> (M.disturbance, M.sampling_period, …, the names of
// analysis/margins.h) whose thresholds the file states (`margins.thresholds:`), so that a CI job
// fails when a parameter change eats a margin.
//
// Row M.k, with v^* the margin measured by scan + bisection (analysis/margins.h; v_pass, the end
// of the bracket [v_pass, v_fail] where the spec still holds) and τ the threshold:
//   larger is better  (disturbance, manoeuvre, effectiveness_hi, input_delay, sampling_period,
//                      inertia_*_hi):   margin = v^* − τ,  holds iff v^* ≥ τ;
//   smaller is better (torque_limit, effectiveness_lo, inertia_*_lo):  margin = τ − v^*,
//                      holds iff v^* ≤ τ.
// Using v_pass (not the bracket's middle) is conservative: a threshold inside the bracket fails.
// No edge up to the scan's limit: v^* = limit (a bound on the margin, the row holds for any
// admissible τ); the spec failing at the file's value already: value NaN, the row fails.
// Evidence of every row: `simulated` (a finite scan and bisection of simulations).
//
// proofs::certify (proofs_numeric/) cannot call analysis, so the combination lives here:
// certify_with_margins runs proofs::certify on the policy without its M tokens, computes only the
// margins that have thresholds, appends their rows and applies the whole policy to all rows.
#pragma once

#include <array>
#include <optional>

#include <string>
#include <string_view>
#include <vector>

#include "analysis/margins.h"
#include "analysis/margin_checks_params.h"
#include "analysis/reach_study.h"
#include "proofs_numeric/certify.h"

namespace quadcert::analysis {

/// The margins part of certification: which run, how the margins are measured, the thresholds.
struct MarginGate {
  std::string controller;        ///< the run (controller name; "" = the first run), as `quadcert margins`
  MarginsParams params;          ///< spec, scan, tolerance, jobs (params.margins is ignored)
  MarginThresholds thresholds;   ///< rows exist for these only
  std::string thresholds_field = "margins.thresholds";  ///< where the file states them (for messages)
  /// kSimulated (rows take the simulated edge) or kProved (the tube's proved edge; params.proved
  /// must be set, analysis/margin_proof.h).
  proofs::CheckEvidence evidence = proofs::CheckEvidence::kSimulated;
};

/// The hint of a failing M row (value v* against threshold τ, the margin's unit): what the row
/// needs and what usually moves it — text only, no derivative (a simulated margin would cost two
/// more scans per parameter), and it says so.
proofs::Hint margin_hint(MarginKind kind, double value, double tau, const std::string& unit);

/// The certificate row M.<kind> of one measured margin against threshold `tau` (with its hint
/// when it fails).
proofs::Check margin_check(const MarginResult& r, double tau, const MarginSpec& spec, const std::string& run_label,
                           const BisectionParams& scan);

/// The row M.<kind> with evidence `proved` (margins.evidence: proved): the value is the proved
/// edge r.proved->edge (undecided, failing, when the nominal loop is not proved or the search met
/// a contradiction); the note gives the proved search and the simulated side.
proofs::Check proved_margin_check(const MarginResult& r, double tau, const MarginSpec& spec, const std::string& run_label,
                                  const BisectionParams& scan);

/// The scan compute_margins uses for kind k under `mp` (default_scan or the override).
BisectionParams margin_scan(MarginKind k, const MarginsParams& mp);

/// The problems of the policy tokens (`field`: "certify.require" or "--require"): a token
/// naming an M row must name a margin (M.disturbance, or a prefix M.inertia_*, channel "all" or
/// none) that has a threshold; a token naming an R row (the reachable tube's, studies/certify.h)
/// must name one of reach_row_families() (or R.*), channel p/q/r/all; every other token must name a
/// check of proofs::known_check_ids().
Problems validate_policy_tokens(const std::vector<std::string>& tokens, const MarginThresholds& th,
                                const std::string& field, const std::string& thresholds_field);

/// True when a policy token ("M.x", "-M.x", "M.*:all") concerns only margin rows.
bool is_margin_token(const std::string& token);
/// True for a token (with or without the leading '-') naming reachable-tube rows: R.…
bool is_reach_token(const std::string& token);
/// The row families of the reachable tube: R.peak_error, R.settle, R.attitude_domain, R.torque, R.observer.
const std::vector<std::string>& reach_row_families();

struct CertifyWithMargins {
  proofs::CertifyResult result;      ///< every row (the theorems' and M.*), verdict, summary, policy
  std::optional<MarginsResult> margins;  ///< the margins computed (none without thresholds)
  std::optional<ReachStudyResult> reach;  ///< the reachable tube (studies/certify.h; none without reach:)
};

/// proofs::certify on the scenario plus one row per margin with a threshold (see above); the
/// policy (opts.require, else params.policy) applies to all rows. Throws InputError before any
/// computation for every bad token at once (an M token naming no margin, or a margin without a
/// threshold, with the field to set) and for bad margins settings; NumericalError as certify.
CertifyWithMargins certify_with_margins(const controllers::Scenario& scenario, const proofs::CertifyParams& params,
                                        const proofs::CertifyOptions& opts, const MarginGate& gate);

}  // namespace quadcert::analysis
