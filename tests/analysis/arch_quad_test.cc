// The ARCH-COMP QUAD benchmark (analysis/arch_quad.h) through the engine's generic interface, and
// the forward-derivative Jacobian (analysis/interval_dual.h) it uses.
#include "analysis/arch_quad.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "analysis/interval_dual.h"
#include "analysis/reach_taylor.h"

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

/// The benchmark's three conditions on a tube whose grid has a point at t = 1 s.
struct QuadVerdict {
  double max_x3 = -1e300;           ///< sup of x3 over [0, 5]
  double min_x3_after_1 = 1e300;    ///< inf of x3 over [1, 5]
  Interval x3_at_5;
  bool verified() const { return max_x3 < 1.4 && min_x3_after_1 > 0.9 && x3_at_5.lo >= 0.98 && x3_at_5.hi <= 1.02; }
};
QuadVerdict verdict(const ReachResult& r) {
  QuadVerdict v;
  for (const ReachStep& s : r.steps) {
    v.max_x3 = std::max(v.max_x3, s.over[2].hi);
    if (s.t_lo >= 1.0 - 1e-12) v.min_x3_after_1 = std::min(v.min_x3_after_1, s.over[2].lo);
  }
  v.x3_at_5 = r.steps.back().end[2];
  return v;
}

/// The 64 corner runs (RK4, 1 ms): the largest x3, the smallest after 1 s; each checked to lie in the tube.
QuadVerdict corners(double D, const ReachResult* tube) {
  QuadVerdict v;
  v.x3_at_5.lo = 1e300;  // an empty accumulator, set by fields (the constructor asserts lo <= hi)
  v.x3_at_5.hi = -1e300;
  for (int c = 0; c < 64; ++c) {
    std::vector<double> x(12, 0.0), k1, k2, k3, k4, y(12);
    for (int i = 0; i < 6; ++i) x[i] = (c >> i & 1) ? D : -D;
    const double dt = 1e-3;
    for (int step = 0; step <= 5000; ++step) {
      const double t = step * dt;
      v.max_x3 = std::max(v.max_x3, x[2]);
      if (t >= 1.0) v.min_x3_after_1 = std::min(v.min_x3_after_1, x[2]);
      if (tube) {
        int comp = -1;
        EXPECT_TRUE(tube->contains(std::min(t, 5.0), x, &comp)) << "corner " << c << " t " << t << " x" << comp + 1;
      }
      if (step == 5000) break;
      k1 = quad_rhs(x);
      for (int i = 0; i < 12; ++i) y[i] = x[i] + dt / 2 * k1[i];
      k2 = quad_rhs(y);
      for (int i = 0; i < 12; ++i) y[i] = x[i] + dt / 2 * k2[i];
      k3 = quad_rhs(y);
      for (int i = 0; i < 12; ++i) y[i] = x[i] + dt * k3[i];
      k4 = quad_rhs(y);
      for (int i = 0; i < 12; ++i) x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    v.x3_at_5.lo = std::min(v.x3_at_5.lo, x[2]);
    v.x3_at_5.hi = std::max(v.x3_at_5.hi, x[2]);
  }
  return v;
}

ReachResult quad_tube(double D) {
  const static ArchQuad q;
  ReachSystem s;
  s.dim = 12;
  s.f = interval_field(q);
  IBox X0(12, Interval(0.0));
  for (int i = 0; i < 6; ++i) X0[i] = Interval(-D, D);
  ReachParams p;
  p.T = 5.0;
  p.h = 1e-2;  // 100 steps per second: t = 1 is a grid point
  return reach_taylor<12>(q, s, X0, p, 4);
}

TEST(ArchQuad, TaylorMethodVerifiesDelta01And04AndTheCornersAgree) {
  for (double D : {0.1, 0.4}) {
    const ReachResult r = quad_tube(D);
    ASSERT_EQ(r.status, ReachStatus::kComplete) << r.message;
    const QuadVerdict v = verdict(r), sim = corners(D, &r);
    EXPECT_TRUE(v.verified()) << "Δ = " << D << ": max " << v.max_x3 << ", min after 1 s " << v.min_x3_after_1
                              << ", x3(5) " << v.x3_at_5.str();
    // Tight: within 5e-3 of the corner runs (measured 6e-4 for Δ = 0.1, 2.4e-3 for Δ = 0.4; the
    // over-step boxes include the motion within each 10-ms step).
    EXPECT_LT(v.max_x3 - sim.max_x3, 5e-3) << D;
    EXPECT_LT(sim.min_x3_after_1 - v.min_x3_after_1, 5e-3) << D;
    RecordProperty("max_x3_" + std::to_string(D), std::to_string(v.max_x3));
  }
}

TEST(ArchQuad, Delta08BreaksTheSpecificationAndTheTubeSaysSoWithoutHidingACorner) {
  // No goals are set for Δ = 0.8 in the benchmark; here a corner run exceeds 1.4 (a verified
  // counterexample: the RK4 run's excess is far above its error) and the tube contains it.
  const ReachResult r = quad_tube(0.8);
  ASSERT_EQ(r.status, ReachStatus::kComplete) << r.message;
  const QuadVerdict v = verdict(r), sim = corners(0.8, &r);
  EXPECT_GT(sim.max_x3, 1.4 + 0.05);
  EXPECT_FALSE(v.verified());
  EXPECT_GE(v.max_x3, sim.max_x3);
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
  (void)corners(D, &r);  // every corner run lies in the tube
}

}  // namespace
}  // namespace quadcert::analysis
