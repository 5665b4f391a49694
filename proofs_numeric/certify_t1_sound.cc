#include "proofs_numeric/certify_t1_sound.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/reference.h"
#include "proofs_numeric/certify_rows.h"
#include "proofs_numeric/settling_row.h"

namespace quadcert::proofs {

using controllers::Record;
using namespace certify_rows;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::string kRef = "Theorem 1, sound replacement of (27) (docs/proofs/theorem1.md)";
// rounding of a sum of O(10) terms of size <= |V̇|: far below 1e-9; a dropped term is O(1)
constexpr double kIdentityTol = 1e-9;

// The ODE of the comparison lemma on the premise the rows rest on: h1ᵖ when it is proved.
ComparisonOde comparison_ode(const T1SoundInputs& in, const T1SoundBasis& b, const T1PremiseProof& pf) {
  const auto& co = b.opt.coefficients;
  return ComparisonOde{pf.proved ? pf.result.h1_proved : co.h1, co.h2, t1_exponent(in.loop.gains.m, in.loop.gains.n),
                       b.opt.delta};
}
}  // namespace

T1SoundBasis t1s_basis(const T1SoundInputs& in) {
  const CertifyParams& s = in.s;
  T1SoundBasis b;
  b.theta = std::min(s.theta_max, s.box_theta);
  b.a = a_norm(s.theta_max);
  for (const Record& r : in.records) {
    b.max_theta = std::max(b.max_theta, std::abs(r.x1[1]));
    b.zmax = b.zmax.cwiseMax((r.d - r.dhat).cwiseAbs());
  }
  b.V0 = v1_of(in.records.front(), -1);
  b.opt = optimise_t1_sound(in.loop.gains, b.a, in.with_z, in.records, s.lemma4_theta, b.V0, in.horizon);
  return b;
}

void t1s_premise_rows(const T1SoundInputs& in, const T1SoundBasis& basis, std::vector<Check>& checks) {
  const CertifyParams& s = in.s;
  const T1Optimum& opt = basis.opt;
  const double max_theta = basis.max_theta, a = basis.a;
  const bool with_z = in.with_z;
  const auto& co = opt.coefficients;
  const std::string& ref = kRef;
  checks.push_back({"T1s.domain", "all", CheckForm::kSound, max_theta, s.theta_max - max_theta, max_theta <= s.theta_max, false,
                    ref,
                    fmt::format("max |θ| along the run = {} rad <= θ̄ = {} rad, where ‖A(x1)‖₂ <= {}", g4(max_theta),
                                g4(s.theta_max), g4(a)),
                    R"(\sup_t|\theta(t)|\le\bar\theta,\ \|A(x_1)\|_2\le\sqrt{1+\sin\bar\theta}/\cos\bar\theta)"});
  checks.back().evidence = max_theta <= s.theta_max ? CheckEvidence::kSimulated : CheckEvidence::kRefuted;
  checks.push_back({"T1s.h1", "all", CheckForm::kSound, co.h1, co.h1, co.h1 > 0, false, ref,
                    fmt::format("min over channels of min{{2c1 − k1²ω1 − b1²ωb − aωc − aωl, 2c3 − k3²ω3 − a/ωc{}}} "
                                "= min{{{}, {}}} with a = {}, {}",
                                with_z ? " − ωz" : "", g4(co.h1_e1), g4(co.h1_e2), g4(a),
                                constants_text(opt.constants, true)),
                    R"(h_1^s=\min_j\min\{2c_1-k_1^2\omega_1-b_1^2\omega_b-a\omega_c-a\omega_l,\;2c_3-k_3^2\omega_3-a/\omega_c-\omega_z\}>0)"});
  checks.push_back({"T1s.h2", "all", CheckForm::kSound, co.h2, co.h2, co.h2 > 0, false, ref,
                    fmt::format("2^v·min over channels {{{}, {}}}", g4(co.h2_e1), g4(co.h2_e2)),
                    R"(h_2^s=2^{v}\min_j\min\{c_2-k_2\tfrac{n}{m+n}d_{31}^{-m/n},c_4-k_4\tfrac{n}{m+n}d_{32}^{-m/n}\}>0)"});
  const auto& b = opt.bound;
  Check res{"T1s.residual", "all", CheckForm::kSound, b.applicable ? b.residual : kNaN, kNaN, b.applicable, false, ref, "",
            kLatexRes};
  res.margin = res.value;
  res.evidence = b.applicable ? CheckEvidence::kSampled : CheckEvidence::kNotApplicable;
  res.note = fmt::format(
      "V = Σ_j(½e1²+½e2²); Δ = sup Ξ^s along the run = {}{}; residual set V <= {} (|(e1,e2)| <= {}); objective: "
      "smallest V_res·max(1, T/horizon) over (ω1, ωb, ω3, ωc, ωl, ωz, d31, d32), {} evaluations",
      g4(opt.delta), with_z ? " (includes |d − d̂|²/(2ωz))" : "", g4(b.residual), g4(std::sqrt(2 * b.residual)),
      opt.evals);
  checks.push_back(res);
  Check st = settling_check("T1s.settling_bound", "all", CheckForm::kSound, b, in.records, -1, in.horizon, kLatexSettle);
  st.ref = ref;
  if (max_theta > s.theta_max) {
    st.holds = false;
    st.note += "; not valid: the run leaves the domain |θ| <= θ̄";
  }
  checks.push_back(st);
}

