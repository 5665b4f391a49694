// The quadrotor attitude plant, eqs. (7)–(8) of Zhang, Li, Zhang (2024), MODEL.md §2.
//
//   \dot x_1 = A(x_1)\,x_2                                   (7)
//   \dot x_2 = B(x_2) + G\,u_1 + d,   G = J^{-1}             (8)
//
// The paper prints G = diag(Jx, Jy, Jz); that is dimensionally impossible in (8), so G is the
// input matrix J^{-1} (MODEL.md §2). x1 = [φ θ ψ]ᵀ (rad, ZYX Euler angles), x2 = [p q r]ᵀ
// (rad/s, body rates), u1 the applied torque (N·m), d the total disturbance (rad/s²).
#pragma once

#include <cmath>

#include "common/errors.h"
#include "model/math.h"

namespace quadcert::model {

/// Constant parameters of the plant.
struct PlantParams {
  /// Principal moments of inertia J = diag(Jx, Jy, Jz), kg·m² (the paper's (2) calls it "G"; G = J⁻¹ here).
  Vec3d J{0.004021, 0.004021, 0.006564};
  /// Torque limits u_j,max of the saturation (9), N·m.
  Vec3d u_max{0.5, 0.5, 0.5};
  /// The simulation stops with an error when cos θ falls below this (A(x1) singular), 1.
  double cos_theta_min = 1e-6;

  /// Every problem with field, value and rule (fields prefixed by `prefix`).
  Problems validate(std::string_view prefix = "plant") const;
};

/// The sines and cosines of x1 that A, A⁻¹ and their rates share: computed once per evaluation.
template <class S>
struct EulerTrig {
  S sphi, cphi, stheta, ctheta, ttheta;
  explicit EulerTrig(const Vec3<S>& x1) {
    using std::cos;
    using std::sin;
    sphi = sin(x1[0]);
    cphi = cos(x1[0]);
    stheta = sin(x1[1]);
    ctheta = cos(x1[1]);
    ttheta = stheta / ctheta;
  }
};

/// A(x1) of (7): body rates to Euler-angle rates. Singular at cos θ = 0.
template <class S>
Mat3<S> A(const EulerTrig<S>& c) {
  Mat3<S> a;
  a << S(1), c.sphi * c.ttheta, c.cphi * c.ttheta,  //
      S(0), c.cphi, -c.sphi,                        //
      S(0), c.sphi / c.ctheta, c.cphi / c.ctheta;
  return a;
}
template <class S>
Mat3<S> A(const Vec3<S>& x1) {
  return A(EulerTrig<S>(x1));
}

/// A⁻¹(x1) = [[1, 0, −sinθ], [0, cosφ, sinφ cosθ], [0, −sinφ, cosφ cosθ]] (MODEL.md §2).
template <class S>
Mat3<S> A_inv(const EulerTrig<S>& c) {
  Mat3<S> a;
  a << S(1), S(0), -c.stheta,              //
      S(0), c.cphi, c.sphi * c.ctheta,      //
      S(0), -c.sphi, c.cphi * c.ctheta;
  return a;
}
template <class S>
Mat3<S> A_inv(const Vec3<S>& x1) {
  return A_inv(EulerTrig<S>(x1));
}

/// d/dt A⁻¹(x1) along \dot x_1 = x1dot: \sum_i \partial A^{-1}/\partial x_{1,i}\,\dot x_{1,i}.
template <class S>
Mat3<S> A_inv_dot(const EulerTrig<S>& c, const Vec3<S>& x1dot) {
  const S dphi = x1dot[0], dtheta = x1dot[1];
  Mat3<S> a;
  a << S(0), S(0), -c.ctheta * dtheta,                                              //
      S(0), -c.sphi * dphi, c.cphi * c.ctheta * dphi - c.sphi * c.stheta * dtheta,  //
      S(0), -c.cphi * dphi, -c.sphi * c.ctheta * dphi - c.cphi * c.stheta * dtheta;
  return a;
}
template <class S>
Mat3<S> A_inv_dot(const Vec3<S>& x1, const Vec3<S>& x1dot) {
  return A_inv_dot(EulerTrig<S>(x1), x1dot);
}

/// d/dt A(x1) along \dot x_1 = x1dot (needed by the CCFNTSM baseline, MODEL.md §6).
template <class S>
Mat3<S> A_dot(const EulerTrig<S>& c, const Vec3<S>& x1dot) {
  const S sec = S(1) / c.ctheta;
  const S sec2 = sec * sec;
  const S dphi = x1dot[0], dtheta = x1dot[1];
  const S dsec = c.ttheta * sec;  // d(1/cosθ)/dθ = tanθ/cosθ
  Mat3<S> a;
  a << S(0), c.cphi * c.ttheta * dphi + c.sphi * sec2 * dtheta, -c.sphi * c.ttheta * dphi + c.cphi * sec2 * dtheta,
      S(0), -c.sphi * dphi, -c.cphi * dphi,
      S(0), c.cphi * sec * dphi + c.sphi * dsec * dtheta, -c.sphi * sec * dphi + c.cphi * dsec * dtheta;
  return a;
}
template <class S>
Mat3<S> A_dot(const Vec3<S>& x1, const Vec3<S>& x1dot) {
  return A_dot(EulerTrig<S>(x1), x1dot);
}

/// B(x2) of (8): the gyroscopic term [(Jy−Jz)/Jx qr, (Jz−Jx)/Jy pr, (Jx−Jy)/Jz pq]ᵀ, rad/s².
template <class S>
Vec3<S> B(const Vec3d& J, const Vec3<S>& x2) {
  return Vec3<S>((J[1] - J[2]) / J[0] * x2[1] * x2[2],  //
                 (J[2] - J[0]) / J[1] * x2[0] * x2[2],  //
                 (J[0] - J[1]) / J[2] * x2[0] * x2[1]);
}

/// The right-hand side of (7)–(8) for applied torque u1 and disturbance d.
template <class S>
void plant_rhs(const PlantParams& p, const Vec3<S>& x1, const Vec3<S>& x2, const Vec3<S>& u1,
               const Vec3<S>& d, Vec3<S>& x1dot, Vec3<S>& x2dot) {
  x1dot = A(x1) * x2;
  x2dot = B(p.J, x2) + (u1.array() / p.J.array().template cast<S>()).matrix() + d;
}

/// Rotational kinetic energy ½ x2ᵀ J x2, J (a conserved quantity of torque-free motion).
double kinetic_energy(const PlantParams& p, const Vec3d& x2);

/// Angular momentum in the inertial frame, R(x1) J x2 (ZYX Euler angles), N·m·s.
Vec3d inertial_angular_momentum(const PlantParams& p, const Vec3d& x1, const Vec3d& x2);

/// Throws NumericalError when cos θ < cos_theta_min: A(x1) is singular at cos θ = 0 and the ZYX
/// angles are valid for θ ∈ (−π/2, π/2) (MODEL.md §2).
void check_euler_singularity(const PlantParams& p, const Vec3d& x1, double t);

}  // namespace quadcert::model
