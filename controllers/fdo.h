// The finite-time disturbance observer (FDO), eqs. (30)–(31), MODEL.md §5.
//
//   z_1 = x_2 − \hat x_2                                                      (28)
//   \dot{\hat x}_2 = B(x_2) + G u_1 + \hat d + A_1 |z_1|^{1/2} \circ \tanh(k z_1)   (30)
//   \dot{\hat d} = A_2 \tanh(k z_1)                                            (31)
#pragma once

#include <cmath>
#include <string_view>

#include "common/errors.h"
#include "model/math.h"

namespace quadcert::controllers {

struct FdoParams {
  Vec3d A1{100, 100, 100};  ///< a1 of (30), (rad/s)^(1/2)/s
  Vec3d A2{300, 300, 300};  ///< a2 of (31), rad/s³
  Vec3d k{100, 100, 100};   ///< k of (30)–(31), s/rad
  /// Multiply the d̂ law by |z1|^{1/2} as the printed (46) does (MODEL.md §6). Off: (31).
  bool sqrt_in_dhat = false;
  Problems validate(std::string_view prefix = "observer") const;
};

/// Derivatives of the FDO states for measured x2, the model term B(x2) + G u1 (`model_accel`).
template <class S>
void fdo_rhs(const FdoParams& p, const Vec3<S>& x2, const Vec3<S>& xhat2, const Vec3<S>& dhat,
             const Vec3<S>& model_accel, Vec3<S>& xhat2_dot, Vec3<S>& dhat_dot) {
  using std::abs;
  using std::sqrt;
  using std::tanh;
  for (int j = 0; j < 3; ++j) {
    const S z1 = x2[j] - xhat2[j];
    const S th = tanh(p.k[j] * z1);
    const S root = z1 == S(0) ? S(0) : sqrt(abs(z1));
    xhat2_dot[j] = model_accel[j] + dhat[j] + p.A1[j] * root * th;
    dhat_dot[j] = p.A2[j] * (p.sqrt_in_dhat ? root * th : th);
  }
}

}  // namespace quadcert::controllers
