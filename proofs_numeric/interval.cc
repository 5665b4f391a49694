// The only translation unit that includes CGAL (compiled with -frounding-math, see
// proofs_numeric/CMakeLists.txt). CGAL::Interval_nt<> (Protected = true) switches the FPU to
// round-upward inside each operation and back, so callers need no rounding-mode scope.
#include "proofs_numeric/interval.h"

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/check.h"

namespace quadcert::proofs {

namespace {
using CI = CGAL::Interval_nt<>;
constexpr double kInf = std::numeric_limits<double>::infinity();

Interval from(const CI& c) { return {c.inf(), c.sup()}; }
CI to(const Interval& a) { return CI(a.lo, a.hi); }

/// x moved n ulps towards −∞ / +∞ (infinities stay).
double dn(double x, int n = kLibmUlps) {
  for (int i = 0; i < n; ++i) x = std::nextafter(x, -kInf);
  return x;
}
double up(double x, int n = kLibmUlps) {
  for (int i = 0; i < n; ++i) x = std::nextafter(x, kInf);
  return x;
}

/// Enclosure of the exact product x·y of two doubles, with 0·(±∞) := 0.
Interval mul_point(double x, double y) {
  if (x == 0.0 || y == 0.0) return {0.0, 0.0};
  if (std::isinf(x) || std::isinf(y)) {
    const double s = ((x > 0) == (y > 0)) ? kInf : -kInf;
    return {s, s};
  }
  return from(CI(x) * CI(y));
}
/// Enclosure of the exact quotient x/y (y ≠ 0); ±∞/±∞ is reported as "unknown" (entire).
Interval div_point(double x, double y) {
  QUADCERT_DEMAND(y != 0.0, "a point quotient's divisor is not zero");
  if (std::isinf(x) && std::isinf(y)) return Interval::entire();
  if (std::isinf(y)) return {0.0, 0.0};
  if (std::isinf(x)) {
    const double s = ((x > 0) == (y > 0)) ? kInf : -kInf;
    return {s, s};
  }
  return from(CI(x) / CI(y));
}

/// An enclosure of π (M_PI is the double just below π).
const Interval kPi{3.141592653589793, std::nextafter(3.141592653589793, 4.0)};

/// True if the interval a may contain a point c + n·period for an integer n (a conservative
/// test: the enclosure of (a − c)/period is checked for an integer).
bool may_contain_lattice(const Interval& a, const Interval& c, const Interval& period) {
  if (!std::isfinite(a.lo) || !std::isfinite(a.hi)) return true;
  const Interval t = (a - c) / period;
  return std::floor(t.hi) >= std::ceil(t.lo);
}
}  // namespace

double Interval::mid() const {
  if (std::isfinite(lo) && std::isfinite(hi)) return std::clamp(0.5 * lo + 0.5 * hi, lo, hi);
  if (std::isfinite(lo)) return lo;
  if (std::isfinite(hi)) return hi;
  return 0.0;
}

Interval Interval::entire() { return {-kInf, kInf}; }

std::string Interval::str() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.17g, %.17g]", lo, hi);
  return buf;
}

Interval operator+(const Interval& a, const Interval& b) { return from(to(a) + to(b)); }
Interval operator-(const Interval& a, const Interval& b) { return from(to(a) - to(b)); }
Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }

Interval operator*(const Interval& a, const Interval& b) {
  if (std::isfinite(a.lo) && std::isfinite(a.hi) && std::isfinite(b.lo) && std::isfinite(b.hi))
    return from(to(a) * to(b));
  Interval r = mul_point(a.lo, b.lo);
  for (const Interval& p : {mul_point(a.lo, b.hi), mul_point(a.hi, b.lo), mul_point(a.hi, b.hi)}) r = hull(r, p);
  return r;
}

Interval operator/(const Interval& a, const Interval& b) {
  if (b.lo > 0.0 || b.hi < 0.0) {
    if (std::isfinite(a.lo) && std::isfinite(a.hi) && std::isfinite(b.lo) && std::isfinite(b.hi))
      return from(to(a) / to(b));
    Interval r = div_point(a.lo, b.lo);
    for (const Interval& p : {div_point(a.lo, b.hi), div_point(a.hi, b.lo), div_point(a.hi, b.hi)}) r = hull(r, p);
    return r;
  }
  // 0 ∈ b: the quotient over b \ {0}.
  if (b.lo == 0.0 && b.hi > 0.0) {  // b ⊂ (0, b.hi]
    if (a.hi <= 0.0) return {-kInf, a.hi < 0.0 ? div_point(a.hi, b.hi).hi : 0.0};
    if (a.lo >= 0.0) return {a.lo > 0.0 ? div_point(a.lo, b.hi).lo : 0.0, kInf};
  } else if (b.hi == 0.0 && b.lo < 0.0) {  // b ⊂ [b.lo, 0)
    if (a.hi <= 0.0) return {a.hi < 0.0 ? div_point(a.hi, b.lo).lo : 0.0, kInf};
    if (a.lo >= 0.0) return {-kInf, a.lo > 0.0 ? div_point(a.lo, b.lo).hi : 0.0};
  }
  return Interval::entire();
}

