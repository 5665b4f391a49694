// analysis/binomial.h: the Clopper–Pearson interval against the values R's binom.test prints
// (R 4.x, stats::binom.test, which computes the same beta quantiles: "95 percent confidence
// interval" lines quoted below), against the closed forms at k = 0, 1 and n, and against its
// definition (the binomial tails at lo and hi equal α/2, summed here term by term, a code path
// independent of Boost's inverse incomplete beta).
#include "analysis/binomial.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::analysis {
namespace {

// R prints 7 significant digits: a printed value of order 0.1–1 is within 5e-8 of the exact one.
constexpr double kPrinted7 = 1e-7;
// The same 7 significant digits of a printed value of order 1e-3 are within 5e-10 of the exact one.
constexpr double kPrinted7Small = 1e-9;
// clopper_pearson uses this very pow() at k = 0 and k = n: the two differ by a few ulps at most.
constexpr double kSameFormulaTol = 1e-15;
// Two ibeta_inv solves (each ~1e-15 relative) of O(1) quantiles compared through 1 − x: round-off.
constexpr double kIbetaInvTol = 1e-13;
// Boost's ibeta_inv at k = 1 against the closed form 1 − (1 − α/2)^{1/n}: a few ulps of O(1) terms.
constexpr double kIbetaClosedFormTol = 1e-14;
// The tails at lo and hi are solved by Boost to ~1e-15 relative; the term-by-term sum of ≤ 101
// terms in double loses at most ~1e-13.
constexpr double kTail = 1e-11;

/// P(X >= k) and P(X <= k) for X ~ Binomial(n, p), summed term by term (log-space coefficients).
double tail_ge(long k, long n, double p) {
  double s = 0;
  for (long j = k; j <= n; ++j)
    s += std::exp(std::lgamma(n + 1.0) - std::lgamma(j + 1.0) - std::lgamma(n - j + 1.0) + j * std::log(p) + (n - j) * std::log1p(-p));
  return s;
}
double tail_le(long k, long n, double p) {
  double s = 0;
  for (long j = 0; j <= k; ++j)
    s += std::exp(std::lgamma(n + 1.0) - std::lgamma(j + 1.0) - std::lgamma(n - j + 1.0) + j * std::log(p) + (n - j) * std::log1p(-p));
  return s;
}

TEST(ClopperPearson, RBinomTestValues) {
  // binom.test(0, 10): 0.0000000 0.3084971
  auto r = clopper_pearson(0, 10);
  EXPECT_EQ(r.p, 0.0);
  EXPECT_EQ(r.lo, 0.0);
  EXPECT_NEAR(r.hi, 0.3084971, kPrinted7);
  // binom.test(5, 10): 0.187086 0.812914
  r = clopper_pearson(5, 10);
  EXPECT_EQ(r.p, 0.5);
  EXPECT_NEAR(r.lo, 0.1870860, kPrinted7);
  EXPECT_NEAR(r.hi, 0.8129140, kPrinted7);
  // binom.test(1, 20): 0.001265089 0.248732762
  r = clopper_pearson(1, 20);
  EXPECT_NEAR(r.lo, 0.001265089, kPrinted7Small);
  EXPECT_NEAR(r.hi, 0.2487328, kPrinted7);
  // binom.test(10, 10): 0.6915029 1.0000000
  r = clopper_pearson(10, 10);
  EXPECT_EQ(r.p, 1.0);
  EXPECT_NEAR(r.lo, 0.6915029, kPrinted7);
  EXPECT_EQ(r.hi, 1.0);
  // R's ?binom.test example (Mendel's peas): binom.test(682, 925, p = 3/4): 0.7076683 0.7654066
  r = clopper_pearson(682, 925);
  EXPECT_NEAR(r.lo, 0.7076683, kPrinted7);
  EXPECT_NEAR(r.hi, 0.7654066, kPrinted7);
}

TEST(ClopperPearson, ClosedFormsAtTheEdges) {
  for (long n : {1L, 2L, 7L, 50L, 1000L}) {
    for (double conf : {0.9, 0.95, 0.99}) {
      const double a2 = (1 - conf) / 2;
      const auto zero = clopper_pearson(0, n, conf);
      EXPECT_EQ(zero.lo, 0.0);
      EXPECT_NEAR(zero.hi, 1 - std::pow(a2, 1.0 / n), kSameFormulaTol);
      const auto all = clopper_pearson(n, n, conf);
      EXPECT_NEAR(all.lo, std::pow(a2, 1.0 / n), kSameFormulaTol);
      EXPECT_EQ(all.hi, 1.0);
      // symmetry: k successes ↔ n − k failures
      if (n >= 2) {
        const auto a = clopper_pearson(1, n, conf), b = clopper_pearson(n - 1, n, conf);
        EXPECT_NEAR(a.lo, 1 - b.hi, kIbetaInvTol);
        EXPECT_NEAR(a.hi, 1 - b.lo, kIbetaInvTol);
        // k = 1: P(X >= 1 | lo) = 1 − (1 − lo)^n = α/2 gives lo = 1 − (1 − α/2)^{1/n}
        EXPECT_NEAR(a.lo, 1 - std::pow(1 - a2, 1.0 / n), kIbetaClosedFormTol);
      }
    }
  }
}

TEST(ClopperPearson, TailsAtTheEndsAreHalfAlpha) {
  for (long n : {3L, 20L, 100L})
    for (long k = 1; k < n; k += (n > 20 ? 13 : 1)) {
      const auto r = clopper_pearson(k, n, 0.95);
      EXPECT_LT(r.lo, r.p);
      EXPECT_GT(r.hi, r.p);
      EXPECT_NEAR(tail_ge(k, n, r.lo), 0.025, kTail) << "k=" << k << " n=" << n;
      EXPECT_NEAR(tail_le(k, n, r.hi), 0.025, kTail) << "k=" << k << " n=" << n;
    }
}

TEST(ClopperPearson, HigherConfidenceGivesAWiderInterval) {
  const auto a = clopper_pearson(30, 118, 0.9), b = clopper_pearson(30, 118, 0.99);
  EXPECT_LT(b.lo, a.lo);
  EXPECT_GT(b.hi, a.hi);
}

TEST(ClopperPearson, BadArgumentsListEveryProblem) {
  EXPECT_EQ(validate_binomial(3, 10, 0.95).size(), 0u);
  const auto p = validate_binomial(-1, 0, 1.5);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].field, "trials");
  EXPECT_EQ(p[1].field, "successes");
  EXPECT_EQ(p[2].field, "confidence");
  const auto q = validate_binomial(11, 10, std::nan(""));
  ASSERT_EQ(q.size(), 2u);
  EXPECT_THAT(q[0].rule, ::testing::HasSubstr("<= trials"));
  EXPECT_EQ(q[1].field, "confidence");
  EXPECT_THROW(clopper_pearson(11, 10), InputError);
  EXPECT_THROW(clopper_pearson(0, 10, 0.0), InputError);
  EXPECT_THROW(clopper_pearson(0, 10, 1.0), InputError);
  try {
    clopper_pearson(-1, 0, 2);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 3u);
  }
}

}  // namespace
}  // namespace quadcert::analysis
