#include "model/sampled_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "model/reference.h"

namespace quadcert::model {
namespace {

SampledReferenceParams points_of(double h, int n, auto f) {
  SampledReferenceParams p;
  p.h = h;
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    p.points.push_back(Vec3d(f(t, 0), f(t, 1), f(t, 2)));
  }
  return p;
}

// Known answer (de Boor, "A Practical Guide to Splines", the uniform cubic B-spline's
// reproduction of polynomials): Σ_k (a + b t_k) B3((t − t_k)/h) = a + b t exactly, and
// Σ_k t_k² B3((t − t_k)/h) = t² + h²/3 (the second moment of B3 is 1/3), away from the padded ends.
constexpr double kRoundoff = 1e-12;  // a few ulps of O(1) values through Eigen's de Boor recursion
// a few ulps of an O(1) value with no recursion in between (a held control point, an affine rescaling)
constexpr double kFewUlpsTol = 1e-14;

TEST(SampledReference, ReproducesLinesAndShiftsParabolasByHSquaredOverThree) {
  const double h = 0.05;
  // derivatives divide O(1) control-point differences by h (ẋ) and h² (ẍ): round-off ~1e-14 and
  // ~1e-13, bounded with margin
  constexpr double kRateRoundoffTol = 1e-10;
  constexpr double kAccelRoundoffTol = 1e-8;
  const SampledReference lin(points_of(h, 60, [](double t, int j) { return 0.1 + (j + 1) * 0.3 * t; }));
  const SampledReference par(points_of(h, 60, [](double t, int) { return t * t; }));
  for (double t : {0.2, 0.731, 1.5, 2.7}) {
    Vec3d x, xd, xdd;
    lin.evaluate(t, x, xd, xdd);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(x[j], 0.1 + (j + 1) * 0.3 * t, kRoundoff);
      EXPECT_NEAR(xd[j], (j + 1) * 0.3, kRateRoundoffTol);
      EXPECT_NEAR(xdd[j], 0.0, kAccelRoundoffTol);
    }
    par.evaluate(t, x, xd, xdd);
    EXPECT_NEAR(x[0], t * t + h * h / 3, kRoundoff);
    EXPECT_NEAR(xd[0], 2 * t, kRateRoundoffTol);
    EXPECT_NEAR(xdd[0], 2.0, kAccelRoundoffTol);
  }
}

// Derivatives against central differences with step e = 1e-6. ẋ: truncation e²|x'''| ≈ 1e-12·1e5,
// round-off 1e-16·|x|/e ≈ 1e-10, so 1e-4 is loose. ẍ is piecewise linear and x''' jumps by up to
// ~|Δ³c|/h³ ≈ 1e5 at a knot, so a difference straddling one is off by ≤ e·1e5/2 ≈ 0.05: a tolerance
// of 1 % of max(1, |ẍ|) (|ẍ| ≈ |Δ²c|/h² ≈ 1e3 here).
TEST(SampledReference, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  SampledReferenceParams p;
  p.h = 0.02;
  for (int k = 0; k < 200; ++k) p.points.push_back(Vec3d(u(rng), u(rng), u(rng)));
  const SampledReference s(p);
  const double e = 1e-6;
  constexpr double kRateFiniteDifferenceTol = 1e-4;        // ẋ: the loose bound above
  constexpr double kAccelFiniteDifferenceRelTol = 1e-2;  // ẍ: 1 % of max(1, |ẍ|), above
  for (double t : {-0.05, 0.0, 0.013, 0.5011, 1.777, 3.97, 3.99, 4.05}) {
    Vec3d a, ad, add, b, bd, bdd, x, xd, xdd;
    s.evaluate(t - e, a, ad, add);
    s.evaluate(t + e, b, bd, bdd);
    s.evaluate(t, x, xd, xdd);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(xd[j], (b[j] - a[j]) / (2 * e), kRateFiniteDifferenceTol) << "t " << t;
      EXPECT_NEAR(xdd[j], (bd[j] - ad[j]) / (2 * e), kAccelFiniteDifferenceRelTol * std::max(1.0, std::abs(xdd[j]))) << "t " << t;
    }
  }
}

