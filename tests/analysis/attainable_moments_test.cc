// Attainable moment set of four thrust-limited rotors at hover (analysis/attainable_moments.h).
#include "analysis/attainable_moments.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace quadcert::analysis {
namespace {

// Symmetric quad-X, T_min = 0, hover at half throttle (m g = 2 T_max). With T_i = T_max/2 + Δ_i,
// ΣΔ = 0, |Δ_i| <= T_max/2, the rows of M and the collective are orthogonal ±1 (Hadamard)
// vectors, and A becomes the octahedron |τx|/(2aT) + |τy|/(2aT) + |τz|/(2cT) <= 1, a = l/√2:
// vertices (±2aT, 0, 0), (0, ±2aT, 0), (0, 0, ±2cT), volume (4/3)(2aT)(2aT)(2cT).
MotorsParams symmetric_x() {
  MotorsParams m;
  m.mixer = "quad_x";
  m.arm_length = 0.25;
  m.yaw_coefficient = 0.02;
  m.thrust_min = 0.0;
  m.thrust_max = 6.0;
  m.gravity = 9.81;
  m.mass = 2 * m.thrust_max / m.gravity;
  return m;
}

constexpr double kTol = 1e-12;  // round-off on O(1) numbers

TEST(AttainableMoments, SymmetricQuadXIsTheClosedFormOctahedron) {
  const MotorsParams m = symmetric_x();
  const Vec3d u_max(0.5, 0.5, 0.05);
  const AttainableSet a = attainable_moments(m, u_max);
  const double T = m.thrust_max, A = 2 * m.arm_length / std::sqrt(2.0) * T, C = 2 * m.yaw_coefficient * T;
  ASSERT_EQ(a.vertices.size(), 6u);
  for (const Vec3d& v : a.vertices) {
    const double s = std::abs(v[0]) / A + std::abs(v[1]) / A + std::abs(v[2]) / C;
    EXPECT_NEAR(s, 1.0, kTol);
    EXPECT_EQ((v.cwiseAbs().array() > 1e-9).count(), 1);  // on an axis
  }
  EXPECT_NEAR(a.volume, 4.0 / 3.0 * A * A * C, kTol * A * A * C);
  EXPECT_NEAR(a.axis_reach[0], A, kTol);
  EXPECT_NEAR(a.axis_reach[1], A, kTol);
  EXPECT_NEAR(a.axis_reach[2], C, kTol);
  EXPECT_NEAR(a.box_scale, 1.0 / (u_max[0] / A + u_max[1] / A + u_max[2] / C), kTol);
  EXPECT_NEAR(a.cube_half_side, 1.0 / (2 / A + 1 / C), kTol);
  // inradius of the octahedron at the origin; a point outside on the roll axis
  EXPECT_NEAR(signed_distance(a, Vec3d::Zero()), 1.0 / std::sqrt(2 / (A * A) + 1 / (C * C)), kTol);
  EXPECT_LT(signed_distance(a, Vec3d(1.1 * A, 0, 0)), 0.0);
  EXPECT_GT(signed_distance(a, Vec3d(0.9 * A, 0, 0)), 0.0);
}

TEST(AttainableMoments, QuadPlusRollReachIsArmTimesThrust) {
  MotorsParams m = symmetric_x();
  m.mixer = "quad_plus";
  const AttainableSet a = attainable_moments(m, Vec3d::Constant(0.1));
  // τx = −l(T3 − T4) with T1 = T2 and T1 + T2 = T3 + T4 = T_max (no pitch, no yaw): reach l T_max
  EXPECT_NEAR(a.axis_reach[0], m.arm_length * m.thrust_max, kTol);
  EXPECT_NEAR(a.axis_reach[1], m.arm_length * m.thrust_max, kTol);
  EXPECT_NEAR(a.axis_reach[2], 2 * m.yaw_coefficient * m.thrust_max, kTol);
}

TEST(AttainableMoments, TorqueDistanceAlongARampCrossesAtTheVertex) {
  const MotorsParams m = symmetric_x();
  const AttainableSet a = attainable_moments(m, Vec3d::Constant(0.1));
  const double A = a.axis_reach[0];
  std::vector<controllers::Record> rec(11);
  for (int i = 0; i <= 10; ++i) {
    rec[static_cast<std::size_t>(i)].t = 0.1 * i;
    rec[static_cast<std::size_t>(i)].u1 = Vec3d(2 * A * 0.1 * i, 0, 0);  // crosses ∂A at t = 0.5
  }
  const TorqueDistance d = torque_distance(a, rec);
  EXPECT_NEAR(d.time_outside, 0.5, kTol);  // linear interpolation of a linear distance: exact but for round-off
  EXPECT_EQ(d.time_of_min, 1.0);
  EXPECT_LT(d.min_distance, 0.0);
  EXPECT_EQ(d.distance.size(), 11u);
}

TEST(AttainableMoments, CrazyflieCannotProduceThePapersBox) {
  const MotorsParams cf;  // defaults: configs/airframes/crazyflie21.yaml
  const AttainableSet a = attainable_moments(cf, Vec3d::Constant(0.5));
  std::printf("Crazyflie 2.1: volume %.4g (N m)^3, reach (%.4g, %.4g, %.4g) N m, box scale vs 0.5 N m: %.4g\n", a.volume,
              a.axis_reach[0], a.axis_reach[1], a.axis_reach[2], a.box_scale);
  EXPECT_LT(a.box_scale, 0.05);
  EXPECT_GT(a.box_scale, 0.0);
}

TEST(AttainableMoments, ValidateReportsEveryProblemAtOnce) {
  MotorsParams m;
  m.mixer = "hexa";
  m.arm_length = -0.1;
  m.thrust_min = 2.0;
  m.thrust_max = 1.0;
  const Problems pr = m.validate();
  auto has = [&](const std::string& f) {
    for (const auto& p : pr)
      if (p.field == f) return true;
    return false;
  };
  EXPECT_TRUE(has("motors.mixer"));
  EXPECT_TRUE(has("motors.arm_length"));
  EXPECT_TRUE(has("motors.thrust_min"));
  EXPECT_THROW(attainable_moments(m, Vec3d::Constant(0.1)), InputError);
}

}  // namespace
}  // namespace quadcert::analysis