// The comparison-lemma bounds (docs/proofs/theorem1.md §7) on the same premise (27)-sound with the
// same Δ: the validated time for v̇ = −h1v − h2v^ν + Δ from V0 to V_res, and the exponential phase
// ln(V0/V_res)/(θh1). The ODE integration is validated (interval sums); Δ, θ̄ come from the run, so
// the evidence is simulated when the premise is proved, sampled otherwise. The interval proof of
// the premise (proofs_numeric/theorem1_proof.h, theorem1.md §8) on {V_res <= V <= max(V0, V_res)}
// with the box's λ bounds and the run's |d − d̂| bounds: when it proves, the comparison rows use its
// h1ᵖ = (1 − 1.5η)h1ˢ (the premise they then rest on).
T1PremiseProof t1s_prove_premise(const T1SoundInputs& in, const T1SoundBasis& basis) {
  const CertifyParams& s = in.s;
  const T1Optimum& opt = basis.opt;
  const auto& b = opt.bound;
  const auto& co = opt.coefficients;
  const double V0 = basis.V0, max_theta = basis.max_theta;
  T1PremiseProof pf;
  double lambda1_run = 0, lambda2_run = 0, V_run = 0;
  for (const Record& r : in.records) {
    lambda1_run = std::max(lambda1_run, r.lambda1.cwiseAbs().maxCoeff());
    lambda2_run = std::max(lambda2_run, r.lambda2.cwiseAbs().maxCoeff());
    V_run = std::max(V_run, v1_of(r, -1));
  }
  pf.c_top = std::max(V0, b.applicable ? b.residual : 0.0);
  // A start inside the residual set leaves the proof the single level V = V_res: a set no state of
  // the run lies in (a proof there would read "proved … on 0.5582 <= V <= 0.5582" with "the run
  // stays in the proved set" below it). The prover is not run; the row keeps its falsifier's evidence.
  pf.degenerate = b.applicable && b.residual > 0 && !(V0 > b.residual);
  if (pf.degenerate) {
    pf.result.message = fmt::format("not run: the set V_res <= V <= max(V0, V_res) is the single level V = V_res = {} "
                                    "(the run starts inside the residual set, V0 = {}), so a proof there covers no "
                                    "state of the run",
                                    g4(b.residual), g4(V0));
    pf.scope = fmt::format("in simulation the run {} the residual set (max V = {} {} V_res = {})",
                           V_run <= b.residual ? "stays inside" : "leaves", g4(V_run),
                           V_run <= b.residual ? "<=" : ">", g4(b.residual));
    return pf;
  }
  if (!(b.applicable && co.h1 > 0 && b.residual > 0)) return pf;
  pf.attempted = true;
  T1ProofInput pin;
  pin.gains = in.loop.gains;
  pin.constants = opt.constants;
  pin.a = basis.a;
  pin.with_z = in.with_z;
  pin.h1 = co.h1;
  pin.h2 = co.h2;
  pin.v_target = b.residual;
  pin.c_top = pf.c_top;
  pin.lambda1 = s.box_lambda1;
  pin.lambda2 = s.box_lambda2;
  pin.z = in.with_z ? basis.zmax : Vec3d::Zero();
  pf.result = t1_prove_sound(pin, s.t1_proof);
  const bool covers = lambda1_run <= s.box_lambda1 && lambda2_run <= s.box_lambda2 && V_run <= pf.c_top &&
                      max_theta <= s.theta_max;
  pf.scope = fmt::format("the run stays in the proved set: max |λ1| = {}, max |λ2| = {}, max V = {}, max |θ| = {}{}",
                         g4(lambda1_run), g4(lambda2_run), g4(V_run), g4(max_theta),
                         covers ? "" : " — NOT inside it, so the proof does not cover this run");
  // step (i) of the proof, the identity V̇ = Σ_j Φ_j + e1ᵀA(x1)(e2 + λ2), on the simulator's field
  pf.identity = t1_identity_check(in.analysis,
                                  t1_box(s, in.t0, in.horizon, basis.theta, in.with_z ? basis.zmax : Vec3d::Zero()),
                                  2000, s.direct.seed + 6000u);
  pf.proved = pf.result.evidence == Evidence::kProved && covers && pf.identity <= kIdentityTol;
  return pf;
}

