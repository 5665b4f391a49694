// Lemmas 1–5 spot-checked on random inputs (each inequality must hold on every draw).
#include "proofs_numeric/lemmas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace quadcert::proofs {
namespace {

// Relative slack for round-off in sums of a few powers: 1e-12 (|terms| <= 1e3 here, so the
// absolute round-off is < 1e-12·|rhs|).
constexpr double kRel = 1e-12;
// hand values of size ~1–2 from one sqrt or a division: a few ulps (ulp(2) ≈ 4.4e-16)
constexpr double kRoundoffTol = 1e-15;
// closed forms of size <= 10 through pow/log, or sides summed in a different order: a few ulps
constexpr double kClosedFormTol = 1e-12;

TEST(Lemmas, Lemma1OnRandomVectors) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-10, 10), pv(0.01, 1.0), qv(1.0001, 4.0);
  std::uniform_int_distribution<int> nn(1, 6);
  for (int it = 0; it < 5000; ++it) {
    std::vector<double> g(nn(rng));
    for (double& x : g) x = u(rng);
    const double v1 = pv(rng), v2 = qv(rng);
    for (Sides s : {lemma1_sub_lower(g, v1), lemma1_sub_upper(g, v1), lemma1_super_lower(g, v2),
                    lemma1_super_upper(g, v2)})
      ASSERT_LE(s.lhs, s.rhs * (1 + kRel) + 1e-300);
  }
}

TEST(Lemmas, Lemma1HandValues) {
  // g = (1, 1), v1 = 1/2: (1+1)^{1/2} = 1.41421 <= 1 + 1 = 2 <= 2^{1/2}·2^{1/2} = 2.
  const std::vector<double> g{1.0, 1.0};
  EXPECT_NEAR(lemma1_sub_lower(g, 0.5).lhs, std::sqrt(2.0), kRoundoffTol);
  EXPECT_NEAR(lemma1_sub_lower(g, 0.5).rhs, 2.0, kRoundoffTol);
  EXPECT_NEAR(lemma1_sub_upper(g, 0.5).rhs, 2.0, kRoundoffTol);
}

TEST(Lemmas, Lemma2YoungOnRandomInputs) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-5, 5), xi(0.05, 5), pp(1.05, 5);
  for (int it = 0; it < 5000; ++it) {
    const Sides s = lemma2_young(u(rng), u(rng), xi(rng), pp(rng));
    ASSERT_LE(s.lhs, s.rhs * (1 + kRel) + 1e-300);
  }
  // Equality case p = q = 2, ξ = 1, a = b = 3: |ab| = 9 = 9/2 + 9/2.
  const Sides e = lemma2_young(3, 3, 1, 2);
  EXPECT_NEAR(e.lhs, e.rhs, kClosedFormTol);
}

TEST(Lemmas, Lemma3OnRandomInputs) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-5, 5), z(0.05, 3);
  for (int it = 0; it < 5000; ++it) {
    const Sides s = lemma3(u(rng), u(rng), z(rng), z(rng), z(rng));
    ASSERT_LE(s.lhs, s.rhs * (1 + kRel) + 1e-300);
  }
  // Equality when |φ| = |γ| and ζ3 = 1: |φ|^{ζ1+ζ2} on both sides.
  const Sides e = lemma3(2, 2, 0.7, 1.0, 1.0);
  EXPECT_NEAR(e.lhs, e.rhs, kClosedFormTol);
}

/// Integrates V̇ = −h1 V − h2 V^v + Δ (the worst case Lemma 4 allows) and returns the time V
/// first reaches `level`.
double time_to_reach(double h1, double h2, double v, double delta, double V0, double level) {
  double V = V0, t = 0;
  const double dt = 1e-4;
  auto f = [&](double x) { return -h1 * x - h2 * std::pow(std::max(x, 0.0), v) + delta; };
  while (V > level && t < 1e3) {
    const double k1 = f(V), k2 = f(V + 0.5 * dt * k1), k3 = f(V + 0.5 * dt * k2), k4 = f(V + dt * k3);
    V += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += dt;
  }
  return t;
}

