// `quadcert certify` of a loaded parameter file: the theorems' checks (proofs::certify with the
// `certify:` section), the gateable margin rows M.<margin> of `margins.thresholds:`
// (analysis/margin_checks.h), measured with the `margins:` section's spec and scan, and — when
// the file has a `reach:` section with `certify: true` (its default) — the rows R.* of the
// reachable tube (analysis/reach_study.h, docs/proofs/reach.md). The one entry point of
// `quadcert certify`, `quadcert reproduce`, `quadcert sweep` and the Python module, so their
// certificates agree.
#pragma once

#include "analysis/attainable_moments.h"
#include "analysis/margin_checks.h"
#include "analysis/reach_study.h"
#include "configs/config.h"

namespace quadcert::studies {

/// The result of `quadcert certify`: the certificate (theorem, margin M.* and reach R.* rows,
/// verdict, policy) with the margins and the tube it measured. It is analysis's
/// CertifyWithMargins, named here by the study's convention (XResult run_x): the type lives in
/// analysis/ because analysis::certify_with_margins fills its first two members.
using CertifyResult = analysis::CertifyWithMargins;

/// Reads the margins settings (read_margins) and runs analysis::certify_with_margins, then adds
/// the reach rows (add_reach_rows). Throws InputError / NumericalError as those do.
CertifyResult run_certify(const config::Config& cfg, const proofs::CertifyOptions& opts = {});

/// The study's rows as certificate rows (form "tube"), channel p/q/r from the row's [j] ("all"
/// without). Under the default policy R.peak_error, R.settle and R.attitude_domain are required
/// (they are the study's verdict) and R.torque, R.observer informative; under an explicit policy
/// (`--require` or certify.require) r.policy's tokens decide (R.*, R.peak_error:q, -R.settle,
/// all, none). Evidence `proved` when the tube reached the horizon, `not_applicable` when it
/// stopped (the row then says nothing and fails if required). The verdict and failed summary
/// are recomputed.
void add_reach_rows(const analysis::ReachStudyResult& st, const std::string& run_label, bool default_policy,
                    proofs::CertifyResult& r);

/// Appends G.attitude_band (proofs::attitude_band_row: the certificate's best guarantee — the
/// tube's R.peak_error when completed, else Theorem 1's residual — against the spec band), under
/// r.policy (the default requires it: it is a sound row), and recomputes the verdict.
void add_attitude_band_row(double lambda1_bound, double band, proofs::CertifyResult& r);

/// Appends S.producible when the file has `motors:` (without it certify would ignore them and could certify
/// a u_max box the rotors produce only 0.339 of): the largest scale s* of the box [−u_max, u_max]
/// inside the rotors' attainable moment set at hover, holds iff s* >= 1 (evidence computed: a
/// convex hull in floating point). Under r.policy (a sound row: required by default).
void add_producible_row(const analysis::MotorsParams& motors, const Vec3d& u_max, proofs::CertifyResult& r);

}  // namespace quadcert::studies
