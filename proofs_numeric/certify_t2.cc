#include "proofs_numeric/certify_t2.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "proofs_numeric/certify_conditions.h"
#include "proofs_numeric/certify_rows.h"
#include "proofs_numeric/direct_check.h"
#include "proofs_numeric/theorem1.h"
#include "proofs_numeric/theorem2_proof.h"

namespace quadcert::proofs {

using controllers::Record;
using namespace certify_rows;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::string kRefSound = "Theorem 2, sound replacement of (34)/(44) (docs/proofs/theorem2.md)";
const std::string kRefLevels = "Theorem 2, level-set bounds on the true (32)–(33) (docs/proofs/theorem2.md §9)";

// z = (x2 − x̂2, d − d̂) of channel j (35)
std::pair<double, double> z_of(const Record& r, int j) { return {r.x2[j] - r.xhat2[j], r.d[j] - r.dhat_obs[j]}; }

// The box of the Theorem-2 direct checks: |z1| <= box.z1 (log-scaled), |z2| <= box.z2, |ḋ| <= ϑ.
Box t2_box(const CertifyParams& s, double vartheta) {
  Box box;
  box.names = {"z1", "z2", "d_dot"};
  box.lo = {-s.box_z1, -s.box_z2, -vartheta};
  box.hi = {s.box_z1, s.box_z2, vartheta};
  box.log_scale = {true, false, false};
  return box;
}

// The constant disturbance rates the error system is simulated with: 0 and ±ϑ.
std::vector<double> constant_rates(double vartheta) {
  std::vector<double> rates{0.0};
  if (vartheta > 0) rates.insert(rates.end(), {vartheta, -vartheta});
  return rates;
}
}  // namespace

std::vector<T2Segment> t2_segments(const T2ChannelInputs& in, double a1, double P11, double level) {
  const int j = in.j;
  std::vector<T2Segment> out;
  for (std::size_t k = 0; k + 1 < in.cuts.size(); ++k) {
    std::vector<Record> seg;
    for (const Record& r : in.records)
      if (r.t >= in.cuts[k] && r.t < in.cuts[k + 1] && (k == 0 || r.t > in.cuts[k])) seg.push_back(r);
    if (seg.size() < 2) continue;
    const auto [z1, z2] = z_of(seg.front(), j);
    const double tin = time_in_for_good(
        seg,
        [&](const Record& r) {
          const auto [a, b] = z_of(r, j);
          return t2_V(a1, P11, a, b);
        },
        level);
    out.push_back({t2_V(a1, P11, z1, z2), seg.front().t, seg.back().t, tin - seg.front().t});
  }
  return out;
}

