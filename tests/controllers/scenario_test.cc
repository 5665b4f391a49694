// controllers::Scenario: a run's loop and simulation settings, and the lookup of runs by name.
#include "controllers/scenario.h"

#include <gtest/gtest.h>

namespace quadcert::controllers {
namespace {

Scenario two_runs() {
  Scenario sc;
  sc.simulation.integrator.kind = model::IntegratorKind::kDopri5;
  RunSpec a{ControllerKind::kFdoacm, DisturbanceEstimate::kObserver, "FDOACM", std::nullopt};
  model::IntegratorParams rk4;
  rk4.kind = model::IntegratorKind::kRk4;
  rk4.dt = 1e-5;
  RunSpec b{ControllerKind::kCcfntsm, DisturbanceEstimate::kObserver, "CCFNTSM", rk4};
  sc.runs = {a, b};
  return sc;
}

TEST(Scenario, LoopForTakesTheRunsControllerAndEstimate) {
  Scenario sc = two_runs();
  sc.runs[0].dhat = DisturbanceEstimate::kZero;
  const ClosedLoopParams p = sc.loop_for(sc.runs[0]);
  EXPECT_EQ(p.controller, ControllerKind::kFdoacm);
  EXPECT_EQ(p.dhat, DisturbanceEstimate::kZero);
  EXPECT_EQ(p.plant.J, sc.loop.plant.J);  // everything else is the scenario's
}

TEST(Scenario, SimulationForAppliesOnlyTheRunsOwnIntegrator) {
  const Scenario sc = two_runs();
  EXPECT_EQ(sc.simulation_for(sc.runs[0]).integrator.kind, model::IntegratorKind::kDopri5);
  const SimulationParams s = sc.simulation_for(sc.runs[1]);
  EXPECT_EQ(s.integrator.kind, model::IntegratorKind::kRk4);
  EXPECT_EQ(s.integrator.dt, 1e-5);
  EXPECT_EQ(s.horizon, sc.simulation.horizon);
}

TEST(Scenario, RunLooksUpByControllerNameAndNamesTheChoicesWhenAbsent) {
  const Scenario sc = two_runs();
  EXPECT_EQ(&sc.run(""), &sc.runs[0]);
  EXPECT_EQ(&sc.run("ccfntsm"), &sc.runs[1]);
  try {
    sc.run("ndi");
    FAIL() << "ndi is not a run";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("runs: fdoacm, ccfntsm"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Scenario{}.run(""), InputError);  // no run at all
}

}  // namespace
}  // namespace quadcert::controllers
