#include "proofs_numeric/certify_rows.h"
#include "proofs_numeric/theorem1_proof.h"
#include "proofs_numeric/interval.h"

#include "proofs_numeric/certify_conditions.h"

#include <fmt/format.h>

#include <random>

#include <algorithm>
#include <cmath>
#include <limits>

#include "proofs_numeric/settling_row.h"

namespace quadcert::proofs::certify_rows {

using controllers::Record;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kRefT1 = "Theorem 1, eq. (27)";
}  // namespace


std::string g4(double v) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.4g}", v);
}

Check direct_row(const std::string& id, const std::string& ch, CheckForm form, const std::string& ref,
                 const DirectCheckResult& r, const Box& box, const std::string& what,
                 const std::string& latex) {
  if (r.status == DirectStatus::kNumericalFailure)
    throw NumericalError(fmt::format("direct check {}[{}] ({}): {}", id, ch, form, r.message));
  if (r.status == DirectStatus::kVacuous) {
    // the stated set is empty: a claim on it says nothing, so not applicable, not "holds"
    Check c{id, ch, form, kNaN, kNaN, false, false, ref,
            "not applicable: " + what + " is an empty set: " + r.message +
                " (the box lies inside the claimed residual set; enlarge certify.box)",
            latex};
    c.evidence = CheckEvidence::kNotApplicable;
    return c;
  }
  Check c{id, ch, form, r.worst, -r.worst, r.status == DirectStatus::kHolds, false, ref, "", latex};
  c.evidence = c.holds ? CheckEvidence::kSampled : CheckEvidence::kRefuted;
  c.note = fmt::format("{}: max violation {} (sampled {}) at {}; {}", what, g4(r.worst), g4(r.worst_sampled),
                       r.where(box.names), r.message);
  if (c.holds) c.note += "; no violation found on the box (a falsifier, not a proof)";
  return c;
}

/// A row whose premise is refuted by its own direct check: it says nothing (holds = false).
void premise_refuted(Check& c, const std::string& premise_id) {
  c.holds = false;
  c.vacuous = false;
  c.evidence = CheckEvidence::kNotApplicable;
  c.margin = kNaN;
  c.ratio_to_simulation = kNaN;
  c.note = "not applicable: premise refuted by " + premise_id + " (its falsifier found a violation); was: " + c.note;
}

/// Theorem 1 direct-check box over y = (t, x1[3], e2[3], λ1[3], λ2[3], z[3]).
Box t1_box(const CertifyParams& s, double t0, double horizon, double theta, const Vec3d& zmax) {
  Box b;
  b.names = {"t", "phi", "theta", "psi", "e2_p", "e2_q", "e2_r", "lambda1_phi", "lambda1_theta", "lambda1_psi",
             "lambda2_p", "lambda2_q", "lambda2_r", "z_p", "z_q", "z_r"};
  b.lo = {t0, -s.box_phi, -theta, -s.box_psi};
  b.hi = {t0 + horizon, s.box_phi, theta, s.box_psi};
  for (int i = 0; i < 3; ++i) b.lo.push_back(-s.box_e2), b.hi.push_back(s.box_e2);
  for (int i = 0; i < 3; ++i) b.lo.push_back(-s.box_lambda1), b.hi.push_back(s.box_lambda1);
  for (int i = 0; i < 3; ++i) b.lo.push_back(-s.box_lambda2), b.hi.push_back(s.box_lambda2);
  for (int i = 0; i < 3; ++i) b.lo.push_back(-zmax[i]), b.hi.push_back(zmax[i]);
  return b;
}

T1Point eval_t1(const controllers::ClosedLoopParams& p, const std::vector<double>& y) {
  const Vec3d x1(y[1], y[2], y[3]), e2(y[4], y[5], y[6]), l1(y[7], y[8], y[9]), l2(y[10], y[11], y[12]),
      z(y[13], y[14], y[15]);
  return t1_true_field(p, y[0], x1, e2, l1, l2, z);
}

Check t1_invariant_domain_row(const CertifyParams& s, double theta_d_max, double c_top, const std::string& ref) {
  const Interval room = Interval(s.theta_max) - Interval(theta_d_max) - Interval(s.box_lambda1);
  const Interval c_theta = room.hi <= 0 ? Interval(0.0) : Interval(0.5) * sqr(max(room, Interval(0.0)));
  Check c{"T1s.invariant_domain", "all", CheckForm::kSound, c_theta.lo, c_theta.lo - c_top, c_theta.lo >= c_top, false, ref, "",
          R"(c_\theta=\tfrac12(\bar\theta-\max_t|\theta_d|-\bar\lambda_1)^2\ge c_{top}\ \Rightarrow\ \{V\le c_{top}\}\subset\{|\theta|\le\bar\theta\})"};
  c.evidence = c.holds ? CheckEvidence::kProved : CheckEvidence::kComputed;
  c.note = fmt::format(
      "the largest {{V <= c}} inside |θ| <= θ̄ = {} for every |λ1| <= {} is c_θ = ½(θ̄ − max|θd| − λ̄1)² = {} (max|θd| "
      "= {} rad, exact for the file's reference) vs the top of the proved set c_top = {}: {}",
      g4(s.theta_max), g4(s.box_lambda1), g4(c_theta.lo), g4(theta_d_max), g4(c_top),
      c.holds ? "the attitude domain follows from the invariance of {V <= c_top} (λ and z staying in the box remain "
                "assumptions, checked on the run)"
              : "NO sublevel set of this V inside the attitude domain contains the proved set, so |θ| <= θ̄ is an "
                "assumption checked on the run (T1s.domain), not a theorem (not required by the default policy)");
  return c;
}