Check t2_time_row(const T2ChannelInputs& in, const std::string& id, CheckForm form, const std::string& ref,
                  bool premise, const std::string& premise_note, double a1, double P11, double level,
                  const std::function<double(double)>& bound, const std::string& latex, CheckEvidence evidence) {
  Check r{id, kChannel[in.j], form, kNaN, kNaN, false, false, ref, "", latex};
  r.evidence = premise ? evidence : CheckEvidence::kNotApplicable;
  if (!(level >= 0) || !std::isfinite(level)) {
    r.note = "no level to measure against: " + premise_note;
    r.evidence = CheckEvidence::kNotApplicable;
    return r;
  }
  bool ok = true;
  // value/margin: over the segments that start outside the level set (the ones whose
  // convergence the row certifies); a segment that starts inside has bound 0 = simulated 0.
  double worst_margin = INFINITY, worst_ratio = 0, first_bound = kNaN;
  double outside_bound = -INFINITY, outside_margin = INFINITY;
  std::string seg_notes;
  int inside = 0, n_seg = 0;
  for (const T2Segment& sg : t2_segments(in, a1, P11, level)) {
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
  if (premise && !ok) r.evidence = CheckEvidence::kRefuted;  // a simulated segment takes longer than the bound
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
           in.run_note;
  return r;
}

Check t2_direct_row(const T2ChannelInputs& in, const T2Channel& c, const T2Printed& pr) {
  const CertifyParams& s = in.s;
  const Sym2 P = t2_P(c.a1, pr.P11);
  const double gam = pr.pi_ref * std::sqrt(P.lambda_min()) / P.lambda_max();
  const Box box = t2_box(s, c.vartheta);
  const double P11 = pr.P11;
  const auto f = [&](const std::vector<double>& y) {
    const double z1 = nonzero(y[0]);
    return t2_Vdot(c, P11, z1, y[1], y[2]) + gam * std::sqrt(std::max(0.0, t2_V(c.a1, P11, z1, y[1])));
  };
  DirectCheckParams dp = s.direct;
  dp.seed = s.direct.seed + 7000u + static_cast<unsigned>(in.j);
  const auto r = maximise_violation(f, box, dp);
  return direct_row("T2.direct", kChannel[in.j], CheckForm::kPrinted, "Theorem 2, eq. (44)", r, box,
                    fmt::format("V̇_FDO on (32)–(33), |ḋ| <= ϑ, γ = λmin(Π(r_ref))λmin(P)^{{1/2}}/λmax(P) = {}{}",
                                g4(gam), gam > 0 ? "" : " (Π ≻ 0 nowhere: the weakest form V̇ <= 0 is checked)"),
                    R"(\max_{|z_1|\le\bar z_1,|z_2|\le\bar z_2,|\dot d|\le\vartheta}\dot V_{FDO}+\gamma V_{FDO}^{1/2}\le0)");
}

T2ConstantRateEntries t2_constant_rate_entries(const T2Channel& c, double P11, double z2_0, double level,
                                               double t_max, std::size_t max_points) {
  T2ConstantRateEntries e;
  double latest_key = -INFINITY;  // the run kept: never entered (+inf), else the latest entry
  for (double dd : constant_rates(c.vartheta)) {
    T2SimulatedRun run = t2_simulate(c, P11, 0.0, z2_0, dd, level, t_max, 1e-5, max_points);
    const double te = run.entry;
    e.per_rate += fmt::format("{}ḋ = {}: {} s", e.per_rate.empty() ? "" : ", ", g4(dd), g4(te));
    if (std::isnan(te)) e.entered_all = false;
    else e.worst = std::max(e.worst, te);
    const double key = std::isnan(te) ? INFINITY : te;
    if (key > latest_key) {
      latest_key = key;
      e.latest_rate = dd;
      e.latest = std::move(run);
    }
  }
  e.latest_never_entered = std::isinf(latest_key);
  return e;
}

// the same bound from a non-trivial start (the runs start inside V <= V_b)
Check t2s_time_bound_z0_row(const T2ChannelInputs& in, const T2Channel& c, const T2Sound& so) {
  const CertifyParams& s = in.s;
  Check r{"T2s.time_bound_z0", kChannel[in.j], CheckForm::kSound, kNaN, kNaN, false, false, kRefSound, "",
          R"(T_s=\tfrac{2}{\gamma}(V_0^{1/2}-V_b^{1/2})\ \ge\ T_{sim},\ V_0=f\,V_b)"};
  if (!(so.pi0 > 0)) {
    r.note = "not run: no sound constant (" + so.why + ")";
    return r;
  }
  const double V0 = s.t2_start_factor * so.V_b, z2_0 = std::sqrt(V0 / 2);  // z1 = 0: V = 2 z2²
  const double T = t2_sound_time(so, V0);
  const double t_sim_max = std::min(T, 20.0);
  const T2ConstantRateEntries e = t2_constant_rate_entries(c, so.P11, z2_0, so.V_b, t_sim_max, 0);
  const double worst = e.worst;
  const bool entered_all = e.entered_all;
  const std::string& per = e.per_rate;
  r.value = T;
  r.evidence = CheckEvidence::kSampled;
  if (entered_all) {
    r.margin = T - worst;
    r.holds = T >= worst;
    if (worst > 0) r.ratio_to_simulation = T / worst;
    if (!r.holds) r.evidence = CheckEvidence::kRefuted;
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
    if (!r.holds) r.evidence = CheckEvidence::kRefuted;
  }
  return r;
}

void t2s_direct_rows(const T2ChannelInputs& in, const T2Channel& c, const T2Sound& so,
                     const std::vector<std::string>& inheritor_ids, std::vector<Check>& checks) {
  const CertifyParams& s = in.s;
  const int j = in.j;
  const std::string ch = kChannel[j];
  if (!(so.pi0 > 0)) {
    checks.push_back({"T2s.direct", ch, CheckForm::kSound, kNaN, kNaN, false, false, kRefSound,
                      "not run: no sound constant (Π_s not positive definite)", ""});
    checks.back().evidence = CheckEvidence::kNotApplicable;
    return;
  }
  const Box box = t2_box(s, c.vartheta);
  const auto f = [&](const std::vector<double>& y) {
    const double z1 = nonzero(y[0]);
    return t2_Vdot(c, so.P11, z1, y[1], y[2]) + so.gamma * std::sqrt(std::max(0.0, t2_V(c.a1, so.P11, z1, y[1])));
  };
  // outside the reached level set: V >= V_b
  const auto g0 = [&](const std::vector<double>& y) { return t2_V(c.a1, so.P11, nonzero(y[0]), y[1]) - so.V_b; };
  DirectCheckParams dp = s.direct;
  dp.seed = s.direct.seed + 9000u + static_cast<unsigned>(j);
  const auto r = maximise_violation(f, box, dp, g0);
  Check row = direct_row("T2s.direct", ch, CheckForm::kSound, kRefSound, r, box,
                         fmt::format("V̇_FDO on (32)–(33) where V >= V_b = {}, γ = {}", g4(so.V_b), g4(so.gamma)),
                         R"(\max_{\text{box},\,V\ge V_b}\dot V_{FDO}+\gamma V_{FDO}^{1/2}\le0)");
  // Then the interval branch-and-bound on the same set (theorem2_proof.h), seeded with the
  // falsifier's worst point: proved replaces sampled; refuted gives the point.
  ProverParams pp;
  if (!r.argmax.empty()) pp.seeds.push_back(t2_prover_point(nonzero(r.argmax[0]), r.argmax[1]));
  const T2DecreaseProof pf = t2_prove_sound_decrease(c, so, s.box_z1, s.box_z2, pp);
  row.note += fmt::format("; interval prover: {} ({} boxes): {}", evidence_name(pf.prover.evidence), pf.prover.boxes,
                          pf.message);
  if (pf.prover.evidence == Evidence::kProved && row.evidence != CheckEvidence::kNotApplicable) {
    // the value is what is proved (issue 27): the prover's bound on the stated set, not
    // the falsifier's sampled maximum (a lower bound on the truth)
    row.note = fmt::format("value = the proved bound {} of the prover's function on the stated set (interval "
                           "arithmetic); the falsifier's sampled maximum {} is a lower bound on the truth; ",
                           g4(pf.prover.proved_upper), g4(row.value)) +
               row.note;
    row.value = pf.prover.proved_upper;
    row.margin = -pf.prover.proved_upper;
    row.evidence = CheckEvidence::kProved;
    row.holds = true;
    // what the proof excludes (issue 27): Theorem 2 needs |ḋ| <= ϑ, which a jump of d breaks
    int n_jumps = 0;
    for (const auto& jp : in.jumps) n_jumps += std::abs(jp.size[j]) > 0;
    if (n_jumps > 0)
      row.note += fmt::format("; it holds BETWEEN the disturbance's {} jump(s) on this channel only: at a jump "
                              "|ḋ| is unbounded and Assumption 1 fails (A1.rate_bound), so the proof restarts "
                              "from the state after each jump",
                              n_jumps);
  } else if (pf.prover.evidence == Evidence::kRefuted) {
    row.evidence = CheckEvidence::kRefuted;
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
  for (Check& inh : checks) {
    if (inh.channel != ch ||
        std::find(inheritor_ids.begin(), inheritor_ids.end(), inh.id) == inheritor_ids.end())
      continue;
    if (inh.evidence == CheckEvidence::kNotApplicable || inh.evidence == CheckEvidence::kRefuted || inh.vacuous) continue;
    const bool outside = inh.id == "T2s.time_bound_z0" && !z0_in_box;
    inh.evidence = row.evidence == CheckEvidence::kRefuted                 ? CheckEvidence::kNotApplicable
                   : row.evidence == CheckEvidence::kProved && !outside ? CheckEvidence::kProved
                                                          : CheckEvidence::kSampled;
    inh.note += fmt::format("; premise T2s.direct {} on |z1| <= {}, |z2| <= {}", row.evidence, g4(s.box_z1),
                            g4(s.box_z2));
    if (outside)
      inh.note += fmt::format(", but {{V <= V0}} reaches |z1| = {}, |z2| = {} outside that box: the premise "
                              "covers part of the trajectory only (enlarge certify.box.z1, certify.box.z2)",
                              g4(z1_reach), g4(z2_reach));
  }
  checks.push_back(row);
}

namespace {

// T2s.time_bound_levels_z0: the proved level-set time from V0 = f·V_b (z1 = 0) against the error
// system simulated with constant ḋ ∈ {0, ±ϑ}; the plot shows the run that never entered, else the
// latest entry.
Check t2_levels_z0_row(const T2ChannelInputs& in, const T2Channel& c, const T2Sound& so, const T2LevelResult& lr,
                       bool proved, double V0_z0, double c_res, std::vector<BoundSeries>& series) {
  const CertifyParams& s = in.s;
  const std::string ch = kChannel[in.j];
  Check z0{"T2s.time_bound_levels_z0", ch, CheckForm::kSound, kNaN, kNaN, false, false, kRefLevels, "",
           R"(T\le\sum_k\frac{c_k-c_{k+1}}{w_k}\ \ge\ T_{sim},\ V_0=f\,V_b)"};
  z0.evidence = CheckEvidence::kNotApplicable;
  if (!proved || !(V0_z0 > 0)) {
    z0.note = "not run: " + std::string(!proved ? "the level-set bounds are not proved" : "no V_b to start from");
    return z0;
  }
  const double z2_0 = std::sqrt(V0_z0 / 2);  // z1 = 0: V = 2 z2²
  const double T = t2_level_time(lr, V0_z0, c_res);
  const double T_vb = so.V_b >= lr.c_res ? t2_level_time(lr, V0_z0, so.V_b) : kNaN;
  T2ConstantRateEntries e =
      t2_constant_rate_entries(c, so.P11, z2_0, c_res, std::min(std::max(T, 1.0), 20.0), 20000);
  const double worst = e.worst;
  const bool entered_all = e.entered_all;
  const std::string& per = e.per_rate;
  const T2SimulatedRun& plotted = e.latest;
  BoundSeries sr = t2_level_series(lr, V0_z0, 0.0, plotted.t, plotted.V);
  sr.check_id = "T2s.time_bound_levels_z0";
  sr.channel = ch;
  sr.title = fmt::format("Theorem 2, channel {}: V_FDO of the error system (32)–(33) from z1 = 0, z2 = {} rad/s² "
                         "(V0 = {}·V_b), constant ḋ = {} ({})",
                         ch, g4(z2_0), g4(s.t2_start_factor), g4(e.latest_rate),
                         e.latest_never_entered ? "never inside V <= c_res" : "the latest entry of ḋ ∈ {0, ±ϑ}");
  sr.y_label = "V_FDO";
  sr.premise = fmt::format("V̇_FDO <= −w_k proved on each slab c_(k+1) <= V <= c_k down to c_res = {}, |ḋ| <= ϑ = {}",
                           g4(c_res), g4(c.vartheta));
  series.push_back(std::move(sr));
  z0.value = T;
  z0.evidence = CheckEvidence::kProved;
  if (entered_all) {
    z0.margin = T - worst;
    z0.holds = T >= worst;
    if (worst > 0) z0.ratio_to_simulation = T / worst;
  } else {
    z0.margin = kNaN;
    z0.holds = false;  // the simulation did not reach c_res within the simulated span: contradicted or too short
  }
  if (!z0.holds) z0.evidence = CheckEvidence::kRefuted;
  z0.note = fmt::format("from z1 = 0, z2 = {} rad/s² (V0 = {}·V_b = {}): proved time to V <= c_res = {}: {} s "
                        "(to V_b: {} s, the Lemma-style T2s.time_bound_z0 gives {} s) vs simulated entry (worst "
                        "over constant ḋ ∈ {{0, ±ϑ}}) {} s, ratio {}; {}{}",
                        g4(z2_0), g4(s.t2_start_factor), g4(V0_z0), g4(c_res), g4(T), g4(T_vb),
                        g4(t2_sound_time(so, V0_z0)), g4(worst), worst > 0 ? g4(T / worst) : std::string("n/a"), per,
                        z0.holds ? "" : "; CONTRADICTED or not reached in the simulated span");
  return z0;
}

// The plot of T2s.time_bound_levels: the run's segment with the largest start, if above c_res.
void t2_levels_series(const T2ChannelInputs& in, const T2Channel& c, const T2Sound& so, const T2LevelResult& lr,
                      double c_res, std::vector<BoundSeries>& series) {
  const std::string ch = kChannel[in.j];
  const std::vector<T2Segment> segs = t2_segments(in, c.a1, so.P11, c_res);
  const auto top =
      std::max_element(segs.begin(), segs.end(), [](const T2Segment& a, const T2Segment& b2) { return a.V0 < b2.V0; });
  if (top == segs.end() || !(top->V0 > c_res) || !(top->V0 <= lr.c_max)) return;
  std::vector<double> st, sv;
  for (const Record& rec : in.records)
    if (rec.t >= top->t_start && rec.t <= top->t_end) {
      const auto [z1, z2] = z_of(rec, in.j);
      st.push_back(rec.t);
      sv.push_back(t2_V(c.a1, so.P11, z1, z2));
    }
  BoundSeries sr = t2_level_series(lr, top->V0, top->t_start, st, sv);
  sr.check_id = "T2s.time_bound_levels";
  sr.channel = ch;
  sr.title = fmt::format("Theorem 2, channel {}: V_FDO along the run from t = {} s (V0 = {}){}", ch, g4(top->t_start),
                         g4(top->V0), in.run_note);
  sr.y_label = "V_FDO";
  sr.premise = fmt::format("V̇_FDO <= −w_k proved on each slab c_(k+1) <= V <= c_k down to c_res = {}, "
                           "|ḋ| <= ϑ = {} (Assumption 1 on the segment)",
                           g4(c_res), g4(c.vartheta));
  series.push_back(std::move(sr));
}

}  // namespace

// Level-set bounds (theorem2_proof.h, docs/proofs/theorem2.md §9): V̇ <= −w_k proved by interval
// arithmetic on each slab {c_{k+1} <= V <= c_k} from c_max (>= every start) down to the smallest
// proved level c_res; then |d − d̂| <= (c_res P11/det P)^{1/2} and the time to reach {V <= c_res}
// is <= Σ ΔV_k/w_k. The certificate's time verdict rests on these rows: c_res is far below V_b, so
// a run that starts inside V <= V_b (T2s.time_bound vacuous) still starts above c_res and the bound
// says something.
void t2_level_rows(const T2ChannelInputs& in, const T2Channel& c, const T2Sound& so, std::vector<Check>& checks,
                   std::vector<BoundSeries>& series) {
  const CertifyParams& s = in.s;
  const std::string ch = kChannel[in.j];
  double c_max = 0;
  for (const T2Segment& sg : t2_segments(in, c.a1, so.P11, 0.0)) c_max = std::max(c_max, sg.V0);
  const double V0_z0 = so.V_b > 0 ? s.t2_start_factor * so.V_b : 0.0;
  c_max = std::max(c_max, V0_z0);
  const bool run_levels = c_max > 0 && 2 * so.P11 > c.a1 * c.a1;
  T2LevelResult lr;
  if (run_levels) lr = t2_level_set_bounds(c, so.P11, T2LevelParams{.c_max = c_max});
  const bool proved = run_levels && lr.evidence == Evidence::kProved;
  Check res{"T2s.residual_levels", ch, CheckForm::kSound, kNaN, kNaN, false, false, kRefLevels, "",
            R"(\dot V\le-w_k<0\ \text{on}\ \{c_{k+1}\le V\le c_k\},\ |z_2|\le(c_{res}P_{11}/\det P)^{1/2})"};
  if (!run_levels) {
    res.evidence = CheckEvidence::kNotApplicable;
    res.note = "not run: no level to start from (every start is at V = 0) or P not positive definite";
  } else {
    res.value = lr.z2_bound;
    res.margin = s.z2_target > 0 ? s.z2_target - lr.z2_bound : kNaN;
    res.holds = proved && (s.z2_target == 0 || lr.z2_bound <= s.z2_target);
    // undecided (budget) is no evidence either way: not_applicable, the note says undecided
    res.evidence = proved ? CheckEvidence::kProved : lr.evidence == Evidence::kRefuted ? CheckEvidence::kRefuted : CheckEvidence::kNotApplicable;
    res.note = fmt::format("{}: |d − d̂| <= {} rad/s² (target {}), |z1| <= {} rad/s once V <= c_res = {} "
                           "(= {}·V_b); V̇ < 0 on {{c_res <= V <= c_max = {}}} ({} slabs, {} boxes), P11 = {}; "
                           "vs the Lemma-style T2s.residual {} rad/s²; {}",
                           evidence_name(lr.evidence), g4(lr.z2_bound),
                           s.z2_target > 0 ? g4(s.z2_target) : std::string("none"), g4(lr.z1_bound), g4(lr.c_res),
                           so.V_b > 0 ? g4(lr.c_res / so.V_b) : std::string("n/a"), g4(lr.c_max), lr.slabs.size(),
                           lr.boxes, g4(so.P11), g4(so.z2_bound), lr.message);
  }
  checks.push_back(res);
  const double c_res = proved ? lr.c_res : kNaN;
  Check tb = t2_time_row(
      in, "T2s.time_bound_levels", CheckForm::kSound, kRefLevels, proved, run_levels ? lr.message : std::string("not run"), c.a1,
      so.P11, c_res, [&](double V0) { return t2_level_time(lr, V0, lr.c_res); },
      R"(T\le\sum_k\frac{c_k-c_{k+1}}{w_k}\ \text{to reach}\ V\le c_{res})", CheckEvidence::kProved);
  if (proved) {
    double run_v0 = 0;
    for (const T2Segment& sg : t2_segments(in, c.a1, so.P11, c_res)) run_v0 = std::max(run_v0, sg.V0);
    tb.note = fmt::format("the verdict on the observer's time rests on this row: c_res = {} {} the run's largest "
                          "start V = {} (T2s.time_bound measures to V_b = {} instead); ",
                          g4(c_res), c_res < run_v0 ? "<" : ">=", g4(run_v0), g4(so.V_b)) +
              tb.note;
  }
  checks.push_back(tb);
  if (proved) t2_levels_series(in, c, so, lr, c_res, series);
  checks.push_back(t2_levels_z0_row(in, c, so, lr, proved, V0_z0, c_res, series));
}

void t2_channel_rows(const T2ChannelInputs& in, std::vector<Check>& checks, std::vector<BoundSeries>& series) {
  const CertifyParams& s = in.s;
  const int j = in.j;
  const std::string ch = kChannel[j];
  a1_rate_row(checks, j, in.vartheta, in.jumps, in.disturbance_kind);
  const T2Channel c{in.loop.fdo.A1[j], in.loop.fdo.A2[j], in.loop.fdo.k[j], in.vartheta};
  const double p11_max = s.p11_max_factor * c.a1 * c.a1;
  const T2Printed pr = t2_analyse_printed(c, s.p11_min, p11_max);
  const std::string variant = in.loop.fdo.sqrt_in_dhat ? "; NOTE observer.sqrt_in_dhat is on: (32)–(33) are not its "
                                                         "error system, these rows are for the printed (31)"
                                                       : "";
  t2_printed_gain_rows(checks, ch, c, pr, variant);
  const T2Sound so = t2_optimise_sound(c, s.p11_min, p11_max);

  // printed (45), derived and printed forms, with the most favourable λmin(Π(r_ref))
  const double level_for_printed = so.ok || so.V_b > 0 ? t2_V(c.a1, pr.P11, 0, so.z2_bound) : kNaN;
  const std::string prem = pr.r.empty ? std::string("Π is positive definite for no r ∈ (0, 1)")
                                      : fmt::format("Π ≻ 0 fails for r < {}", g4(pr.r.lo));
  checks.push_back(t2_time_row(
      in, "T2.time_bound", CheckForm::kPrinted, "Theorem 2, eq. (45) (derived form, λmin(P)^{1/2})", pr.holds_on_all, prem, c.a1,
      pr.P11, level_for_printed, [&](double V0) { return t2_time_bound(c.a1, pr.P11, pr.pi_ref, V0, false); },
      R"(T\le\frac{2\lambda_{\max}(P)}{\lambda_{\min}(\Pi)\lambda_{\min}(P)^{1/2}}V_{FDO}(0)^{1/2})", CheckEvidence::kSimulated));
  checks.back().note = fmt::format("λmin(Π) = {} at r = {}; ", g4(pr.pi_ref), g4(pr.r_ref)) + checks.back().note;
  checks.push_back(t2_time_row(
      in, "T2.time_bound_printed_eq", CheckForm::kPrinted, "Theorem 2, eq. (45) as printed (λmin(P))", pr.holds_on_all, prem,
      c.a1, pr.P11, level_for_printed, [&](double V0) { return t2_time_bound(c.a1, pr.P11, pr.pi_ref, V0, true); },
      R"(T\le\frac{2\lambda_{\max}(P)}{\lambda_{\min}(\Pi)\lambda_{\min}(P)}V_{FDO}(0)^{1/2})", CheckEvidence::kSimulated));
  checks.push_back(t2_direct_row(in, c, pr));

  // sound rows
  t2_sound_gain_rows(checks, ch, c, so, s, variant);
  checks.push_back(t2_time_row(in, "T2s.time_bound", CheckForm::kSound, kRefSound, so.pi0 > 0, so.why, c.a1, so.P11, so.V_b,
                               [&](double V0) { return t2_sound_time(so, V0); },
                               R"(T_s=\tfrac{2}{\gamma}(V_0^{1/2}-V_b^{1/2})\ \text{to reach}\ V\le V_b)", CheckEvidence::kSampled));
  checks.push_back(t2s_time_bound_z0_row(in, c, so));
  // the rows that rest on T2s.direct's decrease inequality inherit its evidence
  t2s_direct_rows(in, c, so, {"T2s.residual", "T2s.time_bound", "T2s.time_bound_z0"}, checks);
  t2_level_rows(in, c, so, checks, series);
}

}  // namespace quadcert::proofs
