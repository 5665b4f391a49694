#include "studies/paper/signal_measures.h"

#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::studies {
namespace {

std::vector<double> grid(double t1, double dt) {
  std::vector<double> t;
  for (int i = 0; i * dt <= t1 + 1e-12; ++i) t.push_back(i * dt);  // i·dt: exact at 2.0 for dt = 0.001
  return t;
}

TEST(SettleTimeWithin, FirstTimeAfterWhichTheSignalStaysInTheBand) {
  // a settle time is a grid time i·dt: equal to the decimal up to the round-off of that product
  constexpr double kGridTimeTol = 1e-9;
  const auto t = grid(10, 0.01);
  std::vector<double> v;
  for (double x : t) v.push_back(std::exp(-x));  // |v| <= 0.01 from t = ln 100 = 4.605 on
  EXPECT_NEAR(settle_time_within(t, v, 0.01, 0, 10), 4.61, kGridTimeTol);
  // A late excursion resets it; a window ending before the excursion does not see it.
  v[800] = 0.5;
  EXPECT_NEAR(settle_time_within(t, v, 0.01, 0, 10), 8.01, kGridTimeTol);
  EXPECT_NEAR(settle_time_within(t, v, 0.01, 0, 7.0), 4.61, kGridTimeTol);
  // Outside the band at the window's end: never (+inf, so that "settles by X" fails).
  const double never = settle_time_within(t, v, 0.01, 0, 8.0);
  EXPECT_TRUE(std::isinf(never) && never > 0);
  // No sample in the window: undetermined (NaN).
  EXPECT_TRUE(std::isnan(settle_time_within(t, v, 0.01, 20.0, 30.0)));
}

TEST(LastTimeAbove, NaNWhenNeverAbove) {
  const std::vector<double> t{0, 1, 2, 3}, v{0.0, 2.0, -3.0, 0.1};
  EXPECT_DOUBLE_EQ(last_time_above(t, v, 1.0), 2.0);
  EXPECT_TRUE(std::isnan(last_time_above(t, v, 5.0)));
}

TEST(TotalVariation, CountsOnlySamplesInsideTheWindow) {
  const std::vector<double> t{0, 1, 2, 3, 4}, v{0, 1, -1, 2, 2};
  EXPECT_DOUBLE_EQ(total_variation(t, v, 0, 4), 1 + 2 + 3 + 0);
  EXPECT_DOUBLE_EQ(total_variation(t, v, 1, 3), 2 + 3);
}

TEST(ExcessVariation, ZeroForAFaithfulEstimateLargeForAChatteringOne) {
  const auto t = grid(10, 0.001);
  std::vector<double> d, smooth, chatter;
  for (std::size_t i = 0; i < t.size(); ++i) {
    d.push_back(std::sin(t[i]));
    smooth.push_back(std::sin(t[i] - 0.05));  // lagging, not chattering
    chatter.push_back(std::sin(t[i]) + ((i % 2) ? 0.01 : -0.01));
  }
  // a lag δ = 0.05 changes the variation inside [1, 10] only at the window's two ends, by at most
  // 2δ against the signal's own variation ≈ 5.8 there: |excess| <= 0.017 (it is −0.0026)
  constexpr double kLagEndsTol = 0.02;
  EXPECT_NEAR(excess_variation(t, smooth, d, 1, 10), 0.0, kLagEndsTol);
  EXPECT_GT(excess_variation(t, chatter, d, 1, 10), 1.0);
  const std::vector<double> flat(t.size(), 1.0);
  EXPECT_TRUE(std::isnan(excess_variation(t, d, flat, 1, 10)));
}

TEST(SlopeReversals, CountsOscillationsAboveTheDeadBand) {
  const auto t = grid(10, 0.001);
  std::vector<double> slow, fast;
  for (double x : t) {
    slow.push_back(std::sin(x));                            // extrema at π/2, 3π/2, 5π/2: 3 reversals
    fast.push_back(std::sin(x) + 0.01 * std::sin(200 * x)); // ~ 2·200·10/(2π) ≈ 636 extra reversals
  }
  EXPECT_EQ(slope_reversals(t, slow, 0, 10, 1e-6), 3);
  EXPECT_GT(slope_reversals(t, fast, 0, 10, 1e-6), 500);
  // A dead band above the largest slope (|cos x + 2 cos 200x| <= 3) skips every slope.
  EXPECT_EQ(slope_reversals(t, fast, 0, 10, 3.5), 0);
}

TEST(StepOvershoot, FractionOfTheStepPastTheNewValue) {
  // the Gaussian peak of the overshooting estimate lies on the 1-ms grid; were it 1 ms off, the
  // sampled peak would be exp(−(0.001/0.02)²) ≈ 1 − 2.5e-3 of it, an overshoot 0.2 − 5e-4
  constexpr double kSampledPeakTol = 1e-3;
  const auto t = grid(4, 0.001);
  std::vector<double> d, est, late;
  for (double x : t) {
    d.push_back(x <= 2 ? -3.0 : -8.0);  // a step of −5 at t = 2
    // an estimate that goes 1 past −8 (20 % of the step) at t = 2.1, then returns
    const double s = x <= 2 ? -3.0 : -8.0 - 1.0 * std::exp(-std::pow((x - 2.1) / 0.02, 2));
    est.push_back(s);
    late.push_back(x <= 2 ? -3.0 : -3.0 - 5.0 * (1 - std::exp(-(x - 2) / 0.1)));  // first order: none
  }
  // a first-order approach stays on its side of the new value: the overshoot is max(0, negatives),
  // exactly 0 but for round-off
  constexpr double kNoOvershootTol = 1e-12;
  EXPECT_NEAR(step_overshoot(t, est, d, 2.0, 0.5), 0.2, kSampledPeakTol);
  EXPECT_NEAR(step_overshoot(t, late, d, 2.0, 0.5), 0.0, kNoOvershootTol);
  EXPECT_TRUE(std::isnan(step_overshoot(t, est, d, 1.0, 0.5)));  // no step at t = 1
  // A sample exactly at the step time that already shows the new value changes nothing.
  std::vector<double> d2 = d;
  d2[2000] = -8.0;
  ASSERT_DOUBLE_EQ(t[2000], 2.0);
  EXPECT_NEAR(step_overshoot(t, est, d2, 2.0, 0.5), 0.2, kSampledPeakTol);
}

}  // namespace
}  // namespace quadcert::studies
