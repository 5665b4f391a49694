// StepObserver: every integrator step is seen once, contiguously, with the dense output on it, and
// what it sees does not depend on the output grid (issue 9: metrics at full rate).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controllers/simulation.h"
#include "test_loops.h"

namespace quadcert::controllers {
namespace {

// Records the steps and the largest |u_p| at each step's end and midpoint.
class Recorder final : public StepObserver {
 public:
  void on_step(const StepView& v) override {
    steps.push_back({v.ta, v.tb});
    const Record end = v.record(v.tb), mid = v.record(0.5 * (v.ta + v.tb));
    peak_u = std::max({peak_u, std::abs(end.u[0]), std::abs(mid.u[0])});
    mid_x1.push_back(v.state(0.5 * (v.ta + v.tb))[0]);
  }
  std::vector<std::pair<double, double>> steps;
  std::vector<double> mid_x1;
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

TEST(StepObserver, StepsAreContiguousFromTheInitialPointToTheHorizon) {
  for (auto kind : {model::IntegratorKind::kDopri5, model::IntegratorKind::kRk4}) {
    const ClosedLoopParams p = testing::scenario2(ControllerKind::kFdoacm, DisturbanceEstimate::kObserver);
    Recorder rec;
    const auto res = simulate(p, short_run(1e-2, kind), &rec);
    ASSERT_TRUE(res.ok) << res.message;
    ASSERT_GE(rec.steps.size(), 10u);
    EXPECT_EQ(rec.steps.front().first, 0.0);
    EXPECT_EQ(rec.steps.front().second, 0.0);  // the initial point
    for (std::size_t i = 1; i < rec.steps.size(); ++i) {
      EXPECT_LT(rec.steps[i].first, rec.steps[i].second);
      EXPECT_NEAR(rec.steps[i].first, rec.steps[i - 1].second, 1e-12) << "gap before step " << i;
    }
    EXPECT_NEAR(rec.steps.back().second, 3.0, 1e-12);
    EXPECT_EQ(static_cast<long>(rec.steps.size()) - 1, res.stats.steps);
  }
}

// The steps (and so every full-rate quantity) are the same for output grids 1e-4 … 0.5 s: the
// output times are interpolated from the dense output, they never shorten a step.
TEST(StepObserver, WhatItSeesDoesNotDependOnTheOutputGrid) {
  const ClosedLoopParams p = testing::scenario1(ControllerKind::kFacm);
  Recorder fine, coarse;
  ASSERT_TRUE(simulate(p, short_run(1e-4, model::IntegratorKind::kDopri5), &fine).ok);
  ASSERT_TRUE(simulate(p, short_run(0.5, model::IntegratorKind::kDopri5), &coarse).ok);
  ASSERT_EQ(fine.steps.size(), coarse.steps.size());
  for (std::size_t i = 0; i < fine.steps.size(); ++i) {
    EXPECT_EQ(fine.steps[i], coarse.steps[i]);
    EXPECT_EQ(fine.mid_x1[i], coarse.mid_x1[i]);
  }
  EXPECT_EQ(fine.peak_u, coarse.peak_u);
}

// Consistency with the recorded run: the dense output at an output time equals the record there.
TEST(StepObserver, DenseOutputAgreesWithTheRecordsAtOutputTimes) {
  const ClosedLoopParams p = testing::scenario2(ControllerKind::kFdoacm, DisturbanceEstimate::kObserver);
  struct AtOne final : StepObserver {
    void on_step(const StepView& v) override {
      if (v.ta < 1.0 && 1.0 <= v.tb) phi = v.state(1.0)[0];
    }
    double phi = NAN;
  } at;
  const auto res = simulate(p, short_run(0.25, model::IntegratorKind::kDopri5), &at);
  ASSERT_TRUE(res.ok);
  ASSERT_EQ(res.records[4].t, 1.0);
  EXPECT_EQ(at.phi, res.records[4].x1[0]);  // the same interpolant, the same bits
}

}  // namespace
}  // namespace quadcert::controllers
