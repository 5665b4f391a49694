// Systems with known basins for the region-of-attraction tests.
#pragma once

#include <cmath>

#include "analysis/roa_system.h"

namespace quadcert::analysis::roa::testing {

/// ẋ = −x + x³ (+ w): basin of 0 is (−1, 1) (Drake's region_of_attraction test; V = x², level 1).
/// Solution: x(t)² = 1 / (1 + (1/x0² − 1) e^{2t}); for |x0| > 1 it blows up at
/// t* = −½ ln(1 − 1/x0²).
class Cubic final : public OdeSystem {
 public:
  explicit Cubic(double eps = 1e-3, double bound = 1e3) : eps_(eps), bound_(bound) {}
  int dim() const override { return 1; }
  int param_dim() const override { return 1; }
  void rhs(double, const double* x, const double* w, double* dx) const override {
    dx[0] = -x[0] + x[0] * x[0] * x[0] + (w ? w[0] : 0.0);
  }
  bool converged(double, const double* x) const override { return std::fabs(x[0]) < eps_; }
  double divergence_bound() const override { return bound_; }

 private:
  double eps_, bound_;
};

/// Cubic in x times ẏ = −y (a second stable coordinate): basin (−1, 1) × ℝ.
class CubicTimesStable final : public OdeSystem {
 public:
  int dim() const override { return 2; }
  int param_dim() const override { return 1; }
  void rhs(double, const double* x, const double* w, double* dx) const override {
    dx[0] = -x[0] + x[0] * x[0] * x[0] + (w ? w[0] : 0.0);
    dx[1] = -x[1];
  }
  bool converged(double, const double* x) const override { return std::hypot(x[0], x[1]) < 0.05; }
  double divergence_bound() const override { return 10.0; }
};

/// Reversed-time Van der Pol, μ = 1: ẋ = −y, ẏ = x − μ(1 − x²)y. The origin is stable and its basin
/// is the interior of the (now unstable) limit cycle; area in tests/data/roa/vdp_area.txt.
class ReversedVanDerPol final : public OdeSystem {
 public:
  int dim() const override { return 2; }
  void rhs(double, const double* x, const double*, double* dx) const override {
    dx[0] = -x[1];
    dx[1] = x[0] - (1.0 - x[0] * x[0]) * x[1];
  }
  bool converged(double, const double* x) const override { return std::hypot(x[0], x[1]) < 1e-2; }
  double divergence_bound() const override { return 20.0; }
};

/// A saturated linear loop with a known invariant ellipse. In z = T x:
///   ż = (ωJ + I) z + u,  u = −2 sat_1(z),  sat_1(z) = z·min(1, 1/|z|)  (norm saturation, level 1),
/// J the rotation generator. The open loop ωJ + I is unstable; the feedback saturates at |u| = 2.
/// d|z|²/dt = 2|z|²(1 − 2 min(1, 1/|z|)) < 0 exactly for 0 < |z| < 2 and > 0 for |z| > 2, so the
/// basin of 0 is the ellipse {|T x| < 2} (area 4π / |det T|), invariant for every level < 4.
/// Linearisation A_x = T⁻¹(ωJ − I)T; the Lyapunov equation A_xᵀP + P A_x = −2 TᵀT has P = TᵀT,
/// so V = xᵀPx = |Tx|² and the largest certified level is c = 4.
class SaturatedEllipse final : public OdeSystem {
 public:
  // T = [[t00, t01], [0, t11]] (upper triangular, det = t00·t11)
  SaturatedEllipse(double omega = 1.5, double t00 = 1.0, double t01 = 0.5, double t11 = 2.0)
      : w_(omega), a_(t00), b_(t01), c_(t11) {}
  int dim() const override { return 2; }
  void rhs(double, const double* x, const double*, double* dx) const override {
    const double z0 = a_ * x[0] + b_ * x[1], z1 = c_ * x[1];
    const double r = std::hypot(z0, z1);
    const double k = 1.0 - 2.0 * (r > 1.0 ? 1.0 / r : 1.0);
    const double zd0 = -w_ * z1 + k * z0, zd1 = w_ * z0 + k * z1;
    dx[1] = zd1 / c_;  // x = T⁻¹ z
    dx[0] = (zd0 - b_ * dx[1]) / a_;
  }
  bool converged(double, const double* x) const override { return std::hypot(x[0], x[1]) < 1e-3; }
  double divergence_bound() const override { return 50.0; }
  double det() const { return a_ * c_; }
  /// |T x|²
  double v(double x0, double x1) const { return std::pow(a_ * x0 + b_ * x1, 2) + std::pow(c_ * x1, 2); }
  double t00() const { return a_; }
  double t01() const { return b_; }
  double t11() const { return c_; }

 private:
  double w_, a_, b_, c_;
};

}  // namespace quadcert::analysis::roa::testing
