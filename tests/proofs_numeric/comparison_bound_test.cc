#include "proofs_numeric/comparison_bound.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <tuple>

#include "proofs_numeric/lemmas.h"

namespace quadcert::proofs {
namespace {

// ComparisonParams::rel_tol = 1e-4 bounds (upper − lower)/upper, and the exact value lies
// between, so upper/exact − 1 <= 1e-4/(1 − 1e-4); 2e-4 leaves room for the rounding of the test.
constexpr double kTight = 2e-4;

// Known answer: v̇ = −a v + b (h2 = 0) from v0 reaches v_t > b/a at T = ln((v0 − b/a)/(v_t − b/a))/a.
TEST(ComparisonBound, LinearOdeAgainstTheClosedForm) {
  // v_eq comes from a bisection stopped at 1e-15·hi on outward-rounded signs: a few ulps of b/a
  constexpr double kBisectionRelTol = 1e-12;
  for (const auto& [a, b, v0, vt] : {std::tuple{2.0, 1.0, 10.0, 0.6}, std::tuple{0.5, 0.0, 3.0, 1e-3},
                                    std::tuple{7.0, 3.0, 100.0, 3.0 / 7.0 + 1e-3}}) {
    const ComparisonOde ode{a, 0.0, 0.5, b};
    const ComparisonBound r = comparison_time(ode, v0, vt, {});
    ASSERT_EQ(r.evidence, Evidence::kProved) << r.message;
    const double exact = std::log((v0 - b / a) / (vt - b / a)) / a;
    EXPECT_LE(r.time_lower, exact);
    EXPECT_GE(r.time_upper, exact);
    EXPECT_LT(r.time_upper / exact - 1, kTight) << r.message;
    EXPECT_NEAR(r.v_eq, b / a, kBisectionRelTol * std::max(1.0, b / a));
  }
}

// Known answer: Δ = 0, v̇ = −h1 v − h2 v^ν reaches 0 at the Yu et al. 2005 time
// ln((h1 V0^{1−ν} + h2)/h2)/(h1(1−ν)) (= lemma4_bound's Δ = 0 form, lemmas.h).
TEST(ComparisonBound, FiniteTimeAgainstYu2005) {
  constexpr double kClosedFormRelTol = 1e-9;  // lemma4_bound evaluates the same closed form: round-off only
  for (const auto& [h1, h2, nu, V0] : {std::tuple{4.48, 1.86, 0.9806, 9.7}, std::tuple{1.0, 1.0, 0.5, 2.0},
                                      std::tuple{0.1, 5.0, 0.2, 100.0}}) {
    const ComparisonOde ode{h1, h2, nu, 0.0};
    const ComparisonBound r = comparison_time(ode, V0, 0.0, {});
    ASSERT_EQ(r.evidence, Evidence::kProved) << r.message;
    const double yu = std::log((h1 * std::pow(V0, 1 - nu) + h2) / h2) / (h1 * (1 - nu));
    EXPECT_LE(r.time_lower, yu);
    EXPECT_GE(r.time_upper, yu);
    EXPECT_LT(r.time_upper / yu - 1, kTight) << r.message;
    const PracticalBound l4 = lemma4_bound(h1, h2, nu, 0.0, 0.5, V0);
    EXPECT_NEAR(l4.time, yu, kClosedFormRelTol * yu);
  }
}

// The comparison solution bounds the Lemma-4 time from below (Lemma 4 bounds the same ODE by
// two cruder phases) and lies above an RK4 solution of the comparison ODE.
TEST(ComparisonBound, BelowLemma4AndAboveTheOdeSolution) {
  const ComparisonOde ode{4.48, 1.86, 0.9806, 2.0};
  const double V0 = 9.7, theta = 0.5;
  const PracticalBound l4 = lemma4_bound(ode.h1, ode.h2, ode.nu, ode.delta, theta, V0);
  ASSERT_TRUE(l4.applicable);
  const ComparisonBound r = comparison_time(ode, V0, l4.residual, {});
  ASSERT_EQ(r.evidence, Evidence::kProved) << r.message;
  EXPECT_LT(r.time_upper, l4.time);
  // RK4 on the comparison ODE, h = 1e-5 s: the time it first reaches the target
  double v = V0, t = 0;
  const double h = 1e-5;
  auto f = [&](double x) { return -ode.h1 * x - ode.h2 * std::pow(x, ode.nu) + ode.delta; };
  while (v > l4.residual) {
    const double k1 = f(v), k2 = f(v + 0.5 * h * k1), k3 = f(v + 0.5 * h * k2), k4 = f(v + h * k3);
    v += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += h;
  }
  EXPECT_GE(r.time_upper, t - h);
  EXPECT_LE(r.time_lower, t);
  EXPECT_LT(r.time_upper - (t - h), kTight * t + h);
}

TEST(ComparisonBound, NotApplicableBelowTheEquilibrium) {
  const ComparisonOde ode{1.0, 0.0, 0.5, 2.0};  // v_eq = 2
  EXPECT_EQ(comparison_time(ode, 10.0, 1.9, {}).evidence, Evidence::kUndecided);
  EXPECT_EQ(comparison_time(ode, 10.0, 2.0, {}).evidence, Evidence::kUndecided);
  EXPECT_EQ(comparison_time({1.0, 0.0, 0.5, 0.0}, 10.0, 0.0, {}).evidence, Evidence::kUndecided);  // e^{−t}: never 0
  const ComparisonBound z = comparison_time(ode, 1.0, 3.0, {});
  EXPECT_EQ(z.evidence, Evidence::kProved);
  EXPECT_EQ(z.time_upper, 0.0);
  EXPECT_THROW(comparison_time({-1.0, 0.0, 0.5, 0.0}, 1.0, 0.5, {}), InputError);
  EXPECT_THROW(comparison_time({1.0, 1.0, 1.5, 0.0}, 1.0, 0.5, {}), InputError);
}

TEST(ComparisonBound, ExponentialPhase) {
  const ComparisonOde ode{2.0, 1.0, 0.5, 1.0};
  const double theta = 0.5;  // V_θ = Δ/((1−θ)h1) = 1
  constexpr double kOutwardRoundingTol = 1e-12;  // upper end of an interval log(20)/(θh1) ≈ 3: a few ulps
  const ComparisonBound e = exponential_phase_time(ode, theta, 20.0, 1.0);
  ASSERT_EQ(e.evidence, Evidence::kProved);
  EXPECT_NEAR(e.time_upper, std::log(20.0) / (theta * 2.0), kOutwardRoundingTol);
  EXPECT_GE(e.time_upper, std::log(20.0) / (theta * 2.0));
  // it is a valid bound: at least the comparison time to the same level
  EXPECT_GE(e.time_upper, comparison_time(ode, 20.0, 1.0, {}).time_upper);
  EXPECT_EQ(exponential_phase_time(ode, theta, 20.0, 0.9).evidence, Evidence::kUndecided);
}

// The paper's scenarios: the sound Theorem-1 coefficients as certify computes them (rows T1s.h1,
// T1s.h2, T1s.residual of configs/paper_s1.yaml and paper_s2.yaml at commit b3e58e7, θ = 0.5,
// v = 202/206, V0 = V(0) = 9.702 in both; Δ = V_res(1−θ)h1 since V_res is Lemma 4's first
// branch). The simulated runs enter V <= V_res at 0.041 s (S1) and 0.031 s (S2). Lemma 4 gives
// 20.67 s and 16.80 s; the comparison solution must be far below it and still above the
// simulated time (it bounds every trajectory with V(0) <= V0, the simulated one included).
TEST(ComparisonBound, PaperScenariosSoundTheorem1Coefficients) {
  struct Case {
    const char* name;
    double h1, h2, V_res, lemma4, t_sim;
  };
  constexpr double kRecordedDigitsTol = 1e-9;  // V_res recorded to 16 digits from the same formula: round-off
  constexpr double kQuotedTimeTol = 1e-3;      // the Lemma-4 times are quoted to 3–4 decimals (20.669, 16.8015)
  for (const Case& k : {Case{"S1", 4.483147602507993, 1.8573022753006192, 3.045704474313529, 20.669, 0.041},
                        Case{"S2", 6.206537128948299, 1.9731181188223275, 3.8460153411245326, 16.8015, 0.031}}) {
    const double theta = 0.5, V0 = 9.702;
    const ComparisonOde ode{k.h1, k.h2, 202.0 / 206.0, k.V_res * (1 - theta) * k.h1};
    const PracticalBound l4 = lemma4_bound(k.h1, k.h2, ode.nu, ode.delta, theta, V0);
    ASSERT_TRUE(l4.applicable);
    EXPECT_NEAR(l4.residual, k.V_res, kRecordedDigitsTol);
    EXPECT_NEAR(l4.time, k.lemma4, kQuotedTimeTol);
    const ComparisonBound cmp = comparison_time(ode, V0, l4.residual, {});
    ASSERT_EQ(cmp.evidence, Evidence::kProved) << cmp.message;
    // V_res = V_θ here: the enclosure of V_θ is a few ulps above it, so the phase is asked for
    // V_res·(1 + 1e-9) (a target the rounding can confirm)
    const ComparisonBound ex = exponential_phase_time(ode, theta, V0, l4.residual * (1 + 1e-9));
    ASSERT_EQ(ex.evidence, Evidence::kProved) << ex.message;
    EXPECT_GT(cmp.time_upper, k.t_sim);
    EXPECT_LT(cmp.time_upper, ex.time_upper);  // the exponential phase drops h2 V^v and θ
    EXPECT_LT(cmp.time_upper, l4.time);
    const auto env = comparison_envelope(ode, V0, {9.0, 6.0, 4.0, l4.residual, 0.1 * l4.residual}, {});
    ASSERT_EQ(env.size(), 4u);  // 0.1·V_res is below the equilibrium (≈ 0.35·V_res): left out
    for (std::size_t i = 1; i < env.size(); ++i) EXPECT_GT(env[i].t, env[i - 1].t);
    EXPECT_EQ(env.back().t, cmp.time_upper);
    std::printf("[T1s %s] Lemma 4: %.4g s; exponential phase: %.4g s; comparison: [%.5g, %.5g] s (%d pieces); "
                "simulated %.3g s; ratio comparison/simulated %.3g (Lemma 4: %.3g)\n",
                k.name, l4.time, ex.time_upper, cmp.time_lower, cmp.time_upper, cmp.pieces, k.t_sim,
                cmp.time_upper / k.t_sim, l4.time / k.t_sim);
  }
}

}  // namespace
}  // namespace quadcert::proofs