Interval hull(const Interval& a, const Interval& b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }

Interval sqr(const Interval& a) {
  const Interval m = abs(a);
  return {m.lo == 0.0 ? 0.0 : std::max(0.0, mul_point(m.lo, m.lo).lo), mul_point(m.hi, m.hi).hi};
}

Interval sqrt(const Interval& a) {
  QUADCERT_DEMAND(a.hi >= 0.0, "sqrt's argument meets its domain [0, inf)");
  const double lo = std::max(0.0, a.lo);
  if (std::isinf(a.hi)) return {from(CGAL::sqrt(CI(lo))).lo, kInf};
  return from(CGAL::sqrt(CI(lo, a.hi)));
}

Interval abs(const Interval& a) {
  if (a.lo >= 0.0) return a;
  if (a.hi <= 0.0) return -a;
  return {0.0, std::max(-a.lo, a.hi)};
}

Interval sign(const Interval& a) {
  const double lo = a.lo > 0.0 ? 1.0 : (a.lo == 0.0 ? 0.0 : -1.0);
  const double hi = a.hi < 0.0 ? -1.0 : (a.hi == 0.0 ? 0.0 : 1.0);
  return {lo, hi};
}

Interval sat(const Interval& a, double L) {
  QUADCERT_DEMAND(L >= 0.0, "a saturation limit is not negative");
  return {std::clamp(a.lo, -L, L), std::clamp(a.hi, -L, L)};
}

Interval min(const Interval& a, const Interval& b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }
Interval max(const Interval& a, const Interval& b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }

Interval exp(const Interval& a) { return {std::max(0.0, dn(std::exp(a.lo))), up(std::exp(a.hi))}; }

Interval log(const Interval& a) {
  QUADCERT_DEMAND(a.hi > 0.0, "log's argument meets its domain (0, inf)");
  return {a.lo <= 0.0 ? -kInf : dn(std::log(a.lo)), up(std::log(a.hi))};
}

Interval tanh(const Interval& a) {
  return {std::max(-1.0, dn(std::tanh(a.lo))), std::min(1.0, up(std::tanh(a.hi)))};
}

Interval pow_abs(const Interval& a, double p) {
  QUADCERT_DEMAND(p > 0.0, "the exponent is positive");
  const Interval m = abs(a);
  const double lo = m.lo == 0.0 ? 0.0 : std::max(0.0, dn(std::pow(m.lo, p)));
  return {lo, up(std::pow(m.hi, p))};
}

Interval sig_pow(const Interval& a, double p) {
  QUADCERT_DEMAND(p > 0.0, "the exponent is positive");
  auto lower = [&](double x) {
    if (x == 0.0) return 0.0;
    return x > 0.0 ? std::max(0.0, dn(std::pow(x, p))) : -up(std::pow(-x, p));
  };
  auto upper = [&](double x) {
    if (x == 0.0) return 0.0;
    return x > 0.0 ? up(std::pow(x, p)) : -std::max(0.0, dn(std::pow(-x, p)));
  };
  return {lower(a.lo), upper(a.hi)};
}

Interval sin(const Interval& a) {
  if (!(a.width() < 6.0)) return {-1.0, 1.0};
  const double s0 = std::sin(a.lo), s1 = std::sin(a.hi);
  double lo = std::max(-1.0, dn(std::min(s0, s1))), hi = std::min(1.0, up(std::max(s0, s1)));
  const Interval half_pi = kPi * Interval(0.5), two_pi = kPi * Interval(2.0);
  if (may_contain_lattice(a, half_pi, two_pi)) hi = 1.0;
  if (may_contain_lattice(a, -half_pi, two_pi)) lo = -1.0;
  return {lo, hi};
}

Interval cos(const Interval& a) {
  if (!(a.width() < 6.0)) return {-1.0, 1.0};
  const double c0 = std::cos(a.lo), c1 = std::cos(a.hi);
  double lo = std::max(-1.0, dn(std::min(c0, c1))), hi = std::min(1.0, up(std::max(c0, c1)));
  const Interval two_pi = kPi * Interval(2.0);
  if (may_contain_lattice(a, Interval(0.0), two_pi)) hi = 1.0;
  if (may_contain_lattice(a, kPi, two_pi)) lo = -1.0;
  return {lo, hi};
}

Interval tan(const Interval& a) {
  if (!(a.width() < 3.0) || may_contain_lattice(a, kPi * Interval(0.5), kPi)) return Interval::entire();
  return {dn(std::tan(a.lo)), up(std::tan(a.hi))};
}

Interval atanh(const Interval& a) {
  QUADCERT_DEMAND(a.hi > -1.0 && a.lo < 1.0, "atanh's argument meets its domain (-1, 1)");
  const double lo = a.lo <= -1.0 ? -kInf : dn(std::atanh(a.lo));
  const double hi = a.hi >= 1.0 ? kInf : up(std::atanh(a.hi));
  return {lo, hi};
}

double volume(std::span<const Interval> box) {
  double v = 1.0;
  for (const Interval& x : box)
    if (x.hi > x.lo) v *= x.width();
  return v;
}

}  // namespace quadcert::proofs
