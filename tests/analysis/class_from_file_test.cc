// The class follows the file: the default class of the worst-case search is the file's
// own disturbance's bound, rate and steps (analysis/class_from_file.h). Known solutions: a single
// sine a sin(ωt + φ) over a horizon containing its extremes has sup|d| = |a| and sup|ḋ| = |a|ω;
// a constant c has sup|d| = |c| and ḋ = 0; Table 1's jumps (and an added step) are evaluated here
// independently as left/right limits.
#include "analysis/class_from_file.h"

#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::analysis {
namespace {

const std::string kDerived = kDerivedFromDisturbance;

// Bounds, rates and jump sizes are closed forms of O(1–10) values evaluated in double: round-off.
constexpr double kClosedFormTol = 1e-12;

bool names_field(const InputError& e, const std::string& field, const std::string& in_rule) {
  for (const Problem& p : e.problems())
    if (p.field == field && p.rule.find(in_rule) != std::string::npos) return true;
  return false;
}

TEST(ClassFromFile, SinesGiveTheirAmplitudeAndSlope) {
  model::DisturbanceParams d;
  d.kind = model::DisturbanceKind::kSines;
  d.sines = {{0, 2.0, 1.0, 0.0}, {1, -3.0, 2.0, 0.3}, {2, 1.0, 0.5, 0.0}};
  d.sine_offset = Vec3d(0, 0, 0.5);
  // T = 10 s contains the extremes of every sine and of every derivative (for r: cos(0.5t) is 1 at t = 0)
  const ResolvedClass r = class_from_file(d, 0.0, 10.0, DisturbanceClassParams{}, ClassSources{});
  EXPECT_NEAR(r.params.bound[0], 2.0, kClosedFormTol);
  EXPECT_NEAR(r.params.bound[1], 3.0, kClosedFormTol);
  EXPECT_NEAR(r.params.bound[2], 1.5, kClosedFormTol);  // offset + amplitude
  EXPECT_NEAR(r.params.rate[0], 2.0, kClosedFormTol);
  EXPECT_NEAR(r.params.rate[1], 6.0, kClosedFormTol);
  EXPECT_NEAR(r.params.rate[2], 0.5, kClosedFormTol);
  EXPECT_EQ(r.params.steps, 0);
  EXPECT_EQ(r.params.knots, 50);  // never derived
  EXPECT_TRUE(r.derived);
  EXPECT_EQ(r.source.D, kDerived);
  EXPECT_EQ(r.source.rate, kDerived);
  EXPECT_EQ(r.source.steps, kDerived);
  EXPECT_EQ(r.source.knots, "default");
  // the derived class is a valid class and does not break Assumption 1
  const DisturbanceClass cls(r.params, 0.0, 10.0, 10.0 / 49 / 205);
  EXPECT_FALSE(cls.breaks_assumption1());
}

TEST(ClassFromFile, Table1WithAStepGivesItsJumpsAsStepsBreakingAssumption1) {
  model::DisturbanceParams d;
  d.kind = model::DisturbanceKind::kTable1;
  d.steps = {{4.0, Vec3d(1.0, -2.0, 0.5)}};
  const double T = 10.0;
  const ResolvedClass r = class_from_file(d, 0.0, T, DisturbanceClassParams{}, ClassSources{});
  const model::Disturbance m(d);
  EXPECT_EQ(r.params.bound, m.magnitude_bound(0.0, T));  // the step acts in the window: the same triangle bound
  EXPECT_EQ(r.params.rate, m.rate_bound(0.0, T));
  // Table 1 (sign −1) alone: sup |d| = (8, 8, 8.4) (docs/worst_case.md), plus |H| of the step by
  // the triangle inequality; sup |ḋ| = (2·0.1π, 10·0.2π, 2.4·0.25π) from its sines after 6 s
  EXPECT_NEAR(r.params.bound[0], 9.0, kClosedFormTol);
  EXPECT_NEAR(r.params.bound[1], 10.0, kClosedFormTol);
  EXPECT_NEAR(r.params.bound[2], 8.9, kClosedFormTol);
  EXPECT_NEAR(r.params.rate[0], 0.2 * M_PI, kClosedFormTol);
  EXPECT_NEAR(r.params.rate[1], 2.0 * M_PI, kClosedFormTol);
  EXPECT_NEAR(r.params.rate[2], 0.6 * M_PI, kClosedFormTol);
  // three steps: Table 1's switches at 2 s and 6 s, and the file's step at 4 s
  ASSERT_EQ(r.params.steps, 3);
  ASSERT_EQ(r.params.step_times.size(), 3u);
  EXPECT_DOUBLE_EQ(r.params.step_times[0], 2.0);
  EXPECT_DOUBLE_EQ(r.params.step_times[1], 4.0);
  EXPECT_DOUBLE_EQ(r.params.step_times[2], 6.0);
  Vec3d hmax = Vec3d::Zero();
  for (double t : {2.0, 4.0, 6.0}) hmax = hmax.cwiseMax((m.value(t, t + 1e-7) - m.value(t, t - 1e-7)).cwiseAbs());
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(r.params.step_height[j], hmax[j], kClosedFormTol) << j;
  EXPECT_GE(r.params.step_height[1], 2.0);  // at least the added step's |H_q|
  EXPECT_EQ(r.source.step_height, kDerived);
  const DisturbanceClass cls(r.params, 0.0, T, T / 49 / 205);
  EXPECT_TRUE(cls.breaks_assumption1());
  // a horizon that ends before the first switch has no steps — and, Table 1 being constant there,
  // no rate: that is refused unless the rate is given
  EXPECT_THROW((void)class_from_file(d, 0.0, 1.5, DisturbanceClassParams{}, ClassSources{}), InputError);
  ClassSources rate_given;
  rate_given.rate = "worst_case.class.rate";
  const ResolvedClass early = class_from_file(d, 0.0, 1.5, DisturbanceClassParams{}, rate_given);
  EXPECT_EQ(early.params.steps, 0);
  EXPECT_EQ(early.params.bound, Vec3d(3, 5, 3));
}

TEST(ClassFromFile, ConstantHasNoRateAndIsRefusedUnlessTheRateIsGiven) {
  model::DisturbanceParams d;
  d.kind = model::DisturbanceKind::kConstant;
  d.constant = Vec3d(0.2, -0.3, 0.1);
  try {
    (void)class_from_file(d, 0.0, 5.0, DisturbanceClassParams{}, ClassSources{});
    ADD_FAILURE() << "a derived rate of 0 was accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(names_field(e, "worst_case.class.rate", "give worst_case.class.rate explicitly")) << e.what();
    EXPECT_FALSE(names_field(e, "worst_case.class.D", "")) << "D = |c| > 0 is fine: " << e.what();
  }
  DisturbanceClassParams given;
  given.rate = Vec3d(1.0, 2.0, 3.0);
  ClassSources keys;
  keys.rate = "worst_case.class.rate";
  const ResolvedClass r = class_from_file(d, 0.0, 5.0, given, keys);
  EXPECT_EQ(r.params.bound, Vec3d(0.2, 0.3, 0.1));
  EXPECT_EQ(r.params.rate, Vec3d(1.0, 2.0, 3.0));
  EXPECT_EQ(r.source.D, kDerived);
  EXPECT_EQ(r.source.rate, "worst_case.class.rate");
}

TEST(ClassFromFile, ZeroDisturbanceIsRefusedNamingBothKeys) {
  model::DisturbanceParams d;  // kZero (paper_s1.yaml)
  try {
    (void)class_from_file(d, 0.0, 5.0, DisturbanceClassParams{}, ClassSources{});
    ADD_FAILURE() << "a zero class was accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(names_field(e, "worst_case.class.D", "kind zero")) << e.what();
    EXPECT_TRUE(names_field(e, "worst_case.class.rate", "kind zero")) << e.what();
  }
}

TEST(ClassFromFile, ExplicitKeysOverridePerFieldAndTheStepKeysGoTogether) {
  model::DisturbanceParams d;
  d.kind = model::DisturbanceKind::kTable1;
  DisturbanceClassParams given;
  given.bound = Vec3d(10, 10, 10);
  given.steps = 0;
  ClassSources keys;
  keys.D = "worst_case.class.D";
  keys.steps = "worst_case.class.steps";
  const ResolvedClass r = class_from_file(d, 0.0, 10.0, given, keys);
  EXPECT_EQ(r.params.bound, Vec3d(10, 10, 10));
  EXPECT_NEAR(r.params.rate[1], 2.0 * M_PI, kClosedFormTol);  // still derived
  EXPECT_EQ(r.params.steps, 0);                      // Table 1's jumps are not added
  EXPECT_EQ(r.params.step_height, Vec3d::Zero());
  EXPECT_TRUE(r.params.step_times.empty());
  EXPECT_EQ(r.source.D, "worst_case.class.D");
  EXPECT_EQ(r.source.rate, kDerived);
  EXPECT_EQ(r.source.steps, "worst_case.class.steps");
  EXPECT_EQ(r.source.step_height.rfind("default", 0), 0u) << r.source.step_height;
  // as given: nothing derived
  const ResolvedClass g = class_as_given(given);
  EXPECT_FALSE(g.derived);
  EXPECT_EQ(g.params.bound, given.bound);
}

}  // namespace
}  // namespace quadcert::analysis
