// The anti-saturation auxiliary system, eqs. (12)–(13), MODEL.md §3.
//
//   \dot\lambda_1 = −K_1\lambda_1 − K_2 |\lambda_1|^{α} \circ \mathrm{sign}(e_1) + b_1 \lambda_2   (12)
//   \dot\lambda_2 = −K_3\lambda_2 − K_4 |\lambda_2|^{α} \circ \mathrm{sign}(e_2) + G\,Δu,  Δu = u_1 − u   (13)
//
// With AuxSign::kSelf, sign(e) is replaced by sign(λ) (the usual sig^α(λ)).
#pragma once

#include "controllers/gains.h"
#include "model/math.h"

namespace quadcert::controllers {

/// The K2 (resp. K4) term |λ|^α ∘ sign(e) of (12) (resp. (13)), or sig^α(λ) for kSelf.
template <class S>
S aux_power_term(const FacmGains& g, const S& lambda, const S& e) {
  return g.aux_sign == AuxSign::kError ? pow_abs_sign(lambda, g.alpha(), e) : sig(lambda, g.alpha());
}

/// λ̇1 of (12).
template <class S>
Vec3<S> lambda1_dot(const FacmGains& g, const Vec3<S>& lambda1, const Vec3<S>& lambda2, const Vec3<S>& e1) {
  Vec3<S> out;
  for (int j = 0; j < 3; ++j)
    out[j] = -g.K1[j] * lambda1[j] - g.K2[j] * aux_power_term(g, lambda1[j], e1[j]) + g.b1[j] * lambda2[j];
  return out;
}

/// λ̇2 of (13); `G_delta_u` is G Δu = J⁻¹ (u1 − u), rad/s².
template <class S>
Vec3<S> lambda2_dot(const FacmGains& g, const Vec3<S>& lambda2, const Vec3<S>& e2, const Vec3<S>& G_delta_u) {
  Vec3<S> out;
  for (int j = 0; j < 3; ++j)
    out[j] = -g.K3[j] * lambda2[j] - g.K4[j] * aux_power_term(g, lambda2[j], e2[j]) + G_delta_u[j];
  return out;
}

}  // namespace quadcert::controllers