double t1_identity_check(const controllers::ClosedLoopParams& analysis_loop, const Box& box, int samples,
                         unsigned seed) {
  std::mt19937_64 rng(seed);
  double worst = 0;
  std::vector<double> y(box.lo.size());
  for (int k = 0; k < samples; ++k) {
    for (std::size_t i = 0; i < y.size(); ++i)
      y[i] = std::uniform_real_distribution<double>(box.lo[i], box.hi[i])(rng);
    const T1Point q = eval_t1(analysis_loop, y);
    worst = std::max(worst, t1_identity_residual(analysis_loop.gains, Vec3d(y[1], y[2], y[3]), q));
  }
  return worst;
}

/// V̇_FDO has |z1|^{-1/2}: evaluate at |z1| >= 1e-300 (the limit z1 → 0 is −∞ for z2 ≠ 0).
double nonzero(double z1) { return std::abs(z1) < 1e-300 ? (z1 < 0 ? -1e-300 : 1e-300) : z1; }

std::string constants_text(const T1Constants& k, bool sound) {
  std::string s = fmt::format("ω1={}, ωb={}, ω3={}, d31={}, d32={}", g4(k.w1), g4(k.wb), g4(k.w3), g4(k.d31), g4(k.d32));
  if (sound) s += fmt::format(", ωc={}, ωl={}, ωz={}", g4(k.wc), g4(k.wl), g4(k.wz));
  return s;
}

const char* const kLatexRes = R"(V_{res}=\min\{\tfrac{\Delta}{(1-\theta)h_1},(\tfrac{\Delta}{(1-\theta)h_2})^{1/v}\},\ \Delta=\sup_t\Xi(t))";
const char* const kLatexSettle = R"(T\le\max\{\tfrac{\ln((\theta h_1V_0^{1-v}+h_2)/h_2)}{\theta h_1(1-v)},\tfrac{\ln((h_1V_0^{1-v}+\theta h_2)/(\theta h_2))}{h_1(1-v)}\}\ \ge T_{sim})";
const char* const kLatexDirect1 = R"(\max_{\text{box}}\ \dot V_1+h_1V_1+h_2V_1^{\frac{m+n}{2n}}-\Xi\le 0)";

/// The Theorem 1 rows of one form for channel j (printed or optimised).
void t1_channel_rows(std::vector<Check>& out, CheckForm form, int j, const controllers::FacmGains& g,
                     const T1Constants& k, const std::vector<Record>& recs, const controllers::ClosedLoopParams& ap,
                     const CertifyParams& s, double t0, double horizon, double V0, const std::string& extra_note) {
  const std::string ch = kChannel[j];
  const ChannelGains cg = ChannelGains::of(g, j);
  const T1Coefficients co = t1_printed_coefficients(cg, g.m, g.n, k);
  const double v = t1_exponent(g.m, g.n);
  t1_gain_rows(out, form, j, g, k, extra_note);
  // direct check of (27) on the true closed loop (d̂ = d: the theorem's hypothesis)
  const Box box = t1_box(s, t0, horizon, s.box_theta, Vec3d::Zero());
  const auto terms = [&](const std::vector<double>& y) {
    const T1Point q = eval_t1(ap, y);
    const double V = 0.5 * q.e1[j] * q.e1[j] + 0.5 * q.e2[j] * q.e2[j];
    const double Vd = q.e1[j] * q.e1_dot[j] + q.e2[j] * q.e2_dot[j];
    return T1Terms{Vd, co.h1 * V, co.h2 * std::pow(V, v), t1_printed_xi(cg, g.m, g.n, k, q.lambda1[j], q.lambda2[j])};
  };
  DirectCheckParams dp = s.direct;
  dp.seed = s.direct.seed + 17u * static_cast<unsigned>(j) + (form == CheckForm::kPrinted ? 0u : 1000u);
  const auto r = maximise_violation([&](const std::vector<double>& y) { return terms(y).relative(); }, box, dp);
  Check row = direct_row("T1.direct", ch, form, kRefT1, r, box,
                         "relative violation (V̇1 + h1V1 + h2V1^v − Ξ)/(|V̇1| + |h1|V1 + |h2|V1^v + Ξ) on the true loop "
                         "(ė1 = r1 + A(x1)(e2 + λ2), not r1), d̂ = d",
                         kLatexDirect1);
  if (!r.argmax.empty()) row.note += fmt::format("; absolute violation there {}", g4(terms(r.argmax).absolute()));
  const double delta = sup_over(
      recs, [&](const Record& rec) { return t1_printed_xi(cg, g.m, g.n, k, rec.lambda1[j], rec.lambda2[j]); });
  const PracticalBound b = lemma4_bound(co.h1, co.h2, v, delta, s.lemma4_theta, V0);
  Check res{"T1.residual", ch, form, b.applicable ? b.residual : kNaN, kNaN, b.applicable, false,
            "Theorem 1, eq. (27) with Lemma 4", "", kLatexRes};
  res.margin = res.value;
  res.evidence = b.applicable ? CheckEvidence::kSampled : CheckEvidence::kNotApplicable;
  res.note = b.applicable ? fmt::format("Δ = sup Ξ along the simulated run = {}; residual set V1 <= {} (|e| <= {})",
                                        g4(delta), g4(b.residual), g4(std::sqrt(2 * b.residual)))
                          : fmt::format("Δ = {}; no residual set: h1 > 0 and h2 > 0 are needed", g4(delta));
  Check st = settling_check("T1.settling_bound", ch, form, b, recs, j, horizon, kLatexSettle);
  if (row.evidence == CheckEvidence::kRefuted) {
    premise_refuted(res, "T1.direct");
    premise_refuted(st, "T1.direct");
  }
  out.push_back(res);
  out.push_back(st);
  out.push_back(row);
}


}  // namespace quadcert::proofs::certify_rows
