// Rigorous interval arithmetic for the interval-arithmetic prover (docs/proofs/prover.md).
//
// An Interval [lo, hi] ENCLOSES a set of reals: every function below returns an interval that
// contains f(x) for every x in the argument interval(s) (the inclusion property
//   x \in X \Rightarrow f(x) \in F(X)),
// in spite of floating-point rounding:
//   * + − × ÷ and sqrt use CGAL::Interval_nt<> (directed rounding: the FPU is switched to
//     round-upward inside each operation), in interval.cc only — the one translation unit that
//     includes CGAL and is compiled with -frounding-math;
//   * exp, log, tanh, pow, sin, cos, tan, atanh trust glibc's libm only up to kLibmUlps units in the
//     last place (glibc documents ≤ 2–4 ulp for these on x86-64, not correct rounding), so each
//     endpoint value is widened outward by kLibmUlps ulps and the function's monotone pieces are
//     used to pick the endpoints;
//   * sat, min, max, |x|, sign are exact (no rounding happens).
// Extended intervals: lo may be −∞ and hi +∞ (e.g. division by an interval with 0 at an end);
// 0·∞ is taken as 0 inside products (the limit of bounded factors), which keeps the inclusion
// property. An interval with lo > hi is never produced (NaN inputs are an internal error: assert).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "common/check.h"

namespace quadcert::proofs {

/// ulps of widening applied to every libm result (exp, log, tanh, pow, sin, cos, tan, atanh).
inline constexpr int kLibmUlps = 4;

struct Interval {
  double lo = 0.0, hi = 0.0;
  Interval() = default;
  /// The degenerate interval [x, x] (x is exact: it is the double itself).
  Interval(double x) : lo(x), hi(x) {}  // NOLINT: implicit, so constants mix with intervals
  /// [l, h]. Checked in every build type (common/check.h): l <= h and neither is NaN. Inline, so
  /// that the compiler drops the check where it can see the order (the check costs ~7 % of the
  /// prover's time out of line, docs/PERFORMANCE.md).
  Interval(double l, double h) : lo(l), hi(h) {
    QUADCERT_DEMAND(l <= h, "an interval's bounds are ordered and not NaN");
  }
  double width() const { return hi - lo; }
  /// A double inside the interval near its midpoint (finite if both ends are finite).
  double mid() const;
  bool contains(double x) const { return lo <= x && x <= hi; }
  bool contains_zero() const { return lo <= 0.0 && 0.0 <= hi; }
  static Interval entire();
  std::string str() const;
};

Interval operator+(const Interval& a, const Interval& b);
Interval operator-(const Interval& a, const Interval& b);
Interval operator-(const Interval& a);
Interval operator*(const Interval& a, const Interval& b);
/// Extended division: 0 in the interior of b gives entire(); 0 at an end of b gives a half-line.
Interval operator/(const Interval& a, const Interval& b);
inline Interval& operator+=(Interval& a, const Interval& b) { return a = a + b; }
inline Interval& operator-=(Interval& a, const Interval& b) { return a = a - b; }
inline Interval& operator*=(Interval& a, const Interval& b) { return a = a * b; }

/// The smallest interval containing both.
Interval hull(const Interval& a, const Interval& b);
/// {x²: x ∈ a} (tighter than a·a when 0 ∈ a).
Interval sqr(const Interval& a);
/// √x on a ∩ [0, ∞) (asserts a.hi >= 0).
Interval sqrt(const Interval& a);
/// |x|.
Interval abs(const Interval& a);
/// The set {sign x : x ∈ a} ⊂ {−1, 0, 1} as its hull (sign 0 = 0): e.g. [0, 1] for a = [0, 2].
Interval sign(const Interval& a);
/// sat(x) = max(−L, min(L, x)), L >= 0 (MODEL.md: the actuator saturation), exact.
Interval sat(const Interval& a, double L);
Interval min(const Interval& a, const Interval& b);
Interval max(const Interval& a, const Interval& b);
/// e^x (increasing).
Interval exp(const Interval& a);
/// ln x on a ∩ (0, ∞) (increasing; −∞ at 0; asserts a.hi > 0).
Interval log(const Interval& a);
/// tanh x (increasing, in [−1, 1]).
Interval tanh(const Interval& a);
/// |x|^p, 0 < p <= 2 (|x|^p is decreasing on x <= 0 and increasing on x >= 0; 0^p = 0).
Interval pow_abs(const Interval& a, double p);
/// sig^p(x) = |x|^p sign x, 0 < p (increasing).
Interval sig_pow(const Interval& a, double p);
/// sin, cos: the endpoint values widened, hulled with ±1 when a maximiser/minimiser
/// π/2 + 2nπ / −π/2 + 2nπ (cos: 2nπ / π + 2nπ) may lie in a (tested with an enclosure of π).
Interval sin(const Interval& a);
Interval cos(const Interval& a);
/// tan on a range that contains no pole π/2 + nπ (entire() if it may).
Interval tan(const Interval& a);
/// atanh on a ∩ (−1, 1) (−∞/+∞ at ends that reach ∓1/±1).
Interval atanh(const Interval& a);

/// A box: one interval per coordinate.
using IBox = std::vector<Interval>;
/// Product of the widths of the non-degenerate coordinates (1 if all are degenerate).
double volume(std::span<const Interval> box);

}  // namespace quadcert::proofs
