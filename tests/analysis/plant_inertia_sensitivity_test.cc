// The hand-derived ∂f/∂J_p of the plant rows (analysis/plant_inertia_sensitivity.h) against central
// differences of the code the simulator runs (controllers::plant_part with the perturbation's
// inertia factor), at random states, torques, inertias and adjoint weights.
#include "analysis/plant_inertia_sensitivity.h"

#include <gtest/gtest.h>

#include <random>

#include "controllers/closed_loop.h"

namespace quadcert::analysis {
namespace {

// wᵀ f_{x2} of the plant part with plant inertia Jp (factor Jp/J on the nominal J)
double wf(const controllers::ClosedLoopParams& base, const Vec3d& Jp, const Vec3d& x2, const Vec3d& u1, const Vec3d& w) {
  controllers::ClosedLoopParams p = base;
  p.perturbation.inertia_factor = Jp.cwiseQuotient(p.plant.J);
  std::array<double, controllers::kStateDim> x{}, xdot{};
  for (int j = 0; j < 3; ++j) x[static_cast<std::size_t>(controllers::slot::kX2 + j)] = x2[j];
  controllers::plant_part(p, x.data(), Vec3d::Zero().eval(), u1, Vec3d(0.3, -0.2, 0.1).eval(), xdot.data());
  double s = 0;
  for (int j = 0; j < 3; ++j) s += w[j] * xdot[static_cast<std::size_t>(controllers::slot::kX2 + j)];
  return s;
}

TEST(PlantInertiaSensitivity, MatchesCentralDifferencesOfThePlantPart) {
  controllers::ClosedLoopParams base;  // J = paper's (0.004021, 0.004021, 0.006564)
  base.perturbation.effectiveness = Vec3d(0.9, 1.0, 1.1);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  constexpr double kCentralDiffRelTol = 1e-6;  // the central difference's ~1e-9 relative error, with margin
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3d Jp = base.plant.J.cwiseProduct(Vec3d(1 + 0.2 * U(rng), 1 + 0.2 * U(rng), 1 + 0.2 * U(rng)));
    const Vec3d x2(3 * U(rng), 3 * U(rng), 3 * U(rng));
    const Vec3d u1(0.5 * U(rng), 0.5 * U(rng), 0.5 * U(rng));
    const Vec3d w(U(rng), U(rng), U(rng));
    const Vec3d g = plant_inertia_vjp(Jp, base.perturbation.effectiveness, x2, u1, w);
    for (int m = 0; m < 3; ++m) {
      // ε = 1e-7 J: truncation ε²|∂³f|/6 ~ 1e-14 relative, round-off 1e-16|f|/ε ~ 1e-9 relative
      const double eps = 1e-7 * Jp[m];
      Vec3d a = Jp, b = Jp;
      a[m] += eps;
      b[m] -= eps;
      const double fd = (wf(base, a, x2, u1, w) - wf(base, b, x2, u1, w)) / (2 * eps);
      EXPECT_NEAR(g[m], fd, kCentralDiffRelTol * std::max(1.0, std::abs(fd))) << "trial " << trial << " J_" << m;
    }
  }
}

}  // namespace
}  // namespace quadcert::analysis
