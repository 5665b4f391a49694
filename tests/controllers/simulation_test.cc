// The closed-loop simulator: accuracy shown (two tolerances, an independent method), sampled-data
// mode, the auxiliary system at rest without saturation, clear failures.
#include "controllers/simulation.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "common/interruption.h"

#include "test_loops.h"

namespace quadcert::controllers {
namespace {

double max_x1_difference(const SimulationResult& a, const SimulationResult& b) {
  EXPECT_EQ(a.records.size(), b.records.size());
  double worst = 0;
  for (std::size_t i = 0; i < std::min(a.records.size(), b.records.size()); ++i)
    worst = std::max(worst, (a.records[i].x1 - b.records[i].x1).cwiseAbs().maxCoeff());
  return worst;
}

// The Scenario-2 FDOACM run at two tolerances agrees to better than 1e-6 rad, and both
// agree with an independent fixed-step RK4 solution (h = 2e-5 s, global error ~ h^4 ≪ 1e-6).
TEST(Simulation, Scenario2FdoacmIsConvergedInTolerance) {
  const ClosedLoopParams p = testing::scenario2(ControllerKind::kFdoacm, DisturbanceEstimate::kObserver);
  SimulationParams s;
  s.output_dt = 1e-3;
  s.integrator.rtol = 1e-8;
  s.integrator.atol = 1e-10;
  const auto coarse = simulate(p, s);
  s.integrator.rtol = 1e-11;
  s.integrator.atol = 1e-13;
  const auto fine = simulate(p, s);
  ASSERT_TRUE(coarse.ok && fine.ok);
  EXPECT_LT(max_x1_difference(coarse, fine), 1e-6);
  s.integrator.kind = model::IntegratorKind::kRk4;
  s.integrator.dt = 2e-5;
  const auto rk4 = simulate(p, s);
  ASSERT_TRUE(rk4.ok);
  EXPECT_LT(max_x1_difference(fine, rk4), 1e-6);
  // the fine run is much tighter than the coarse one: the difference is the coarse run's error
  EXPECT_GT(fine.stats.rhs_evals, coarse.stats.rhs_evals);
}

TEST(Simulation, AuxiliarySystemStaysAtZeroWithoutSaturation) {
  ClosedLoopParams p = testing::scenario2(ControllerKind::kFdoacm, DisturbanceEstimate::kObserver);
  p.plant.u_max = Vec3d::Constant(100.0);
  SimulationParams s;
  s.output_dt = 0.01;
  const auto res = simulate(p, s);
  ASSERT_TRUE(res.ok);
  for (const auto& r : res.records) {
    ASSERT_EQ(r.lambda1, Vec3d::Zero()) << "t = " << r.t;  // exactly: λ̇ = 0 at λ = 0 when Δu = 0
    ASSERT_EQ(r.lambda2, Vec3d::Zero()) << "t = " << r.t;
  }
}

TEST(Simulation, AuxiliarySystemLeavesZeroUnderSaturationAndReturns) {
  const ClosedLoopParams p = testing::scenario1(ControllerKind::kFacm);
  SimulationParams s;
  s.output_dt = 0.01;
  const auto res = simulate(p, s);
  ASSERT_TRUE(res.ok);
  double peak = 0;
  for (const auto& r : res.records) peak = std::max(peak, r.lambda2.cwiseAbs().maxCoeff());
  EXPECT_GT(peak, 0.1);  // it really moved (the actuator saturates at the start)
  // finite-time return (α < 1): at t = 10 s λ is at round-off level
  EXPECT_LT(res.records.back().lambda1.cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT(res.records.back().lambda2.cwiseAbs().maxCoeff(), 1e-8);
}

TEST(Simulation, SampledDataHoldsTheTorqueBetweenSamples) {
  ClosedLoopParams p = testing::scenario2(ControllerKind::kFdoacm, DisturbanceEstimate::kObserver);
  p.sampled.enabled = true;
  p.sampled.rate_hz = 250.0;
  SimulationParams s;
  s.horizon = 2.0;
  s.output_dt = 1e-3;  // four outputs per sample period
  const auto res = simulate(p, s);
  ASSERT_TRUE(res.ok) << res.message;
  int changes = 0;
  for (std::size_t i = 1; i < res.records.size(); ++i) {
    const bool at_sample = std::abs(std::remainder(res.records[i].t, 1.0 / 250.0)) < 1e-9;
    if (res.records[i].u != res.records[i - 1].u) {
      ++changes;
      EXPECT_TRUE(at_sample) << "torque changed between samples at t = " << res.records[i].t;
    }
  }
  EXPECT_GT(changes, 400);  // ~500 samples in 2 s
}

TEST(Simulation, SampledDataConvergesToContinuousAsTheRateGrows) {
  ClosedLoopParams p = testing::scenario1(ControllerKind::kFacm);
  SimulationParams s;
  s.horizon = 3.0;
  s.output_dt = 1e-3;
  const auto cont = simulate(p, s);
  double prev = 1e9;
  for (double rate : {250.0, 1000.0, 4000.0}) {
    p.sampled.enabled = true;
    p.sampled.rate_hz = rate;
    const auto smp = simulate(p, s);
    ASSERT_TRUE(smp.ok) << smp.message;
    const double diff = max_x1_difference(cont, smp);
    EXPECT_LT(diff, prev) << rate;  // first-order hold error shrinks with the period
    prev = diff;
  }
  EXPECT_LT(prev, 5e-3);  // at 4 kHz within 5 mrad of the continuous loop
}

TEST(Simulation, EulerSingularityStopsWithTimeAndVariable) {
  ClosedLoopParams p = testing::scenario1(ControllerKind::kNdi);
  p.initial.x1 = Vec3d(0, 1.4, 0);
  p.initial.x2 = Vec3d(0, 30.0, 0);  // pitch rate far beyond 0.03 N·m of authority: θ runs at π/2
  // With the default threshold 1e-6 the integrator resolves this particular pass (θ peaks at
  // 1.5617, φ and ψ flip by π within a millisecond); a wider guard band must stop it.
  p.plant.cos_theta_min = 0.05;
  SimulationParams s;
  s.horizon = 1.0;
  const auto res = simulate(p, s);
  ASSERT_FALSE(res.ok);
  EXPECT_EQ(res.variable, "theta");
  EXPECT_NE(res.message.find("Euler singularity"), std::string::npos) << res.message;
  EXPECT_GT(res.t_end, 0.0);
  EXPECT_LT(res.t_end, 0.1);
}

TEST(Simulation, InvalidParamsThrowInputError) {
  ClosedLoopParams p;
  p.gains.m = 4;
  SimulationParams s;
  s.horizon = -1;
  try {
    simulate(p, s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_GE(e.problems().size(), 2u);
  }
}

TEST(Simulation, CommandFilterVariantTracks) {
  ClosedLoopParams p = testing::scenario2(ControllerKind::kFdoacm, DisturbanceEstimate::kObserver);
  p.command_filter.enabled = true;
  SimulationParams s;
  s.output_dt = 0.01;
  s.horizon = 2.0;
  const auto res = simulate(p, s);
  ASSERT_TRUE(res.ok) << res.message;
  const auto& r = res.records.back();
  EXPECT_LT((r.x1 - r.x1d).cwiseAbs().maxCoeff(), 0.01);
}

TEST(Simulation, CcfntsmBaselineConverges) {
  ClosedLoopParams p = testing::scenario2(ControllerKind::kCcfntsm, DisturbanceEstimate::kObserver);
  SimulationParams s;
  s.horizon = 2.0;
  s.output_dt = 0.01;
  s.integrator.kind = model::IntegratorKind::kRk4;  // sign() in the observer chatters
  s.integrator.dt = 2e-5;
  const auto res = simulate(p, s);
  ASSERT_TRUE(res.ok) << res.message;
  EXPECT_LT((res.records.back().x1 - res.records.back().x1d).cwiseAbs().maxCoeff(), 0.01);
}

// common/interruption.h: a scope that asks to stop after 0.2 s ends a run of 10⁵ s of simulated
// time (minutes of CPU) with Interrupted, thrown from an interruption point of the step loop; a
// scope that never asks leaves the run bit-identical to one without a scope.
TEST(Simulation, AnInterruptionScopeStopsALongRun) {
  const ClosedLoopParams p = testing::scenario2(ControllerKind::kFdoacm, DisturbanceEstimate::kObserver);
  SimulationParams s;
  s.output_dt = 1.0;
  {
    const auto t0 = std::chrono::steady_clock::now();
    InterruptionScope scope([&] { return std::chrono::steady_clock::now() - t0 > std::chrono::milliseconds(200); });
    s.horizon = 1e5;
    EXPECT_THROW(simulate(p, s), Interrupted);
  }
  s.horizon = 2.0;
  const auto plain = simulate(p, s);
  InterruptionScope never([] { return false; });
  const auto scoped = simulate(p, s);
  ASSERT_TRUE(plain.ok && scoped.ok);
  EXPECT_EQ(max_x1_difference(plain, scoped), 0.0);
  EXPECT_EQ(plain.stats.rhs_evals, scoped.stats.rhs_evals);
}

}  // namespace
}  // namespace quadcert::controllers
