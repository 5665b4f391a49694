// proofs_numeric/attitude_guarantee.h: Theorem 1's residual in radians of attitude error, and the tube's
// proved band when the certificate has R rows (known answers from the rows' own numbers).
#include "proofs_numeric/attitude_guarantee.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::proofs {
namespace {

using ::testing::HasSubstr;

Check row(const std::string& id, const std::string& ch, double value, CheckEvidence evidence) {
  Check c;
  c.id = id;
  c.channel = ch;
  c.value = value;
  c.holds = true;
  c.evidence = evidence;
  return c;
}

TEST(AttitudeGuarantee, TheoremOnesResidualInRadiansOfAttitude) {
  // V_res = 0.5 -> |(e1, e2)| <= 1; |x1 − x1d| <= |e1| + |λ1| <= 1 + 0.2 by (10)
  const AttitudeGuarantee g = attitude_guarantee({row("T1s.residual", "all", 0.5, CheckEvidence::kSampled)}, 0.2, 0.01);
  EXPECT_DOUBLE_EQ(g.theorem1, 1.2);
  EXPECT_EQ(g.theorem1_evidence, CheckEvidence::kSampled);
  EXPECT_TRUE(g.tube.empty());
  EXPECT_THAT(g.text, HasSubstr("|x1 − x1d| <= 1.2 rad per channel eventually"));
  EXPECT_THAT(g.text, HasSubstr("|(e1, e2)| <= 1 from V_res = 0.5"));
  EXPECT_THAT(g.text, HasSubstr("120× the settle band 0.01 rad"));
}

TEST(AttitudeGuarantee, TheTubesProvedBandIsAddedAndANotApplicableResidualSaysSo) {
  std::vector<Check> rows{row("T1s.residual", "all", 0.0, CheckEvidence::kNotApplicable)};
  for (const auto& [ch, v] : {std::pair{"p", 1.8e-3}, {"q", 1.9e-3}, {"r", 2.0e-3}}) {
    rows.push_back(row("R.peak_error", ch, v, CheckEvidence::kProved));
    rows.back().note = "sup |x1 − x1d| of the roll channel after t = 2 s, over every start and disturbance of the class; rad";
  }
  AttitudeGuarantee g = attitude_guarantee(rows, 0.2, 0.05);
  EXPECT_TRUE(std::isnan(g.theorem1));
  EXPECT_THAT(g.text, HasSubstr("none from Theorem 1"));
  ASSERT_EQ(g.tube.size(), 3u);
  EXPECT_EQ(g.tube_after, "t = 2 s");
  EXPECT_THAT(g.text, HasSubstr("|x1 − x1d| <= [0.0018, 0.0019, 0.002] rad after t = 2 s for every start and disturbance"));
  EXPECT_THAT(g.text, HasSubstr("(reachable tube, proved)"));
  // a row whose band an attack broke (refuted) still carries the tube's proved bound
  rows[1].holds = false;
  rows[1].evidence = CheckEvidence::kRefuted;
  g = attitude_guarantee(rows, 0.2, 0.05);
  EXPECT_THAT(g.text, HasSubstr("[0.0018, 0.0019, 0.002] rad after t = 2 s"));
  // a tube that stopped bounds nothing
  rows[2].holds = false;
  rows[2].evidence = CheckEvidence::kNotApplicable;
  g = attitude_guarantee(rows, 0.2, 0.05);
  EXPECT_THAT(g.text, HasSubstr("the reachable tube bounds no attitude error"));
}

// G.attitude_band: the verdict is about what the gains guarantee against the band.
TEST(AttitudeBandRow, TheoremOneAloneFailsAnyBandBelowLambdaBarAndItsHintSaysNoGainCanFixIt) {
  // sqrt(2 * 0.5) + 0.2 = 1.2 rad against 0.01: fails, and λ̄1 = 0.2 alone is above the band
  const Check c = attitude_band_row({row("T1s.residual", "all", 0.5, CheckEvidence::kSampled)}, 0.2, 0.01);
  EXPECT_EQ(c.id, "G.attitude_band");
  EXPECT_EQ(c.form, CheckForm::kSound);  // so the default policy requires it
  EXPECT_FALSE(c.holds);
  EXPECT_DOUBLE_EQ(c.value, 1.2);
  EXPECT_DOUBLE_EQ(c.margin, 0.01 - 1.2);
  EXPECT_EQ(c.evidence, CheckEvidence::kSampled);  // the residual's own evidence, never more
  EXPECT_THAT(c.hint.text, HasSubstr("no gain can fix this from Theorem 1 alone"));
  EXPECT_THAT(c.hint.text, HasSubstr("reach:"));
}

TEST(AttitudeBandRow, TheoremOneFitsAWideBandAndAFixableOneSaysWhatVResMustReach) {
  // V_res = 0.005: sqrt(0.01) + 0.01 = 0.11 rad
  constexpr double kRoundoffTol = 1e-12;  // one sqrt and one sum of O(0.1) values: a few ulps
  Check c = attitude_band_row({row("T1s.residual", "all", 0.005, CheckEvidence::kProved)}, 0.01, 0.2);
  EXPECT_TRUE(c.holds);
  EXPECT_NEAR(c.value, 0.11, kRoundoffTol);
  EXPECT_EQ(c.evidence, CheckEvidence::kProved);
  EXPECT_TRUE(c.hint.text.empty());
  // band 0.05 with λ̄1 = 0.01: fixable, V_res must fall below (0.05 − 0.01)²/2 = 8e-4
  c = attitude_band_row({row("T1s.residual", "all", 0.005, CheckEvidence::kProved)}, 0.01, 0.05);
  EXPECT_FALSE(c.holds);
  EXPECT_THAT(c.hint.text, HasSubstr("below (band − λ̄1)²/2 = 0.0008"));
}

TEST(AttitudeBandRow, ACompletedTubeDecidesWithItsProvedBoundsAndBands) {
  std::vector<Check> rows{row("T1s.residual", "all", 0.5, CheckEvidence::kSampled)};
  for (const auto& [ch, v] : {std::pair{"p", 1.8e-3}, {"q", 1.9e-3}, {"r", 2.0e-3}}) {
    rows.push_back(row("R.peak_error", ch, v, CheckEvidence::kProved));
    rows.back().margin = 0.01 - v;  // band 0.01
    rows.back().note = "sup |x1 − x1d| after t = 2 s, over every start and disturbance of the class";
  }
  Check c = attitude_band_row(rows, 0.2, 0.01);
  EXPECT_TRUE(c.holds);
  EXPECT_EQ(c.evidence, CheckEvidence::kProved);
  EXPECT_DOUBLE_EQ(c.value, 2.0e-3);
  EXPECT_DOUBLE_EQ(c.margin, 0.01 - 2.0e-3);
  EXPECT_THAT(c.note, HasSubstr("Theorem 1 alone guarantees 1.2 rad"));
  // a channel whose proved bound exceeds its band fails the row (refuted: an attack broke the band)
  rows[3].value = 0.02;
  rows[3].margin = -0.01;
  rows[3].evidence = CheckEvidence::kRefuted;
  c = attitude_band_row(rows, 0.2, 0.01);
  EXPECT_FALSE(c.holds);
  EXPECT_THAT(c.hint.text, HasSubstr("the proved tube exceeds the band"));
  // a tube that stopped falls back on Theorem 1
  rows[2].evidence = CheckEvidence::kNotApplicable;
  c = attitude_band_row(rows, 0.2, 0.01);
  EXPECT_DOUBLE_EQ(c.value, 1.2);
  EXPECT_THAT(c.note, HasSubstr("the reachable tube stopped"));
  // neither bound: not applicable, fails
  c = attitude_band_row({row("T1s.residual", "all", 0.0, CheckEvidence::kNotApplicable)}, 0.2, 0.01);
  EXPECT_EQ(c.evidence, CheckEvidence::kNotApplicable);
  EXPECT_FALSE(c.holds);
}

}  // namespace
}  // namespace quadcert::proofs
