#include "studies/paper/claims.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace quadcert::studies {
namespace {

using Fn = std::function<double(double)>;

RunSignals make_run(const std::string& id, Fn err, Fn lambda, Fn d, Fn dhat, double T = 10, double dt = 1e-3) {
  RunSignals r;
  r.id = id;
  r.label = id;
  for (int i = 0; i * dt <= T + 1e-12; ++i) {
    const double t = i * dt;
    r.t.push_back(t);
    for (auto& c : r.ch) {
      c.err.push_back(err(t));
      c.lambda1.push_back(lambda(t));
      c.lambda2.push_back(lambda(t));
      c.d.push_back(d(t));
      c.dhat_obs.push_back(dhat(t));
    }
  }
  for (auto& c : r.metrics.channel) c = analysis::ChannelMetrics{};
  return r;
}

double table1(double t) { return t <= 2 ? -3.0 : (t <= 6 ? -8.0 : 6 - 2 * std::sin(0.1 * M_PI * t)); }
/// A first-order lag of table1 with time constant tau (no overshoot).
Fn lagged(double tau) {
  return [tau](double t) {
    // exact response of x' = (d − x)/tau to the piecewise-constant part; the sine part is tracked
    // closely enough for tau = 0.02 for these tests.
    if (t <= 2) return -3.0 * (1 - std::exp(-t / tau));
    if (t <= 6) return -8.0 + 5.0 * std::exp(-(t - 2) / tau);
    const double sinpart = 6 - 2 * std::sin(0.1 * M_PI * (t - tau));
    return sinpart + (-8.0 - (6 - 2 * std::sin(0.6 * M_PI))) * std::exp(-(t - 6) / tau);
  };
}
/// An estimate that overshoots every step by 30 % and chatters by ±0.2.
double jumpy(double t) {
  const double base = table1(t);
  double bump = 0;
  if (t > 0 && t < 0.5) bump = -5.0 * std::exp(-std::pow((t - 0.05) / 0.02, 2));
  if (t > 2 && t < 2.5) bump = -1.5 * std::exp(-std::pow((t - 2.05) / 0.02, 2));
  if (t > 6 && t < 6.5) bump = 4.5 * std::exp(-std::pow((t - 6.05) / 0.02, 2));
  const int k = static_cast<int>(std::lround(t * 1000));
  return base + bump + ((k % 2) ? 0.2 : -0.2);
}

ClaimInputs baseline() {
  ClaimInputs in;
  auto settles = [](double ts) { return [ts](double t) { return t < ts ? 0.3 * (1 - t / ts) + 0.02 : 0.001; }; };
  auto zero = [](double) { return 0.0; };
  in.s1_facm = make_run("s1_facm", settles(2.0), [](double t) { return t < 0.5 ? 0.01 : 0.0; }, zero, zero);
  in.s1_ndi = make_run("s1_ndi", settles(2.7), zero, zero, zero);
  for (int j = 0; j < 3; ++j) {
    in.s1_facm.metrics.channel[j].time_saturated = 0.1;
    in.s1_ndi.metrics.channel[j].time_saturated = 0.2;
    in.s1_facm.metrics.channel[j].overshoot = 0.01;
    in.s1_ndi.metrics.channel[j].overshoot = 0.08;
  }
  in.s2_fdoacm = make_run("s2_fdoacm", settles(0.9), zero, table1, lagged(0.02));
  in.s2_facm = make_run("s2_facm", settles(9.0), zero, table1, zero);
  in.s2_ccfntsm = make_run("s2_ccfntsm", settles(0.95), zero, table1, jumpy);
  for (int j = 0; j < 3; ++j) {
    in.s2_fdoacm.metrics.channel[j].iae = 0.2;
    in.s2_ccfntsm.metrics.channel[j].iae = 0.25;
    in.s2_facm.metrics.channel[j].iae = 1.0;
  }
  in.s2_fdoacm.metrics.channel[2].overshoot = 0.001;
  in.s2_ccfntsm.metrics.channel[2].overshoot = 0.05;
  in.s2_fdoacm.metrics.channel[1].peak_lambda1 = 0.01;
  in.s2_steps = {2.0, 6.0};
  for (int i = 0; i <= 10000; ++i) {
    const double t = i * 1e-3;
    in.fig3.t.push_back(t);
    in.fig3.d.push_back(2 * std::sin(t) + std::cos(2 * t));
    in.fig3.dhat_fdo.push_back((2 * std::sin(t) + std::cos(2 * t)) * (1 - std::exp(-t / 0.05)));
    in.fig3.dhat_hom.push_back((2 * std::sin(t) + std::cos(2 * t)) * (1 - std::exp(-t / 0.5)) +
                               0.05 * std::sin(300 * t));
  }
  return in;
}

Claim find(const std::vector<Claim>& cs, const std::string& id) {
  for (const auto& c : cs)
    if (c.id == id) return c;
  throw std::runtime_error("no claim " + id);
}

TEST(Claims, OneRowPerClaimOfModelSection7PlusFig8) {
  const auto cs = evaluate_claims(baseline());
  ASSERT_EQ(cs.size(), 13u);
  for (const auto& c : cs) {
    EXPECT_FALSE(c.paper.empty()) << c.id;
    EXPECT_FALSE(c.measured.empty()) << c.id;
    EXPECT_FALSE(c.definition.empty()) << c.id;
  }
}

TEST(Claims, AllHoldOnSignalsBuiltToSatisfyThem) {
  const auto cs = evaluate_claims(baseline());
  ASSERT_FALSE(cs.empty());
  for (const auto& c : cs) EXPECT_EQ(c.verdict, Verdict::kHolds) << c.id << ": " << c.measured;
}

TEST(Claims, Scenario1VerdictsFollowTheNumbers) {
  auto in = baseline();
  in.s1_ndi.metrics.channel[1].time_saturated = 0.05;  // NDI less saturated in pitch
  in.s1_ndi.metrics.channel[2].overshoot = 0.0;        // and no yaw overshoot
  in.s1_ndi = [&] {
    auto r = in.s1_ndi;
    for (std::size_t i = 0; i < r.t.size(); ++i)
      if (r.t[i] > 3.5 && r.t[i] < 3.6) r.ch[0].err[i] = 0.05;  // leaves the band late
    return r;
  }();
  const auto cs = evaluate_claims(in);
  EXPECT_EQ(find(cs, "S1.saturation").verdict, Verdict::kFails);
  EXPECT_EQ(find(cs, "S1.overshoot").verdict, Verdict::kFails);
  EXPECT_EQ(find(cs, "S1.settle").verdict, Verdict::kFails);
  constexpr double kGridTimeTol = 1e-9;  // the settle time is a grid time i·dt: round-off of the product
  EXPECT_NEAR(find(cs, "S1.settle").values["ndi"][0].get<double>(), 3.6, kGridTimeTol);
}

TEST(Claims, LambdaMustLeaveZeroAndComeBack) {
  auto in = baseline();
  for (auto& c : in.s1_facm.ch) std::fill(c.lambda1.begin(), c.lambda1.end(), 0.0), std::fill(c.lambda2.begin(), c.lambda2.end(), 0.0);
  EXPECT_EQ(find(evaluate_claims(in), "S1.lambda").verdict, Verdict::kFails);  // never leaves zero
  in = baseline();
  for (auto& c : in.s1_facm.ch) std::fill(c.lambda2.begin(), c.lambda2.end(), 0.01);
  EXPECT_EQ(find(evaluate_claims(in), "S1.lambda").verdict, Verdict::kFails);  // never returns
}

TEST(Claims, Scenario2ObserverVerdictsSwapWhenTheObserversSwap) {
  auto in = baseline();
  std::swap(in.s2_fdoacm.ch, in.s2_ccfntsm.ch);  // now the FDO is the jumpy one
  const auto cs = evaluate_claims(in);
  EXPECT_EQ(find(cs, "S2.fdo_smooth").verdict, Verdict::kFails);
  EXPECT_EQ(find(cs, "S2.ccfntsm_steps").verdict, Verdict::kFails);
  EXPECT_EQ(find(cs, "S2.ccfntsm_start").verdict, Verdict::kFails);
}

TEST(Claims, SharpStartNeedsMoreThanTwiceTheTruePeak) {
  // the bump's top (t = 0.05) is a sample of the 1-ms grid, so the sampled ratio is the closed form
  // but for round-off; a neighbouring sample as the peak (7.79 instead of 8.2) would be 0.14 off
  constexpr double kPeakSampleTol = 0.01;
  auto in = baseline();
  const auto& c = find(evaluate_claims(in), "S2.ccfntsm_start");
  // jumpy(): −3 − 5 − 0.2 at t = 0.05 against a true peak |d| = 3.
  EXPECT_NEAR(c.values[1]["ratio"].get<double>(), (3 + 5 + 0.2) / 3.0, kPeakSampleTol);
  EXPECT_EQ(c.verdict, Verdict::kHolds);
  for (std::size_t i = 0; i < in.s2_ccfntsm.t.size(); ++i)  // halve every excursion from d
    in.s2_ccfntsm.ch[1].dhat_obs[i] = 0.5 * (in.s2_ccfntsm.ch[1].dhat_obs[i] + in.s2_ccfntsm.ch[1].d[i]);
  const auto& c2 = find(evaluate_claims(in), "S2.ccfntsm_start");
  EXPECT_NEAR(c2.values[1]["ratio"].get<double>(), (3 + 2.6) / 3.0, kPeakSampleTol);
  EXPECT_EQ(c2.verdict, Verdict::kFails);
}

TEST(Claims, Fig3FasterAndChatterFollowTheSignals) {
  auto in = baseline();
  std::swap(in.fig3.dhat_fdo, in.fig3.dhat_hom);
  const auto cs = evaluate_claims(in);
  EXPECT_EQ(find(cs, "F3.faster").verdict, Verdict::kFails);
  EXPECT_EQ(find(cs, "F3.chatter").verdict, Verdict::kFails);
}

TEST(Claims, NotSettlingIsNotAPass) {
  auto in = baseline();
  for (auto& c : in.s2_fdoacm.ch)
    for (std::size_t i = 0; i < c.err.size(); ++i) c.err[i] = 0.1;
  const auto& c = find(evaluate_claims(in), "S2.converge");
  EXPECT_EQ(c.verdict, Verdict::kFails);
  EXPECT_TRUE(c.values["fdoacm"][0].is_null());
  EXPECT_NE(c.measured.find("never"), std::string::npos) << c.measured;
}

TEST(Claims, JsonCarriesVerdictText) {
  const auto j = claims_json(evaluate_claims(baseline()));
  ASSERT_TRUE(j.is_array());
  EXPECT_EQ(j[0]["verdict"], "holds");
  EXPECT_TRUE(j[0].contains("definition"));
}

}  // namespace
}  // namespace quadcert::studies