TEST(SampledReference, EndsAreHeldWithZeroDerivativesAndTheSignalIsC2There) {
  const SampledReference s(points_of(0.1, 10, [](double t, int) { return std::sin(3 * t); }));
  Vec3d x, xd, xdd;
  s.evaluate(-5.0, x, xd, xdd);
  EXPECT_NEAR(x[0], 0.0, kFewUlpsTol);  // c_0 = sin 0
  EXPECT_EQ(xd[0], 0.0);
  EXPECT_EQ(xdd[0], 0.0);
  // just inside the held region's edge t0 − h the spline's own derivatives vanish as well
  // δ = 1e-9 inside, only c_1 − c_0 ≈ 0.3 enters, with weight (δ/h)³/6: ẋ ~ 1e-16, ẍ ~ 3e-7;
  // a kink at the edge would give ẋ ~ Δc/h ≈ 3 and ẍ ~ Δc/h² ≈ 30
  constexpr double kEdgeRateTol = 1e-6;
  constexpr double kEdgeAccelTol = 1e-3;
  s.evaluate(-0.1 + 1e-9, x, xd, xdd);
  EXPECT_NEAR(xd[0], 0.0, kEdgeRateTol);
  EXPECT_NEAR(xdd[0], 0.0, kEdgeAccelTol);
  s.evaluate(100.0, x, xd, xdd);
  EXPECT_NEAR(x[0], std::sin(3 * 0.9), kFewUlpsTol);
  EXPECT_EQ(xd[0], 0.0);
}

// The convex-hull property: the spline never leaves [min c, max c], so peak_abs is an upper bound;
// a setpoint step is smoothed without overshoot.
TEST(SampledReference, NoOvershootOnAStepAndPeakAbsBounds) {
  const SampledReference s(points_of(0.02, 100, [](double t, int j) { return t < 1.0 ? 0.0 : 0.3 * (j + 1); }));
  // the spline leaves the hull only by rounding: a few ulps of values <= 0.9
  constexpr double kHullRoundoffTol = 1e-15;
  // peak_abs widens the largest control point by 16 ulps (kHullRounding); 32 ulps bound that
  constexpr double kHullWideningTol = 0.9 * 32 * std::numeric_limits<double>::epsilon();
  double mx[3] = {0, 0, 0};
  for (double t = -0.1; t < 2.2; t += 1e-3) {
    Vec3d x, xd, xdd;
    s.evaluate(t, x, xd, xdd);
    for (int j = 0; j < 3; ++j) {
      EXPECT_GE(x[j], -kHullRoundoffTol);
      EXPECT_LE(x[j], 0.3 * (j + 1) + kHullRoundoffTol);
      mx[j] = std::max(mx[j], std::abs(x[j]));
    }
  }
  for (int j = 0; j < 3; ++j) EXPECT_LE(mx[j], s.peak_abs(j));
  EXPECT_GE(s.peak_abs(2), 0.9);               // the largest control point, widened outward
  EXPECT_NEAR(s.peak_abs(2), 0.9, kHullWideningTol);
}

TEST(SampledReference, ValidateReportsEveryProblem) {
  SampledReferenceParams p;
  p.h = -1;
  p.points = {Vec3d(0, std::nan(""), 0)};
  const Problems ps = p.validate("reference");
  ASSERT_EQ(ps.size(), 3u);
  EXPECT_EQ(ps[0].field, "reference.h");
  EXPECT_EQ(ps[1].field, "reference.points");
  EXPECT_EQ(ps[2].field, "reference.points[0]");
  EXPECT_THROW(SampledReference{p}, InputError);
}

// Through ReferenceParams: scale multiplies the deviation from the first sample, and peak_abs
// bounds the scaled signal.
TEST(SampledReference, ScaleOnReferenceParams) {
  ReferenceParams r;
  r.sampled = std::make_shared<const SampledReference>(points_of(0.05, 40, [](double t, int) { return 0.2 + 0.1 * std::sin(2 * t); }));
  r.scale = 2.0;
  const ReferenceSample a = evaluate(r, 0.8);
  r.scale = 1.0;
  const ReferenceSample b = evaluate(r, 0.8);
  EXPECT_NEAR(a.x1d[0] - 0.2, 2 * (b.x1d[0] - 0.2), kFewUlpsTol);
  EXPECT_NEAR(a.x1d_d[0], 2 * b.x1d_d[0], kFewUlpsTol);
  r.scale = 3.0;
  // the largest sample (at 0.80 s) and sin(2·0.75) differ by 0.3·(sin 1.6 − sin 1.5) ≈ 6e-4; a wrong
  // scale (1 instead of 3) would be off by 0.2
  constexpr double kControlPointTol = 0.03;
  EXPECT_NEAR(peak_abs(r, 0), 0.2 + 3 * 0.1 * std::sin(2 * 0.75), kControlPointTol);  // the largest control point, near π/4
  EXPECT_TRUE(r.validate().empty());
}

}  // namespace
}  // namespace quadcert::model
