// The CCFNTSM baseline of the paper's reference [46] — a *reconstruction* (MODEL.md §6): the
// formula is not in the paper; this is the standard nonsingular fast terminal sliding mode with a
// continuous reaching law and a super-twisting disturbance observer. Every constant is configurable.
//
//   e = x_1 − x_{1d},  \dot e = A(x_1)x_2 − \dot x_{1d}
//   s = e + β_1 sig^{γ_1}(e) + β_2 sig^{γ_2}(\dot e),     1 < γ_2 < 2,  γ_1 > γ_2
//   \ddot x_1^* = \ddot x_{1d} − \frac{1}{β_2γ_2} sig^{2−γ_2}(\dot e)∘(1 + β_1γ_1|e|^{γ_1−1}) − k_1 s − k_2 sig^ρ(s)
//   u = G^{-1}(A^{-1}(x_1)(\ddot x_1^* − \dot A(x_1)x_2) − B(x_2) − \hat d)
// Super-twisting observer (sign-based, so it chatters by design):
//   \dot{\hat x}_2 = B + G u_1 + \hat d + l_1 L^{1/2} sig^{1/2}(x_2 − \hat x_2),
//   \dot{\hat d} = l_2 L \mathrm{sign}(x_2 − \hat x_2)
#pragma once

#include <cmath>
#include <string_view>

#include "common/errors.h"
#include "model/plant.h"
#include "model/reference.h"

namespace quadcert::controllers {

struct CcfntsmParams {
  Vec3d beta1{1.0, 1.0, 1.0};     ///< β1 of the surface, rad^(1−γ1)
  Vec3d beta2{0.15, 0.15, 0.15};  ///< β2 of the surface, rad^(1−γ2)·s^γ2
  Vec3d gamma1{2.0, 2.0, 2.0};    ///< γ1 > γ2
  Vec3d gamma2{1.5, 1.5, 1.5};    ///< γ2 ∈ (1, 2)
  Vec3d k1{12.0, 12.0, 12.0};     ///< linear reaching gain, 1/s² (tuned: ~1 s settling on Scenario 2)
  Vec3d k2{6.0, 6.0, 6.0};        ///< power reaching gain, rad^(1−ρ)/s²
  double rho = 0.5;               ///< reaching-law power ρ ∈ (0, 1)
  double l1 = 1.5;                ///< super-twisting λ1 (standard 1.5)
  double l2 = 1.1;                ///< super-twisting λ0 (standard 1.1)
  Vec3d L{400, 400, 400};         ///< Lipschitz constant of the observer (bound on |ḋ|), rad/s³
  Problems validate(std::string_view prefix = "ccfntsm") const;
};

/// The CCFNTSM torque and its surface (for recording).
template <class S>
struct CcfntsmTerms {
  Vec3<S> x1_dot; ///< A(x1) x2, rad/s
  Vec3<S> e;     ///< x1 − x1d, rad
  Vec3<S> e_dot; ///< rad/s
  Vec3<S> s;     ///< sliding variable
  Vec3<S> u;     ///< N·m
};

template <class S>
void ccfntsm_law(const CcfntsmParams& p, const Vec3d& J, const Vec3<S>& x1, const Vec3<S>& x2,
                 const model::ReferenceSample& ref, const Vec3<S>& dhat, CcfntsmTerms<S>& out) {
  using std::abs;
  using std::pow;
  const model::EulerTrig<S> trig(x1);
  out.x1_dot = model::A(trig) * x2;
  const Vec3<S>& x1_dot = out.x1_dot;
  out.e = x1 - ref.x1d.template cast<S>();
  out.e_dot = x1_dot - ref.x1d_d.template cast<S>();
  Vec3<S> acc;  // desired Euler-angle acceleration ẍ1*
  for (int j = 0; j < 3; ++j) {
    const S e = out.e[j], ed = out.e_dot[j];
    out.s[j] = e + p.beta1[j] * sig(e, p.gamma1[j]) + p.beta2[j] * sig(ed, p.gamma2[j]);
    const S ae = abs(e);
    const S grow = S(1) + p.beta1[j] * p.gamma1[j] * (ae == S(0) ? S(0) : pow(ae, p.gamma1[j] - 1.0));
    acc[j] = ref.x1d_dd[j] - sig(ed, 2.0 - p.gamma2[j]) * grow / (p.beta2[j] * p.gamma2[j]) -
             p.k1[j] * out.s[j] - p.k2[j] * sig(out.s[j], p.rho);
  }
  const Vec3<S> body_acc = model::A_inv(trig) * (acc - model::A_dot(trig, x1_dot) * x2);
  const Vec3<S> b = model::B(J, x2);
  for (int j = 0; j < 3; ++j) out.u[j] = J[j] * (body_acc[j] - b[j] - dhat[j]);
}

/// Super-twisting observer derivatives; `model_accel` = B(x2) + G u1.
template <class S>
void super_twisting_rhs(const CcfntsmParams& p, const Vec3<S>& x2, const Vec3<S>& xhat2, const Vec3<S>& dhat,
                        const Vec3<S>& model_accel, Vec3<S>& xhat2_dot, Vec3<S>& dhat_dot) {
  using std::sqrt;
  for (int j = 0; j < 3; ++j) {
    const S z = x2[j] - xhat2[j];
    xhat2_dot[j] = model_accel[j] + dhat[j] + p.l1 * sqrt(p.L[j]) * sig(z, 0.5);
    dhat_dot[j] = p.l2 * p.L[j] * sign(z);
  }
}

}  // namespace quadcert::controllers
