// The Assumption-1 class: members are feasible, the knot/step representation agrees with
// model::Disturbance, and the bounds are exactly the linear constraints on the knots.
#include "analysis/disturbance_class.h"

#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::analysis {
namespace {

// Values and bounds of magnitude <= 10 computed by two code paths (class vs model): round-off.
constexpr double kTwoPathsTol = 1e-12;

DisturbanceClassParams params(int knots, int steps = 0) {
  DisturbanceClassParams p;
  p.knots = knots;
  p.bound = Vec3d(10, 8, 6);
  p.rate = Vec3d(6.283185307179586, 3.0, 12.0);
  p.steps = steps;
  p.step_height = Vec3d(2, 2, 1);
  return p;
}

TEST(DisturbanceClass, SamplesAreFeasible) {
  const DisturbanceClass cls(params(50), 0.0, 10.0, 10.0 / 49 / 205);
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    EXPECT_LE(cls.max_violation(cls.random_walk(rng)), 1e-12);
    EXPECT_LE(cls.max_violation(cls.bang_bang(rng)), 1e-12);
  }
}

TEST(DisturbanceClass, BangBangMovesAtTheRateLimitOrSitsOnABound) {
  const DisturbanceClass cls(params(50), 0.0, 10.0, 10.0 / 49 / 205);
  std::mt19937_64 rng(3);
  long at_rate = 0, total = 0;
  for (int n = 0; n < 20; ++n) {
    const Eigen::VectorXd z = cls.bang_bang(rng);
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i + 1 < cls.knots(); ++i) {
        const double next = z[cls.knot_index(j, i + 1)];
        const double dc = std::abs(next - z[cls.knot_index(j, i)]);
        const double r = cls.params().rate[j] * cls.knot_spacing();
        const bool on_bound = std::abs(std::abs(next) - cls.params().bound[j]) < 1e-12;
        const bool full = std::abs(dc - r) < 1e-9 * r;
        ++total;
        at_rate += full;
        // every move is a full rate-limit step, or ends on a bound (a hold, or the last partial step)
        EXPECT_TRUE(full || on_bound) << "channel " << j << " interval " << i << ": moves " << dc << " of " << r;
      }
  }
  EXPECT_GT(static_cast<double>(at_rate) / static_cast<double>(total), 0.5);
}

TEST(DisturbanceClass, AgreesWithModelDisturbanceIncludingSteps) {
  const double T = 3.0;
  const DisturbanceClassParams p = params(7, 2);
  const long m = steps_per_interval(T, p.knots, 1e-2);
  const double h = T / (p.knots - 1) / static_cast<double>(m);
  const DisturbanceClass cls(p, 0.5, T, h);
  ASSERT_EQ(cls.step_times().size(), 2u);
  EXPECT_TRUE(cls.breaks_assumption1());
  std::mt19937_64 rng(11);
  const Eigen::VectorXd z = cls.random_walk(rng);
  const model::Disturbance d(cls.to_params(z));
  std::vector<std::pair<int, double>> basis;
  const long K = std::lround(T / h);
  for (long k = 0; k < K; ++k) {
    for (double frac : {0.0, 0.5, 1.0}) {
      const double t = 0.5 + (static_cast<double>(k) + frac) * h;
      const double hint = 0.5 + (static_cast<double>(k) + 0.5) * h;  // the step's own side
      const Vec3d a = cls.value(z, t, k), b = d.value(t, hint);
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(a[j], b[j], kTwoPathsTol) << "t = " << t << " channel " << j;
        cls.basis(t, k, j, basis);
        double s = 0;
        for (const auto& [idx, w] : basis) s += w * z[idx];
        EXPECT_NEAR(s, a[j], kTwoPathsTol);
      }
    }
  }
}

TEST(DisturbanceClass, BoundsAreTheKnotConstraints) {
  const DisturbanceClass cls(params(5), 0.0, 4.0, 0.01);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(cls.size());
  EXPECT_EQ(cls.max_violation(z), 0.0);
  z[cls.knot_index(1, 2)] = 8.5;  // |d_q| bound 8 broken by 0.5, and the rate bound 3·1 by 5.5
  EXPECT_NEAR(cls.max_violation(z), 8.5 - 3.0, kTwoPathsTol);
  const model::Disturbance d(cls.to_params(z));
  EXPECT_NEAR(d.magnitude_bound(0, 4)[1], 8.5, kTwoPathsTol);
  EXPECT_NEAR(d.rate_bound(0, 4)[1], 8.5, kTwoPathsTol);  // 8.5 over one 1-s interval
}

TEST(DisturbanceClass, RejectsBadParameters) {
  DisturbanceClassParams p = params(1);
  p.bound[0] = -1;
  p.steps = 2;
  p.step_times = {1.0};
  const Problems ps = p.validate();
  EXPECT_EQ(ps.size(), 3u);
  DisturbanceClassParams q = params(5, 1);
  q.step_times = {7.0};
  EXPECT_THROW(DisturbanceClass(q, 0.0, 4.0, 0.01), InputError);
  EXPECT_THROW(DisturbanceClass(params(5), 0.0, 4.0, 0.3), InputError);  // 1 s is no multiple of 0.3 s
}

}  // namespace
}  // namespace quadcert::analysis
