// The quadrotor loop as an roa::OdeSystem: its trajectories agree with
// controllers::simulate, and the three verdicts occur where they must.
#include "analysis/roa_quadrotor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/roa_sampling.h"
#include "analysis/roa_trajectory.h"
#include "controllers/simulation.h"

namespace quadcert::analysis::roa {
namespace {

// Scenario 2 of the paper (Section 4 defaults; FDOACM with the FDO, Table 1 disturbance)
controllers::ClosedLoopParams scenario2() {
  controllers::ClosedLoopParams p;
  p.controller = controllers::ControllerKind::kFdoacm;
  p.dhat = controllers::DisturbanceEstimate::kObserver;
  p.disturbance.kind = model::DisturbanceKind::kTable1;
  return p;
}

TEST(RoaQuadrotor, FlowAgreesWithTheSimulator) {
  constexpr double kOneRoundingTol = 1e-15;  // O(1) states equal up to one rounding
  // two error-controlled integrations at rtol 1e-10 of the same field: agreement to ~1e-7
  constexpr double kTwoIntegrationsRelTol = 1e-7;
  controllers::ClosedLoopParams loop = scenario2();
  loop.initial.x1 = Vec3d(0.2, 0.1, -0.1);
  loop.initial.x2 = Vec3d(0.5, -0.3, 0.2);
  QuadrotorRoaParams qp;
  qp.horizon = 4.0;
  const QuadrotorSystem sys(loop, false, qp);
  const std::vector<double> s = sys.file_sample();
  std::vector<double> x0(24);
  sys.initial_state(s.data(), x0.data());
  const controllers::State ref0 = controllers::initial_state(loop, 0.0);
  for (int i = 0; i < 24; ++i)  // x1 = x1d(0) + (x1(0) − x1d(0)): equal up to one rounding
    EXPECT_NEAR(x0[static_cast<std::size_t>(i)], ref0[static_cast<std::size_t>(i)], kOneRoundingTol) << i;

  Workspace ws(sys);
  TrajectoryParams tp;
  tp.rtol = 1e-10;
  tp.atol = 1e-12;
  tp.max_step = 0.01;
  const TrajectoryResult r = ws.flow(x0.data(), 0.0, 4.0, nullptr, tp);  // across the Table 1 switches
  ASSERT_EQ(r.outcome, Outcome::kUndecided);
  ASSERT_FALSE(r.step_failure);
  controllers::SimulationParams sp;
  sp.horizon = 4.0;
  sp.output_dt = 0.0;
  sp.integrator.rtol = 1e-10;
  sp.integrator.atol = 1e-12;
  sp.integrator.max_step = 0.01;
  const controllers::SimulationResult sim = controllers::simulate(loop, sp);
  ASSERT_TRUE(sim.ok) << sim.message;
  for (int i = 0; i < 24; ++i)
    EXPECT_NEAR(ws.state()[static_cast<std::size_t>(i)], sim.final_state[static_cast<std::size_t>(i)],
                kTwoIntegrationsRelTol * std::max(1.0, std::fabs(sim.final_state[static_cast<std::size_t>(i)])))
        << controllers::state_name(i);
  // w = 0 is the file's disturbance; a constant w added to d changes the flow
  const std::vector<double> final_w0(ws.state());
  const double zero[3] = {0.0, 0.0, 0.0}, push[3] = {5.0, 0.0, 0.0};
  ws.flow(x0.data(), 0.0, 4.0, zero, tp);
  EXPECT_EQ(ws.state(), final_w0);
  ws.flow(x0.data(), 0.0, 4.0, push, tp);
  EXPECT_GT(std::fabs(ws.state()[controllers::slot::kDhat] - final_w0[controllers::slot::kDhat]), 1.0);  // the FDO sees it
  // sample_of inverts initial_state
  std::vector<double> back(6);
  sys.sample_of(0.0, x0.data(), back.data());
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(back[static_cast<std::size_t>(j)], s[static_cast<std::size_t>(j)], kOneRoundingTol);
}

TEST(RoaQuadrotor, Verdicts) {
  const controllers::ClosedLoopParams loop = scenario2();
  QuadrotorRoaParams qp;
  qp.horizon = 10.0;
  const QuadrotorSystem sys(loop, false, qp);
  Workspace ws(sys);
  TrajectoryParams tp;
  tp.horizon = 10.0;
  tp.dwell = 1.0;
  // the file's own start converges (Fig. 7 of the paper: settled within about a second)
  const std::vector<double> s = sys.file_sample();
  TrajectoryResult r = ws.run(s.data(), nullptr, tp);
  EXPECT_EQ(r.outcome, Outcome::kConverged);
  EXPECT_GT(r.t_converge, 0.0);
  EXPECT_LT(r.t_converge, 5.0);
  EXPECT_GE(r.t_end - r.t_converge, 1.0);
  // a start inside the singular band: θ(0) = π/2 − 1e-7 (x1d_θ(0) = 0.5), cos θ = 1e-7 < 1e-6.
  // (A start at θ = 1.5 rad with q = 20 rad/s is NOT singular: the trajectory passes over the pole
  // with cos θ ≈ 1.3e-3 while φ and ψ flip by π — measured while writing this test.)
  const std::vector<double> sing = {0.0, 1.5707963267948966 - 0.5 - 1e-7, 0.0, 0.0, 0.0, 0.0};
  r = ws.run(sing.data(), nullptr, tp);
  EXPECT_EQ(r.outcome, Outcome::kSingular);
  EXPECT_EQ(r.t_end, 0.0);  // early termination: at the start
  // diverged: a roll rate beyond the norm bound
  const std::vector<double> fast = {0.0, 0.0, 0.0, 2e3, 0.0, 0.0};
  r = ws.run(fast.data(), nullptr, tp);
  EXPECT_EQ(r.outcome, Outcome::kDiverged);
  // the file's start with the band made unreachable: undecided at the horizon
  QuadrotorRoaParams tight = qp;
  tight.settle_band = 1e-9;
  const QuadrotorSystem sys2(loop, false, tight);
  Workspace ws2(sys2);
  r = ws2.run(s.data(), nullptr, tp);
  EXPECT_EQ(r.outcome, Outcome::kUndecided);
  EXPECT_DOUBLE_EQ(r.t_end, 10.0);
}

TEST(RoaQuadrotor, SampledDataIsRejected) {
  controllers::ClosedLoopParams loop = scenario2();
  EXPECT_THROW(QuadrotorSystem(loop, true, QuadrotorRoaParams{}), InputError);
  QuadrotorRoaParams bad;
  bad.settle_band = 0;
  EXPECT_THROW(QuadrotorSystem(loop, false, bad), InputError);
  EXPECT_EQ(quadrotor_sample_index("q"), 4);
  EXPECT_EQ(quadrotor_sample_index("theta"), -1);
}

}  // namespace
}  // namespace quadcert::analysis::roa
