// The building blocks of certify's rows (proofs_numeric/certify.cc): the row of a direct check
// (falsifier), a row whose premise its direct check refuted, the Theorem-1 direct-check box and
// the terms of (27) at a point, and the per-channel Theorem-1 rows of the printed and optimised
// forms (T1.h1, T1.h2, T1.residual, T1.settling_bound, T1.direct).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "controllers/closed_loop.h"
#include "controllers/simulation.h"
#include "proofs_numeric/certificate.h"
#include "proofs_numeric/certify.h"
#include "proofs_numeric/direct_check.h"
#include "proofs_numeric/theorem1.h"

namespace quadcert::proofs::certify_rows {

/// A number for a note: 4 significant digits, "n/a" for NaN, "inf"/"-inf".
std::string g4(double v);

/// The row of a direct check: holds (sampled) when no violation was found, refuted otherwise,
/// vacuous when the box lies inside the claimed residual set. Throws NumericalError when the
/// falsifier could not run.
Check direct_row(const std::string& id, const std::string& ch, CheckForm form, const std::string& ref,
                 const DirectCheckResult& r, const Box& box, const std::string& what, const std::string& latex);

/// A row whose premise is refuted by its own direct check: it says nothing (holds = false).
void premise_refuted(Check& c, const std::string& premise_id);

/// The terms of a Theorem-1 direct check at one point: V̇ + h1 V + h2 V^v − Ξ <= 0 is claimed.
/// `relative()` divides by |V̇| + |h1 V| + |h2 V^v| + Ξ, so it lies in [−1, 1] and is 0 only where
/// the claim is tight: unnormalised, the maximum is the trivial 0 at e = λ = z = 0 (every term
/// vanishes there) and says nothing about how much slack the inequality has elsewhere.
struct T1Terms {
  double vdot, h1v, h2v, xi;
  double absolute() const { return vdot + h1v + h2v - xi; }
  double relative() const {
    const double d = std::abs(vdot) + std::abs(h1v) + std::abs(h2v) + std::abs(xi);
    return d > 0 ? absolute() / d : absolute();
  }
};

/// Theorem 1 direct-check box over y = (t, x1[3], e2[3], λ1[3], λ2[3], z[3]).
Box t1_box(const CertifyParams& s, double t0, double horizon, double theta, const Vec3d& zmax);

/// The true closed-loop field of Theorem 1 at a point y of t1_box.
T1Point eval_t1(const controllers::ClosedLoopParams& p, const std::vector<double>& y);
/// T1s.invariant_domain (theorem1.md §8, "the domain"): on {V <= c}, |θ − θd − λ1,θ| = |e1,θ| <= (2c)^{1/2},
/// so {V <= c} lies in |θ| <= θ̄ for every |λ1| <= λ̄1 and every t iff
///   c <= c_θ = ½ max(0, θ̄ − max_t|θd| − λ̄1)²   (equality on the e1,θ axis).
/// The row holds (evidence proved: outward-rounded) when c_θ >= c_top, the top of the proved set.
Check t1_invariant_domain_row(const CertifyParams& s, double theta_d_max, double c_top, const std::string& ref);

/// Step (i) of the proof of T1s.direct (theorem1_proof.h): the largest t1_identity_residual at
/// `samples` uniform points of t1_box (deterministic for a seed).
double t1_identity_check(const controllers::ClosedLoopParams& analysis_loop, const Box& box, int samples,
                         unsigned seed);

/// V̇_FDO has |z1|^{-1/2}: evaluate at |z1| >= 1e-300 (the limit z1 → 0 is −∞ for z2 ≠ 0).
double nonzero(double z1);

/// "ω1=…, ωb=…, …" of the Theorem-1 constants (with ωc, ωl, ωz for the sound form).
std::string constants_text(const T1Constants& k, bool sound);

/// LaTeX of the residual set and of the Lemma-4 settling bound (the HTML report shows them).
extern const char* const kLatexRes;
extern const char* const kLatexSettle;

/// The Theorem 1 rows of one form (printed or optimised) for channel j.
void t1_channel_rows(std::vector<Check>& out, CheckForm form, int j, const controllers::FacmGains& g,
                     const T1Constants& k, const std::vector<controllers::Record>& recs,
                     const controllers::ClosedLoopParams& ap, const CertifyParams& s, double t0, double horizon,
                     double V0, const std::string& extra_note);

}  // namespace quadcert::proofs::certify_rows
