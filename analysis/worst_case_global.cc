#include "analysis/worst_case_global.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/nelder_mead.h"

namespace quadcert::analysis {
namespace {

double trap(double tau, double A, double R, double H, double rate, double phase) {
  const double P = 2.0 * R + 2.0 * H;
  const double x = tau / P + phase;
  const double u = (x - std::floor(x)) * P;  // rise, hold +A, fall, hold −A
  if (u < R) return -A + rate * u;
  if (u < R + H) return A;
  if (u < 2.0 * R + H) return A - rate * (u - R - H);
  return -A;
}

// NM coordinates y (all O(1)) ↔ (a, η, φ).
Eigen::Vector3d from_y(const std::vector<double>& y) {
  return {std::clamp(y[0], 0.05, 1.0), std::clamp(4.0 * y[1], 0.0, 4.0), y[2] - std::floor(y[2])};
}

}  // namespace

Eigen::VectorXd trapezoid_member(const DisturbanceClass& cls, int pattern, double a, double eta, double phase) {
  const auto& p = cls.params();
  a = std::clamp(a, 0.05, 1.0);
  eta = std::clamp(eta, 0.0, 4.0);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(cls.size());
  for (int j = 0; j < 3; ++j) {
    const double s = (pattern >> j) & 1 ? -1.0 : 1.0;
    const double A = a * p.bound[j], R = 2.0 * A / p.rate[j];
    for (int i = 0; i < cls.knots(); ++i)
      z[cls.knot_index(j, i)] = s * trap(cls.knot_times()[static_cast<std::size_t>(i)] - cls.t0(), A, R, eta * R, p.rate[j], phase);
    for (int st = 0; st < cls.num_steps(); ++st) z[cls.step_index(st, j)] = s * p.step_height[j];
  }
  return repair(cls, std::move(z));
}

GlobalStageResult global_stage(const std::function<double(const Eigen::VectorXd&)>& E, const DisturbanceClass& cls,
                               double sense, const GlobalStageParams& p) {
  GlobalStageResult out;
  bool have = false;
  auto f = [&](const std::vector<double>& y) -> double {
    const Eigen::Vector3d x = from_y(y);
    Eigen::VectorXd z = trapezoid_member(cls, p.pattern, x[0], x[1], x[2]);
    const double e = E(z);
    ++out.evaluations;
    if (!std::isfinite(e)) return std::numeric_limits<double>::infinity();
    if (!have || sense * e > sense * out.best) {
      have = true;
      out.best = e;
      out.z = std::move(z);
      out.x = x;
    }
    return -sense * e;
  };
  // 1. the coarse grid (and x0)
  std::vector<double> y_best{p.x0[0], p.x0[1] / 4.0, p.x0[2]};
  double f_best = f(y_best);
  for (double eta : {0.0, 1.0})
    for (int k = 0; k < 16 && out.evaluations < p.max_evals; ++k) {
      const std::vector<double> y{1.0, eta / 4.0, k / 16.0};
      const double v = f(y);
      if (v < f_best) {
        f_best = v;
        y_best = y;
      }
    }
  // 2. Nelder–Mead from the best grid point with what is left of the budget
  const int left = p.max_evals - static_cast<int>(out.evaluations);
  if (left > 4) {
    NelderMeadParams nm;
    nm.max_evals = left;
    nm.initial_step = 1.0 / 32.0;  // half a grid cell in φ; 3 % of the amplitude; 0.125 rise times of hold
    nm.ftol = 1e-9;
    nm.restarts = 1;
    nelder_mead(f, y_best, nm);
  }
  if (!have) out.best = std::nan("");
  return out;
}

}  // namespace quadcert::analysis
