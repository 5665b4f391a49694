#include "studies/paper/claims.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "model/math.h"
#include "studies/paper/signal_measures.h"

namespace quadcert::studies {
namespace {

constexpr const char* kName[3] = {"roll", "pitch", "yaw"};

std::string num(double v, int digits = 3) {
  if (std::isinf(v) && v > 0) return "never";  // settle_time_within: never settles
  if (std::isnan(v)) return "n/a";
  return fmt::format("{:.{}g}", v, digits);
}
nlohmann::json jnum(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

Verdict all_of(const std::vector<int>& oks) {
  // 1 holds, 0 fails, -1 undetermined (NaN): any failure fails, else any NaN is undetermined.
  if (std::find(oks.begin(), oks.end(), 0) != oks.end()) return Verdict::kFails;
  if (std::find(oks.begin(), oks.end(), -1) != oks.end()) return Verdict::kUndetermined;
  return Verdict::kHolds;
}
// NaN (no data) is undetermined; +inf ("never settles") compares as a number, so a loop that
// never settles fails "settles by X". Two infinities cannot be ranked: undetermined.
int le(double a, double b) {
  if (std::isnan(a) || std::isnan(b) || (std::isinf(a) && std::isinf(b))) return -1;
  return a <= b ? 1 : 0;
}
int lt(double a, double b) {
  if (std::isnan(a) || std::isnan(b) || (std::isinf(a) && std::isinf(b))) return -1;
  return a < b ? 1 : 0;
}

double horizon_of(const RunSignals& r) { return r.t.empty() ? 0.0 : r.t.back(); }
double t_begin(const RunSignals& r) { return r.t.empty() ? 0.0 : r.t.front(); }

/// max(|λ1|, |λ2|) sample by sample.
std::vector<double> lambda_mag(const ChannelSignals& c) {
  std::vector<double> m(c.lambda1.size());
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = std::max(std::abs(c.lambda1[i]), std::abs(c.lambda2[i]));
  return m;
}

std::vector<double> diff(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = a[i] - b[i];
  return out;
}

std::string per_channel(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::string& la,
                        const std::string& lb, const std::string& unit) {
  std::string s;
  for (int j = 0; j < 3; ++j) {
    if (j) s += "; ";
    s += fmt::format("{}: {} {} vs {} {}{}", kName[j], la, num(a[j]), lb, num(b[j]), unit);
  }
  return s;
}

Claim s1_settle(const ClaimInputs& in, const ClaimThresholds& th) {
  Claim c{"S1.settle", "Scenario 1", "Fig. 5",
          "The attitude tracking error tends to zero around 2.5 s, with or without the anti-saturation "
          "auxiliary system (FACM and NDI).",
          "", "", Verdict::kUndetermined, {}};
  const double limit = 2.5 * th.about_factor;
  std::vector<int> oks;
  std::array<double, 3> a{}, b{};
  for (int j = 0; j < 3; ++j) {
    const auto& f = in.s1_facm;
    const auto& n = in.s1_ndi;
    a[j] = settle_time_within(f.t, f.ch[j].err, in.settle_band, t_begin(f), horizon_of(f));
    b[j] = settle_time_within(n.t, n.ch[j].err, in.settle_band, t_begin(n), horizon_of(n));
    oks.push_back(le(a[j], limit));
    oks.push_back(le(b[j], limit));
  }
  c.measured = "settling time (|x1 − x1d| ≤ " + num(in.settle_band) + " rad for good): " +
               per_channel(a, b, "FACM", "NDI", " s");
  c.definition = fmt::format("holds when every channel of both loops settles by {} × 2.5 s = {} s", th.about_factor,
                             num(limit));
  c.verdict = all_of(oks);
  c.values = {{"facm", {jnum(a[0]), jnum(a[1]), jnum(a[2])}}, {"ndi", {jnum(b[0]), jnum(b[1]), jnum(b[2])}},
              {"limit_s", limit}};
  return c;
}

Claim s1_saturation(const ClaimInputs& in) {
  Claim c{"S1.saturation", "Scenario 1", "Fig. 4",
          "FACM is in the saturated state for less time than NDI (it minimises the duration of torque "
          "saturation).",
          "", "", Verdict::kUndetermined, {}};
  std::array<double, 3> a{}, b{};
  std::vector<int> oks;
  double ta = 0, tb = 0;
  for (int j = 0; j < 3; ++j) {
    a[j] = in.s1_facm.metrics.channel[j].time_saturated;
    b[j] = in.s1_ndi.metrics.channel[j].time_saturated;
    ta += a[j];
    tb += b[j];
    oks.push_back(lt(a[j], b[j]));
  }
  c.measured = "time with |u| > u_max: " + per_channel(a, b, "FACM", "NDI", " s") +
               fmt::format(" (total {} vs {} s)", num(ta), num(tb));
  c.definition = "holds when FACM's time saturated is shorter than NDI's in every channel";
  c.verdict = all_of(oks);
  c.values = {{"facm", {a[0], a[1], a[2]}}, {"ndi", {b[0], b[1], b[2]}}};
  return c;
}

Claim s1_overshoot(const ClaimInputs& in) {
  Claim c{"S1.overshoot", "Scenario 1", "Fig. 5",
          "Without the anti-saturation auxiliary system (NDI) the overshoot is larger, especially in the roll "
          "and yaw channels.",
          "", "", Verdict::kUndetermined, {}};
  std::array<double, 3> a{}, b{};
  for (int j = 0; j < 3; ++j) {
    a[j] = in.s1_facm.metrics.channel[j].overshoot;
    b[j] = in.s1_ndi.metrics.channel[j].overshoot;
  }
  c.measured = "overshoot of the tracking error: " + per_channel(b, a, "NDI", "FACM", " rad");
  c.definition = "holds when NDI's overshoot exceeds FACM's in roll and in yaw";
  c.verdict = all_of({lt(a[0], b[0]), lt(a[2], b[2])});
  c.values = {{"facm", {jnum(a[0]), jnum(a[1]), jnum(a[2])}}, {"ndi", {jnum(b[0]), jnum(b[1]), jnum(b[2])}}};
  return c;
}

Claim lambda_claim(const RunSignals& r, const ClaimThresholds& th) {
  Claim c{"S1.lambda", "Scenario 1", "Fig. 6",
          "The auxiliary states λ change abruptly from zero at the start (saturation), then converge to zero "
          "in finite time once the torque leaves saturation.",
          "", "", Verdict::kUndetermined, {}};
  const double T = horizon_of(r);
  std::vector<int> oks;
  std::string s;
  nlohmann::json vals = nlohmann::json::array();
  for (int j = 0; j < 3; ++j) {
    const auto mag = lambda_mag(r.ch[j]);
    const double early = max_abs(r.t, mag, t_begin(r), t_begin(r) + 1.0);
    const double peak = max_abs(r.t, mag, t_begin(r), T);
    const double back = peak > 0 ? last_time_above(r.t, mag, th.lambda_return_rel * peak) : std::nan("");
    const double final_value = mag.empty() ? 0.0 : mag.back();
    const bool left = early > th.lambda_active;
    oks.push_back(left ? 1 : 0);
    oks.push_back(left ? le(back, T - 1.0) : 0);
    if (j) s += "; ";
    s += fmt::format("{}: peak {} in the first second, below {}·peak from t = {} s on, {} at the end", kName[j],
                     num(early), num(th.lambda_return_rel), num(back), num(final_value));
    vals.push_back({{"peak_first_second", early}, {"return_time", jnum(back)}, {"final", final_value}});
  }
  c.measured = r.label + " max(|λ1|,|λ2|): " + s;
  c.definition = fmt::format(
      "holds when in every channel max(|λ1|,|λ2|) exceeds {} within the first second and stays below {} × its "
      "peak from some time before the last second of the run (sampling cannot tell finite-time from asymptotic "
      "convergence)",
      num(th.lambda_active), num(th.lambda_return_rel));
  c.verdict = all_of(oks);
  c.values = vals;
  return c;
}

Claim s2_worst(const ClaimInputs& in) {
  Claim c{"S2.worst", "Scenario 2", "Fig. 7",
          "FACM, which has no disturbance observer, tracks worst of the three controllers.", "", "",
          Verdict::kUndetermined, {}};
  std::vector<int> oks;
  std::string s;
  nlohmann::json vals = nlohmann::json::array();
  for (int j = 0; j < 3; ++j) {
    const double f = in.s2_facm.metrics.channel[j].iae;
    const double a = in.s2_fdoacm.metrics.channel[j].iae;
    const double b = in.s2_ccfntsm.metrics.channel[j].iae;
    oks.push_back(lt(a, f));
    oks.push_back(lt(b, f));
    if (j) s += "; ";
    s += fmt::format("{}: FACM (no obs.) {}, FDOACM {}, CCFNTSM {}", kName[j], num(f), num(a), num(b));
    vals.push_back({{"facm", f}, {"fdoacm", a}, {"ccfntsm", b}});
  }
  c.measured = "IAE of the tracking error (rad·s) — " + s;
  c.definition = "holds when FACM without observer has the largest IAE in every channel";
  c.verdict = all_of(oks);
  c.values = vals;
  return c;
}

Claim s2_converge(const ClaimInputs& in, const ClaimThresholds& th) {
  Claim c{"S2.converge", "Scenario 2", "Fig. 7",
          "FDOACM and CCFNTSM both make the tracking error converge in about 1 s.", "", "", Verdict::kUndetermined,
          {}};
  const double limit = 1.0 * th.about_factor;
  const double t_step = in.s2_steps.empty() ? horizon_of(in.s2_fdoacm) : in.s2_steps.front();
  std::array<double, 3> a{}, b{};
  std::vector<int> oks;
  for (int j = 0; j < 3; ++j) {
    a[j] = settle_time_within(in.s2_fdoacm.t, in.s2_fdoacm.ch[j].err, in.settle_band, 0.0, t_step);
    b[j] = settle_time_within(in.s2_ccfntsm.t, in.s2_ccfntsm.ch[j].err, in.settle_band, 0.0, t_step);
    oks.push_back(le(a[j], limit));
    oks.push_back(le(b[j], limit));
  }
  c.measured = fmt::format("settling time into ±{} rad, over [0, {}] s (before the first disturbance step): ",
                           num(in.settle_band), num(t_step)) +
               per_channel(a, b, "FDOACM", "CCFNTSM", " s");
  c.definition = fmt::format("holds when every channel of both settles by {} × 1 s = {} s", th.about_factor,
                             num(limit));
  c.verdict = all_of(oks);
  c.values = {{"fdoacm", {jnum(a[0]), jnum(a[1]), jnum(a[2])}},
              {"ccfntsm", {jnum(b[0]), jnum(b[1]), jnum(b[2])}},
              {"window_end_s", t_step},
              {"limit_s", limit}};
  return c;
}

Claim s2_yaw_overshoot(const ClaimInputs& in) {
  Claim c{"S2.yaw_overshoot", "Scenario 2", "Fig. 7",
          "In the yaw channel FDOACM overshoots much less than CCFNTSM.", "", "", Verdict::kUndetermined, {}};
  const double a = in.s2_fdoacm.metrics.channel[2].overshoot;
  const double b = in.s2_ccfntsm.metrics.channel[2].overshoot;
  c.measured = fmt::format("yaw overshoot of the tracking error: FDOACM {} rad, CCFNTSM {} rad", num(a), num(b));
  c.definition = "holds when FDOACM's yaw overshoot is smaller than CCFNTSM's";
  c.verdict = all_of({lt(a, b)});
  c.values = {{"fdoacm", jnum(a)}, {"ccfntsm", jnum(b)}};
  return c;
}

Claim s2_ccfntsm_start(const ClaimInputs& in, const ClaimThresholds& th) {
  Claim c{"S2.ccfntsm_start", "Scenario 2", "Fig. 9b",
          "The CCFNTSM observer [46] changes extremely sharply at the start: in pitch it jumps from zero to about "
          "420 rad/s², then converges.",
          "", "", Verdict::kUndetermined, {}};
  const auto& r = in.s2_ccfntsm;
  const double t0 = t_begin(r);
  std::string s;
  nlohmann::json vals = nlohmann::json::array();
  std::array<double, 3> ratio{};
  for (int j = 0; j < 3; ++j) {
    const double pk = max_abs(r.t, r.ch[j].dhat_obs, t0, t0 + 0.5);
    const double dk = max_abs(r.t, r.ch[j].d, t0, t0 + 0.5);
    ratio[j] = dk > 0 ? pk / dk : std::nan("");
    if (j) s += "; ";
    s += fmt::format("{}: peak |d̂| {} rad/s² (true peak |d| {})", kName[j], num(pk), num(dk));
    vals.push_back({{"peak_dhat", pk}, {"peak_d", dk}, {"ratio", jnum(ratio[j])}});
  }
  c.measured = "over the first 0.5 s — " + s + "; the paper's pitch value is ≈420 rad/s²";
  c.definition = fmt::format("holds when the pitch estimate's peak over [0, 0.5] s exceeds {} × the true peak |d|",
                             num(th.jump_ratio));
  c.verdict = std::isnan(ratio[1]) ? Verdict::kUndetermined
                                   : (ratio[1] > th.jump_ratio ? Verdict::kHolds : Verdict::kFails);
  c.values = vals;
  return c;
}

Claim s2_ccfntsm_steps(const ClaimInputs& in, const ClaimThresholds& th) {
  Claim c{"S2.ccfntsm_steps", "Scenario 2", "Fig. 9",
          "At each large sudden change of the disturbance the CCFNTSM observer's output also changes abruptly, "
          "with some overshoot.",
          "", "", Verdict::kUndetermined, {}};
  const auto& r = in.s2_ccfntsm;
  std::vector<int> oks;
  std::string s;
  nlohmann::json vals = nlohmann::json::array();
  for (double ts : in.s2_steps) {
    for (int j = 0; j < 3; ++j) {
      const double ov = step_overshoot(r.t, r.ch[j].dhat_obs, r.ch[j].d, ts, 0.5);
      if (std::isnan(ov)) continue;  // this channel does not jump at ts
      oks.push_back(ov > th.overshoot_step ? 1 : 0);
      if (!s.empty()) s += "; ";
      s += fmt::format("t = {} s {}: {} %", num(ts), kName[j], num(100 * ov, 2));
      vals.push_back({{"t", ts}, {"channel", kChannel[j]}, {"overshoot", ov}});
    }
  }
  c.measured = s.empty() ? "no disturbance step in this run" : "overshoot past the new value, in % of the step — " + s;
  c.definition = fmt::format("holds when at every step of every channel the estimate goes more than {} % of the "
                             "step past the true value within 0.5 s",
                             num(100 * th.overshoot_step));
  c.verdict = oks.empty() ? Verdict::kUndetermined : all_of(oks);
  c.values = vals;
  return c;
}

Claim s2_fdo_smooth(const ClaimInputs& in, const ClaimThresholds& th) {
  Claim c{"S2.fdo_smooth", "Scenario 2", "Fig. 9",
          "The FDO's output shows no sudden change, at the start or at the disturbance's steps, no overshoot, and "
          "its error settles near zero without chattering (unlike the CCFNTSM observer).",
          "", "", Verdict::kUndetermined, {}};
  const auto& f = in.s2_fdoacm;
  const auto& g = in.s2_ccfntsm;
  const double T = horizon_of(f);
  std::vector<int> oks;
  std::string s;
  nlohmann::json vals = nlohmann::json::array();
  for (int j = 0; j < 3; ++j) {
    double worst_step = 0;
    for (double ts : in.s2_steps) {
      const double ov = step_overshoot(f.t, f.ch[j].dhat_obs, f.ch[j].d, ts, 0.5);
      if (!std::isnan(ov)) worst_step = std::max(worst_step, ov);
    }
    const double start_ratio =
        max_abs(f.t, f.ch[j].dhat_obs, t_begin(f), t_begin(f) + 1.0) / max_abs(f.t, f.ch[j].d, t_begin(f), t_begin(f) + 1.0);
    const double ev = excess_variation(f.t, f.ch[j].dhat_obs, f.ch[j].d, in.observer_after, T);
    const double ev_g = excess_variation(g.t, g.ch[j].dhat_obs, g.ch[j].d, in.observer_after, T);
    const int rev = slope_reversals(f.t, f.ch[j].dhat_obs, in.observer_after, T, th.reversal_dead_band);
    const int rev_g = slope_reversals(g.t, g.ch[j].dhat_obs, in.observer_after, T, th.reversal_dead_band);
    oks.push_back(le(worst_step, th.no_overshoot));
    oks.push_back(le(start_ratio, 1.0 + th.no_overshoot));
    oks.push_back(le(ev, th.smooth_excess_tv));
    if (j) s += "; ";
    s += fmt::format(
        "{}: step overshoot {} %, start peak/true {}, excess variation {} % (CCFNTSM {} %), slope reversals {} "
        "(CCFNTSM {})",
        kName[j], num(100 * worst_step, 2), num(start_ratio), num(100 * ev, 2), num(100 * ev_g, 2), rev, rev_g);
    vals.push_back({{"step_overshoot", worst_step},
                    {"start_peak_ratio", jnum(start_ratio)},
                    {"excess_variation", jnum(ev)},
                    {"excess_variation_ccfntsm", jnum(ev_g)},
                    {"slope_reversals", rev},
                    {"slope_reversals_ccfntsm", rev_g}});
  }
  c.measured = "FDOACM's FDO — " + s;
  c.definition = fmt::format(
      "holds when in every channel the FDO's step overshoot is ≤ {} % of each step, its peak over the first second "
      "is ≤ {} × the true peak, and its excess total variation over d after t = {} s is ≤ {} %; slope reversals "
      "count sign changes of dd̂/dt ignoring |dd̂/dt| ≤ {} rad/s³",
      num(100 * th.no_overshoot), num(1 + th.no_overshoot), num(in.observer_after), num(100 * th.smooth_excess_tv),
      num(th.reversal_dead_band));
  c.verdict = all_of(oks);
  c.values = vals;
  return c;
}

Claim s2_lambda(const ClaimInputs& in, const ClaimThresholds& th) {
  Claim c{"S2.lambda", "Scenario 2", "Fig. 8",
          "(Also in the text, not in MODEL.md §7's list.) With the observer, only the pitch channel triggers the "
          "anti-saturation auxiliary system; roll and yaw λ stay at zero.",
          "", "", Verdict::kUndetermined, {}};
  std::array<double, 3> pk{};
  for (int j = 0; j < 3; ++j)
    pk[j] = std::max(in.s2_fdoacm.metrics.channel[j].peak_lambda1, in.s2_fdoacm.metrics.channel[j].peak_lambda2);
  c.measured = fmt::format("FDOACM peak max(|λ1|,|λ2|): roll {}, pitch {}, yaw {}; peak |u|/u_max: {}, {}, {}",
                           num(pk[0]), num(pk[1]), num(pk[2]), num(in.s2_fdoacm.metrics.channel[0].peak_u_ratio),
                           num(in.s2_fdoacm.metrics.channel[1].peak_u_ratio),
                           num(in.s2_fdoacm.metrics.channel[2].peak_u_ratio));
  c.definition = fmt::format("holds when pitch λ exceeds {} and roll and yaw λ do not", num(th.lambda_active));
  c.verdict = all_of({pk[1] > th.lambda_active ? 1 : 0, pk[0] <= th.lambda_active ? 1 : 0,
                      pk[2] <= th.lambda_active ? 1 : 0});
  c.values = {{"peak_lambda", {pk[0], pk[1], pk[2]}}};
  return c;
}

Claim fig3_faster(const ClaimInputs& in, const ClaimThresholds& th) {
  Claim c{"F3.faster", "Fig. 3", "Fig. 3",
          "Both observers overshoot at the beginning (their output starts at zero); the FDO responds faster than "
          "the homogeneous observer of [31].",
          "", "", Verdict::kUndetermined, {}};
  const auto& f = in.fig3;
  const double T = f.t.empty() ? 0.0 : f.t.back();
  const double band = th.estimate_band_rel * max_abs(f.t, f.d, 0.0, T);
  const double a = settle_time_within(f.t, diff(f.dhat_fdo, f.d), band, 0.0, T);
  const double b = settle_time_within(f.t, diff(f.dhat_hom, f.d), band, 0.0, T);
  c.measured = fmt::format("time after which |d̂ − d| ≤ {} for good: FDO {} s, [31] {} s", num(band), num(a), num(b));
  c.definition = fmt::format("holds when the FDO's estimate enters a band of {} % of max|d| for good earlier",
                             num(100 * th.estimate_band_rel));
  c.verdict = all_of({lt(a, b)});
  c.values = {{"band", band}, {"fdo", jnum(a)}, {"hom", jnum(b)}};
  return c;
}

Claim fig3_chatter(const ClaimInputs& in, const ClaimThresholds& th) {
  Claim c{"F3.chatter", "Fig. 3", "Fig. 3",
          "At the peaks and troughs the estimate of [31] chatters, the FDO's does not.", "", "",
          Verdict::kUndetermined, {}};
  const auto& f = in.fig3;
  const double T = f.t.empty() ? 0.0 : f.t.back();
  const double a = excess_variation(f.t, f.dhat_fdo, f.d, in.observer_after, T);
  const double b = excess_variation(f.t, f.dhat_hom, f.d, in.observer_after, T);
  const int ra = slope_reversals(f.t, f.dhat_fdo, in.observer_after, T, th.reversal_dead_band);
  const int rb = slope_reversals(f.t, f.dhat_hom, in.observer_after, T, th.reversal_dead_band);
  const int rd = slope_reversals(f.t, f.d, in.observer_after, T, th.reversal_dead_band);
  c.measured = fmt::format(
      "excess total variation over d after t = {} s: FDO {} %, [31] {} %; slope reversals: FDO {}, [31] {}, d itself {}",
      num(in.observer_after), num(100 * a, 2), num(100 * b, 2), ra, rb, rd);
  c.definition = fmt::format("holds when the FDO's excess variation is ≤ {} % and that of [31] is above it",
                             num(100 * th.smooth_excess_tv));
  c.verdict = all_of({le(a, th.smooth_excess_tv), lt(th.smooth_excess_tv, b)});
  c.values = {{"fdo_excess_variation", jnum(a)}, {"hom_excess_variation", jnum(b)},
              {"fdo_reversals", ra}, {"hom_reversals", rb}, {"d_reversals", rd}};
  return c;
}

}  // namespace

RunSignals run_signals(std::string id, std::string label, const std::vector<controllers::Record>& records,
                       const analysis::RunMetrics& metrics) {
  RunSignals r;
  r.id = std::move(id);
  r.label = std::move(label);
  r.metrics = metrics;
  r.t.reserve(records.size());
  for (const auto& rec : records) {
    r.t.push_back(rec.t);
    for (int j = 0; j < 3; ++j) {
      auto& c = r.ch[j];
      c.err.push_back(rec.x1[j] - rec.x1d[j]);
      c.lambda1.push_back(rec.lambda1[j]);
      c.lambda2.push_back(rec.lambda2[j]);
      c.d.push_back(rec.d[j]);
      c.dhat_obs.push_back(rec.dhat_obs[j]);
    }
  }
  return r;
}

Fig3Signals fig3_signals(const std::vector<controllers::ScalarRecord>& records) {
  Fig3Signals f;
  for (const auto& r : records) {
    f.t.push_back(r.t);
    f.d.push_back(r.d);
    f.dhat_fdo.push_back(r.dhat_fdo);
    f.dhat_hom.push_back(r.dhat_hom);
  }
  return f;
}

nlohmann::json ClaimThresholds::to_json() const {
  return {{"about_factor", about_factor},         {"lambda_active", lambda_active},
          {"lambda_return_rel", lambda_return_rel}, {"jump_ratio", jump_ratio},
          {"overshoot_step", overshoot_step},     {"no_overshoot", no_overshoot},
          {"smooth_excess_tv", smooth_excess_tv}, {"reversal_dead_band", reversal_dead_band},
          {"estimate_band_rel", estimate_band_rel}};
}

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::kHolds: return "holds";
    case Verdict::kFails: return "does not hold";
    case Verdict::kUndetermined: return "undetermined";
  }
  return "undetermined";
}

std::vector<Claim> evaluate_claims(const ClaimInputs& in, const ClaimThresholds& th) {
  std::vector<Claim> out;
  out.push_back(s1_settle(in, th));
  out.push_back(s1_saturation(in));
  out.push_back(s1_overshoot(in));
  out.push_back(lambda_claim(in.s1_facm, th));
  out.push_back(s2_worst(in));
  out.push_back(s2_converge(in, th));
  out.push_back(s2_yaw_overshoot(in));
  out.push_back(s2_ccfntsm_start(in, th));
  out.push_back(s2_ccfntsm_steps(in, th));
  out.push_back(s2_fdo_smooth(in, th));
  out.push_back(s2_lambda(in, th));
  out.push_back(fig3_faster(in, th));
  out.push_back(fig3_chatter(in, th));
  return out;
}

nlohmann::json claims_json(const std::vector<Claim>& claims) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& c : claims) {
    a.push_back({{"id", c.id},
                 {"scenario", c.scenario},
                 {"figure", c.figure},
                 {"paper", c.paper},
                 {"measured", c.measured},
                 {"definition", c.definition},
                 {"verdict", std::string(to_string(c.verdict))},
                 {"values", c.values}});
  }
  return a;
}

}  // namespace quadcert::studies
