#include "analysis/class_samples.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace quadcert::analysis {

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream, std::uint64_t i) {
  std::uint64_t x = seed * 0x9E3779B97F4A7C15ULL ^ (stream + 0x632BE59BD9B4E019ULL) ^ (i * 0xD1B54A32D192ED03ULL);
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

Eigen::VectorXd class_sample(const DisturbanceClass& cls, std::uint64_t seed, std::uint64_t stream, std::uint64_t i) {
  std::mt19937_64 rng(mix_seed(seed, stream, i));
  return i % 2 == 0 ? cls.bang_bang(rng) : cls.random_walk(rng);
}

const char* class_sample_kind(std::uint64_t i) { return i % 2 == 0 ? "bang_bang" : "random_walk"; }

namespace {

// Shapes: index ranges of the enumeration (before the 8 sign patterns).
constexpr int kRamps = 8, kTriangles = 3 * 4, kTrapezoids = 2 * 4, kSines = 6 * 4;
constexpr int kShapes = kRamps + kTriangles + kTrapezoids + kSines;

// The shape s at time τ = t − t0 for bound D and rate ϑ (|value| ≤ D, |slope| ≤ ϑ).
double shape(int s, double tau, double T, double D, double rate) {
  auto frac = [](double x) { return x - std::floor(x); };
  if (s < kRamps) {
    const double ts = T * s / 8.0;
    return std::clamp(-D + rate * std::max(0.0, tau - ts), -D, D);
  }
  s -= kRamps;
  if (s < kTriangles) {
    const double A = D / std::pow(2.0, s / 4), phase = (s % 4) / 4.0;
    const double P = 4.0 * A / rate;
    return A * (1.0 - 4.0 * std::abs(frac(tau / P + phase) - 0.5));  // slope ±4A/P = ±ϑ
  }
  s -= kTriangles;
  if (s < kTrapezoids) {
    const double R = 2.0 * D / rate, H = s / 4 == 0 ? 0.5 * R : 2.0 * R, phase = (s % 4) / 4.0;
    const double P = 2.0 * R + 2.0 * H;
    const double u = frac(tau / P + phase) * P;  // position in the period: rise, hold +D, fall, hold −D
    if (u < R) return -D + rate * u;
    if (u < R + H) return D;
    if (u < 2.0 * R + H) return D - rate * (u - R - H);
    return -D;
  }
  s -= kTrapezoids;
  static constexpr double kK[6] = {1.0, 1.5, 2.0, 3.0, 4.0, 6.0};
  const double k = kK[s / 4], phi = (s % 4) * std::numbers::pi / 2.0;
  const double w = k * rate / D, A = D / k;  // A ω = ϑ
  return A * std::sin(w * tau + phi);
}

}  // namespace

int structured_count() { return 8 * kShapes; }

int structured_pattern(int m) { return m / kShapes; }

const char* structured_family(int m) {
  const int s = m % kShapes;
  if (s < kRamps) return "ramp";
  if (s < kRamps + kTriangles) return "triangle";
  if (s < kRamps + kTriangles + kTrapezoids) return "trapezoid";
  return "sine";
}

StructuredMember structured_member(const DisturbanceClass& cls, int m) {
  const int s = m % kShapes, pattern = m / kShapes;
  const auto& p = cls.params();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(cls.size());
  for (int j = 0; j < 3; ++j) {
    const double sign = (pattern >> j) & 1 ? -1.0 : 1.0;
    for (int i = 0; i < cls.knots(); ++i)
      z[cls.knot_index(j, i)] = sign * shape(s, cls.knot_times()[static_cast<std::size_t>(i)] - cls.t0(), cls.horizon(),
                                             p.bound[j], p.rate[j]);
    for (int st = 0; st < cls.num_steps(); ++st) z[cls.step_index(st, j)] = sign * p.step_height[j];
  }
  return {structured_family(m), repair(cls, std::move(z))};
}

}  // namespace quadcert::analysis
