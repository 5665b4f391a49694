// The worst-case search end to end on a small Scenario-2 problem (8 knots, 3 s): the result lies in
// the class, is confirmed by the error-controlled re-simulation, and Ipopt (SLP) beats a random
// search with the same number of simulations on a smooth objective; a class with steps is flagged
// as breaking Assumption 1; every Ipopt option is checked (a bad one is reported, not ignored).
#include "analysis/worst_case.h"

#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::analysis {
namespace {

controllers::ClosedLoopParams fdoacm() {
  controllers::ClosedLoopParams p;
  p.controller = controllers::ControllerKind::kFdoacm;
  p.dhat = controllers::DisturbanceEstimate::kObserver;
  return p;
}

WorstCaseParams small(ObjectiveKind kind) {
  WorstCaseParams p;
  p.disturbance_class.knots = 8;
  p.horizon = 3.0;
  p.dt = 2e-3;
  p.objective.kind = kind;
  p.objective.after = 1.0;
  p.starts = 2;
  p.screen = 8;
  p.max_iter = 10;
  p.seed = 7;
  return p;
}

TEST(WorstCase, SlpResultIsInTheClassConfirmedAndBeatsRandomSearchOnIse) {
  const WorstCaseParams p = small(ObjectiveKind::kIse);
  const WorstCaseResult r = worst_case(fdoacm(), p);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(r.confirmed) << r.message;
  const long m = steps_per_interval(p.horizon, p.disturbance_class.knots, p.dt);
  const DisturbanceClass cls(p.disturbance_class, p.t0, p.horizon,
                             p.horizon / (p.disturbance_class.knots - 1.0) / static_cast<double>(m));
  EXPECT_LE(cls.max_violation(r.z), 1e-12);
  EXPECT_FALSE(r.breaks_assumption1);
  EXPECT_EQ(r.random_search_simulations, r.simulations);  // the same budget
  // The ISE is smooth: exact gradients must beat random sampling of the same class clearly.
  EXPECT_GT(r.objective, 1.05 * r.random_search_best)
      << "SLP " << r.objective << " vs random search " << r.random_search_best;
  EXPECT_GE(r.objective, r.start_objective);  // the steps only go up
  EXPECT_NEAR(r.objective_true, r.objective, p.confirm_rtol * r.objective + p.confirm_atol);
}

TEST(WorstCase, PeakErrorTargetedNeverBelowItsStart) {
  const WorstCaseResult r = worst_case(fdoacm(), small(ObjectiveKind::kPeakError));
  ASSERT_TRUE(r.ok) << r.message;
  for (const auto& s : r.starts) {
    EXPECT_TRUE(s.ok) << s.status;
    EXPECT_GE(s.exact, s.start_exact * (1 - 1e-12)) << s.status;  // E ≥ Σ_target, which only grows
    EXPECT_FALSE(std::isnan(s.target_time));
  }
}

TEST(WorstCase, StepsBreakAssumption1) {
  WorstCaseParams p = small(ObjectiveKind::kIse);
  p.disturbance_class.steps = 1;
  p.disturbance_class.step_height = Vec3d(2, 2, 2);
  p.starts = 1;
  p.max_iter = 3;
  const WorstCaseResult r = worst_case(fdoacm(), p);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(r.breaks_assumption1);
}

TEST(WorstCase, AnInvalidIpoptOptionIsReportedNotIgnored) {
  WorstCaseParams p = small(ObjectiveKind::kIse);
  p.method = WorstCaseParams::Method::kNlp;
  p.starts = 1;
  p.max_iter = 2;
  p.ipopt_options = {{"no_such_option", "3"}};
  const WorstCaseResult r = worst_case(fdoacm(), p);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("Ipopt rejected option(s): no_such_option=3"), std::string::npos) << r.message;
}

TEST(WorstCase, ClassLpFindsTheVertex) {
  // max Σ c_i y_i with c = +1 on channel p: every knot of d_p at +D where the rate allows.
  DisturbanceClassParams cp;
  cp.knots = 5;
  cp.bound = Vec3d(1, 1, 1);
  cp.rate = Vec3d(100, 100, 100);  // the rate does not bind
  const DisturbanceClass cls(cp, 0.0, 1.0, 0.05);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(cls.size());
  for (int i = 0; i < 5; ++i) c[cls.knot_index(0, i)] = 1.0;
  for (int i = 0; i < 5; ++i) c[cls.knot_index(1, i)] = -1.0;
  Eigen::VectorXd y;
  std::string status;
  ASSERT_TRUE(class_lp(cls, c, y, status)) << status;
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(y[cls.knot_index(0, i)], 1.0, 1e-6);
    EXPECT_NEAR(y[cls.knot_index(1, i)], -1.0, 1e-6);
  }
  EXPECT_LE(cls.max_violation(y), 1e-12);
}

}  // namespace
}  // namespace quadcert::analysis
