// Plant (7)–(8): known identities and conservation laws.
#include "model/plant.h"

#include <gtest/gtest.h>

#include <array>
#include <Eigen/Geometry>
#include <random>

#include "model/integrator.h"

namespace quadcert::model {
namespace {

// Machine-precision identities of 3x3 trigonometric matrices: a few ulps of entries of size 1.
constexpr double kIdentityTol = 1e-12;

TEST(Plant, AtimesAinvIsIdentity) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ang(-1.4, 1.4);
  for (int i = 0; i < 200; ++i) {
    const Vec3d x1(ang(rng), ang(rng), ang(rng));
    const Mat3d prod = A(x1) * A_inv(x1);
    EXPECT_TRUE(prod.isApprox(Mat3d::Identity(), kIdentityTol)) << prod;
    EXPECT_TRUE((A_inv(x1) * A(x1)).isApprox(Mat3d::Identity(), kIdentityTol));
  }
}

// d/dt A⁻¹ and d/dt A against central differences along a random direction.
TEST(Plant, MatrixRatesMatchFiniteDifferences) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> ang(-1.2, 1.2);
  const double h = 1e-6;  // central difference: error O(h²) ≈ 1e-12 on O(1) entries, round-off ≈ 1e-10
  for (int i = 0; i < 50; ++i) {
    const Vec3d x1(ang(rng), ang(rng), ang(rng)), v(ang(rng), ang(rng), ang(rng));
    const Mat3d fd_inv = (A_inv(Vec3d(x1 + h * v)) - A_inv(Vec3d(x1 - h * v))) / (2 * h);
    const Mat3d fd = (A(Vec3d(x1 + h * v)) - A(Vec3d(x1 - h * v))) / (2 * h);
    EXPECT_LT((A_inv_dot(x1, v) - fd_inv).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((A_dot(x1, v) - fd).cwiseAbs().maxCoeff(), 1e-7 * (1 + fd.cwiseAbs().maxCoeff()));
  }
}

TEST(Plant, GyroscopicTermIsEulersEquation) {
  // J ω̇ = −ω × Jω  ⇔  ω̇ = B(ω) for torque-free motion (B of (8)).
  const Vec3d J(0.004021, 0.005, 0.006564);
  const Vec3d w(0.3, -1.2, 2.0);
  const Vec3d euler = -(w.cross(J.cwiseProduct(w))).cwiseQuotient(J);
  EXPECT_TRUE(B(J, w).isApprox(euler, 1e-14));
}

// Torque-free tumbling of an asymmetric body: kinetic energy and inertial angular momentum are
// conserved by the exact flow, so the integrated ones drift only by the integration error.
struct TorqueFree {
  static constexpr int kDim = 6;
  using State = std::array<double, kDim>;
  PlantParams p;
  void operator()(const State& x, State& dx, double) const {
    Vec3d x1(x[0], x[1], x[2]), x2(x[3], x[4], x[5]), d1, d2;
    plant_rhs(p, x1, x2, Vec3d::Zero().eval(), Vec3d::Zero().eval(), d1, d2);
    for (int j = 0; j < 3; ++j) { dx[j] = d1[j]; dx[3 + j] = d2[j]; }
  }
  void begin_segment(double, double) {}
  void at_breakpoint(double, State&) {}
  void check(double t, const State& x) const { check_euler_singularity(p, Vec3d(x[0], x[1], x[2]), t); }
  std::string_view state_name(int) const { return "x"; }
};

TEST(Plant, TorqueFreeMotionConservesEnergyAndMomentum) {
  TorqueFree sys;
  sys.p.J = Vec3d(0.004021, 0.0055, 0.006564);
  TorqueFree::State x{0.1, -0.2, 0.3, 0.5, -0.4, 0.8};
  const Vec3d x1_0(x[0], x[1], x[2]), x2_0(x[3], x[4], x[5]);
  const double E0 = kinetic_energy(sys.p, x2_0);
  const Vec3d H0 = inertial_angular_momentum(sys.p, x1_0, x2_0);
  IntegratorParams ip;
  ip.rtol = 1e-11;
  ip.atol = 1e-13;
  integrate(sys, x, 0.0, 5.0, {}, {}, ip, [](double, const TorqueFree::State&) {});
  const Vec3d x1(x[0], x[1], x[2]), x2(x[3], x[4], x[5]);
  // the drift of a 5(4) method at rtol 1e-11 over ~5 rad of tumbling stays below 1e-9 relative
  constexpr double kRelativeDriftTol = 1e-9;
  EXPECT_NEAR(kinetic_energy(sys.p, x2) / E0, 1.0, kRelativeDriftTol);
  EXPECT_LT((inertial_angular_momentum(sys.p, x1, x2) - H0).norm() / H0.norm(), kRelativeDriftTol);
}

TEST(Plant, SingularityGuardThrowsWithTimeAndVariable) {
  PlantParams p;
  try {
    check_euler_singularity(p, Vec3d(0, 1.5707963267948966, 0), 1.25);
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_EQ(e.variable(), "theta");
    EXPECT_DOUBLE_EQ(e.time(), 1.25);
    EXPECT_NE(std::string(e.what()).find("t = 1.25"), std::string::npos);
  }
  EXPECT_NO_THROW(check_euler_singularity(p, Vec3d(0, 1.5, 0), 0.0));
}

TEST(Plant, ValidateReportsEveryProblem) {
  PlantParams p;
  p.J = Vec3d(-1, 0.004, std::nan(""));
  p.u_max = Vec3d(0, 0.5, 0.5);
  const Problems ps = p.validate("plant");
  ASSERT_EQ(ps.size(), 3u);
  EXPECT_EQ(ps[0].field, "plant.J[0]");
  EXPECT_EQ(ps[1].field, "plant.J[2]");
  EXPECT_EQ(ps[2].field, "plant.u_max[0]");
}

TEST(Plant, ValidateRejectsUnphysicalInertia) {
  PlantParams p;
  p.J = Vec3d(0.001, 0.001, 0.01);  // Jz > Jx + Jy
  const Problems ps = p.validate("plant");
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_EQ(ps[0].field, "plant.J[2]");
}

}  // namespace
}  // namespace quadcert::model
