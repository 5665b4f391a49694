// The ARCH-COMP QUAD benchmark (analysis/arch_quad.h) through the engine's generic interface, and
// the forward-derivative Jacobian (analysis/interval_dual.h) it uses.
#include "analysis/arch_quad.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "analysis/interval_dual.h"

namespace quadcert::analysis {
namespace {

std::vector<double> quad_rhs(const std::vector<double>& x) {
  const ArchQuad q;
  std::vector<double> dx(12), w;
  q.rhs<double>(0.0, x, w, dx);
  return dx;
}

TEST(ArchQuad, DualJacobianEnclosesCentralDifferencesOverBoxes) {
  const ArchQuad q;
  const IntervalJacobian jac = dual_jacobian<12>(q);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    std::vector<double> c(12);
    for (double& v : c) v = 0.5 * u(rng);
    IBox X(12);
    for (int i = 0; i < 12; ++i) X[i] = Interval(c[i] - 0.01, c[i] + 0.01);
    IBox J(144);
    jac(Interval(0.0), X, {}, J);
    std::vector<double> x = c;
    for (int i = 0; i < 12; ++i) x[i] += 0.01 * u(rng);  // a point of the box
    for (int j = 0; j < 12; ++j) {
      std::vector<double> xp = x, xm = x;
      xp[j] += 1e-6;
      xm[j] -= 1e-6;
      const std::vector<double> fp = quad_rhs(xp), fm = quad_rhs(xm);
      for (int i = 0; i < 12; ++i) {
        const double fd = (fp[i] - fm[i]) / 2e-6;
        const double tol = 1e-7 * (1.0 + std::fabs(fd));  // δ² |f'''| and 1e-16 |f| / δ
        EXPECT_LE(J[i * 12 + j].lo, fd + tol) << i << "," << j;
        EXPECT_GE(J[i * 12 + j].hi, fd - tol) << i << "," << j;
      }
    }
  }
}

TEST(ArchQuad, AffineTubeHoldsTheCornerRunsOfDelta01) {
  // Δ = 0.1, the affine method at h = 10 ms (first order): sound, but too wide for the benchmark's
  // x3 > 0.9 after 1 s (docs/proofs/reach.md §6 gives the numbers at 1 ms).
  const ArchQuad q;
  ReachSystem s;
  s.dim = 12;
  s.f = interval_field(q);
  const double D = 0.1;
  IBox X0(12, Interval(0.0));
  for (int i = 0; i < 6; ++i) X0[i] = Interval(-D, D);
  ReachParams p;
  p.T = 5.0;
  p.h = 1e-2;
  const ReachResult r = reach_affine(s, dual_jacobian<12>(q), X0, p);
  ASSERT_EQ(r.status, ReachStatus::kComplete) << r.message;
  for (int c = 0; c < 64; ++c) {
    std::vector<double> x(12, 0.0), k1, k2, k3, k4, y(12);
    for (int i = 0; i < 6; ++i) x[i] = (c >> i & 1) ? D : -D;
    const double dt = 1e-3;
    for (int step = 0; step <= 5000; ++step) {
      const double t = step * dt;
      int comp = -1;
      ASSERT_TRUE(r.contains(std::min(t, 5.0), x, &comp)) << "corner " << c << " t " << t << " x" << comp + 1;
      k1 = quad_rhs(x);
      for (int i = 0; i < 12; ++i) y[i] = x[i] + dt / 2 * k1[i];
      k2 = quad_rhs(y);
      for (int i = 0; i < 12; ++i) y[i] = x[i] + dt / 2 * k2[i];
      k3 = quad_rhs(y);
      for (int i = 0; i < 12; ++i) y[i] = x[i] + dt * k3[i];
      k4 = quad_rhs(y);
      for (int i = 0; i < 12; ++i) x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
  }
}

}  // namespace
}  // namespace quadcert::analysis
