#include "model/plant.h"

#include <Eigen/Geometry>
#include <cmath>

#include "common/validate.h"

namespace quadcert::model {

Problems PlantParams::validate(std::string_view prefix) const {
  Problems out;
  check_positive(out, join_field(prefix, "J"), J);
  check_positive(out, join_field(prefix, "u_max"), u_max);
  check_range(out, join_field(prefix, "cos_theta_min"), cos_theta_min, 1e-15, 0.5);
  // Physical inertia satisfies the triangle inequality Ji <= Jj + Jk.
  if ((J.array() > 0).all() && J.allFinite()) {
    for (int i = 0; i < 3; ++i) {
      const double others = J.sum() - J[i];
      if (J[i] > others * (1 + 1e-12))
        out.push_back({index_field(join_field(prefix, "J"), i), format_value(J[i]),
                       "must not exceed the sum of the other two moments (triangle inequality)"});
    }
  }
  return out;
}

double kinetic_energy(const PlantParams& p, const Vec3d& x2) {
  return 0.5 * x2.dot(p.J.cwiseProduct(x2));
}

Vec3d inertial_angular_momentum(const PlantParams& p, const Vec3d& x1, const Vec3d& x2) {
  // ZYX: R = Rz(ψ) Ry(θ) Rx(φ), body -> inertial.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(x1[2], Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(x1[1], Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(x1[0], Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return R * p.J.cwiseProduct(x2);
}

void check_euler_singularity(const PlantParams& p, const Vec3d& x1, double t) {
  // Signed: θ must stay in (−π/2, π/2). A step may jump over the thin band |cos θ| < threshold
  // (θ̇ is finite there); a sign change of cos θ is a crossing of the singularity all the same.
  const double c = std::cos(x1[1]);
  if (!(c >= p.cos_theta_min))
    throw NumericalError("Euler singularity: cos(theta) = " + format_value(c) + " < " +
                             format_value(p.cos_theta_min) + " at t = " + format_value(t) +
                             " s (theta = " + format_value(x1[1]) + " rad)",
                         t, "theta");
}

}  // namespace quadcert::model
