// ∂Σ/∂J_p by the discrete adjoint's parameter term (analysis/adjoint.h: uncertain plant
// inertia, the controller keeping the nominal J) against central differences of the same discrete
// map in J_p. Tolerance as in adjoint_test.cc: ε = 1e-6·J_m, truncation ε²/6·|∂³Σ| and round-off
// 1e-16·|Σ|/ε are far below 1e-5 of the gradient on smooth pieces; the loop is only piecewise
// smooth (sat, sign, |·|^α), so 1e-5 relative to the largest component is required (observed: see
// the printed line), and the gradient must not be trivially zero.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "analysis/adjoint.h"

namespace quadcert::analysis {
namespace {

struct Case {
  controllers::ControllerKind controller;
  ObjectiveKind objective;
  double u_max;
};

class AdjointInertia : public ::testing::TestWithParam<Case> {};

TEST_P(AdjointInertia, MatchesCentralDifferencesInThePlantInertia) {
  const Case c = GetParam();
  DisturbanceClassParams cp;
  cp.knots = 6;
  cp.bound = Vec3d(10, 10, 10);
  cp.rate = Vec3d(40, 40, 40);
  const DisturbanceClass cls(cp, 0.0, 1.0, 2e-3);
  ObjectiveParams op;
  op.kind = c.objective;
  op.after = 0.3;
  op.beta = 200.0;
  op.peak_method = PeakMethod::kSoftmax;
  controllers::ClosedLoopParams loop;
  loop.controller = c.controller;
  loop.dhat = c.controller == controllers::ControllerKind::kFacm ? controllers::DisturbanceEstimate::kZero
                                                                 : controllers::DisturbanceEstimate::kObserver;
  loop.plant.u_max = Vec3d::Constant(c.u_max);
  Rk4Adjoint adj(loop, cls, op);
  const Vec3d J = loop.plant.J;
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 2; ++trial) {
    const Eigen::VectorXd z = trial ? cls.bang_bang(rng) : cls.random_walk(rng);
    const Vec3d Jp = J.cwiseProduct(trial ? Vec3d(1.08, 0.93, 1.02) : Vec3d(0.95, 1.04, 0.9));
    adj.set_plant_inertia(Jp);
    adj.set_inertia_gradient(false);
    const auto off = adj.evaluate(z, true);
    adj.set_inertia_gradient(true);
    const auto ev = adj.evaluate(z, true);
    ASSERT_TRUE(ev.ok) << ev.message;
    // the parameter term leaves ∂Σ/∂z untouched
    EXPECT_EQ((ev.gradient - off.gradient).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(off.inertia_gradient, Vec3d::Zero());
    Vec3d fd;
    for (int m = 0; m < 3; ++m) {
      const double eps = 1e-6 * Jp[m];
      Vec3d a = Jp, b = Jp;
      a[m] += eps;
      b[m] -= eps;
      adj.set_plant_inertia(a);
      const auto ea = adj.evaluate(z, false);
      adj.set_plant_inertia(b);
      const auto eb = adj.evaluate(z, false);
      ASSERT_TRUE(ea.ok && eb.ok);
      fd[m] = (ea.smooth - eb.smooth) / (2 * eps);
    }
    adj.set_plant_inertia(Jp);
    const double scale = fd.cwiseAbs().maxCoeff();
    const double err = (ev.inertia_gradient - fd).cwiseAbs().maxCoeff() / scale;
    std::printf("  trial %d: dSigma/dJ_p = (%.6e, %.6e, %.6e), fd (%.6e, %.6e, %.6e), rel %.2e\n", trial,
                ev.inertia_gradient[0], ev.inertia_gradient[1], ev.inertia_gradient[2], fd[0], fd[1], fd[2], err);
    EXPECT_GT(scale, 1e-12);
    EXPECT_LT(err, 1e-5) << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Objectives, AdjointInertia,
    ::testing::Values(Case{controllers::ControllerKind::kFdoacm, ObjectiveKind::kIse, 0.5},
                      Case{controllers::ControllerKind::kFdoacm, ObjectiveKind::kPeakError, 0.5},
                      Case{controllers::ControllerKind::kFacm, ObjectiveKind::kPeakError, 0.5},
                      Case{controllers::ControllerKind::kFdoacm, ObjectiveKind::kPeakObserverError, 0.5},
                      Case{controllers::ControllerKind::kFdoacm, ObjectiveKind::kTimeSaturated, 0.02}));

}  // namespace
}  // namespace quadcert::analysis

namespace quadcert::analysis {
namespace {

// With inertia variables in the class (θ_j, J_p,j = J_j(1 + ρθ_j)), ∂Σ/∂z's last three entries are
// ∂Σ/∂θ_j: against central differences in θ (ε = 1e-5, θ of order 1), same tolerance as above;
// a class without inertia draws the same knots from the same generator (the θ draws come last).
TEST(AdjointInertiaInZ, ThetaGradientMatchesCentralDifferences) {
  DisturbanceClassParams cp;
  cp.knots = 6;
  cp.rate = Vec3d(40, 40, 40);
  cp.inertia_rel = 0.1;
  const DisturbanceClass cls(cp, 0.0, 1.0, 2e-3);
  ASSERT_EQ(cls.size(), 3 * 6 + 3);
  ObjectiveParams op;
  op.kind = ObjectiveKind::kIse;
  op.after = 0.3;
  Rk4Adjoint adj(controllers::ClosedLoopParams{}, cls, op);
  std::mt19937_64 rng(5), rng_plain(5);
  const Eigen::VectorXd z = cls.random_walk(rng);
  DisturbanceClassParams plain = cp;
  plain.inertia_rel = 0;
  const Eigen::VectorXd z_plain = DisturbanceClass(plain, 0.0, 1.0, 2e-3).random_walk(rng_plain);
  EXPECT_EQ(z.head(18), z_plain);
  const auto ev = adj.evaluate(z, true);
  ASSERT_TRUE(ev.ok) << ev.message;
  double scale = 0, err = 0;
  Vec3d fd;
  for (int j = 0; j < 3; ++j) {
    Eigen::VectorXd a = z, b = z;
    a[cls.inertia_index(j)] += 1e-5;
    b[cls.inertia_index(j)] -= 1e-5;
    fd[j] = (adj.evaluate(a, false).smooth - adj.evaluate(b, false).smooth) / 2e-5;
    scale = std::max(scale, std::abs(fd[j]));
  }
  for (int j = 0; j < 3; ++j) err = std::max(err, std::abs(ev.gradient[cls.inertia_index(j)] - fd[j]) / scale);
  std::printf("  dSigma/dtheta (%.6e, %.6e, %.6e), fd (%.6e, %.6e, %.6e), rel %.2e\n", ev.gradient[18], ev.gradient[19],
              ev.gradient[20], fd[0], fd[1], fd[2], err);
  EXPECT_GT(scale, 1e-14);
  EXPECT_LT(err, 1e-5);
}

}  // namespace
}  // namespace quadcert::analysis

namespace quadcert::analysis {
namespace {

// The initial attitude as decision variables (ψ_j, x1_j(t0) = x1_j,file + a ψ_j): ∂Σ/∂ψ is the
// adjoint left at k = 0, against central differences in ψ (ε = 1e-5; tolerance as above). Also with
// inertia variables in front of them, so the index arithmetic is exercised.
TEST(AdjointInertiaInZ, InitialAttitudeGradientMatchesCentralDifferences) {
  DisturbanceClassParams cp;
  cp.knots = 6;
  cp.rate = Vec3d(40, 40, 40);
  cp.inertia_rel = 0.1;
  cp.attitude_box = 0.05;
  const DisturbanceClass cls(cp, 0.0, 1.0, 2e-3);
  ASSERT_EQ(cls.size(), 3 * 6 + 6);
  ObjectiveParams op;
  op.kind = ObjectiveKind::kIse;
  op.after = 0.0;
  Rk4Adjoint adj(controllers::ClosedLoopParams{}, cls, op);
  std::mt19937_64 rng(8);
  const Eigen::VectorXd z = cls.random_walk(rng);
  const auto ev = adj.evaluate(z, true);
  ASSERT_TRUE(ev.ok) << ev.message;
  double scale = 0, err = 0;
  Eigen::VectorXd fd(6);
  for (int k = 0; k < 6; ++k) {
    const int i = cls.inertia_index(0) + k;  // θ then ψ
    Eigen::VectorXd a = z, b = z;
    a[i] += 1e-5;
    b[i] -= 1e-5;
    fd[k] = (adj.evaluate(a, false).smooth - adj.evaluate(b, false).smooth) / 2e-5;
    scale = std::max(scale, std::abs(fd[k]));
  }
  for (int k = 0; k < 6; ++k) err = std::max(err, std::abs(ev.gradient[cls.inertia_index(0) + k] - fd[k]) / scale);
  std::printf("  dSigma/dpsi (%.6e, %.6e, %.6e), fd (%.6e, %.6e, %.6e), rel %.2e (theta and psi)\n", ev.gradient[cls.attitude_index(0)],
              ev.gradient[cls.attitude_index(1)], ev.gradient[cls.attitude_index(2)], fd[3], fd[4], fd[5], err);
  EXPECT_GT(std::abs(fd[3]) + std::abs(fd[4]) + std::abs(fd[5]), 1e-12);
  EXPECT_LT(err, 1e-5);
}

}  // namespace
}  // namespace quadcert::analysis

namespace quadcert::analysis {
namespace {

// The command filter starts at x2d(t0), a function of x1(t0) that the adjoint does not
// differentiate: the initial attitude is refused as a decision variable with it (input error).
TEST(AdjointInertiaInZ, InitialAttitudeWithTheCommandFilterIsRefused) {
  DisturbanceClassParams cp;
  cp.knots = 6;  // knot spacing 0.2 s: a whole multiple of the 2 ms grid
  cp.attitude_box = 0.05;
  const DisturbanceClass cls(cp, 0.0, 1.0, 2e-3);
  controllers::ClosedLoopParams loop;
  loop.command_filter.enabled = true;
  EXPECT_THROW(Rk4Adjoint(loop, cls, ObjectiveParams{}), InputError);
  loop.command_filter.enabled = false;
  EXPECT_NO_THROW(Rk4Adjoint(loop, cls, ObjectiveParams{}));
}

}  // namespace
}  // namespace quadcert::analysis
