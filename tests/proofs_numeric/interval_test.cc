#include "proofs_numeric/interval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <tuple>

#include "common/errors.h"

namespace quadcert::proofs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A random interval with float endpoints (so sums and products of endpoints are exact in long
/// double and the long-double reference value is the true value, not another rounding).
Interval random_interval(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<float> u(static_cast<float>(-scale), static_cast<float>(scale));
  float a = u(rng), b = u(rng);
  if (a > b) std::swap(a, b);
  return {a, b};
}
/// A float point inside a.
long double point_in(std::mt19937_64& rng, const Interval& a) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const float x = static_cast<float>(a.lo + u(rng) * (a.hi - a.lo));
  return std::clamp<long double>(x, a.lo, a.hi);
}
bool inside(long double v, const Interval& a) { return a.lo <= v && v <= a.hi; }

/// The inclusion property on 20000 random (box, point) pairs: f_ld(x) ∈ F(X) for x ∈ X.
void check_unary(const char* name, const std::function<Interval(const Interval&)>& F,
                 const std::function<long double(long double)>& f, double scale, double shift = 0.0) {
  std::mt19937_64 rng(std::hash<std::string>{}(name));
  for (int i = 0; i < 20000; ++i) {
    Interval X = random_interval(rng, scale);
    X = {X.lo + shift, X.hi + shift};
    const Interval Y = F(X);
    for (int k = 0; k < 3; ++k) {
      const long double x = point_in(rng, X);
      ASSERT_TRUE(inside(f(x), Y)) << name << " at x = " << static_cast<double>(x) << " in " << X.str() << " gives "
                                   << Y.str() << " but f(x) = " << static_cast<double>(f(x));
    }
    // the endpoints themselves (where monotone pieces take their extremes)
    ASSERT_TRUE(inside(f(X.lo), Y)) << name << " at lo of " << X.str();
    ASSERT_TRUE(inside(f(X.hi), Y)) << name << " at hi of " << X.str();
  }
}

// The prover's invariants are checked in Release too (common/check.h): a NaN or reversed bound, or
// an argument outside a function's domain, is a bug that must stop the proof, not pass through it.
TEST(Interval, BrokenInvariantsThrowInEveryBuildType) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Interval(nan, 1.0), InternalError);
  EXPECT_THROW(Interval(2.0, 1.0), InternalError);
  EXPECT_THROW(sqrt(Interval(-2.0, -1.0)), InternalError);
  EXPECT_THROW(log(Interval(-2.0, 0.0)), InternalError);
  EXPECT_THROW(atanh(Interval(1.0, 2.0)), InternalError);
  EXPECT_NO_THROW(Interval(1.0, 1.0));
}

TEST(Interval, ArithmeticContainsTheLongDoubleValue) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 20000; ++i) {
    const Interval A = random_interval(rng, 100), B = random_interval(rng, 100);
    const long double a = point_in(rng, A), b = point_in(rng, B);
    ASSERT_TRUE(inside(a + b, A + B));
    ASSERT_TRUE(inside(a - b, A - B));
    ASSERT_TRUE(inside(a * b, A * B));
    ASSERT_TRUE(inside(a * a, sqr(A)));
    ASSERT_TRUE(inside(std::abs(a), abs(A)));
    if (b != 0) {
      const Interval Q = A / B;
      ASSERT_TRUE(inside(a / b, Q)) << A.str() << "/" << B.str() << " = " << Q.str();
    }
  }
}

TEST(Interval, ExactCasesAndDirectedRounding) {
  // 1/3 is not a double: the enclosure is the two neighbouring doubles, strictly.
  const Interval third = Interval(1.0) / Interval(3.0);
  EXPECT_LT(third.lo, third.hi);
  EXPECT_EQ(std::nextafter(third.lo, 1.0), third.hi);
  EXPECT_TRUE(inside(1.0L / 3.0L, third));
  // exact operations stay degenerate
  const Interval s = Interval(1.5) + Interval(2.25);
  EXPECT_EQ(s.lo, 3.75);
  EXPECT_EQ(s.hi, 3.75);
  const Interval r2 = sqrt(Interval(2.0));
  EXPECT_TRUE(inside(std::sqrt(2.0L), r2));
  EXPECT_EQ(sqrt(Interval(4.0)).lo, 2.0);
  EXPECT_EQ(sqrt(Interval(4.0)).hi, 2.0);
  // sqr of a straddling interval starts at 0 (a·a would give −4)
  EXPECT_EQ(sqr(Interval(-2, 1)).lo, 0.0);
  EXPECT_EQ((Interval(-2, 1) * Interval(-2, 1)).lo, -2.0);
  // set-valued sign
  EXPECT_EQ(sign(Interval(0, 2)).lo, 0.0);
  EXPECT_EQ(sign(Interval(0, 2)).hi, 1.0);
  EXPECT_EQ(sign(Interval(-1, 2)).lo, -1.0);
  EXPECT_EQ(sign(Interval(0.5, 2)).lo, 1.0);
  EXPECT_EQ(sign(Interval(0, 0)).hi, 0.0);
  // sat is exact
  EXPECT_EQ(sat(Interval(-3, 0.5), 1.0).lo, -1.0);
  EXPECT_EQ(sat(Interval(-3, 0.5), 1.0).hi, 0.5);
  EXPECT_EQ(pow_abs(Interval(-1, 0), 0.5).lo, 0.0);
  EXPECT_EQ(exp(Interval(0.0)).lo <= 1.0 && exp(Interval(0.0)).hi >= 1.0, true);
}

