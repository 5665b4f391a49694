#include "proofs_numeric/lemmas.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quadcert::proofs {
namespace {
double sum_abs(std::span<const double> g) {
  double s = 0;
  for (double v : g) s += std::abs(v);
  return s;
}
double sum_pow(std::span<const double> g, double p) {
  double s = 0;
  for (double v : g) s += std::pow(std::abs(v), p);
  return s;
}
}  // namespace

Sides lemma1_sub_lower(std::span<const double> g, double v1) { return {std::pow(sum_abs(g), v1), sum_pow(g, v1)}; }
Sides lemma1_sub_upper(std::span<const double> g, double v1) {
  return {sum_pow(g, v1), std::pow(static_cast<double>(g.size()), 1.0 - v1) * std::pow(sum_abs(g), v1)};
}
Sides lemma1_super_lower(std::span<const double> g, double v2) { return {sum_pow(g, v2), std::pow(sum_abs(g), v2)}; }
Sides lemma1_super_upper(std::span<const double> g, double v2) {
  return {std::pow(sum_abs(g), v2), std::pow(static_cast<double>(g.size()), v2 - 1.0) * sum_pow(g, v2)};
}

Sides lemma2_young(double a, double b, double xi, double p) {
  const double q = p / (p - 1.0);
  return {std::abs(a * b),
          std::pow(xi, p) / p * std::pow(std::abs(a), p) + std::pow(std::abs(b), q) / (q * std::pow(xi, q))};
}

Sides lemma3(double phi, double gamma, double z1, double z2, double z3) {
  const double s = z1 + z2;
  return {std::pow(std::abs(phi), z1) * std::pow(std::abs(gamma), z2),
          z1 / s * z3 * std::pow(std::abs(phi), s) + z2 / s * std::pow(z3, -z1 / z2) * std::pow(std::abs(gamma), s)};
}

PracticalBound lemma4_bound(double h1, double h2, double v, double delta, double theta, double V0) {
  PracticalBound b;
  if (!(h1 > 0) || !(h2 > 0) || !(v > 0 && v < 1) || !(delta >= 0) || !(theta > 0 && theta < 1) || !(V0 >= 0) ||
      !std::isfinite(delta) || !std::isfinite(V0))
    return b;
  b.applicable = true;
  const double w = std::pow(V0, 1.0 - v);
  if (delta == 0.0) {
    b.residual = 0.0;
    b.time = std::log((h1 * w + h2) / h2) / (h1 * (1.0 - v));
    b.time_formula = b.time;
    return b;
  }
  b.residual = std::min(delta / ((1.0 - theta) * h1), std::pow(delta / ((1.0 - theta) * h2), 1.0 / v));
  const double t1 = std::log((theta * h1 * w + h2) / h2) / (theta * h1 * (1.0 - v));
  const double t2 = std::log((h1 * w + theta * h2) / (theta * h2)) / (h1 * (1.0 - v));
  b.time_formula = std::max(t1, t2);
  b.time = V0 <= b.residual ? 0.0 : b.time_formula;
  return b;
}

double lemma5_time(double gamma, double p, double V0) {
  if (!(gamma > 0) || !(p > 0 && p < 1) || !(V0 >= 0)) return std::numeric_limits<double>::quiet_NaN();
  return std::pow(V0, 1.0 - p) / (gamma * (1.0 - p));
}

}  // namespace quadcert::proofs
