// One trajectory's classification against the closed-form solution of ẋ = −x + x³.
#include "analysis/roa_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "roa_test_systems.h"

namespace quadcert::analysis::roa {
namespace {

using testing::Cubic;

// Time for |x| to fall from |x0| < 1 to eps: from x² = 1/(1 + (1/x0² − 1)e^{2t}).
double time_to(double x0, double eps) {
  return 0.5 * std::log((1.0 / (eps * eps) - 1.0) / (1.0 / (x0 * x0) - 1.0));
}

TEST(RoaTrajectory, ConvergesAtTheClosedFormEntryTime) {
  const Cubic sys(1e-3);
  Workspace ws(sys);
  TrajectoryParams p;
  p.max_step = 0.01;
  for (double x0 : {-0.99, -0.5, 0.1, 0.5, 0.9, 0.999}) {
    const TrajectoryResult r = ws.run(&x0, nullptr, p);
    ASSERT_EQ(r.outcome, Outcome::kConverged) << x0;
    // the entry is seen at the first accepted step after it: within one step (<= max_step) late
    const double t = time_to(x0, 1e-3);
    EXPECT_GE(r.t_converge, t - 1e-6) << x0;
    EXPECT_LE(r.t_converge, t + p.max_step) << x0;
    EXPECT_LT(std::fabs(ws.state()[0]), 1e-3);
  }
}

TEST(RoaTrajectory, DivergesBeforeTheBlowUpTime) {
  const Cubic sys(1e-3, 1e3);  // near |x| = 1e6 the blow-up needs steps below 1e-12 s (a step failure)
  Workspace ws(sys);
  const TrajectoryParams p;
  for (double x0 : {1.01, -1.5, 3.0}) {
    const TrajectoryResult r = ws.run(&x0, nullptr, p);
    ASSERT_EQ(r.outcome, Outcome::kDiverged) << x0 << " t_end " << r.t_end << " failure " << r.step_failure << " steps " << r.steps << " x " << ws.state()[0];
    const double blow_up = -0.5 * std::log(1.0 - 1.0 / (x0 * x0));
    // |x| reaches 1e3 about 1/(2·1e6) s before t*: the run stops just before t*
    EXPECT_LT(r.t_end, blow_up) << x0;
    EXPECT_GT(r.t_end, blow_up - 1e-3) << x0;
    EXPECT_LT(r.steps, 2000) << r.t_end << " " << r.step_failure;  // early termination: no horizon-long run
  }
}

TEST(RoaTrajectory, UndecidedAtTheHorizonAndDwellRequiresStaying) {
  const Cubic sys(1e-3);
  Workspace ws(sys);
  TrajectoryParams p;
  p.horizon = 1.0;  // x0 = 0.9 needs time_to(0.9) ≈ 7.7 s
  double x0 = 0.9;
  TrajectoryResult r = ws.run(&x0, nullptr, p);
  EXPECT_EQ(r.outcome, Outcome::kUndecided);
  EXPECT_FALSE(r.step_failure);
  EXPECT_DOUBLE_EQ(r.t_end, 1.0);
  // a dwell longer than what is left of the horizon after the entry: undecided
  p.horizon = 10.0;
  p.dwell = 10.0 - time_to(0.9, 1e-3) + 0.5;
  r = ws.run(&x0, nullptr, p);
  EXPECT_EQ(r.outcome, Outcome::kUndecided);
  p.dwell = 1.0;
  r = ws.run(&x0, nullptr, p);
  ASSERT_EQ(r.outcome, Outcome::kConverged);
  EXPECT_NEAR(r.t_converge, time_to(0.9, 1e-3), p.max_step);
  EXPECT_GE(r.t_end - r.t_converge, 1.0);
}

TEST(RoaTrajectory, ConstantParameterShiftsTheEquilibrium) {
  // ẋ = −x + x³ + w with w = 0.2: the stable equilibrium moves to x ≈ 0.2085 (root of x³ − x + 0.2),
  // outside the target |x| < 1e-3: the run is undecided, and ends near that root.
  const Cubic sys(1e-3);
  Workspace ws(sys);
  TrajectoryParams p;
  p.horizon = 30.0;
  double x0 = 0.5, w = 0.2;
  const TrajectoryResult r = ws.run(&x0, &w, p);
  EXPECT_EQ(r.outcome, Outcome::kUndecided);
  const double xe = ws.state()[0];
  // after 30 s the transient (rate 1 − 3x² ≈ 0.87) is gone: the state is the root to the
  // integrator's default rtol 1e-6, and the residual (slope ≈ 0.87) no larger
  constexpr double kIntegratorRtolTol = 1e-6;
  EXPECT_NEAR(xe * xe * xe - xe + 0.2, 0.0, kIntegratorRtolTol);
}

TEST(RoaTrajectory, ValidateListsEveryProblem) {
  TrajectoryParams p;
  p.horizon = -1;
  p.rtol = 0;
  p.max_steps = 0;
  const Problems pr = p.validate();
  EXPECT_EQ(pr.size(), 3u);
}

}  // namespace
}  // namespace quadcert::analysis::roa