TEST(Lemmas, Lemma4BoundIsAnUpperBoundOfTheWorstCase) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> h(0.2, 5), vv(0.3, 0.95), d(0.01, 1), V0s(1, 20), th(0.2, 0.8);
  for (int it = 0; it < 30; ++it) {
    const double h1 = h(rng), h2 = h(rng), v = vv(rng), delta = d(rng), V0 = V0s(rng), theta = th(rng);
    const PracticalBound b = lemma4_bound(h1, h2, v, delta, theta, V0);
    ASSERT_TRUE(b.applicable);
    if (V0 <= b.residual) continue;
    const double t = time_to_reach(h1, h2, v, delta, V0, b.residual);
    EXPECT_LE(t, b.time + 1e-3) << "h1=" << h1 << " h2=" << h2 << " v=" << v;
  }
  // Not applicable without h1 > 0.
  EXPECT_FALSE(lemma4_bound(-1, 1, 0.5, 0.1, 0.5, 1).applicable);
}

TEST(Lemmas, Lemma4HandValueWithoutResidual) {
  // Δ = 0, h1 = h2 = 1, v = 1/2, V0 = 1: T = ln((1·1 + 1)/1)/(1·(1/2)) = 2 ln 2 = 1.386294.
  const PracticalBound b = lemma4_bound(1, 1, 0.5, 0, 0.5, 1);
  EXPECT_NEAR(b.time, 2 * std::log(2.0), kClosedFormTol);
  EXPECT_EQ(b.residual, 0.0);
  // and the exact solution of V̇ = −V − V^{1/2} from 1 reaches 0 at exactly 2 ln 2
  constexpr double kRk4ReachTimeTol = 2e-3;  // time_to_reach counts RK4 steps of 1e-4: 20 steps of slack
  EXPECT_NEAR(time_to_reach(1, 1, 0.5, 0, 1, 1e-12), 2 * std::log(2.0), kRk4ReachTimeTol);
}

TEST(Lemmas, Lemma5IsExactForTheComparisonEquation) {
  // V̇ = −γ V^p: V^{1−p}(t) = V0^{1−p} − γ(1−p)t, zero at V0^{1−p}/(γ(1−p)).
  // γ = 2, p = 1/2, V0 = 4: T = 2/(2·0.5) = 2.
  EXPECT_NEAR(lemma5_time(2, 0.5, 4), 2.0, kRoundoffTol);
  EXPECT_TRUE(std::isnan(lemma5_time(-1, 0.5, 4)));
}

TEST(Lemma4, VacuousBoundKeepsTheFormulaForTheOptimiser) {
  // h1 = 1, h2 = 1, v = 1/2, θ = 1/2, Δ = 1: V_res = min{1/0.5, (1/0.5)^2} = 2.
  // From V0 = 1 <= V_res the bound is T = 0 (vacuous) but time_formula is the max{…} at V0 = 1:
  //   t1 = ln((0.5·1 + 1)/1)/(0.5·0.5) = 4 ln 1.5 = 1.62186,  t2 = ln((1 + 0.5)/0.5)/0.5 = 2 ln 3 = 2.19722.
  const PracticalBound b = lemma4_bound(1, 1, 0.5, 1, 0.5, 1);
  ASSERT_TRUE(b.applicable);
  EXPECT_DOUBLE_EQ(b.residual, 2.0);
  EXPECT_EQ(b.time, 0.0);
  EXPECT_NEAR(b.time_formula, 2 * std::log(3.0), kClosedFormTol);
  const PracticalBound c = lemma4_bound(1, 1, 0.5, 1, 0.5, 9);  // V0 = 9 > V_res: time = formula
  EXPECT_EQ(c.time, c.time_formula);
  EXPECT_GT(c.time, 0.0);
}

}  // namespace
}  // namespace quadcert::proofs