Check t1s_bound_row(const T1SoundInputs& in, const T1SoundBasis& basis, const T1PremiseProof& pf, const std::string& id,
                    const ComparisonBound& cb, double target, const std::string& what, const std::string& latex) {
  const CertifyParams& s = in.s;
  const auto& b = basis.opt.bound;
  const double V0 = basis.V0, horizon = in.horizon;
  const double level_sim = std::max(target, 1e-6 * V0);
  const double t_sim = time_in_for_good(in.records, [](const Record& rec) { return v1_of(rec, -1); }, level_sim);
  Check c{id, "all", CheckForm::kSound, kNaN, kNaN, false, false, kRef, "", latex};
  c.evidence = pf.proved ? CheckEvidence::kSimulated : CheckEvidence::kSampled;
  if (!b.applicable || cb.evidence != Evidence::kProved) {
    c.evidence = CheckEvidence::kNotApplicable;
    c.note = "not applicable: " + (b.applicable ? cb.message : std::string("h1 > 0 and h2 > 0 are needed"));
    return c;
  }
  c.value = cb.time_upper;
  c.vacuous = V0 <= target;
  if (std::isnan(t_sim)) {
    c.margin = cb.time_upper - horizon;
    c.holds = c.margin >= 0;
    c.note = fmt::format("{}: bound {} s; the run is still outside V <= {} at the horizon {} s{}", what,
                         g4(cb.time_upper), g4(level_sim), g4(horizon),
                         c.holds ? "" : ": the bound is CONTRADICTED by the simulation");
  } else {
    c.margin = cb.time_upper - t_sim;
    c.holds = c.margin >= 0;
    if (t_sim > 0) c.ratio_to_simulation = cb.time_upper / t_sim;
    c.note = fmt::format("{}: bound {} s (comparison solution needs >= {} s) vs simulated entry into V <= {}: {} s "
                         "(ratio {}){}",
                         what, g4(cb.time_upper), g4(cb.time_lower), g4(level_sim), g4(t_sim),
                         t_sim > 0 ? g4(cb.time_upper / t_sim) : std::string("n/a"),
                         c.holds ? "" : "; the bound is CONTRADICTED by the simulation");
  }
  if (!c.holds) {
    grade_contradicted(c);  // contradicted fails, even when V0 starts inside the target
  } else if (c.vacuous) {
    c.note += fmt::format("; VACUOUS (holds trivially): V0 = {} is already inside V <= {}, the best case", g4(V0),
                          g4(target));
  }
  if (basis.max_theta > s.theta_max) {
    c.holds = false;
    c.note += "; not valid: the run leaves the domain |θ| <= θ̄";
  }
  if (pf.proved)
    c.note += fmt::format("; premise PROVED (T1s.direct, interval arithmetic) with h1ᵖ = {} on V_res <= V <= {}; Δ = "
                          "{}, θ̄ and the λ, z box from the run",
                          g4(pf.result.h1_proved), g4(pf.c_top), g4(basis.opt.delta));
  else
    c.note += fmt::format("; Δ = {} and θ̄ from the run, premise (27)-sound sampled by T1s.direct (not proved)",
                          g4(basis.opt.delta));
  return c;
}