TEST(Interval, ExtendedDivisionAndInfiniteProducts) {
  // [−4, −1]/[0, 2] = [−∞, −1/2]: the quotient over b ∈ (0, 2]
  const Interval q = Interval(-4, -1) / Interval(0, 2);
  EXPECT_EQ(q.lo, -kInf);
  EXPECT_EQ(q.hi, -0.5);
  const Interval q2 = Interval(1, 4) / Interval(-2, 0);
  EXPECT_EQ(q2.hi, -0.5);
  EXPECT_EQ(q2.lo, -kInf);
  const Interval e = Interval(-1, 1) / Interval(-1, 1);
  EXPECT_EQ(e.lo, -kInf);
  EXPECT_EQ(e.hi, kInf);
  // [0, 3]·[1, ∞] = [0, ∞] (0·∞ := 0, no NaN)
  const Interval p = Interval(0, 3) * Interval(1, kInf);
  EXPECT_EQ(p.lo, 0.0);
  EXPECT_EQ(p.hi, kInf);
  // −a z²/w with w ∋ 0: bounded above by 0, the form the T2 proof uses
  const Interval t = (Interval(-2) * sqr(Interval(0, 1))) / Interval(0, 1);
  EXPECT_EQ(t.hi, 0.0);
}

TEST(Interval, TranscendentalsContainTheLongDoubleValue) {
  check_unary("exp", [](const Interval& x) { return exp(x); }, [](long double x) { return std::exp(x); }, 30);
  check_unary("tanh", [](const Interval& x) { return tanh(x); }, [](long double x) { return std::tanh(x); }, 5);
  check_unary("tanh_wide", [](const Interval& x) { return tanh(x); }, [](long double x) { return std::tanh(x); }, 40);
  check_unary("sin", [](const Interval& x) { return sin(x); }, [](long double x) { return std::sin(x); }, 10);
  check_unary("cos", [](const Interval& x) { return cos(x); }, [](long double x) { return std::cos(x); }, 10);
  for (double shift : {1.5707963, 3.14159265, 0.3})  // narrow intervals near the extremes and a monotone piece
    for (const auto& [n, F, f] :
         {std::tuple{"sin_narrow", +[](const Interval& x) { return sin(x); }, +[](long double x) { return std::sin(x); }},
          std::tuple{"cos_narrow", +[](const Interval& x) { return cos(x); }, +[](long double x) { return std::cos(x); }}})
      check_unary(n, F, f, 1e-3, shift);
  check_unary("log", [](const Interval& x) { return log(x); }, [](long double x) { return std::log(x); }, 50, 50.01);
  check_unary("tan", [](const Interval& x) { return tan(x); }, [](long double x) { return std::tan(x); }, 1.5);
  check_unary("atanh", [](const Interval& x) { return atanh(x); }, [](long double x) { return std::atanh(x); },
              0.999);
  check_unary("sqrt", [](const Interval& x) { return sqrt(x); }, [](long double x) { return std::sqrt(x); }, 50, 50);
  for (double p : {0.05, 0.5, 0.9612, 1.0, 1.5, 2.0}) {
    check_unary("pow_abs", [p](const Interval& x) { return pow_abs(x, p); },
                [p](long double x) { return std::pow(std::abs(x), static_cast<long double>(p)); }, 3);
    check_unary("sig_pow", [p](const Interval& x) { return sig_pow(x, p); },
                [p](long double x) {
                  return (x < 0 ? -1 : 1) * std::pow(std::abs(x), static_cast<long double>(p));
                },
                3);
  }
}

TEST(Interval, MonotonePiecesAndExtremes) {
  // sin over [0, π] reaches 1 inside; over [0, 1] it is increasing: [0, sin 1] (widened).
  EXPECT_EQ(sin(Interval(0, 3.2)).hi, 1.0);
  const Interval s = sin(Interval(0.0, 1.0));
  EXPECT_LT(s.hi, 0.8415);
  EXPECT_GT(s.hi, 0.84147);
  EXPECT_LE(s.lo, 0.0);
  EXPECT_GT(s.lo, -1e-300);
  EXPECT_EQ(cos(Interval(-0.1, 0.1)).hi, 1.0);
  EXPECT_EQ(cos(Interval(3.0, 3.3)).lo, -1.0);
  EXPECT_LT(cos(Interval(0.5, 1.0)).hi, 0.8776);
  // tan across the pole π/2 is entire; away from it finite
  EXPECT_EQ(tan(Interval(1.5, 1.6)).hi, kInf);
  EXPECT_TRUE(std::isfinite(tan(Interval(-1.0, 1.0)).hi));
  // |x|^p on a straddling interval: [0, max]
  const Interval pa = pow_abs(Interval(-4, 1), 0.5);
  EXPECT_EQ(pa.lo, 0.0);
  EXPECT_GE(pa.hi, 2.0);
  EXPECT_LT(pa.hi, 2.0 + 1e-14);
  // widening is a few ulps, not more: tanh(1) enclosure width ~ 8 ulps
  const Interval t = tanh(Interval(1.0));
  EXPECT_LT(t.width(), 1e-14);
  EXPECT_TRUE(inside(std::tanh(1.0L), t));
  EXPECT_EQ(min(Interval(1, 3), Interval(2, 2.5)).hi, 2.5);
  EXPECT_EQ(max(Interval(1, 3), Interval(2, 2.5)).lo, 2.0);
  EXPECT_DOUBLE_EQ(volume(IBox{Interval(0, 2), Interval(1), Interval(-1, 2)}), 6.0);
}

}  // namespace
}  // namespace quadcert::proofs
