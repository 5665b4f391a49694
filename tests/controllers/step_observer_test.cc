// StepObserver: every accepted integrator step is seen once, in order, from t0 to the horizon,
// and what it sees does not depend on the output grid (the metrics are taken at full rate).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controllers/simulation.h"
#include "test_loops.h"

namespace quadcert::controllers {
namespace {

// Records the step times and the largest |u_p| seen.
class Recorder final : public StepObserver {
 public:
  bool on_step(const StepSample& s) override {
    times.push_back(s.t);
    phi.push_back((*s.x)[0]);
    peak_u = std::max(peak_u, std::abs(s.sig->u[0]));
    return true;
  }
  std::vector<double> times, phi;
  double peak_u = 0.0;
};

SimulationParams short_run(double output_dt, model::IntegratorKind kind) {
  SimulationParams s;
  s.horizon = 3.0;
  s.output_dt = output_dt;
  s.integrator.kind = kind;
  s.integrator.dt = kind == model::IntegratorKind::kRk4 ? 1e-3 : 1e-4;
  return s;
}

TEST(StepObserver, SeesEveryStepInOrderFromT0ToTheHorizon) {
  for (auto kind : {model::IntegratorKind::kDopri5, model::IntegratorKind::kRk4}) {
    const ClosedLoopParams p = testing::scenario2(ControllerKind::kFdoacm, DisturbanceEstimate::kObserver);
    Recorder rec;
    const auto res = simulate(p, short_run(1e-2, kind), &rec);
    ASSERT_TRUE(res.ok) << res.message;
    ASSERT_GE(rec.times.size(), 10u);
    EXPECT_EQ(rec.times.front(), 0.0);
    for (std::size_t i = 1; i < rec.times.size(); ++i) EXPECT_LE(rec.times[i - 1], rec.times[i]) << "step " << i;
    // the last step ends on the horizon; step times are sums of ~1e3..1e4 steps: round-off only
    constexpr double kHorizonEndTol = 1e-12;
    EXPECT_NEAR(rec.times.back(), 3.0, kHorizonEndTol);
    // every accepted step, plus t0 and the breakpoints (Table 1 switches at 2 s)
    EXPECT_GE(static_cast<long>(rec.times.size()), res.stats.steps);
  }
}

// The steps (and so every full-rate quantity) are the same for output grids 1e-4 ... 0.5 s: the
// output times are interpolated from the dense output, they never shorten a step.
TEST(StepObserver, WhatItSeesDoesNotDependOnTheOutputGrid) {
  const ClosedLoopParams p = testing::scenario1(ControllerKind::kFacm);
  Recorder fine, coarse;
  ASSERT_TRUE(simulate(p, short_run(1e-4, model::IntegratorKind::kDopri5), &fine).ok);
  ASSERT_TRUE(simulate(p, short_run(0.5, model::IntegratorKind::kDopri5), &coarse).ok);
  EXPECT_EQ(fine.times, coarse.times);
  EXPECT_EQ(fine.phi, coarse.phi);
  EXPECT_EQ(fine.peak_u, coarse.peak_u);
  EXPECT_GT(fine.peak_u, 0.0);
}

}  // namespace
}  // namespace quadcert::controllers