void t1s_comparison_rows(const T1SoundInputs& in, const T1SoundBasis& basis, const T1PremiseProof& pf,
                         std::vector<Check>& checks, std::vector<BoundSeries>& series) {
  const CertifyParams& s = in.s;
  const T1Optimum& opt = basis.opt;
  const auto& b = opt.bound;
  const double V0 = basis.V0;
  if (!b.applicable) {
    for (const char* id : {"T1s.settling_comparison", "T1s.exponential_phase"}) {
      Check c{id, "all", CheckForm::kSound, kNaN, kNaN, false, false, kRef, "not applicable: h1 > 0 and h2 > 0 are needed", ""};
      c.evidence = CheckEvidence::kNotApplicable;
      checks.push_back(c);
    }
    return;
  }
  const ComparisonOde ode = comparison_ode(in, basis, pf);
  // the exponential phase holds above V_θ = Δ/((1−θ)h1) only: its target is max(V_res, V_θ)
  const double v_theta = opt.delta / ((1 - s.lemma4_theta) * ode.h1);
  const double target_e = std::max(b.residual, v_theta) * (1 + 1e-9);
  checks.push_back(t1s_bound_row(in, basis, pf, "T1s.settling_comparison", comparison_time(ode, V0, b.residual, {}),
                                 b.residual,
                                 "comparison lemma, v̇ = −h1v − h2v^ν + Δ from V0 to V_res, validated integral",
                                 R"(T\le\int_{V_{res}}^{V_0}\frac{dv}{h_1v+h_2v^{\nu}-\Delta}\ \ge T_{sim})"));
  const bool settling_applies = checks.back().evidence != CheckEvidence::kNotApplicable;
  checks.push_back(t1s_bound_row(in, basis, pf, "T1s.exponential_phase",
                                 exponential_phase_time(ode, s.lemma4_theta, V0, target_e), target_e,
                                 fmt::format("exponential phase V̇ <= −θh1V above V_θ = Δ/((1−θ)h1) = {}, θ = {}, to "
                                             "max(V_res, V_θ)",
                                             g4(v_theta), g4(s.lemma4_theta)),
                                 R"(T\le\ln(V_0/V_{res})/(\theta h_1)\ \ge T_{sim})"));
  if (!settling_applies || !(V0 > b.residual)) return;
  // the comparison envelope against the simulated V (the report's plot); coarser pieces than the
  // row's: each level's time is still a validated upper bound
  BoundSeries sr = comparison_series(ode, b.residual, in.records, kT1EnvelopeLevels, ComparisonParams{200, 20000, 1e-3});
  sr.check_id = "T1s.settling_comparison";
  sr.channel = "all";
  sr.title = fmt::format("Theorem 1 (sound): V = Σ_j(½e1_j² + ½e2_j²) from V0 = {} to V_res = {}{}", g4(V0),
                         g4(b.residual), in.run_note);
  sr.y_label = "V";
  sr.premise = pf.proved ? fmt::format("V̇ <= −h1ᵖV − h2V^ν + Δ, h1ᵖ = {}, proved by T1s.direct's interval proof on "
                                       "V_res <= V <= {}; Δ = {}, |θ| <= θ̄ and the λ, z box from the run",
                                       g4(ode.h1), g4(pf.c_top), g4(opt.delta))
                         : fmt::format("V̇ <= −h1V − h2V^ν + Δ (27)-sound, sampled by T1s.direct; Δ = {} and |θ| <= "
                                       "θ̄ from the run",
                                       g4(opt.delta));
  series.push_back(std::move(sr));
}

