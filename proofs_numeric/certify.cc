#include "proofs_numeric/certify.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/reference.h"
#include "common/validate.h"
#include "proofs_numeric/bound_series.h"
#include "proofs_numeric/certify_conditions.h"
#include "proofs_numeric/certify_hints.h"
#include "proofs_numeric/certify_rows.h"
#include "proofs_numeric/certify_scope.h"
#include "proofs_numeric/comparison_bound.h"
#include "proofs_numeric/settling_row.h"
#include "proofs_numeric/theorem2.h"
#include "proofs_numeric/theorem2_proof.h"

namespace quadcert::proofs {

using controllers::Record;
using namespace certify_rows;


namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

Problems CertifyParams::validate(const std::string& prefix) const {
  Problems out = policy.validate(prefix + ".require");
  check_positive(out, prefix + ".d31", d31);
  check_positive(out, prefix + ".d32", d32);
  if (!(lemma4_theta > 0 && lemma4_theta < 1))
    out.push_back({prefix + ".lemma4_theta", format_value(lemma4_theta), "must be in (0, 1)"});
  if (!(theta_max > 0 && theta_max < 1.5))
    out.push_back({prefix + ".theta_max", format_value(theta_max), "must be in (0, 1.5) rad (A(x1) is singular at π/2)"});
  check_positive(out, prefix + ".box.phi", box_phi);
  if (!(box_theta > 0 && box_theta < 1.5))
    out.push_back({prefix + ".box.theta", format_value(box_theta), "must be in (0, 1.5) rad"});
  check_positive(out, prefix + ".box.psi", box_psi);
  check_positive(out, prefix + ".box.e2", box_e2);
  check_nonnegative(out, prefix + ".box.lambda1", box_lambda1);
  check_nonnegative(out, prefix + ".box.lambda2", box_lambda2);
  check_nonnegative(out, prefix + ".p11_min", p11_min);
  if (!(p11_max_factor > 0.5)) out.push_back({prefix + ".p11_max_factor", format_value(p11_max_factor), "must be > 0.5"});
  check_nonnegative(out, prefix + ".z2_target", z2_target);
  if (!(t2_start_factor > 1 && t2_start_factor <= 1e6))
    out.push_back({prefix + ".t2_start_factor", format_value(t2_start_factor), "must be in (1, 1e6]"});
  if (!(box_z1 > 1e-9)) out.push_back({prefix + ".box.z1", format_value(box_z1), "must be > 1e-9"});
  check_positive(out, prefix + ".box.z2", box_z2);
  const Problems d = direct.validate(prefix + ".direct");
  out.insert(out.end(), d.begin(), d.end());
  const Problems tp = t1_proof.validate(prefix + ".t1_proof");
  out.insert(out.end(), tp.begin(), tp.end());
  return out;
}


CertifyResult certify(const controllers::Scenario& cfg, const CertifyParams& params, const CertifyOptions& opts) {
  const CertifyParams s = resolve_certify_params(params, opts);
  const std::vector<std::string> known = known_check_ids();
  std::vector<Check> checks;
  std::vector<BoundSeries> series;  // the time bounds as curves for the report (bound_series.h)

  // ---------------------------------------------------------------- the simulated runs
  const CertifiedRuns runs = select_certified_runs(cfg, s);
  const controllers::RunSpec* t1_run = runs.t1 >= 0 ? &cfg.runs[static_cast<std::size_t>(runs.t1)] : &runs.synth1;
  const controllers::RunSpec& synth = runs.synth1;
  auto run_sim = [&](const controllers::RunSpec& run, controllers::ClosedLoopParams loop) {
    controllers::SimulationParams sp = cfg.simulation_for(run);
    if (sp.output_dt <= 0) sp.output_dt = 1e-3;
    auto res = controllers::simulate(loop, sp);
    if (!res.ok) throw NumericalError("simulation of " + run.label + " failed: " + res.message, res.t_end, res.variable);
    return res;
  };
  const controllers::ClosedLoopParams loop1 = cfg.loop_for(*t1_run);
  const auto sim1 = run_sim(*t1_run, loop1);
  const double t0 = cfg.simulation.t0, horizon = cfg.simulation.horizon;
  const controllers::FacmGains& g = loop1.gains;
  const controllers::ClosedLoopParams ap = t1_analysis_loop(loop1);
  const bool with_z = t1_run->dhat != controllers::DisturbanceEstimate::kKnown;
  const std::string run_note = fmt::format(" (trajectory: {})", t1_run->label);

  // ---------------------------------------------------------------- Theorem 1, per channel
  T1Constants printed;
  printed.d31 = s.d31;
  printed.d32 = s.d32;
  for (int j = 0; j < 3; ++j) {
    const double V0 = v1_of(sim1.records.front(), j);
    t1_channel_rows(checks, "printed", j, g, printed, sim1.records, ap, s, t0, horizon, V0, run_note);
    const T1Optimum opt = optimise_t1_printed(ChannelGains::of(g, j), g.m, g.n, sim1.records,
                                                              j, s.lemma4_theta, V0, horizon);
    t1_channel_rows(checks, "optimised", j, g, opt.constants, sim1.records, ap, s, t0, horizon, V0,
                    "; objective: smallest V_res·max(1, T/horizon) (Lemma 4)");
  }

  // ---------------------------------------------------------------- Theorem 1, sound (joint)
  HintContext hints;  // what the rows' computations take from the runs (for the hints of failing rows)
  {
    const double theta = std::min(s.theta_max, s.box_theta);
    const double a = a_norm(s.theta_max);
    double max_theta = 0;
    Vec3d zmax = Vec3d::Zero();
    for (const Record& r : sim1.records) {
      max_theta = std::max(max_theta, std::abs(r.x1[1]));
      zmax = zmax.cwiseMax((r.d - r.dhat).cwiseAbs());
    }
    const double V0 = v1_of(sim1.records.front(), -1);
    const T1Optimum opt = optimise_t1_sound(g, a, with_z, sim1.records, s.lemma4_theta, V0, horizon);
    hints.t1s_constants = opt.constants;
    hints.t1s_a = a;
    hints.t1s_with_z = with_z;
    const auto& co = opt.coefficients;
    const std::string ref = "Theorem 1, sound replacement of (27) (docs/proofs/theorem1.md)";
    checks.push_back({"T1s.domain", "all", "sound", max_theta, s.theta_max - max_theta, max_theta <= s.theta_max, false,
                      ref,
                      fmt::format("max |θ| along the run = {} rad <= θ̄ = {} rad, where ‖A(x1)‖₂ <= {}", g4(max_theta),
                                  g4(s.theta_max), g4(a)),
                      R"(\sup_t|\theta(t)|\le\bar\theta,\ \|A(x_1)\|_2\le\sqrt{1+\sin\bar\theta}/\cos\bar\theta)"});
    checks.back().evidence = max_theta <= s.theta_max ? "simulated" : "refuted";
    checks.push_back({"T1s.h1", "all", "sound", co.h1, co.h1, co.h1 > 0, false, ref,
                      fmt::format("min over channels of min{{2c1 − k1²ω1 − b1²ωb − aωc − aωl, 2c3 − k3²ω3 − a/ωc{}}} "
                                  "= min{{{}, {}}} with a = {}, {}",
                                  with_z ? " − ωz" : "", g4(co.h1_e1), g4(co.h1_e2), g4(a),
                                  constants_text(opt.constants, true)),
                      R"(h_1^s=\min_j\min\{2c_1-k_1^2\omega_1-b_1^2\omega_b-a\omega_c-a\omega_l,\;2c_3-k_3^2\omega_3-a/\omega_c-\omega_z\}>0)"});
    checks.push_back({"T1s.h2", "all", "sound", co.h2, co.h2, co.h2 > 0, false, ref,
                      fmt::format("2^v·min over channels {{{}, {}}}", g4(co.h2_e1), g4(co.h2_e2)),
                      R"(h_2^s=2^{v}\min_j\min\{c_2-k_2\tfrac{n}{m+n}d_{31}^{-m/n},c_4-k_4\tfrac{n}{m+n}d_{32}^{-m/n}\}>0)"});
    const auto& b = opt.bound;
    Check res{"T1s.residual", "all", "sound", b.applicable ? b.residual : kNaN, kNaN, b.applicable, false, ref, "",
              kLatexRes};
    res.margin = res.value;
    res.evidence = b.applicable ? "sampled" : "not_applicable";
    res.note = fmt::format(
        "V = Σ_j(½e1²+½e2²); Δ = sup Ξ^s along the run = {}{}; residual set V <= {} (|(e1,e2)| <= {}); objective: "
        "smallest V_res·max(1, T/horizon) over (ω1, ωb, ω3, ωc, ωl, ωz, d31, d32), {} evaluations",
        g4(opt.delta), with_z ? " (includes |d − d̂|²/(2ωz))" : "", g4(b.residual), g4(std::sqrt(2 * b.residual)),
        opt.evals);
    checks.push_back(res);
    Check st = settling_check("T1s.settling_bound", "all", "sound", b, sim1.records, -1, horizon, kLatexSettle);
    st.ref = ref;
    if (max_theta > s.theta_max) {
      st.holds = false;
      st.note += "; not valid: the run leaves the domain |θ| <= θ̄";
    }
    checks.push_back(st);
    const std::size_t i_res = checks.size() - 2, i_settle = checks.size() - 1;
    // The comparison-lemma bounds (docs/proofs/theorem1.md §7) on the same premise (27)-sound
    // with the same Δ: the validated time for v̇ = −h1v − h2v^ν + Δ from V0 to V_res, and the
    // exponential phase ln(V0/V_res)/(θh1). The ODE integration is validated (interval sums); Δ, θ̄
    // come from the run, so the evidence is simulated when the premise is proved, sampled otherwise.
    // The interval proof of the premise (proofs_numeric/theorem1_proof.h, theorem1.md §8) on
    // {V_res <= V <= max(V0, V_res)} with the box's λ bounds and the run's |d − d̂| bounds: when it
    // proves, the comparison rows use its h1ᵖ = (1 − 1.5η)h1ˢ (the premise they then rest on).
    T1ProofResult t1p;
    bool t1_proved = false;
    double lambda1_run = 0, lambda2_run = 0, V_run = 0;
    for (const Record& r : sim1.records) {
      lambda1_run = std::max(lambda1_run, r.lambda1.cwiseAbs().maxCoeff());
      lambda2_run = std::max(lambda2_run, r.lambda2.cwiseAbs().maxCoeff());
      V_run = std::max(V_run, v1_of(r, -1));
    }
    const double c_top = std::max(V0, b.applicable ? b.residual : 0.0);
    std::string proof_scope;  // why the proved set covers the run (or does not)
    double identity = kNaN;   // step (i): the largest relative residual of the identity at the samples
    // rounding of a sum of O(10) terms of size <= |V̇|: far below 1e-9; a dropped term is O(1)
    constexpr double kIdentityTol = 1e-9;
    // A start inside the residual set leaves the proof the single level V = V_res: a set no state of
    // the run lies in (issue 27: it said "proved … on 0.5582 <= V <= 0.5582" and "the run stays in
    // the proved set" below it). The prover is not run; the row keeps its falsifier's evidence.
    const bool degenerate = b.applicable && b.residual > 0 && !(V0 > b.residual);
    if (degenerate) {
      t1p.message = fmt::format("not run: the set V_res <= V <= max(V0, V_res) is the single level V = V_res = {} "
                                "(the run starts inside the residual set, V0 = {}), so a proof there covers no state of "
                                "the run",
                                g4(b.residual), g4(V0));
      proof_scope = fmt::format("in simulation the run {} the residual set (max V = {} {} V_res = {})",
                                V_run <= b.residual ? "stays inside" : "leaves", g4(V_run),
                                V_run <= b.residual ? "<=" : ">", g4(b.residual));
    } else if (b.applicable && co.h1 > 0 && b.residual > 0) {
      T1ProofInput pin;
      pin.gains = g;
      pin.constants = opt.constants;
      pin.a = a;
      pin.with_z = with_z;
      pin.h1 = co.h1;
      pin.h2 = co.h2;
      pin.v_target = b.residual;
      pin.c_top = c_top;
      pin.lambda1 = s.box_lambda1;
      pin.lambda2 = s.box_lambda2;
      pin.z = with_z ? zmax : Vec3d::Zero();
      t1p = t1_prove_sound(pin, s.t1_proof);
      const bool covers = lambda1_run <= s.box_lambda1 && lambda2_run <= s.box_lambda2 && V_run <= c_top &&
                          max_theta <= s.theta_max;
      proof_scope = fmt::format("the run stays in the proved set: max |λ1| = {}, max |λ2| = {}, max V = {}, max |θ| = {}{}",
                                g4(lambda1_run), g4(lambda2_run), g4(V_run), g4(max_theta),
                                covers ? "" : " — NOT inside it, so the proof does not cover this run");
      // step (i) of the proof, the identity V̇ = Σ_j Φ_j + e1ᵀA(x1)(e2 + λ2), on the simulator's field
      identity = t1_identity_check(ap, t1_box(s, t0, horizon, theta, with_z ? zmax : Vec3d::Zero()), 2000,
                                   s.direct.seed + 6000u);
      t1_proved = t1p.evidence == Evidence::kProved && covers && identity <= kIdentityTol;
    }
    const ComparisonOde ode{t1_proved ? t1p.h1_proved : co.h1, co.h2, t1_exponent(g.m, g.n), opt.delta};
    auto bound_row = [&](const std::string& id, const ComparisonBound& cb, double target, const std::string& what,
                         const std::string& latex) {
      const double level_sim = std::max(target, 1e-6 * V0);
      const double t_sim = time_in_for_good(sim1.records, [](const Record& rec) { return v1_of(rec, -1); }, level_sim);
      Check c{id, "all", "sound", kNaN, kNaN, false, false, ref, "", latex};
      c.evidence = t1_proved ? "simulated" : "sampled";
      if (!b.applicable || cb.evidence != Evidence::kProved) {
        c.evidence = "not_applicable";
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
      if (max_theta > s.theta_max) {
        c.holds = false;
        c.note += "; not valid: the run leaves the domain |θ| <= θ̄";
      }
      if (t1_proved)
        c.note += fmt::format("; premise PROVED (T1s.direct, interval arithmetic) with h1ᵖ = {} on V_res <= V <= {}; Δ = "
                              "{}, θ̄ and the λ, z box from the run",
                              g4(t1p.h1_proved), g4(c_top), g4(opt.delta));
      else
        c.note += fmt::format("; Δ = {} and θ̄ from the run, premise (27)-sound sampled by T1s.direct (not proved)",
                              g4(opt.delta));
      return c;
    };
    if (b.applicable) {
      // the exponential phase holds above V_θ = Δ/((1−θ)h1) only: its target is max(V_res, V_θ)
      const double v_theta = opt.delta / ((1 - s.lemma4_theta) * ode.h1);
      const double target_e = std::max(b.residual, v_theta) * (1 + 1e-9);
      checks.push_back(bound_row("T1s.settling_comparison", comparison_time(ode, V0, b.residual, {}), b.residual,
                                 "comparison lemma, v̇ = −h1v − h2v^ν + Δ from V0 to V_res, validated integral",
                                 R"(T\le\int_{V_{res}}^{V_0}\frac{dv}{h_1v+h_2v^{\nu}-\Delta}\ \ge T_{sim})"));
      checks.push_back(bound_row("T1s.exponential_phase",
                                 exponential_phase_time(ode, s.lemma4_theta, V0, target_e), target_e,
                                 fmt::format("exponential phase V̇ <= −θh1V above V_θ = Δ/((1−θ)h1) = {}, θ = {}, to "
                                             "max(V_res, V_θ)",
                                             g4(v_theta), g4(s.lemma4_theta)),
                                 R"(T\le\ln(V_0/V_{res})/(\theta h_1)\ \ge T_{sim})"));
      if (checks[checks.size() - 2].evidence != "not_applicable" && V0 > b.residual) {
        // the comparison envelope against the simulated V (the report's plot); coarser pieces than
        // the row's: each level's time is still a validated upper bound
        BoundSeries sr =
            comparison_series(ode, b.residual, sim1.records, kT1EnvelopeLevels, ComparisonParams{200, 20000, 1e-3});
        sr.check_id = "T1s.settling_comparison";
        sr.channel = "all";
        sr.title = fmt::format("Theorem 1 (sound): V = Σ_j(½e1_j² + ½e2_j²) from V0 = {} to V_res = {}{}", g4(V0),
                               g4(b.residual), run_note);
        sr.y_label = "V";
        sr.premise = t1_proved ? fmt::format("V̇ <= −h1ᵖV − h2V^ν + Δ, h1ᵖ = {}, proved by T1s.direct's interval proof on "
                                             "V_res <= V <= {}; Δ = {}, |θ| <= θ̄ and the λ, z box from the run",
                                             g4(ode.h1), g4(c_top), g4(opt.delta))
                               : fmt::format("V̇ <= −h1V − h2V^ν + Δ (27)-sound, sampled by T1s.direct; Δ = {} and |θ| <= "
                                             "θ̄ from the run",
                                             g4(opt.delta));
        series.push_back(std::move(sr));
      }
    } else {
      for (const char* id : {"T1s.settling_comparison", "T1s.exponential_phase"}) {
        Check c{id, "all", "sound", kNaN, kNaN, false, false, ref, "not applicable: h1 > 0 and h2 > 0 are needed", ""};
        c.evidence = "not_applicable";
        checks.push_back(c);
      }
    }
    const std::size_t i_cmp = checks.size() - 2, i_exp = checks.size() - 1;
    const Box box = t1_box(s, t0, horizon, theta, with_z ? zmax : Vec3d::Zero());
    const double v = t1_exponent(g.m, g.n);
    const auto k = opt.constants;
    const auto terms = [&](const std::vector<double>& y) {
      const T1Point q = eval_t1(ap, y);
      double V = 0, Vd = 0, xi = 0;
      for (int j = 0; j < 3; ++j) {
        V += 0.5 * q.e1[j] * q.e1[j] + 0.5 * q.e2[j] * q.e2[j];
        Vd += q.e1[j] * q.e1_dot[j] + q.e2[j] * q.e2_dot[j];
        xi += t1_sound_xi(ChannelGains::of(g, j), g.m, g.n, k, a, with_z, q.lambda1[j], q.lambda2[j],
                                  q.z[j]);
      }
      return T1Terms{Vd, co.h1 * V, co.h2 * std::pow(V, v), xi};
    };
    DirectCheckParams dp = s.direct;
    dp.seed = s.direct.seed + 5000u;
    const auto r =
        maximise_violation([&](const std::vector<double>& y) { return terms(y).relative(); }, box, dp);
    Check row = direct_row("T1s.direct", "all", "sound", ref, r, box,
                           fmt::format("relative violation (V̇ + h1V + h2V^v − Ξ^s)/(|V̇| + h1V + h2V^v + Ξ^s) on the "
                                       "true loop, |θ| <= {}, |d − d̂| within the run's sup",
                                       g4(theta)),
                           R"(\max_{\text{box}}\ \dot V+h_1^sV+h_2^sV^{v}-\Xi^s\le0)");
    if (!r.argmax.empty()) row.note += fmt::format("; absolute violation there {}", g4(terms(r.argmax).absolute()));
    if (degenerate) {
      row.note += "; interval prover: " + t1p.message + "; " + proof_scope;
    } else if (b.applicable && co.h1 > 0 && b.residual > 0) {
      const bool identity_ok = identity <= kIdentityTol;
      row.note += fmt::format("; interval prover: {}; step (i), the identity V̇ = Σ_j Φ_j + e1ᵀA(e2 + λ2), checked on the "
                              "simulator's field at 2000 points of the box: max relative residual {}{}; {}",
                              t1p.message, g4(identity), identity_ok ? "" : " (FAILED: the proof does not apply)",
                              proof_scope);
      if (t1_proved && row.holds) {
        // the value is what is proved (issue 27), not the falsifier's sampled maximum: step (v)'s
        // max_j sup (G_j − ε) over the stated set, an interval bound (<= 0)
        double proved = -std::numeric_limits<double>::infinity();
        for (const ProverResult& ch : t1p.channels) proved = std::max(proved, ch.proved_upper);
        row.note = fmt::format("value = the proved bound: max_j (G_j − ε) <= {} on the stated set (step (v), interval "
                               "arithmetic, so V̇ <= −h1ᵖV − h2V^ν + Ξ there); the falsifier's sampled maximum {} of "
                               "the relative violation is a lower bound on the truth, not a maximum; ",
                               g4(proved), g4(row.value)) +
                   row.note;
        row.value = proved;
        row.margin = -proved;
        row.evidence = "proved";
        // what the proof excludes (issue 27; theorem1.md §8): off the guard slabs of ẋ2d
        row.note += fmt::format("; proved off the slabs |e1,j| < gains.guard_eps = {} rad, where the implemented ẋ2d "
                                "uses a guarded slope of sig^α, so ė2 differs from (17) there and the identity of step "
                                "(i) does not hold (trajectories cross the slabs, they do not stay in them)",
                                g4(g.guard_eps));
      }
    }
    if (row.evidence == "refuted")
      for (std::size_t i : {i_res, i_settle, i_cmp, i_exp}) premise_refuted(checks[i], "T1s.direct");
    checks.push_back(row);
    checks.push_back(t1_invariant_domain_row(s, model::peak_abs(loop1.reference, 1), c_top, ref));
  }

  // ---------------------------------------------------------------- Assumption 1 and Theorem 2
  const model::Disturbance dist(cfg.loop.disturbance);
  const Vec3d vartheta = dist.rate_bound(t0, t0 + horizon);
  const auto jumps = dist.jumps(t0, t0 + horizon);
  const controllers::RunSpec* t2_run = runs.t2 >= 0 ? &cfg.runs[static_cast<std::size_t>(runs.t2)] : &runs.synth2;
  const controllers::RunSpec& synth2 = runs.synth2;
  const controllers::ClosedLoopParams loop2 = cfg.loop_for(*t2_run);
  const auto sim2 = (t2_run == t1_run) ? sim1 : run_sim(*t2_run, loop2);
  const std::string t2_note = fmt::format(" (trajectory: {}{})", t2_run->label, t2_run == &synth2 ? ", added" : "");
  const bool sqrt_variant = loop2.fdo.sqrt_in_dhat;
  // segments between jumps of d (Assumption 1 holds inside each)
  std::vector<double> cuts{t0};
  for (const auto& jp : jumps) cuts.push_back(jp.time);
  cuts.push_back(t0 + horizon + 1.0);

  // ---------------------------------------------------------------- torque authority (issue 9)
  {
    const AuthorityMaxima mx = authority_rows(checks, loop1, dist, t0, horizon, {&sim1.records, &sim2.records});
    hints.xdd_max = mx.xdd_max;
    hints.b_max = mx.b_max;
  }

  // ---------------------------------------------------------------- scope: what no theorem covers
  {
    // the runs the theorems were checked on (comparison runs of other laws are not certified)
    std::vector<std::string> sampled_runs, filter_runs, other_law_runs;
    for (const auto* lp : {&loop1, &loop2}) {
      const std::string& label = lp == &loop1 ? t1_run->label : t2_run->label;
      if (lp == &loop2 && t2_run == t1_run) continue;
      if (lp->sampled.enabled) sampled_runs.push_back(label);
      if (lp->command_filter.enabled) filter_runs.push_back(label);
    }
    if (t1_run == &synth)
      for (const auto& r : cfg.runs) other_law_runs.push_back(r.label);
    scope_rows(checks, sampled_runs, filter_runs, other_law_runs);
  }

  for (int j = 0; j < 3; ++j) {
    const std::string ch = kChannel[j];
    a1_rate_row(checks, j, vartheta[j], jumps, std::string(model::to_string(cfg.loop.disturbance.kind)));
    const T2Channel c{loop2.fdo.A1[j], loop2.fdo.A2[j], loop2.fdo.k[j], vartheta[j]};
    const double p11_max = s.p11_max_factor * c.a1 * c.a1;
    const T2Printed pr = t2_analyse_printed(c, s.p11_min, p11_max);
    const Sym2 P = t2_P(c.a1, pr.P11);
    const std::string variant = sqrt_variant ? "; NOTE observer.sqrt_in_dhat is on: (32)–(33) are not its error "
                                               "system, these rows are for the printed (31)" : "";
    t2_printed_gain_rows(checks, ch, c, pr, variant);

    // sound replacement
    const T2Sound so = t2_optimise_sound(c, s.p11_min, p11_max);
    const std::string ref2 = "Theorem 2, sound replacement of (34)/(44) (docs/proofs/theorem2.md)";

    // simulated observer error V(t) per segment
    auto z_of = [j](const Record& r) { return std::pair<double, double>{r.x2[j] - r.xhat2[j], r.d[j] - r.dhat_obs[j]}; };
    struct Seg {
      double V0, t_start, t_end, t_in;  // t_in: time (from t_start) after which V <= level to the end
    };
    auto segments = [&](double P11, double level) {
      std::vector<Seg> out;
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        std::vector<Record> seg;
        for (const Record& r : sim2.records)
          if (r.t >= cuts[k] && r.t < cuts[k + 1] && (k == 0 || r.t > cuts[k])) seg.push_back(r);
        if (seg.size() < 2) continue;
        const auto [z1, z2] = z_of(seg.front());
        const double tin = time_in_for_good(
            seg,
            [&](const Record& r) {
              const auto [a, b] = z_of(r);
              return t2_V(c.a1, P11, a, b);
            },
            level);
        out.push_back({t2_V(c.a1, P11, z1, z2), seg.front().t, seg.back().t, tin - seg.front().t});
      }
      return out;
    };
    // the bound-vs-simulation rows: worst over the segments
    auto time_row = [&](const std::string& id, const std::string& form, const std::string& ref, bool premise,
                        const std::string& premise_note, double P11, double level,
                        const std::function<double(double)>& bound, const std::string& latex,
                        const std::string& evidence) {
      Check r{id, ch, form, kNaN, kNaN, false, false, ref, "", latex};
      r.evidence = premise ? evidence : "not_applicable";
      if (!(level >= 0) || !std::isfinite(level)) {
        r.note = "no level to measure against: " + premise_note;
        r.evidence = "not_applicable";
        return r;
      }
      bool ok = true;
      // value/margin: over the segments that start outside the level set (the ones whose
      // convergence the row certifies); a segment that starts inside has bound 0 = simulated 0.
      double worst_margin = INFINITY, worst_ratio = 0, first_bound = kNaN;
      double outside_bound = -INFINITY, outside_margin = INFINITY;
      std::string seg_notes;
      int inside = 0, n_seg = 0;
      for (const Seg& sg : segments(P11, level)) {
        ++n_seg;
        if (sg.V0 <= level) ++inside;
        const double T = bound(sg.V0);
        if (std::isnan(first_bound)) first_bound = T;
        const bool starts_outside = sg.V0 > level;
        if (starts_outside) outside_bound = std::max(outside_bound, T);
        double margin;
        if (std::isnan(sg.t_in)) {
          margin = T - (sg.t_end - sg.t_start);
          if (margin < 0) ok = false;
          seg_notes += fmt::format("; from t={}: bound {} s, never inside by {} s", g4(sg.t_start), g4(T), g4(sg.t_end));
        } else {
          margin = T - sg.t_in;
          if (margin < 0) ok = false;
          if (sg.t_in > 0) worst_ratio = std::max(worst_ratio, T / sg.t_in);
          seg_notes += fmt::format("; from t={}: bound {} s vs simulated {} s", g4(sg.t_start), g4(T), g4(sg.t_in));
        }
        worst_margin = std::min(worst_margin, margin);
        if (starts_outside) outside_margin = std::min(outside_margin, margin);
      }
      const bool any_outside = std::isfinite(outside_bound);
      r.value = any_outside ? outside_bound : first_bound;
      const double m = any_outside ? outside_margin : worst_margin;
      r.margin = std::isfinite(m) ? m : kNaN;
      if (worst_ratio > 0) r.ratio_to_simulation = worst_ratio;
      if (premise && !ok) r.evidence = "refuted";  // a simulated segment takes longer than the bound
      r.holds = premise && ok && std::isfinite(first_bound);
      // vacuous only when not contradicted (a segment taking longer than its bound fails) and the
      // premise holds (without it the row says nothing: not applicable, never "holds trivially")
      if (premise && ok && n_seg > 0 && inside == n_seg) {
        seg_notes += "; VACUOUS (holds trivially): every segment starts inside the level set, the best case — it "
                     "measures no convergence time";
        r.vacuous = true;
      }
      r.note = fmt::format("level V <= {}{}{}{}", g4(level), seg_notes,
                           worst_ratio > 0 ? fmt::format("; largest ratio bound/simulated {}", g4(worst_ratio)) : "",
                           premise ? "" : "; premise fails: " + premise_note) +
               t2_note;
      return r;
    };
    const double level_for_printed = so.ok || so.V_b > 0 ? t2_V(c.a1, pr.P11, 0, so.z2_bound) : kNaN;
    // printed (45), derived and printed forms, with the most favourable λmin(Π(r_ref))
    const std::string prem = pr.r.empty ? std::string("Π is positive definite for no r ∈ (0, 1)")
                                        : fmt::format("Π ≻ 0 fails for r < {}", g4(pr.r.lo));
    checks.push_back(time_row(
        "T2.time_bound", "printed", "Theorem 2, eq. (45) (derived form, λmin(P)^{1/2})", pr.holds_on_all, prem, pr.P11,
        level_for_printed,
        [&](double V0) { return t2_time_bound(c.a1, pr.P11, pr.pi_ref, V0, false); },
        R"(T\le\frac{2\lambda_{\max}(P)}{\lambda_{\min}(\Pi)\lambda_{\min}(P)^{1/2}}V_{FDO}(0)^{1/2})", "simulated"));
    checks.back().note = fmt::format("λmin(Π) = {} at r = {}; ", g4(pr.pi_ref), g4(pr.r_ref)) + checks.back().note;
    checks.push_back(time_row(
        "T2.time_bound_printed_eq", "printed", "Theorem 2, eq. (45) as printed (λmin(P))", pr.holds_on_all, prem,
        pr.P11, level_for_printed,
        [&](double V0) { return t2_time_bound(c.a1, pr.P11, pr.pi_ref, V0, true); },
        R"(T\le\frac{2\lambda_{\max}(P)}{\lambda_{\min}(\Pi)\lambda_{\min}(P)}V_{FDO}(0)^{1/2})", "simulated"));

    // direct check of (44) with the printed constant (derived form)
    {
      const double gam = pr.pi_ref * std::sqrt(P.lambda_min()) / P.lambda_max();
      Box box;
      box.names = {"z1", "z2", "d_dot"};
      box.lo = {-s.box_z1, -s.box_z2, -c.vartheta};
      box.hi = {s.box_z1, s.box_z2, c.vartheta};
      box.log_scale = {true, false, false};
      const double P11 = pr.P11;
      const auto f = [&](const std::vector<double>& y) {
        const double z1 = nonzero(y[0]);
        return t2_Vdot(c, P11, z1, y[1], y[2]) + gam * std::sqrt(std::max(0.0, t2_V(c.a1, P11, z1, y[1])));
      };
      DirectCheckParams dp = s.direct;
      dp.seed = s.direct.seed + 7000u + static_cast<unsigned>(j);
      const auto r = maximise_violation(f, box, dp);
      checks.push_back(direct_row("T2.direct", ch, "printed", "Theorem 2, eq. (44)", r, box,
                                  fmt::format("V̇_FDO on (32)–(33), |ḋ| <= ϑ, γ = λmin(Π(r_ref))λmin(P)^{{1/2}}/λmax(P) = {}{}",
                                              g4(gam), gam > 0 ? "" : " (Π ≻ 0 nowhere: the weakest form V̇ <= 0 is checked)"),
                                  R"(\max_{|z_1|\le\bar z_1,|z_2|\le\bar z_2,|\dot d|\le\vartheta}\dot V_{FDO}+\gamma V_{FDO}^{1/2}\le0)"));
    }

    // sound rows
    t2_sound_gain_rows(checks, ch, c, so, s, variant);
    checks.push_back(time_row(
        "T2s.time_bound", "sound", ref2, so.pi0 > 0, so.why, so.P11, so.V_b,
        [&](double V0) { return t2_sound_time(so, V0); },
        R"(T_s=\tfrac{2}{\gamma}(V_0^{1/2}-V_b^{1/2})\ \text{to reach}\ V\le V_b)", "sampled"));
    const std::size_t i_t2_res = checks.size() - 2, i_t2_time = checks.size() - 1;
    // the same bound from a non-trivial start (the runs above start inside V <= V_b)
    {
      Check r{"T2s.time_bound_z0", ch, "sound", kNaN, kNaN, false, false, ref2, "",
              R"(T_s=\tfrac{2}{\gamma}(V_0^{1/2}-V_b^{1/2})\ \ge\ T_{sim},\ V_0=f\,V_b)"};
      if (!(so.pi0 > 0)) {
        r.note = "not run: no sound constant (" + so.why + ")";
      } else {
        const double V0 = s.t2_start_factor * so.V_b, z2_0 = std::sqrt(V0 / 2);  // z1 = 0: V = 2 z2²
        const double T = t2_sound_time(so, V0);
        const double t_sim_max = std::min(T, 20.0);
        double worst = -1;
        std::string per;
        bool entered_all = true;
        std::vector<double> rates{0.0};
        if (c.vartheta > 0) rates.insert(rates.end(), {c.vartheta, -c.vartheta});
        for (double dd : rates) {
          const double te = t2_simulated_entry(c, so.P11, 0.0, z2_0, dd, so.V_b, t_sim_max, 1e-5);
          per += fmt::format("{}ḋ = {}: {} s", per.empty() ? "" : ", ", g4(dd), g4(te));
          if (std::isnan(te)) entered_all = false;
          else worst = std::max(worst, te);
        }
        r.value = T;
        r.evidence = "sampled";
        if (entered_all) {
          r.margin = T - worst;
          r.holds = T >= worst;
          if (worst > 0) r.ratio_to_simulation = T / worst;
          if (!r.holds) r.evidence = "refuted";
          r.note = fmt::format("from z1 = 0, z2 = {} rad/s² (V0 = {}·V_b = {}): bound {} s vs simulated entry into "
                               "V <= V_b (worst over constant ḋ ∈ {{0, ±ϑ}}) {} s, ratio bound/simulated {}; {}",
                               g4(z2_0), g4(s.t2_start_factor), g4(V0), g4(T), g4(worst),
                               worst > 0 ? g4(T / worst) : std::string("n/a"), per);
        } else {
          r.holds = T > 20.0;  // not contradicted within the simulated 20 s only if the bound is longer
          r.note = fmt::format("from z1 = 0, z2 = {} rad/s²: not inside V <= V_b = {} after {} s simulated ({}); "
                               "bound {} s {}",
                               g4(z2_0), g4(so.V_b), g4(t_sim_max), per, g4(T),
                               r.holds ? "is not contradicted (longer than the simulated span)" : "is CONTRADICTED");
          if (!r.holds) r.evidence = "refuted";
        }
      }
      checks.push_back(r);
    }
    const std::size_t i_t2_z0 = checks.size() - 1;
    {
      Box box;
      box.names = {"z1", "z2", "d_dot"};
      box.lo = {-s.box_z1, -s.box_z2, -c.vartheta};
      box.hi = {s.box_z1, s.box_z2, c.vartheta};
      box.log_scale = {true, false, false};
      const auto f = [&](const std::vector<double>& y) {
        const double z1 = nonzero(y[0]);
        return t2_Vdot(c, so.P11, z1, y[1], y[2]) +
               so.gamma * std::sqrt(std::max(0.0, t2_V(c.a1, so.P11, z1, y[1])));
      };
      // outside the reached level set: V >= V_b
      const auto g0 = [&](const std::vector<double>& y) { return t2_V(c.a1, so.P11, nonzero(y[0]), y[1]) - so.V_b; };
      if (so.pi0 > 0) {
        DirectCheckParams dp = s.direct;
        dp.seed = s.direct.seed + 9000u + static_cast<unsigned>(j);
        const auto r = maximise_violation(f, box, dp, g0);
        Check row = direct_row("T2s.direct", ch, "sound", ref2, r, box,
                               fmt::format("V̇_FDO on (32)–(33) where V >= V_b = {}, γ = {}", g4(so.V_b), g4(so.gamma)),
                               R"(\max_{\text{box},\,V\ge V_b}\dot V_{FDO}+\gamma V_{FDO}^{1/2}\le0)");
        // Then the interval branch-and-bound on the same set (theorem2_proof.h), seeded with the
        // falsifier's worst point: proved replaces sampled; refuted gives the point.
        ProverParams pp;
        if (!r.argmax.empty()) pp.seeds.push_back(t2_prover_point(nonzero(r.argmax[0]), r.argmax[1]));
        const T2DecreaseProof pf = t2_prove_sound_decrease(c, so, s.box_z1, s.box_z2, pp);
        row.note += fmt::format("; interval prover: {} ({} boxes): {}", evidence_name(pf.prover.evidence),
                                pf.prover.boxes, pf.message);
        if (pf.prover.evidence == Evidence::kProved && row.evidence != "not_applicable") {
          // the value is what is proved (issue 27): the prover's bound on the stated set, not
          // the falsifier's sampled maximum (a lower bound on the truth)
          row.note = fmt::format("value = the proved bound {} of the prover's function on the stated set (interval "
                                 "arithmetic); the falsifier's sampled maximum {} is a lower bound on the truth; ",
                                 g4(pf.prover.proved_upper), g4(row.value)) +
                     row.note;
          row.value = pf.prover.proved_upper;
          row.margin = -pf.prover.proved_upper;
          row.evidence = "proved";
          row.holds = true;
          // what the proof excludes (issue 27): Theorem 2 needs |ḋ| <= ϑ, which a jump of d breaks
          int n_jumps = 0;
          for (const auto& jp : jumps) n_jumps += std::abs(jp.size[j]) > 0;
          if (n_jumps > 0)
            row.note += fmt::format("; it holds BETWEEN the disturbance's {} jump(s) on this channel only: at a jump "
                                    "|ḋ| is unbounded and Assumption 1 fails (A1.rate_bound), so the proof restarts "
                                    "from the state after each jump",
                                    n_jumps);
        } else if (pf.prover.evidence == Evidence::kRefuted) {
          row.evidence = "refuted";
          row.holds = false;
          if (pf.prover.point.size() == 2)
            row.note += fmt::format("; refuting point w = {}, z2 = {} (z1 = w² = {})", g4(pf.prover.point[0]),
                                    g4(pf.prover.point[1]), g4(pf.prover.point[0] * pf.prover.point[0]));
        } else {
          row.note += fmt::format("; undecided fraction {}", g4(pf.prover.undecided_fraction));
        }
        // The rows resting on this decrease inequality inherit its evidence (on the box
        // |z1| <= box.z1, |z2| <= box.z2; their comparison with the simulation is in the note).
        // T2s.time_bound_z0 starts at V0 = f·V_b: its trajectory stays in {V <= V0}, which on (35)
        // (V = ζᵀPζ, ζ = (sig(z1)^{1/2}, z2)) reaches |z1| = 2V0/det P and |z2| = (V0 P11/det P)^{1/2};
        // where that leaves the box the premise covers part of the trajectory only (issue 27: it
        // reached |z1| ≈ 0.7 outside the box and still inherited "proved").
        const Sym2 P = t2_P(c.a1, so.P11);
        const double V0_z0 = s.t2_start_factor * so.V_b;
        const double z1_reach = 2 * V0_z0 / P.det(), z2_reach = std::sqrt(V0_z0 * so.P11 / P.det());
        const bool z0_in_box = z1_reach <= s.box_z1 && z2_reach <= s.box_z2;
        for (std::size_t i : {i_t2_res, i_t2_time, i_t2_z0})
          if (checks[i].evidence != "not_applicable" && checks[i].evidence != "refuted" && !checks[i].vacuous) {
            const bool outside = i == i_t2_z0 && !z0_in_box;
            checks[i].evidence = row.evidence == "refuted" ? "not_applicable"
                                 : row.evidence == "proved" && !outside ? "proved"
                                                                        : "sampled";
            checks[i].note += fmt::format("; premise T2s.direct {} on |z1| <= {}, |z2| <= {}", row.evidence,
                                          g4(s.box_z1), g4(s.box_z2));
            if (outside)
              checks[i].note += fmt::format(", but {{V <= V0}} reaches |z1| = {}, |z2| = {} outside that box: the premise "
                                            "covers part of the trajectory only (enlarge certify.box.z1, certify.box.z2)",
                                            g4(z1_reach), g4(z2_reach));
          }
        checks.push_back(row);
      } else {
        checks.push_back({"T2s.direct", ch, "sound", kNaN, kNaN, false, false, ref2,
                          "not run: no sound constant (Π_s not positive definite)", ""});
        checks.back().evidence = "not_applicable";
      }
    }

    // Level-set bounds (theorem2_proof.h, docs/proofs/theorem2.md §9): V̇ <= −w_k proved by
    // interval arithmetic on each slab {c_{k+1} <= V <= c_k} from c_max (>= every start) down to
    // the smallest proved level c_res; then |d − d̂| <= (c_res P11/det P)^{1/2} and the time to
    // reach {V <= c_res} is <= Σ ΔV_k/w_k. The certificate's time verdict rests on these rows:
    // c_res is far below V_b, so a run that starts inside V <= V_b (T2s.time_bound vacuous)
    // still starts above c_res and the bound says something.
    {
      double c_max = 0;
      for (const Seg& sg : segments(so.P11, 0.0)) c_max = std::max(c_max, sg.V0);
      const double V0_z0 = so.V_b > 0 ? s.t2_start_factor * so.V_b : 0.0;
      c_max = std::max(c_max, V0_z0);
      const std::string lref = "Theorem 2, level-set bounds on the true (32)–(33) (docs/proofs/theorem2.md §9)";
      const bool run_levels = c_max > 0 && 2 * so.P11 > c.a1 * c.a1;
      T2LevelResult lr;
      if (run_levels) lr = t2_level_set_bounds(c, so.P11, T2LevelParams{.c_max = c_max});
      const bool proved = run_levels && lr.evidence == Evidence::kProved;
      Check res{"T2s.residual_levels", ch, "sound", kNaN, kNaN, false, false, lref, "",
                R"(\dot V\le-w_k<0\ \text{on}\ \{c_{k+1}\le V\le c_k\},\ |z_2|\le(c_{res}P_{11}/\det P)^{1/2})"};
      if (!run_levels) {
        res.evidence = "not_applicable";
        res.note = "not run: no level to start from (every start is at V = 0) or P not positive definite";
      } else {
        res.value = lr.z2_bound;
        res.margin = s.z2_target > 0 ? s.z2_target - lr.z2_bound : kNaN;
        res.holds = proved && (s.z2_target == 0 || lr.z2_bound <= s.z2_target);
        // undecided (budget) is no evidence either way: not_applicable, the note says undecided
        res.evidence = proved ? "proved" : lr.evidence == Evidence::kRefuted ? "refuted" : "not_applicable";
        res.note = fmt::format("{}: |d − d̂| <= {} rad/s² (target {}), |z1| <= {} rad/s once V <= c_res = {} "
                               "(= {}·V_b); V̇ < 0 on {{c_res <= V <= c_max = {}}} ({} slabs, {} boxes), P11 = {}; "
                               "vs the Lemma-style T2s.residual {} rad/s²; {}",
                               evidence_name(lr.evidence), g4(lr.z2_bound),
                               s.z2_target > 0 ? g4(s.z2_target) : std::string("none"), g4(lr.z1_bound), g4(lr.c_res),
                               so.V_b > 0 ? g4(lr.c_res / so.V_b) : std::string("n/a"), g4(lr.c_max),
                               lr.slabs.size(), lr.boxes, g4(so.P11), g4(so.z2_bound), lr.message);
      }
      checks.push_back(res);
      const double c_res = proved ? lr.c_res : kNaN;
      Check tb = time_row(
          "T2s.time_bound_levels", "sound", lref, proved, run_levels ? lr.message : std::string("not run"), so.P11,
          c_res, [&](double V0) { return t2_level_time(lr, V0, lr.c_res); },
          R"(T\le\sum_k\frac{c_k-c_{k+1}}{w_k}\ \text{to reach}\ V\le c_{res})", "proved");
      if (proved) {
        double run_v0 = 0;
        for (const Seg& sg : segments(so.P11, c_res)) run_v0 = std::max(run_v0, sg.V0);
        tb.note = fmt::format("the verdict on the observer's time rests on this row: c_res = {} {} the run's largest "
                              "start V = {} (T2s.time_bound measures to V_b = {} instead); ",
                              g4(c_res), c_res < run_v0 ? "<" : ">=", g4(run_v0), g4(so.V_b)) + tb.note;
      }
      checks.push_back(tb);
      if (proved) {  // the plot: the run's segment with the largest start, if above c_res
        const std::vector<Seg> segs = segments(so.P11, c_res);
        const auto top = std::max_element(segs.begin(), segs.end(), [](const Seg& a, const Seg& b2) { return a.V0 < b2.V0; });
        if (top != segs.end() && top->V0 > c_res && top->V0 <= lr.c_max) {
          std::vector<double> st, sv;
          for (const Record& rec : sim2.records)
            if (rec.t >= top->t_start && rec.t <= top->t_end) {
              const auto [z1, z2] = z_of(rec);
              st.push_back(rec.t);
              sv.push_back(t2_V(c.a1, so.P11, z1, z2));
            }
          BoundSeries sr = t2_level_series(lr, top->V0, top->t_start, st, sv);
          sr.check_id = "T2s.time_bound_levels";
          sr.channel = ch;
          sr.title = fmt::format("Theorem 2, channel {}: V_FDO along the run from t = {} s (V0 = {}){}", ch,
                                 g4(top->t_start), g4(top->V0), t2_note);
          sr.y_label = "V_FDO";
          sr.premise = fmt::format("V̇_FDO <= −w_k proved on each slab c_(k+1) <= V <= c_k down to c_res = {}, "
                                   "|ḋ| <= ϑ = {} (Assumption 1 on the segment)",
                                   g4(c_res), g4(c.vartheta));
          series.push_back(std::move(sr));
        }
      }
      Check z0{"T2s.time_bound_levels_z0", ch, "sound", kNaN, kNaN, false, false, lref, "",
               R"(T\le\sum_k\frac{c_k-c_{k+1}}{w_k}\ \ge\ T_{sim},\ V_0=f\,V_b)"};
      z0.evidence = "not_applicable";
      if (!proved || !(V0_z0 > 0)) {
        z0.note = "not run: " + std::string(!proved ? "the level-set bounds are not proved" : "no V_b to start from");
      } else {
        const double z2_0 = std::sqrt(V0_z0 / 2);  // z1 = 0: V = 2 z2²
        const double T = t2_level_time(lr, V0_z0, c_res);
        const double T_vb = so.V_b >= lr.c_res ? t2_level_time(lr, V0_z0, so.V_b) : kNaN;
        double worst = -1;
        bool entered_all = true;
        std::string per;
        std::vector<double> rates{0.0};
        if (c.vartheta > 0) rates.insert(rates.end(), {c.vartheta, -c.vartheta});
        T2SimulatedRun plotted;  // the run the plot shows: never entered, else the latest entry
        double plotted_key = -INFINITY, plotted_dd = 0;
        for (double dd : rates) {
          T2SimulatedRun run =
              t2_simulate(c, so.P11, 0.0, z2_0, dd, c_res, std::min(std::max(T, 1.0), 20.0), 1e-5, 20000);
          const double te = run.entry;
          per += fmt::format("{}ḋ = {}: {} s", per.empty() ? "" : ", ", g4(dd), g4(te));
          if (std::isnan(te)) entered_all = false;
          else worst = std::max(worst, te);
          if ((std::isnan(te) ? INFINITY : te) > plotted_key) {
            plotted_key = std::isnan(te) ? INFINITY : te;
            plotted_dd = dd;
            plotted = std::move(run);
          }
        }
        BoundSeries sr = t2_level_series(lr, V0_z0, 0.0, plotted.t, plotted.V);
        sr.check_id = "T2s.time_bound_levels_z0";
        sr.channel = ch;
        sr.title = fmt::format("Theorem 2, channel {}: V_FDO of the error system (32)–(33) from z1 = 0, z2 = {} rad/s² "
                               "(V0 = {}·V_b), constant ḋ = {} ({})",
                               ch, g4(z2_0), g4(s.t2_start_factor), g4(plotted_dd),
                               std::isinf(plotted_key) ? "never inside V <= c_res" : "the latest entry of ḋ ∈ {0, ±ϑ}");
        sr.y_label = "V_FDO";
        sr.premise = fmt::format("V̇_FDO <= −w_k proved on each slab c_(k+1) <= V <= c_k down to c_res = {}, |ḋ| <= ϑ = {}",
                                 g4(c_res), g4(c.vartheta));
        series.push_back(std::move(sr));
        z0.value = T;
        z0.evidence = "proved";
        if (entered_all) {
          z0.margin = T - worst;
          z0.holds = T >= worst;
          if (worst > 0) z0.ratio_to_simulation = T / worst;
        } else {
          z0.margin = kNaN;
          z0.holds = false;  // the simulation did not reach c_res within the simulated span: contradicted or too short
        }
        if (!z0.holds) z0.evidence = "refuted";
        z0.note = fmt::format("from z1 = 0, z2 = {} rad/s² (V0 = {}·V_b = {}): proved time to V <= c_res = {}: {} s "
                              "(to V_b: {} s, the Lemma-style T2s.time_bound_z0 gives {} s) vs simulated entry (worst "
                              "over constant ḋ ∈ {{0, ±ϑ}}) {} s, ratio {}; {}{}",
                              g4(z2_0), g4(s.t2_start_factor), g4(V0_z0), g4(c_res), g4(T), g4(T_vb),
                              g4(t2_sound_time(so, V0_z0)), g4(worst), worst > 0 ? g4(T / worst) : std::string("n/a"),
                              per, z0.holds ? "" : "; CONTRADICTED or not reached in the simulated span");
      }
      checks.push_back(z0);
    }
  }

  // ---------------------------------------------------------------- policy
  for (const Check& c : checks)
    if (std::find(known.begin(), known.end(), c.id) == known.end())
      throw std::logic_error("certify: check id " + c.id + " missing from known_check_ids()");
  // a row the simulation refutes is failed, never "vacuous" (issue 9)
  for (Check& c : checks)
    if (c.evidence == "refuted" && c.vacuous) grade_contradicted(c);
  apply_policy(checks, s.policy);
  hints.scenario = &cfg;
  hints.loop1 = &loop1;
  hints.loop2 = &loop2;
  hints.t0 = t0;
  hints.horizon = horizon;
  hints.p11_min = s.p11_min;
  hints.p11_max_factor = s.p11_max_factor;
  hints.z2_target = s.z2_target;
  for (Check& c : checks)
    if (c.required && !c.holds) c.hint = hint_for(c, hints);
  CertifyResult out;
  for (BoundSeries& sr : series)  // a series has its row's final evidence (after premise_refuted, …)
    for (const Check& c : checks)
      if (c.id == sr.check_id && c.channel == sr.channel) sr.evidence = c.evidence;
  out.series = std::move(series);
  out.checks = checks;
  out.certified = certified(checks);
  for (const Check& c : checks)
    if (c.required && !c.holds)
      out.failed_summary += fmt::format("{}{}[{}]", out.failed_summary.empty() ? "" : ", ", c.id, c.channel);
  out.policy = s.policy;
  out.runs_note = fmt::format("Theorem 1 on the run '{}'{}; Theorem 2 on the run '{}'{}", t1_run->label,
                              t1_run == &synth ? " (ADDED: the file has no FACM/FDOACM run; gains of the file's loop)"
                                               : " (from the file)",
                              t2_run->label,
                              t2_run == &synth2 ? " (ADDED: the file has no FDOACM run with the observer)" : " (from the file)");
  return out;
}

std::vector<std::string> known_check_ids() {
  return {"T1.h1",          "T1.h2",          "T1.residual",       "T1.settling_bound",  "T1.direct",
          "G.attitude_band", "S.producible", "T1s.domain",     "T1s.h1",         "T1s.h2",            "T1s.residual",       "T1s.settling_bound",
          "T1s.direct",     "T1s.invariant_domain", "A1.rate_bound",  "T2.P",              "T2.Pi",              "T2.time_bound",
          "T2.time_bound_printed_eq",         "T2.direct",         "T2s.P",              "T2s.Pi",
          "T2s.residual",   "T2s.time_bound", "T2s.time_bound_z0", "T2s.direct",
          "T1s.settling_comparison",          "T1s.exponential_phase",              "T2s.residual_levels",
          "T2s.time_bound_levels",            "T2s.time_bound_levels_z0",           "S.authority",
          "S.sampled_data",                   "S.command_filter",                   "S.other_law"};
}

}  // namespace quadcert::proofs
