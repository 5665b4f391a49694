// Truncated Taylor arithmetic (analysis/taylor_series.h) on known series, and the solution
// coefficients of ODEs with closed-form solutions (analysis/reach_taylor.h).
#include "analysis/taylor_series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <span>

#include "analysis/reach_taylor.h"

namespace quadcert::analysis {
namespace {

double factorial(int k) { return k <= 1 ? 1.0 : k * factorial(k - 1); }

TEST(TaylorSeries, KnownSeriesOfProductsQuotientsAndTrigonometry) {
  // t ↦ 0.3 + t: sin and cos about 0.3 have coefficients sin^{(k)}(0.3)/k!.
  constexpr double kRecurrenceRoundoffTol = 1e-15;  // coefficients <= 1 from a few-term recurrence
  const Taylor<double> t(std::vector<double>{0.3, 1.0, 0.0, 0.0, 0.0, 0.0});
  const Taylor<double> s = sin(t), c = cos(t);
  const double d[4] = {std::sin(0.3), std::cos(0.3), -std::sin(0.3), -std::cos(0.3)};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(s.c[k], d[k % 4] / factorial(k), kRecurrenceRoundoffTol) << k;
    EXPECT_NEAR(c.c[k], d[(k + 1) % 4] / factorial(k), kRecurrenceRoundoffTol) << k;
  }
  // 1/(1 − t) = Σ t^k; (1 + t)² = 1 + 2t + t².
  const Taylor<double> u(std::vector<double>{0.0, 1.0, 0.0, 0.0, 0.0});
  const Taylor<double> g = Taylor<double>(1.0) / (Taylor<double>(1.0) - u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(g.c[k], 1.0, kRecurrenceRoundoffTol);
  const Taylor<double> sq = (Taylor<double>(1.0) + u) * (Taylor<double>(1.0) + u);
  EXPECT_DOUBLE_EQ(sq.c[0], 1.0);
  EXPECT_DOUBLE_EQ(sq.c[1], 2.0);
  EXPECT_DOUBLE_EQ(sq.c[2], 1.0);
  EXPECT_DOUBLE_EQ(sq.c[3], 0.0);
}

/// ẋ = x (e^t), and the harmonic oscillator ẋ1 = x2, ẋ2 = −x1.
struct Growth {
  template <class S>
  void rhs(const S&, std::span<const S> x, std::span<const S>, std::span<S> dx) const {
    dx[0] = x[0];
  }
};
struct Oscillator {
  template <class S>
  void rhs(const S&, std::span<const S> x, std::span<const S>, std::span<S> dx) const {
    dx[0] = x[1];
    dx[1] = -x[0];
  }
};

TEST(TaylorSeries, SolutionCoefficientsEncloseTheClosedForms) {
  const auto e = ode_taylor_coefficients<Interval>(Growth{}, {Interval(2.0)}, 8);
  for (int k = 0; k <= 8; ++k) EXPECT_TRUE(e[0][k].contains(2.0 / factorial(k))) << k << " " << e[0][k].str();
  // From (0, 1): x1 = sin t, x2 = cos t.
  const auto o = ode_taylor_coefficients<Interval>(Oscillator{}, {Interval(0.0), Interval(1.0)}, 7);
  const double sin0[4] = {0.0, 1.0, 0.0, -1.0};
  for (int k = 0; k <= 7; ++k) {
    EXPECT_TRUE(o[0][k].contains(sin0[k % 4] / factorial(k))) << k;
    EXPECT_TRUE(o[1][k].contains(sin0[(k + 1) % 4] / factorial(k))) << k;
  }
}

TEST(TaylorSeries, TaylorMethodFollowsTheOscillatorToRoundingOverThreeTurns) {
  // The first-order affine method keeps three turns within 1.17 of the hull (reach_engine_test);
  // order 4 keeps them within 1e-6 relative, and the tube still contains the corner images.
  ReachSystem s;
  Oscillator osc;
  s.dim = 2;
  s.f = interval_field(osc);
  const IBox X0{Interval(0.9, 1.1), Interval(-0.1, 0.1)};
  ReachParams p;
  p.T = 6 * std::numbers::pi;
  p.h = 0.01;
  p.record_every = 10;
  const ReachResult r = reach_taylor<2>(osc, s, X0, p, 4);
  ASSERT_EQ(r.status, ReachStatus::kComplete) << r.message;
  double worst = 0.0;
  for (const ReachStep& st : r.steps) {
    // ẋ1 = x2, ẋ2 = −x1 from (a, b): x1 = a cos t + b sin t, x2 = −a sin t + b cos t.
    double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
    for (double a : {X0[0].lo, X0[0].hi})
      for (double b : {X0[1].lo, X0[1].hi}) {
        const double c = std::cos(st.t_hi), sn = std::sin(st.t_hi);
        const double y[2] = {a * c + b * sn, -a * sn + b * c};
        for (int i = 0; i < 2; ++i) lo[i] = std::min(lo[i], y[i]), hi[i] = std::max(hi[i], y[i]);
      }
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(st.end[i].lo, lo[i]);
      EXPECT_GE(st.end[i].hi, hi[i]);
      worst = std::max(worst, st.end[i].width() / (hi[i] - lo[i]) - 1.0);
    }
  }
  EXPECT_LT(worst, 1e-6) << worst;
}

TEST(TaylorSeries, TaylorMethodRefusesInputsAndBadOrders) {
  ReachSystem s;
  Oscillator osc;
  s.dim = 2;
  s.f = interval_field(osc);
  const IBox X0{Interval(0.0), Interval(1.0)};
  EXPECT_THROW(reach_taylor<2>(osc, s, X0, ReachParams{}, 0), InputError);
  s.W = {Interval(-1.0, 1.0)};
  EXPECT_THROW(reach_taylor<2>(osc, s, X0, ReachParams{}, 4), InputError);
}

}  // namespace
}  // namespace quadcert::analysis