Check t1s_direct_row(const T1SoundInputs& in, const T1SoundBasis& basis, const T1PremiseProof& pf) {
  const CertifyParams& s = in.s;
  const controllers::FacmGains& g = in.loop.gains;
  const T1Optimum& opt = basis.opt;
  const auto& co = opt.coefficients;
  const double a = basis.a;
  const bool with_z = in.with_z;
  const Box box = t1_box(s, in.t0, in.horizon, basis.theta, with_z ? basis.zmax : Vec3d::Zero());
  const double v = t1_exponent(g.m, g.n);
  const auto k = opt.constants;
  const auto terms = [&](const std::vector<double>& y) {
    const T1Point q = eval_t1(in.analysis, y);
    double V = 0, Vd = 0, xi = 0;
    for (int j = 0; j < 3; ++j) {
      V += 0.5 * q.e1[j] * q.e1[j] + 0.5 * q.e2[j] * q.e2[j];
      Vd += q.e1[j] * q.e1_dot[j] + q.e2[j] * q.e2_dot[j];
      xi += t1_sound_xi(ChannelGains::of(g, j), g.m, g.n, k, a, with_z, q.lambda1[j], q.lambda2[j], q.z[j]);
    }
    return T1Terms{Vd, co.h1 * V, co.h2 * std::pow(V, v), xi};
  };
  DirectCheckParams dp = s.direct;
  dp.seed = s.direct.seed + 5000u;
  const auto r = maximise_violation([&](const std::vector<double>& y) { return terms(y).relative(); }, box, dp);
  Check row = direct_row("T1s.direct", "all", CheckForm::kSound, kRef, r, box,
                         fmt::format("relative violation (V̇ + h1V + h2V^v − Ξ^s)/(|V̇| + h1V + h2V^v + Ξ^s) on the "
                                     "true loop, |θ| <= {}, |d − d̂| within the run's sup",
                                     g4(basis.theta)),
                         R"(\max_{\text{box}}\ \dot V+h_1^sV+h_2^sV^{v}-\Xi^s\le0)");
  if (!r.argmax.empty()) row.note += fmt::format("; absolute violation there {}", g4(terms(r.argmax).absolute()));
  if (pf.degenerate) {
    row.note += "; interval prover: " + pf.result.message + "; " + pf.scope;
    return row;
  }
  if (!pf.attempted) return row;
  const bool identity_ok = pf.identity <= kIdentityTol;
  row.note += fmt::format("; interval prover: {}; step (i), the identity V̇ = Σ_j Φ_j + e1ᵀA(e2 + λ2), checked on the "
                          "simulator's field at 2000 points of the box: max relative residual {}{}; {}",
                          pf.result.message, g4(pf.identity), identity_ok ? "" : " (FAILED: the proof does not apply)",
                          pf.scope);
  if (pf.proved && row.holds) {
    // the value is what is proved, not the falsifier's sampled maximum: step (v)'s
    // max_j sup (G_j − ε) over the stated set, an interval bound (<= 0)
    double proved = -std::numeric_limits<double>::infinity();
    for (const ProverResult& ch : pf.result.channels) proved = std::max(proved, ch.proved_upper);
    row.note = fmt::format("value = the proved bound: max_j (G_j − ε) <= {} on the stated set (step (v), interval "
                           "arithmetic, so V̇ <= −h1ᵖV − h2V^ν + Ξ there); the falsifier's sampled maximum {} of "
                           "the relative violation is a lower bound on the truth, not a maximum; ",
                           g4(proved), g4(row.value)) +
               row.note;
    row.value = proved;
    row.margin = -proved;
    row.evidence = CheckEvidence::kProved;
    // what the proof excludes (theorem1.md §8): off the guard slabs of ẋ2d
    row.note += fmt::format("; proved off the slabs |e1,j| < gains.guard_eps = {} rad, where the implemented ẋ2d "
                            "uses a guarded slope of sig^α, so ė2 differs from (17) there and the identity of step "
                            "(i) does not hold (trajectories cross the slabs, they do not stay in them)",
                            g4(g.guard_eps));
  }
  return row;
}

void t1_sound_rows(const T1SoundInputs& in, std::vector<Check>& checks, std::vector<BoundSeries>& series,
                   HintContext& hints) {
  const T1SoundBasis basis = t1s_basis(in);
  hints.t1s_constants = basis.opt.constants;
  hints.t1s_a = basis.a;
  hints.t1s_with_z = in.with_z;
  const std::size_t first = checks.size();
  t1s_premise_rows(in, basis, checks);
  const T1PremiseProof pf = t1s_prove_premise(in, basis);
  t1s_comparison_rows(in, basis, pf, checks, series);
  const Check row = t1s_direct_row(in, basis, pf);
  if (row.evidence == CheckEvidence::kRefuted)
    for (std::size_t i = first; i < checks.size(); ++i)
      for (const char* id : {"T1s.residual", "T1s.settling_bound", "T1s.settling_comparison", "T1s.exponential_phase"})
        if (checks[i].id == id) premise_refuted(checks[i], "T1s.direct");
  checks.push_back(row);
  checks.push_back(t1_invariant_domain_row(in.s, model::peak_abs(in.loop.reference, 1), pf.c_top, kRef));
}

}  // namespace quadcert::proofs
