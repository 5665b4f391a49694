// S.authority and the scope rows (proofs_numeric/certify_scope.h) on known answers.
#include "proofs_numeric/certify_scope.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace quadcert::proofs {
namespace {

using ::testing::HasSubstr;

TEST(CertifyScope, AuthorityKnownAnswerForAConstantWindTorque) {
  // d_p = 0.09 N·m / J_x as an acceleration, no runs (max|ẍ1d| = max|B| = 0): J·D = 0.09 N·m
  // exactly (to round-off, 1e-15), against u_max = 0.07 (fails by 0.02) and 0.1 (holds).
  constexpr double kRoundoffTol = 1e-15;  // J·(0.09/J) and its differences from u_max: a few ulps of 0.1
  controllers::ClosedLoopParams loop;
  loop.plant.J = Vec3d(0.004021, 0.004021, 0.006564);
  loop.plant.u_max = Vec3d(0.07, 0.1, 0.1);
  loop.disturbance.kind = model::DisturbanceKind::kConstant;
  loop.disturbance.constant = Vec3d(0.09 / 0.004021, 0.09 / 0.004021, 0);
  std::vector<Check> out;
  const AuthorityMaxima mx = authority_rows(out, loop, model::Disturbance(loop.disturbance), 0.0, 2.0, {});
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(mx.b_max, Vec3d::Zero());
  EXPECT_NEAR(out[0].value, 0.09, kRoundoffTol);
  EXPECT_NEAR(out[0].margin, -0.02, kRoundoffTol);
  EXPECT_FALSE(out[0].holds);
  EXPECT_EQ(out[0].evidence, CheckEvidence::kRefuted);
  EXPECT_THAT(out[0].note, HasSubstr("cannot reject"));
  EXPECT_TRUE(out[1].holds);
  EXPECT_NEAR(out[1].margin, 0.01, kRoundoffTol);
  EXPECT_EQ(out[1].evidence, CheckEvidence::kSimulated);
  EXPECT_EQ(out[2].value, 0.0);  // no disturbance on yaw
}

TEST(CertifyScope, ScopeRowsHoldOnlyWhenNoCertifiedRunUsesTheFeature) {
  std::vector<Check> out;
  scope_rows(out, {}, {"FDOACM"}, {"NDI", "CCFNTSM"});
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].id, "S.sampled_data");
  EXPECT_TRUE(out[0].holds);
  EXPECT_EQ(out[0].evidence, CheckEvidence::kComputed);
  EXPECT_EQ(out[1].id, "S.command_filter");
  EXPECT_FALSE(out[1].holds);
  EXPECT_THAT(out[1].note, HasSubstr("NOT COVERED"));
  EXPECT_THAT(out[1].note, HasSubstr("FDOACM"));
  EXPECT_EQ(out[2].id, "S.other_law");
  EXPECT_FALSE(out[2].holds);
  EXPECT_EQ(out[2].value, 2.0);
  EXPECT_THAT(out[2].note, HasSubstr("NDI, CCFNTSM"));
  EXPECT_THAT(out[2].note, HasSubstr("-S.other_law"));
}

}  // namespace
}  // namespace quadcert::proofs
