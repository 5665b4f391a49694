// The paper's Section 4 claims that concern simulation (MODEL.md §7), run on the shipped parameter
// files. Where a claim holds, the test asserts it with a justified tolerance; where it does not,
// the test documents what holds instead (a finding, reported in README.md and the HTML report).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "analysis/metrics.h"
#include "configs/config.h"

namespace quadcert {
namespace {

struct LoopRun {
  controllers::ClosedLoopParams loop;
  controllers::SimulationResult res;
  analysis::RunMetrics m;
};

std::map<std::string, LoopRun> run_all(const std::string& file) {
  const config::Config cfg = config::load_config(std::string(QUADCERT_SOURCE_DIR) + "/configs/" + file);
  std::map<std::string, LoopRun> out;
  for (const auto& spec : cfg.runs) {
    LoopRun r;
    r.loop = cfg.loop_for(spec);
    r.res = controllers::simulate(r.loop, cfg.simulation_for(spec));
    EXPECT_TRUE(r.res.ok) << r.res.message;
    r.m = analysis::compute_metrics(r.res.records, r.loop, cfg.metrics);
    out[std::string(controllers::to_string(spec.controller))] = std::move(r);
  }
  return out;
}

const std::map<std::string, LoopRun>& s1() {
  static const auto runs = run_all("paper_s1.yaml");
  return runs;
}
const std::map<std::string, LoopRun>& s2() {
  static const auto runs = run_all("paper_s2.yaml");
  return runs;
}

// "the attitude tracking error tends to become zero around 2.5 s with or without the anti-saturation
// auxiliary system": settling into the 0.01 rad band by 3.0 s ("around" read as +20 %).
TEST(PaperClaimsScenario1, BothControllersSettleAroundTwoAndAHalfSeconds) {
  for (const char* c : {"facm", "ndi"})
    for (int j = 0; j < 3; ++j) {
      const double ts = s1().at(c).m.channel[j].settling_time;
      EXPECT_LE(ts, 3.0) << c << " channel " << kChannel[j];
    }
}

// "the FACM algorithm is in the saturated state for less time" — per channel.
TEST(PaperClaimsScenario1, FacmSpendsLessTimeSaturatedThanNdi) {
  for (int j = 0; j < 3; ++j) {
    const double facm = s1().at("facm").m.channel[j].time_saturated;
    const double ndi = s1().at("ndi").m.channel[j].time_saturated;
    EXPECT_GT(facm, 0.0) << kChannel[j];  // both saturate, as the paper says
    EXPECT_LT(facm, ndi) << kChannel[j];
  }
}

// "the overshooting volume of the roll channel and yaw channel is especially obvious" for NDI.
TEST(PaperClaimsScenario1, NdiOvershootsMoreInRollAndYaw) {
  for (int j : {0, 2}) EXPECT_GT(s1().at("ndi").m.channel[j].overshoot, 2.0 * s1().at("facm").m.channel[j].overshoot) << kChannel[j];
}

// "in the 0~2.5 s interval, without the anti-saturation system, roll and pitch keep up faster,
// while FACM lags slightly": NDI enters the band first in roll and pitch.
TEST(PaperClaimsScenario1, FacmLagsSlightlyInRollAndPitch) {
  for (int j : {0, 1})
    EXPECT_LT(s1().at("ndi").m.channel[j].first_entry_time, s1().at("facm").m.channel[j].first_entry_time) << kChannel[j];
}

// Fig. 6: "the states change abruptly from zero at the very beginning … and converge to zero in
// finite time". The first half holds. The second, as an observation over the 10 s of the figures,
// does not: with α = 99/103 the power term K4|λ2|^α barely differs from a linear one, and λ decays
// *exponentially* at a rate close to K3 = 2 /s (|λ2| ≈ 3e-4 at 4 s, 7e-8 at 8 s). (For the
// aux_sign = self variant the finite settling time of λ̇ = −K3λ − K4 sig^α(λ) from |λ| ≈ 1.4 is
// ln(1 + K3|λ|^{1−α}/K4)/(K3(1−α)) ≈ 39 s.) Documented: exit from zero, exponential return.
TEST(PaperClaimsScenario1, FindingAuxiliaryStatesLeaveZeroAndDecayExponentially) {
  const auto& rec = s1().at("facm").res.records;
  EXPECT_GT(rec[10].lambda2.cwiseAbs().maxCoeff(), 1e-3);  // t = 10 ms: already off zero
  auto at = [&](double t) { return rec[static_cast<std::size_t>(std::lround(t / 1e-3))].lambda2.cwiseAbs().maxCoeff(); };
  const double rate = std::log(at(4.0) / at(8.0)) / 4.0;  // mean decay rate over [4, 8] s, 1/s
  const double K3 = s1().at("facm").loop.gains.K3[0];
  EXPECT_GT(rate, K3);        // faster than the linear part alone (the K4 term helps a little) …
  EXPECT_LT(rate, K3 + 0.5);  // … but not by much: no finite-time collapse
  EXPECT_GT(at(8.0), 1e-10);  // not zero at 8 s (round-off of an O(1) state would be ~1e-16)
  EXPECT_LT(at(10.0), 1e-8);  // and small by the end of the run
}

// "Since the FACM algorithm has no disturbance observer module, the control effects of this
// algorithm are the worst among the three" — IAE per channel.
TEST(PaperClaimsScenario2, FacmWithoutObserverTracksWorst) {
  for (int j = 0; j < 3; ++j) {
    const double facm = s2().at("facm").m.channel[j].iae;
    EXPECT_GT(facm, 2.0 * s2().at("fdoacm").m.channel[j].iae) << kChannel[j];
    EXPECT_GT(facm, 2.0 * s2().at("ccfntsm").m.channel[j].iae) << kChannel[j];
  }
}

// "converging to zero in about 1 s" for FDOACM and CCFNTSM: first entry into the 0.01 rad band
// within 1.2 s ("about" +20 %). (The band is left again at the Table 1 steps at t = 2 s and 6 s.)
TEST(PaperClaimsScenario2, FdoacmAndCcfntsmConvergeInAboutOneSecond) {
  for (const char* c : {"fdoacm", "ccfntsm"})
    for (int j = 0; j < 3; ++j) EXPECT_LE(s2().at(c).m.channel[j].first_entry_time, 1.2) << c << " " << kChannel[j];
}

// "the pitch channel triggered the anti-saturation auxiliary controller" — does NOT hold here: with
// G = J⁻¹ (MODEL.md §2) the FDOACM torque peaks at ~0.19 N·m < 0.5 N·m, so no channel saturates
// and λ stays exactly zero. Documented, not hidden.
TEST(PaperClaimsScenario2, FindingNoChannelSaturatesSoLambdaStaysZero) {
  const LoopRun& r = s2().at("fdoacm");
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT(r.m.channel[j].peak_u_ratio, 0.5) << kChannel[j];
    EXPECT_EQ(r.m.channel[j].peak_lambda1, 0.0);
    EXPECT_EQ(r.m.channel[j].peak_lambda2, 0.0);
  }
}

// "in the yaw channel, the FDOACM algorithm has a much lower amount of overshooting" — with our
// reconstruction of CCFNTSM (MODEL.md §6) neither overshoots noticeably in yaw: both stay below
// 5 mrad (half the settling band). Documented as not reproduced.
TEST(PaperClaimsScenario2, FindingYawOvershootIsNegligibleForBoth) {
  EXPECT_LT(s2().at("fdoacm").m.channel[2].overshoot, 0.005);
  EXPECT_LT(s2().at("ccfntsm").m.channel[2].overshoot, 0.005);
}

// Smoothness of the estimates (Fig. 9): total variation of d̂ over the run relative to that of the
// true d. A chattering estimate accumulates variation without tracking anything; the FDO's is lower
// than the super-twisting observer's in every channel.
double total_variation(const std::vector<controllers::Record>& rec, int j, bool estimate) {
  double tv = 0;
  for (std::size_t i = 1; i < rec.size(); ++i)
    tv += std::abs(estimate ? rec[i].dhat_obs[j] - rec[i - 1].dhat_obs[j] : rec[i].d[j] - rec[i - 1].d[j]);
  return tv;
}

TEST(PaperClaimsScenario2, FdoEstimateIsSmootherThanTheSuperTwistingOne) {
  for (int j = 0; j < 3; ++j) {
    const double truth = total_variation(s2().at("fdoacm").res.records, j, false);
    const double fdo = total_variation(s2().at("fdoacm").res.records, j, true) / truth;
    const double stw = total_variation(s2().at("ccfntsm").res.records, j, true) / truth;
    EXPECT_LT(fdo, stw) << kChannel[j];
    EXPECT_LT(fdo, 1.3) << kChannel[j];  // within 30 % of the unavoidable variation of d itself
  }
}

// "the observer result changes abruptly from the initial zero to about 420 rad/s²" (CCFNTSM, pitch)
// — not reproduced by the reconstructed super-twisting observer started at x̂2(0) = x2(0): its pitch
// estimate stays within 10 rad/s² in the first 0.5 s (true |d_q| = 5).
TEST(PaperClaimsScenario2, FindingNoInitialObserverSpikeInTheReconstruction) {
  double peak = 0;
  for (const auto& r : s2().at("ccfntsm").res.records)
    if (r.t < 0.5) peak = std::max(peak, std::abs(r.dhat_obs[1]));
  EXPECT_LT(peak, 10.0);
  EXPECT_GT(peak, 5.0);  // it does overshoot the true 5 rad/s² a little
}

}  // namespace
}  // namespace quadcert
