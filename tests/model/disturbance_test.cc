#include "model/disturbance.h"

#include <gtest/gtest.h>

#include <numbers>

namespace quadcert::model {
namespace {
constexpr double kPi = std::numbers::pi;

TEST(Disturbance, Table1ValuesAndPieces) {
  // values of size <= 10 from one sin() each: a few ulps (ulp(8) ≈ 1.8e-15)
  constexpr double kRoundoffTol = 1e-14;
  DisturbanceParams p;
  p.kind = DisturbanceKind::kTable1;
  const Disturbance d(p);
  EXPECT_TRUE(d.value(1.0).isApprox(Vec3d(-3, 5, -3)));
  EXPECT_TRUE(d.value(2.0).isApprox(Vec3d(-3, 5, -3)));           // 0 <= t <= 2
  EXPECT_TRUE(d.value(2.0, 2.5).isApprox(Vec3d(-8, 6, -6)));      // right side of the switch
  EXPECT_TRUE(d.value(4.0).isApprox(Vec3d(-8, 6, -6)));
  const Vec3d at7 = d.value(7.0);
  EXPECT_NEAR(at7[0], 6 - 2 * std::sin(0.7 * kPi), kRoundoffTol);         // minus: the [choice]
  EXPECT_NEAR(at7[1], 2 + 10 * std::sin(1.4 * kPi), kRoundoffTol);
  EXPECT_NEAR(at7[2], 6 - 2.4 * std::sin(1.75 * kPi), kRoundoffTol);
  p.table1_sign = 1.0;
  EXPECT_NEAR(Disturbance(p).value(7.0)[0], 6 + 2 * std::sin(0.7 * kPi), kRoundoffTol);
}

TEST(Disturbance, Table1BreakpointsJumpsAndBounds) {
  // the bounds are π products and sin() at a critical point: round-off ~1e-15, with margin
  constexpr double kBoundRoundoffTol = 1e-12;
  DisturbanceParams p;
  p.kind = DisturbanceKind::kTable1;
  const Disturbance d(p);
  EXPECT_EQ(d.breakpoints(0, 10), (std::vector<double>{2.0, 6.0}));
  const auto jumps = d.jumps(0, 10);
  ASSERT_EQ(jumps.size(), 2u);  // Table 1 breaks Assumption 1
  EXPECT_TRUE(jumps[0].size.isApprox(Vec3d(-5, 1, -3)));
  // rate bound over [0, 10]: |ḋ_p| <= 0.2π (reached at t = 10), |ḋ_q| <= 2π (t = 10), |ḋ_r| <= 0.6π (t = 8)
  const Vec3d rb = d.rate_bound(0, 10);
  EXPECT_NEAR(rb[0], 0.2 * kPi, kBoundRoundoffTol);
  EXPECT_NEAR(rb[1], 2 * kPi, kBoundRoundoffTol);
  EXPECT_NEAR(rb[2], 0.6 * kPi, kBoundRoundoffTol);
  // over [0, 6] the disturbance is piecewise constant
  EXPECT_EQ(d.rate_bound(0, 6), Vec3d::Zero());
  // magnitude on [6, 10]: 0.2πt ∈ [1.2π, 2π] so sin(0.2πt) ∈ [−1, 0] and |d_q| peaks at |2 − 10| = 8
  // (t = 7.5); over [0, 10] the constant pieces (5, 6) stay below that; on [0, 6] the max is 6
  EXPECT_NEAR(d.magnitude_bound(0, 10)[1], 8.0, kBoundRoundoffTol);
  EXPECT_NEAR(d.magnitude_bound(0, 6)[1], 6.0, kBoundRoundoffTol);
}

TEST(Disturbance, RateMatchesFiniteDifferences) {
  DisturbanceParams p;
  p.kind = DisturbanceKind::kSines;
  p.sines = {{0, 1.5, 2.0, 0.3}, {1, -0.7, 5.0, 0.0}, {1, 0.2, 1.0, 1.0}};
  const Disturbance d(p);
  const double h = 1e-6;
  for (double t : {0.1, 1.3, 4.4}) {
    const Vec3d fd = (d.value(t + h) - d.value(t - h)) / (2 * h);
    EXPECT_LT((fd - d.rate(t)).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(Disturbance, KnotsInterpolateAndBoundTheirSlopes) {
  DisturbanceParams p;
  p.kind = DisturbanceKind::kKnots;
  p.knot_times = {0, 1, 3};
  p.knot_values = {Vec3d(0, 1, 2), Vec3d(2, 1, 0), Vec3d(-2, 1, 4)};
  const Disturbance d(p);
  EXPECT_TRUE(d.value(0.5).isApprox(Vec3d(1, 1, 1)));
  EXPECT_TRUE(d.value(2.0).isApprox(Vec3d(0, 1, 2)));
  EXPECT_TRUE(d.value(5.0).isApprox(Vec3d(-2, 1, 4)));  // held after the last knot
  EXPECT_TRUE(d.rate(0.5).isApprox(Vec3d(2, 0, -2)));
  EXPECT_TRUE(d.rate_bound(0, 3).isApprox(Vec3d(2, 0, 2)));
  EXPECT_TRUE(d.jumps(0, 3).empty());  // continuous: satisfies Assumption 1
}

TEST(Disturbance, StepsAddJumps) {
  DisturbanceParams p;
  p.kind = DisturbanceKind::kConstant;
  p.constant = Vec3d(1, 1, 1);
  p.steps = {{1.5, Vec3d(0, 2, 0)}};
  const Disturbance d(p);
  EXPECT_TRUE(d.value(1.5).isApprox(Vec3d(1, 1, 1)));
  EXPECT_TRUE(d.value(1.5, 1.6).isApprox(Vec3d(1, 3, 1)));
  ASSERT_EQ(d.jumps(0, 3).size(), 1u);
}

TEST(Disturbance, ValidateCollectsKnotProblems) {
  DisturbanceParams p;
  p.kind = DisturbanceKind::kKnots;
  p.knot_times = {0, 2, 1};
  p.knot_values = {Vec3d::Zero()};
  const auto ps = p.validate();
  ASSERT_EQ(ps.size(), 2u);
  EXPECT_EQ(ps[0].field, "disturbance.knot_values");
  EXPECT_EQ(ps[1].field, "disturbance.knot_times[2]");
}

// The evaluators' invariants are checked in every build (they were assert()s, off in Release): a
// caller that skips validate() gets a logic_error, not an out-of-bounds read.
TEST(Disturbance, UnvalidatedParamsThatBreakTheEvaluatorsInvariantsThrowInEveryBuild) {
  DisturbanceParams k;
  k.kind = DisturbanceKind::kKnots;
  k.knot_times = {0.0, 1.0, 2.0};
  k.knot_values = {Vec3d::Zero(), Vec3d::Zero()};  // one row short
  EXPECT_THROW(Disturbance{k}, std::logic_error);
  DisturbanceParams s;
  s.kind = DisturbanceKind::kSines;
  s.sines.push_back(SineTerm{});
  s.sines.back().channel = 3;
  EXPECT_THROW(Disturbance{s}, std::logic_error);
  k.knot_values.push_back(Vec3d::Zero());
  EXPECT_NO_THROW(Disturbance{k});
}

}  // namespace
}  // namespace quadcert::model
