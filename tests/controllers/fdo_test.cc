// The FDO (30)–(31) on a constant disturbance, inside the closed loop.
#include "controllers/fdo.h"

#include <gtest/gtest.h>

#include "test_loops.h"

namespace quadcert::controllers {
namespace {

// Theorem 2 claims z2 -> 0 in *finite* time. With tanh(k z1) ≈ k z1 near z1 = 0 the error system
// (32)–(33) loses the sign-like term that makes super-twisting finite-time, and what is observed is
// asymptotic convergence: the estimate converges, but a residual remains long after the transient
// and decays slowly (≈ halving per 0.5–1 s). This test documents both facts.
double window_error(const SimulationResult& res, double a, double b) {
  double worst = 0;
  for (const auto& r : res.records)
    if (r.t >= a && r.t <= b) worst = std::max(worst, (r.d - r.dhat_obs).cwiseAbs().maxCoeff());
  return worst;
}

TEST(Fdo, ConvergesOnAConstantDisturbanceButNotInFiniteTime) {
  ClosedLoopParams p;
  p.controller = ControllerKind::kFdoacm;
  p.dhat = DisturbanceEstimate::kObserver;
  p.disturbance.kind = model::DisturbanceKind::kConstant;
  p.disturbance.constant = Vec3d(4.0, -6.0, 2.5);
  SimulationParams s;
  s.horizon = 4.0;
  s.output_dt = 0.01;
  s.integrator.rtol = 1e-10;  // states accurate to ~1e-9: far below the residuals measured here
  s.integrator.atol = 1e-12;
  const auto res = simulate(p, s);
  ASSERT_TRUE(res.ok) << res.message;
  EXPECT_EQ(res.records.front().dhat_obs, Vec3d::Zero());  // d̂(0) = 0: it had to move by 6 rad/s²
  const double early = window_error(res, 1.0, 1.5), late = window_error(res, 3.0, 4.0);
  EXPECT_LT(late, 1e-4);           // converged to 1e-4 of a 6 rad/s² disturbance by t = 3 s
  EXPECT_LT(late, 0.5 * early);    // and still decreasing
  EXPECT_GT(late, 1e-7);           // but not in finite time: a finite-time observer would sit at round-off
}

TEST(Fdo, ErrorSystemIsDrivenByTheDisturbanceRate) {
  // (32)–(33): with x2 following x̂2's model exactly, ż1 = −A1|z1|^{1/2} tanh(k z1) + z2.
  FdoParams p;
  const Vec3d x2(0.1, 0.2, 0.3), xhat2(0.1 - 1e-3, 0.2, 0.3 + 2e-3), dhat(1, 2, 3), accel(0.5, 0.5, 0.5);
  Vec3d xd, dd;
  fdo_rhs(p, x2, xhat2, dhat, accel, xd, dd);
  const double z1 = 1e-3;
  // the same closed forms evaluated in another order, with the code's z1 (a difference of two
  // decimals) off the literal 1e-3 by ~1e-17: round-off only, a few ulps of ẋ̂2 ~ 1.5 and of
  // ḋ̂ = A2 tanh(k z1) ~ 30
  constexpr double kXhat2RateTol = 1e-14;
  constexpr double kDhatRateTol = 1e-12;
  EXPECT_NEAR(xd[0], accel[0] + dhat[0] + p.A1[0] * std::sqrt(z1) * std::tanh(p.k[0] * z1), kXhat2RateTol);
  EXPECT_NEAR(dd[0], p.A2[0] * std::tanh(p.k[0] * z1), kDhatRateTol);
  EXPECT_EQ(dd[1], 0.0);
  EXPECT_LT(dd[2], 0.0);  // z1 < 0 pushes d̂ down
}

}  // namespace
}  // namespace quadcert::controllers
