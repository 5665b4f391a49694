// Run metrics at full rate (analysis/metrics.h, MetricsAccumulator): known solutions
// first, then independence of the output step.
#include "analysis/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace quadcert::analysis {
namespace {

using controllers::ClosedLoopParams;
using controllers::SimulationParams;

// A loop whose tracking error is known in closed form (as in saturation_profile_test.cc): the
// plant ignores the torque (effectiveness k = 0) and rests at x = 0, so on channel p
//   ε(t) = x1 − x1d = −a sin(ωt),  a = 0.1 rad, ω = 2 rad/s,
// and channels q, r track a zero reference exactly (ε ≡ 0).
ClosedLoopParams known_loop() {
  ClosedLoopParams p;
  p.controller = controllers::ControllerKind::kNdi;
  p.dhat = controllers::DisturbanceEstimate::kZero;
  p.perturbation.effectiveness = Vec3d::Zero();
  p.initial.x1 = Vec3d::Zero();
  p.reference.channel[0] = {model::ReferenceKind::kSinusoid, 0.1, 2.0, 0.0, 0.0, 0, 0, 0, 1};
  p.reference.channel[1] = {model::ReferenceKind::kConstant, 0, 0, 0, 0.0, 0, 0, 0, 1};
  p.reference.channel[2] = p.reference.channel[1];
  return p;
}

// The state is constant, so the integrator's error control alone would take arbitrarily long
// steps; the exogenous reference is resolved only when the steps are short. With h = 1e-2 the
// cubic Hermite error is h⁴/384 · max|ε''''| = 1e-8/384 · 1.6 ≈ 4e-11 rad, so integrals over
// 10 s are within ~1e-9 and crossings (error / |ε̇|, |ε̇| >= 0.17 rad/s there) within ~1e-9 s.
constexpr double kHermiteTol = 1e-9;

TEST(FullRateMetrics, IntegralsAndPeaksOfAKnownSinusoidalError) {
  const ClosedLoopParams p = known_loop();
  SimulationParams s;
  s.horizon = 10.0;
  s.output_dt = 0.5;  // a coarse grid: the metrics do not use it
  s.integrator.max_step = 1e-2;
  const MetricsRun r = simulate_with_metrics(p, s, MetricsParams{});
  ASSERT_TRUE(r.result.ok) << r.result.message;
  const double a = 0.1, T = s.horizon, pi = std::numbers::pi;
  // ∫_0^T |sin 2t| dt = n + (1 − cos(2T − nπ))/2, n = ⌊2T/π⌋;  ∫_0^T sin² 2t dt = T/2 − sin(4T)/8
  const double n = std::floor(2 * T / pi);
  const double iae = a * (n + (1 - std::cos(2 * T - n * pi)) / 2);
  const double ise = a * a * (T / 2 - std::sin(4 * T) / 8);
  const ChannelMetrics& c = r.metrics.channel[0];
  EXPECT_NEAR(c.iae, iae, kHermiteTol);
  EXPECT_NEAR(c.ise, ise, kHermiteTol);
  EXPECT_NEAR(c.overshoot, a, kHermiteTol);  // ε(0) = 0: the largest |ε|, between the steps
  EXPECT_EQ(c.first_entry_time, 0.0);
  EXPECT_TRUE(std::isnan(c.settling_time));  // the error never stays in the 0.01 rad band
  // the records' trapezoid at 0.5 s is far off (the reason for this accumulator)
  const RunMetrics grid = compute_metrics(r.result.records, p, MetricsParams{});
  EXPECT_GT(std::abs(grid.channel[0].iae - iae), 1e3 * kHermiteTol);
  for (int j = 1; j < 3; ++j) {
    EXPECT_EQ(r.metrics.channel[static_cast<std::size_t>(j)].iae, 0.0);
    EXPECT_EQ(r.metrics.channel[static_cast<std::size_t>(j)].settling_time, 0.0);
  }
}

TEST(FullRateMetrics, SettlingIsTheLastBandEntryLocatedInsideTheStep) {
  // |0.1 sin 2t| <= 0.05 ⇔ |sin 2t| <= 1/2: the band is entered at 2t = 5π/6 (t = 5π/12) and left
  // again at t = 7π/12; a horizon of 5π/12 + 0.1 ends inside the band.
  const ClosedLoopParams p = known_loop();
  const double pi = std::numbers::pi, t_in = 5 * pi / 12;
  SimulationParams s;
  s.horizon = t_in + 0.1;
  s.output_dt = 0.25;
  s.integrator.max_step = 1e-2;
  MetricsParams m;
  m.settle_band = 0.05;
  const MetricsRun r = simulate_with_metrics(p, s, m);
  ASSERT_TRUE(r.result.ok) << r.result.message;
  const ChannelMetrics& c = r.metrics.channel[0];
  EXPECT_NEAR(c.settling_time, t_in, kHermiteTol);
  EXPECT_EQ(c.first_entry_time, 0.0);  // ε(0) = 0 is inside the band
  // steady window from t = 1 s (the default): |0.1 sin 2t| falls on [1, 5π/12 + 0.1] (2t from 2
  // to 2.82 rad, past the crest at π/2), so its peak is at the window's start: 0.1 sin 2
  EXPECT_NEAR(c.steady_peak_error, 0.1 * std::sin(2.0), kHermiteTol);
  // the steady peak is not the band itself (0.05 here), the value at the band crossing
  EXPECT_GT(std::abs(c.steady_peak_error - m.settle_band), 0.01);
  // a later window: 0.1 sin 2.4 at its start
  m.steady_after = 1.2;
  EXPECT_NEAR(simulate_with_metrics(p, s, m).metrics.channel[0].steady_peak_error, 0.1 * std::sin(2.4), kHermiteTol);
  // a window past the horizon: NaN, not 0
  m.steady_after = 10.0;
  EXPECT_TRUE(std::isnan(simulate_with_metrics(p, s, m).metrics.channel[0].steady_peak_error));
  // the records' version takes its own samples in the window (output_dt = 0.25: t = 1 s is one)
  m.steady_after = 1.0;
  const RunMetrics grid = compute_metrics(r.result.records, p, m);
  constexpr double kRecordSampleTol = 1e-6;  // the record at t = 1 s: the solution up to ~4e-11 (above)
  EXPECT_NEAR(grid.channel[0].steady_peak_error, 0.1 * std::sin(2.0), kRecordSampleTol);
}

TEST(FullRateMetrics, UnchangedAcrossOutputSteps) {
  // the paper's FDOACM loop with a constant disturbance, integrated by DoPri5 at rtol 1e-8; the
  // accepted steps do not depend on output_dt, so the metrics agree far inside the tolerance
  ClosedLoopParams p;
  p.disturbance.kind = model::DisturbanceKind::kConstant;
  p.disturbance.constant = Vec3d(2.0, -1.0, 0.5);
  SimulationParams s;
  s.horizon = 5.0;
  constexpr double kTol = 1e-8;  // the integrator's rtol
  std::vector<RunMetrics> full, grid;
  const std::vector<double> dts{1e-4, 1e-3, 1e-2, 0.1, 0.5};
  for (double dt : dts) {
    s.output_dt = dt;
    const MetricsRun r = simulate_with_metrics(p, s, MetricsParams{});
    ASSERT_TRUE(r.result.ok) << r.result.message;
    full.push_back(r.metrics);
    grid.push_back(compute_metrics(r.result.records, p, MetricsParams{}));
  }
  auto near = [&](double a, double b) { return std::abs(a - b) <= kTol * std::max(1.0, std::abs(a)); };
  for (std::size_t i = 1; i < dts.size(); ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      const ChannelMetrics &a = full[0].channel[j], &b = full[i].channel[j];
      EXPECT_PRED2(near, a.iae, b.iae) << dts[i];
      EXPECT_PRED2(near, a.ise, b.ise) << dts[i];
      EXPECT_PRED2(near, a.overshoot, b.overshoot) << dts[i];
      EXPECT_PRED2(near, a.peak_u, b.peak_u) << dts[i];
      EXPECT_PRED2(near, a.settling_time, b.settling_time) << dts[i];
      EXPECT_PRED2(near, a.first_entry_time, b.first_entry_time) << dts[i];
      EXPECT_PRED2(near, a.time_saturated, b.time_saturated) << dts[i];
      EXPECT_PRED2(near, a.observer_peak_after, b.observer_peak_after) << dts[i];
      EXPECT_PRED2(near, a.observer_rms_after, b.observer_rms_after) << dts[i];
    }
  // the grid metrics (what summary.json held before) move with the output step
  EXPECT_FALSE(near(grid.front().channel[0].iae, grid.back().channel[0].iae));
  EXPECT_FALSE(near(grid.front().channel[0].ise, grid.back().channel[0].ise));
  EXPECT_FALSE(near(grid.front().channel[0].settling_time, grid.back().channel[0].settling_time));
  // and the fine grid converges to the full-rate value
  constexpr double kFineTrapezoidTol = 1e-6;  // trapezoid at 1e-4 s: error T h²/12 |ε''| ≈ 4e-9 |ε''|
  EXPECT_NEAR(grid.front().channel[0].iae, full[0].channel[0].iae, kFineTrapezoidTol);
}

}  // namespace
}  // namespace quadcert::analysis
