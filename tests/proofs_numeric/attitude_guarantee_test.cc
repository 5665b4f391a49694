// reports/attitude_guarantee.h: Theorem 1's residual in radians of attitude error, and the tube's
// proved band when the certificate has R rows (known answers from the rows' own numbers).
#include "reports/attitude_guarantee.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::reports {
namespace {

using ::testing::HasSubstr;

proofs::Check row(const std::string& id, const std::string& ch, double value, const std::string& evidence) {
  proofs::Check c;
  c.id = id;
  c.channel = ch;
  c.value = value;
  c.holds = true;
  c.evidence = evidence;
  return c;
}

TEST(AttitudeGuarantee, TheoremOnesResidualInRadiansOfAttitude) {
  // V_res = 0.5 -> |(e1, e2)| <= 1; |x1 − x1d| <= |e1| + |λ1| <= 1 + 0.2 by (10)
  const AttitudeGuarantee g = attitude_guarantee({row("T1s.residual", "all", 0.5, "sampled")}, 0.2, 0.01);
  EXPECT_DOUBLE_EQ(g.theorem1, 1.2);
  EXPECT_EQ(g.theorem1_evidence, "sampled");
  EXPECT_TRUE(g.tube.empty());
  EXPECT_THAT(g.text, HasSubstr("|x1 − x1d| <= 1.2 rad per channel eventually"));
  EXPECT_THAT(g.text, HasSubstr("|(e1, e2)| <= 1 from V_res = 0.5"));
  EXPECT_THAT(g.text, HasSubstr("120× the settle band 0.01 rad"));
}

TEST(AttitudeGuarantee, TheTubesProvedBandIsAddedAndANotApplicableResidualSaysSo) {
  std::vector<proofs::Check> rows{row("T1s.residual", "all", 0.0, "not_applicable")};
  for (const auto& [ch, v] : {std::pair{"p", 1.8e-3}, {"q", 1.9e-3}, {"r", 2.0e-3}}) {
    rows.push_back(row("R.peak_error", ch, v, "proved"));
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
  rows[1].evidence = "refuted";
  g = attitude_guarantee(rows, 0.2, 0.05);
  EXPECT_THAT(g.text, HasSubstr("[0.0018, 0.0019, 0.002] rad after t = 2 s"));
  // a tube that stopped bounds nothing
  rows[2].holds = false;
  rows[2].evidence = "not_applicable";
  g = attitude_guarantee(rows, 0.2, 0.05);
  EXPECT_THAT(g.text, HasSubstr("the reachable tube bounds no attitude error"));
}

}  // namespace
}  // namespace quadcert::reports
