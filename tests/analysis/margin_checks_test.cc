// Margin rows M.* of the certificate (analysis/margin_checks.h): the direction of each margin
// (larger or smaller is better), a threshold inside the bisection bracket graded fails, the
// statuses without an edge, threshold ranges, and the policy tokens that name margin rows.
// Rows are built from hand-made EdgeResults (the margins themselves are tested in margins_test.cc;
// the end-to-end gate with real simulations in tests/apps/margin_gate_cli_test.cc).
#include "analysis/margin_checks.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::analysis {
namespace {

using ::testing::HasSubstr;

MarginResult found(MarginKind k, double passing, double failing, EdgeStatus st = EdgeStatus::kFound) {
  MarginResult r;
  r.kind = k;
  r.edge.status = st;
  r.edge.value = r.edge.passing = passing;
  r.edge.failing = failing;
  r.edge.tolerance = std::abs(failing - passing);
  r.edge.evaluations = 12;
  return r;
}

proofs::Check row(const MarginResult& r, double tau) {
  return margin_check(r, tau, MarginSpec{}, "FDOACM", default_scan(r.kind));
}

TEST(MarginChecks, LargerIsBetterMarginIsValueMinusThreshold) {
  const auto r = found(MarginKind::kDisturbance, 1.502, 1.505);
  const auto ok = row(r, 1.5);
  EXPECT_EQ(ok.id, "M.disturbance");
  EXPECT_EQ(ok.channel, "all");
  EXPECT_EQ(ok.evidence, proofs::CheckEvidence::kSimulated);
  EXPECT_DOUBLE_EQ(ok.value, 1.502);
  EXPECT_DOUBLE_EQ(ok.margin, 1.502 - 1.5);
  EXPECT_TRUE(ok.holds);
  EXPECT_THAT(ok.note, HasSubstr("larger is better, margin = v* - threshold"));
  EXPECT_THAT(ok.note, HasSubstr("bracket [1.502, 1.505]"));
  EXPECT_THAT(ok.note, HasSubstr("'FDOACM'"));
  const auto bad = row(r, 2.0);
  EXPECT_FALSE(bad.holds);
  EXPECT_DOUBLE_EQ(bad.margin, 1.502 - 2.0);
  EXPECT_THAT(bad.note, HasSubstr("the spec fails before the threshold"));
  // a failing M row has a hint: it says what it needs and that nothing is computed
  EXPECT_TRUE(ok.hint.text.empty());
  EXPECT_THAT(bad.hint.text, HasSubstr("v* = 1.502 must reach the threshold 2"));
  EXPECT_THAT(bad.hint.text, HasSubstr("no derivative is computed"));
  EXPECT_TRUE(bad.hint.terms.empty());
  const auto delay = row(found(MarginKind::kInputDelay, 0.004, 0.0041), 0.01);
  EXPECT_FALSE(delay.holds);
  EXPECT_THAT(delay.hint.text, HasSubstr("s must reach the threshold 0.01 s"));
  EXPECT_THAT(delay.hint.text, HasSubstr("lower loop bandwidth"));
}

TEST(MarginChecks, SmallerIsBetterMarginIsThresholdMinusValue) {
  // torque_limit: the smallest factor on u_max that still meets the spec; a threshold 0.5 asks
  // "still fine at half the torque", so it holds when v* <= 0.5
  const auto r = found(MarginKind::kTorqueLimit, 0.119, 0.1188);
  EXPECT_TRUE(smaller_is_better(MarginKind::kTorqueLimit));
  const auto ok = row(r, 0.5);
  EXPECT_TRUE(ok.holds);
  EXPECT_DOUBLE_EQ(ok.margin, 0.5 - 0.119);
  EXPECT_THAT(ok.note, HasSubstr("smaller is better, margin = threshold - v*"));
  EXPECT_THAT(ok.latex, HasSubstr("\\le"));
  const auto bad = row(r, 0.1);
  EXPECT_FALSE(bad.holds);
  EXPECT_DOUBLE_EQ(bad.margin, 0.1 - 0.119);
  for (MarginKind k : {MarginKind::kEffectivenessLo, MarginKind::kInertiaXLo, MarginKind::kInertiaJointLo})
    EXPECT_TRUE(smaller_is_better(k));
  for (MarginKind k : {MarginKind::kDisturbance, MarginKind::kManoeuvre, MarginKind::kEffectivenessHi,
                       MarginKind::kInputDelay, MarginKind::kSamplingPeriod, MarginKind::kInertiaZHi})
    EXPECT_FALSE(smaller_is_better(k));
}

TEST(MarginChecks, ThresholdInsideTheBracketIsGradedFails) {
  // the edge lies somewhere in (2e-3, 2.1e-3) s: 2.05 ms is undecided, and v* is the passing end
  const auto r = found(MarginKind::kSamplingPeriod, 2.0e-3, 2.1e-3);
  const auto c = row(r, 2.05e-3);
  EXPECT_FALSE(c.holds);
  EXPECT_LT(c.margin, 0);
  EXPECT_THAT(c.note, HasSubstr("inside the bisection bracket"));
  EXPECT_THAT(c.note, HasSubstr(" s,"));  // the unit of a time margin
}

TEST(MarginChecks, NominalFailureNoEdgeAndNotApplicable) {
  MarginResult r = found(MarginKind::kDisturbance, 1, 1, EdgeStatus::kNominalFails);
  r.edge.value = r.edge.passing = r.edge.failing = std::nan("");
  r.edge.message = "the spec fails at the nominal value: error 0.2 rad > 0.05 rad after 2 s";
  const auto nf = row(r, 1.0);
  EXPECT_FALSE(nf.holds);
  EXPECT_TRUE(std::isnan(nf.value));
  EXPECT_EQ(nf.evidence, proofs::CheckEvidence::kSimulated);
  EXPECT_THAT(nf.note, HasSubstr("no margin: the spec fails at the nominal value"));

  r.edge.message = "not applicable: the input-delay margin needs continuous control (simulation.sampled is on)";
  r.kind = MarginKind::kInputDelay;
  const auto na = row(r, 0.01);
  EXPECT_FALSE(na.holds);
  EXPECT_EQ(na.evidence, proofs::CheckEvidence::kNotApplicable);

  MarginResult ne = found(MarginKind::kEffectivenessHi, 100, std::nan(""), EdgeStatus::kNoEdge);
  const auto c = row(ne, 3.0);
  EXPECT_TRUE(c.holds);  // the spec holds on the whole scan up to 100 >= 3
  EXPECT_DOUBLE_EQ(c.margin, 97.0);
  EXPECT_THAT(c.note, HasSubstr("no edge up to the scan's limit"));
}

TEST(MarginChecks, ThresholdsOutsideTheScanAreRefusedEachNamed) {
  MarginThresholds th;
  th.value[static_cast<int>(MarginKind::kDisturbance)] = 0.5;          // below the file's value 1
  th.value[static_cast<int>(MarginKind::kTorqueLimit)] = 1.2;          // a smallest factor above 1
  th.value[static_cast<int>(MarginKind::kSamplingPeriod)] = -0.002;    // negative
  th.value[static_cast<int>(MarginKind::kManoeuvre)] = std::nan("");   // not finite
  th.value[static_cast<int>(MarginKind::kInputDelay)] = 0.02;          // fine
  const Problems ps = th.validate(MarginsParams{});
  ASSERT_EQ(ps.size(), 4u);
  EXPECT_EQ(ps[0].field, "margins.thresholds.disturbance");
  EXPECT_THAT(ps[0].rule, HasSubstr("must lie in [1, 100]"));
  EXPECT_EQ(ps[1].field, "margins.thresholds.manoeuvre");
  EXPECT_EQ(ps[2].field, "margins.thresholds.torque_limit");
  EXPECT_THAT(ps[2].rule, HasSubstr("[0.01, 1]"));
  EXPECT_EQ(ps[3].field, "margins.thresholds.sampling_period");
  EXPECT_EQ(th.kinds().size(), 5u);
  EXPECT_TRUE(th.any());
  EXPECT_FALSE(MarginThresholds{}.any());
}

TEST(MarginChecks, PolicyTokensNamingMarginRows) {
  MarginThresholds th;
  th.value[static_cast<int>(MarginKind::kDisturbance)] = 1.5;
  th.value[static_cast<int>(MarginKind::kInertiaXHi)] = 1.2;
  EXPECT_TRUE(is_margin_token("M.disturbance"));
  EXPECT_TRUE(is_margin_token("-M.*"));
  EXPECT_FALSE(is_margin_token("T2s.*"));
  EXPECT_TRUE(validate_policy_tokens({"sound", "-T2s.time_bound", "M.disturbance", "M.inertia_*", "-M.inertia_x_hi:all"},
                                     th, "certify.require", "margins.thresholds")
                  .empty());
  const Problems ps = validate_policy_tokens({"M.sampling_period", "M.gain", "M.disturbance:p", "M.torque*", "T9.x", "all"},
                                             th, "--require", "margins.thresholds");
  ASSERT_EQ(ps.size(), 5u);
  EXPECT_EQ(ps[0].field, "--require");
  EXPECT_EQ(ps[0].value, "M.sampling_period");
  EXPECT_THAT(ps[0].rule, HasSubstr("has no threshold: a margin row needs margins.thresholds.sampling_period"));
  EXPECT_THAT(ps[1].rule, HasSubstr("names no margin"));
  EXPECT_THAT(ps[2].rule, HasSubstr("channel all only"));
  EXPECT_THAT(ps[3].rule, HasSubstr("no margin with a threshold matches"));
  EXPECT_THAT(ps[4].rule, HasSubstr("names no check"));
}

}  // namespace
}  // namespace quadcert::analysis
