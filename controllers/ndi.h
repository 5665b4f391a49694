// Nonlinear dynamic inversion with the errors (10)–(11), the virtual control (14) and the torque
// law (16) (MODEL.md §3–§4). NDI is this law with λ ≡ 0; FACM/FDOACM add the auxiliary system.
//
//   e_1 = x_1 − x_{1d} − λ_1                                                      (10)
//   e_2 = x_2 − x_{2d} − λ_2                                                      (11)
//   x_{2d} = A^{-1}(x_1)(\dot x_{1d} + \dot λ_1 + r_1),
//   r_1 = −C_1 e_1 − C_2 sig^α(e_1) + K_1 λ_1 + K_2|λ_1|^α∘sign(e_1) − b_1 λ_2       (14)
//   u = G^{-1}(−B(x_2) − \hat d + \dot x_{2d} − C_3 e_2 − C_4 sig^α(e_2))            (16)
//
// Since r1 uses the K2 term of (12), \dot λ_1 + r_1 = −C_1 e_1 − C_2 sig^α(e_1) exactly, so
//   x_{2d} = A^{-1}(x_1) w,   w = \dot x_{1d} − C_1 e_1 − C_2 sig^α(e_1).
// ẋ2d is analytic (chain rule; MODEL.md §4):
//   \dot x_{2d} = \dot{A^{-1}}(x_1) w + A^{-1}(x_1)\dot w,
//   \dot w = \ddot x_{1d} − C_1 \dot e_1 − C_2 α max(|e_1|, ε)^{α−1} \dot e_1,
//   \dot e_1 = A(x_1) x_2 − \dot x_{1d} − \dot λ_1.
// The paper's "ė1 = r1" is *not* assumed: ė1 uses the true A(x1)x2.
#pragma once

#include "controllers/aux_system.h"
#include "controllers/gains.h"
#include "model/plant.h"
#include "model/reference.h"

namespace quadcert::controllers {

/// Everything (14)–(16) computes at one instant.
template <class S>
struct NdiTerms {
  Vec3<S> x1_dot;       ///< A(x1) x2 (7), rad/s
  Vec3<S> e1;           ///< (10), rad
  Vec3<S> lambda1_dot;  ///< (12) (zero without the auxiliary system), rad/s
  Vec3<S> x2d;          ///< virtual control (14), rad/s
  Vec3<S> x2d_dot;      ///< its analytic time derivative, rad/s²
  Vec3<S> e2;           ///< (11), rad/s
  Vec3<S> u;            ///< commanded torque (16), N·m
};

/// x2d of (14) and its analytic derivative. `aux` switches the auxiliary system on.
template <class S>
void virtual_control(const FacmGains& g, const Vec3<S>& x1, const Vec3<S>& x2, const Vec3<S>& lambda1,
                     const Vec3<S>& lambda2, bool aux, const model::ReferenceSample& ref,
                     NdiTerms<S>& out) {
  const double alpha = g.alpha();
  const Vec3<S> x1d = ref.x1d.template cast<S>();
  const Vec3<S> x1d_d = ref.x1d_d.template cast<S>();
  const Vec3<S> x1d_dd = ref.x1d_dd.template cast<S>();
  out.e1 = x1 - x1d - lambda1;
  out.lambda1_dot = aux ? lambda1_dot(g, lambda1, lambda2, out.e1) : Vec3<S>::Zero();
  Vec3<S> w, sig_e1, dsig_e1;
  for (int j = 0; j < 3; ++j) {
    sig_and_dsig(out.e1[j], alpha, g.guard_eps, sig_e1[j], dsig_e1[j]);
    w[j] = x1d_d[j] - g.C1[j] * out.e1[j] - g.C2[j] * sig_e1[j];
  }
  const model::EulerTrig<S> trig(x1);
  const Mat3<S> Ainv = model::A_inv(trig);
  out.x2d = Ainv * w;
  out.x1_dot = model::A(trig) * x2;
  const Vec3<S> e1_dot = out.x1_dot - x1d_d - out.lambda1_dot;
  Vec3<S> w_dot;
  for (int j = 0; j < 3; ++j) w_dot[j] = x1d_dd[j] - g.C1[j] * e1_dot[j] - g.C2[j] * dsig_e1[j] * e1_dot[j];
  out.x2d_dot = model::A_inv_dot(trig, out.x1_dot) * w + Ainv * w_dot;
}

/// The torque (16) for given x2d, ẋ2d (analytic or filtered) and disturbance estimate d̂.
template <class S>
void torque_law(const FacmGains& g, const Vec3d& J, const Vec3<S>& x2, const Vec3<S>& lambda2,
                const Vec3<S>& x2d, const Vec3<S>& x2d_dot, const Vec3<S>& dhat, NdiTerms<S>& out) {
  const double alpha = g.alpha();
  out.e2 = x2 - x2d - lambda2;
  const Vec3<S> b = model::B(J, x2);
  for (int j = 0; j < 3; ++j)
    out.u[j] = J[j] * (-b[j] - dhat[j] + x2d_dot[j] - g.C3[j] * out.e2[j] - g.C4[j] * sig(out.e2[j], alpha));
}

}  // namespace quadcert::controllers
