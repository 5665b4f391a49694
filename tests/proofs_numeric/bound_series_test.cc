#include "proofs_numeric/bound_series.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace quadcert::proofs {
namespace {

// The envelope's steps are strictly ordered: later times, lower levels.
void expect_monotone(const BoundSeries& s) {
  ASSERT_EQ(s.bound_t.size(), s.bound_v.size());
  for (std::size_t k = 1; k < s.bound_t.size(); ++k) {
    EXPECT_GE(s.bound_t[k], s.bound_t[k - 1]) << k;
    EXPECT_LT(s.bound_v[k], s.bound_v[k - 1]) << k;
  }
}

// Known answer: v̇ = −a v + b (h2 = 0) has V(t) = b/a + (V0 − b/a)e^{−at}; the comparison
// solution IS this V, so the envelope must lie above it at every time (a guaranteed bound) and
// touch it at each step (t_k is within rel_tol of the exact time of reaching c_k).
TEST(BoundSeries, ComparisonEnvelopeIsAboveTheClosedFormAndTouchesIt) {
  for (const auto& [a, b, V0, target] : {std::tuple{2.0, 1.0, 10.0, 0.6}, std::tuple{0.5, 0.0, 3.0, 1e-3}}) {
    const ComparisonOde ode{a, 0.0, 0.5, b};
    const auto V = [&](double t) { return b / a + (V0 - b / a) * std::exp(-a * t); };
    std::vector<double> t, v;
    const double t_end = 30.0;  // past the bound's last step in both cases
    for (int i = 0; i <= 30000; ++i) {
      t.push_back(t_end * i / 30000);
      v.push_back(V(t.back()));
    }
    const BoundSeries s = comparison_series(ode, V0, target, 0.0, t, v);
    ASSERT_EQ(s.bound_t.size(), static_cast<std::size_t>(kT1EnvelopeLevels));
    expect_monotone(s);
    EXPECT_EQ(s.bound_t.front(), 0.0);
    EXPECT_EQ(s.bound_v.front(), V0);
    EXPECT_DOUBLE_EQ(s.bound_v.back(), target);
    // guaranteed: above the true V at every one of the dense times (not only the kept samples)
    for (std::size_t i = 0; i < t.size(); ++i) EXPECT_LE(v[i], envelope_at(s, t[i])) << "t = " << t[i];
    ASSERT_FALSE(s.sim_t.empty());
    EXPECT_LE(s.sim_t.size(), kSeriesMaxPoints);
    for (std::size_t i = 0; i < s.sim_t.size(); ++i) EXPECT_LE(s.sim_v[i], envelope_at(s, s.sim_t[i]));
    // tight: t_k <= (1 + 2e-4)·T_k (ComparisonParams::rel_tol = 1e-4, comparison_bound_test's
    // kTight), so V(t_k) − b/a >= (c_k − b/a)·e^{−a·2e-4·t_k}
    for (std::size_t k = 1; k < s.bound_t.size(); ++k) {
      const double c = s.bound_v[k], tk = s.bound_t[k];
      EXPECT_GE(V(tk) - b / a, (c - b / a) * std::exp(-a * 2e-4 * tk)) << k;
    }
  }
}

// The check above can fail: a trajectory decaying at half the rate (not satisfying the premise
// v̇ <= −av + b) rises above the envelope.
TEST(BoundSeries, ATrajectoryOutsideThePremiseCrossesTheEnvelope) {
  const double a = 2.0, V0 = 10.0;
  const ComparisonOde ode{a, 0.0, 0.5, 0.0};
  std::vector<double> t, v;
  for (int i = 0; i <= 4000; ++i) {
    t.push_back(4.0 * i / 4000);
    v.push_back(V0 * std::exp(-0.5 * a * t.back()));
  }
  const BoundSeries s = comparison_series(ode, V0, 1e-2, 0.0, t, v);
  int above = 0;
  for (std::size_t i = 0; i < s.sim_t.size(); ++i) above += s.sim_v[i] > envelope_at(s, s.sim_t[i]);
  EXPECT_GT(above, 0);
}

TEST(BoundSeries, NoEnvelopeWhenTheStartIsInsideTheTarget) {
  const ComparisonOde ode{2.0, 0.0, 0.5, 0.0};
  const BoundSeries s = comparison_series(ode, 0.5, 1.0, 0.0, {0.0, 1.0}, {0.5, 0.1});
  EXPECT_TRUE(s.bound_t.empty());
  EXPECT_EQ(envelope_at(s, 1.0), INFINITY);
}

// decimate_max keeps the largest value of every bucket: a one-sample spike survives, and the
// maximum over each bucket of consecutive samples equals the kept sample.
TEST(BoundSeries, DecimationKeepsTheMaxOfEveryBucket) {
  std::vector<double> t, v;
  const std::size_t n = 10007;
  for (std::size_t i = 0; i < n; ++i) {
    t.push_back(1e-3 * static_cast<double>(i));
    v.push_back(std::exp(-t.back()) * (1 + 0.1 * std::sin(7.0 * static_cast<double>(i))));
  }
  v[5003] = 42.0;  // a spike one sample wide
  const std::size_t m = 50;
  const Samples d = decimate_max(t, v, m);
  ASSERT_EQ(d.t.size(), m);
  EXPECT_EQ(*std::max_element(d.v.begin(), d.v.end()), 42.0);
  for (std::size_t b = 0; b < m; ++b) {
    const std::size_t lo = b * n / m, hi = (b + 1) * n / m;
    EXPECT_EQ(d.v[b], *std::max_element(v.begin() + static_cast<long>(lo), v.begin() + static_cast<long>(hi))) << b;
    // a subsequence: the kept sample is the input's sample at its time
    const std::size_t i = static_cast<std::size_t>(std::llround(d.t[b] / 1e-3));
    EXPECT_EQ(v[i], d.v[b]);
    if (b > 0) {
      EXPECT_GT(d.t[b], d.t[b - 1]);
    }
  }
  // at most max_points: fewer samples pass unchanged
  const Samples same = decimate_max({0, 1, 2}, {3, 1, 2}, 5);
  EXPECT_EQ(same.v, (std::vector<double>{3, 1, 2}));
  EXPECT_TRUE(decimate_max(t, v, 0).t.empty());
}

// A contradicted bound stays in the window: the plot extends to 1.25× the last simulated time
// above the envelope's final level.
TEST(BoundSeries, WindowShowsALateEntry) {
  const std::vector<double> bt{0.0, 1.0}, bv{4.0, 1.0};
  const std::vector<double> st{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, sv{4, 3.5, 3, 2.5, 2, 1.5, 0.9, 0.5, 0.4, 0.3, 0.2};
  EXPECT_DOUBLE_EQ(series_window(bt, bv, st, sv, 0.0), 1.25 * 5);  // last above 1 at t = 5
  const std::vector<double> early{4, 0.5, 0.4, 0.3, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2};
  EXPECT_DOUBLE_EQ(series_window(bt, bv, st, early, 0.0), 2.0);  // 2× the bound's last step
}

// Theorem 2: the level-set envelope of a hand-made proof (slabs with V̇ <= −w_k) against the
// slowest trajectory the proof allows, V̇ = −w_k on each slab (then constant at c_res): the
// envelope is above it everywhere and meets it at the slab boundaries.
TEST(BoundSeries, LevelSetEnvelopeAgainstTheSlowestAllowedTrajectory) {
  T2LevelResult r;
  r.evidence = Evidence::kProved;
  r.c_max = 10.0;
  r.c_res = 1.0;
  r.slabs = {{5.0, 10.0, -2.0, -3.0, 1}, {2.0, 5.0, -1.0, -2.0, 1}, {1.0, 2.0, -0.5, -1.0, 1}};
  const double V0 = 8.0, t0 = 3.0;
  // V reaches 5 at 1.5 s, 2 at 4.5 s, 1 at 6.5 s (from t0)
  const auto V = [&](double s) {
    if (s < 1.5) return V0 - 2.0 * s;
    if (s < 4.5) return 5.0 - 1.0 * (s - 1.5);
    if (s < 6.5) return 2.0 - 0.5 * (s - 4.5);
    return 1.0;
  };
  std::vector<double> t, v;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(t0 + 10.0 * i / 1000);
    v.push_back(V(t.back() - t0));
  }
  const BoundSeries s = t2_level_series(r, V0, t0, t, v);
  ASSERT_EQ(s.bound_t.size(), 4u);
  expect_monotone(s);
  const std::vector<double> at{t0, t0 + 1.5, t0 + 4.5, t0 + 6.5}, lv{8.0, 5.0, 2.0, 1.0};
  constexpr double kUpwardRoundingTol = 1e-12;  // upward-rounded sums of exact binary fractions: a few ulps
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(s.bound_t[k], at[k], kUpwardRoundingTol) << k;
    EXPECT_GE(s.bound_t[k], at[k]) << k;
    EXPECT_EQ(s.bound_v[k], lv[k]) << k;
  }
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_LE(v[i], envelope_at(s, t[i])) << t[i];
  // the window: 2× the last step (13 s from t0) is past the data, so the samples reach its end
  EXPECT_GT(s.sim_t.back(), t0 + 9.9);
  EXPECT_EQ(s.sim_t.front(), t0);
  // a start above c_max has no proved envelope
  EXPECT_TRUE(t2_level_series(r, 11.0, 0.0, t, v).bound_t.empty());
}

}  // namespace
}  // namespace quadcert::proofs
