// The Fig. 3 comparison (MODEL.md §6): our FDO (46) against the homogeneous observer of the
// paper's reference [31] (eq. (47), a *reconstruction*), both on the scalar plant of [31]'s
// "Example 1":  ẋ = −x + d(t)  ([choice]: the sign of x was lost),  d(t) = 2 sin t + cos 2t.
//
// FDO (46):  \dot{\hat x} = −x + \hat d + a_1|x−\hat x|^{1/2} \tanh(k(x−\hat x)),
//            \dot{\hat d} = a_2 \tanh(k(x−\hat x))  (option: a_2|x−\hat x|^{1/2}\tanh(…), as printed)
// [31] (47): \dot{\hat x}_1 = −x + \hat x_2 + L c_1 ⌈x−\hat x_1⌋^{r_2},
//            \dot{\hat x}_2 = \hat x_3 + L^2 c_2 ⌈·⌋^{r_3},  \dot{\hat x}_3 = \hat x_4 + L^3 c_3 ⌈·⌋^{r_4},
//            \dot{\hat x}_4 = Sat_B(L^4 c_4 ⌈·⌋^{r_5}),   r_i = 1 + (i−1)τ.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "common/errors.h"
#include "model/integrator_params.h"

namespace quadcert::controllers {

struct ScalarExampleParams {
  double x_coeff = -1.0;  ///< the plant ẋ = x_coeff·x + d ([choice]: −1), 1/s
  double x0 = 0.0;        ///< x(0) ([choice]: not given in the paper), 1
  /// d(t) = d_sin·sin(d_sin_omega t) + d_cos·cos(d_cos_omega t) ([choice]: 2 sin t + cos 2t).
  double d_sin = 2.0, d_sin_omega = 1.0, d_cos = 1.0, d_cos_omega = 2.0;
  // FDO (46), Remark 2
  double a1 = 5.0;    ///< a1 of (46)
  double a2 = 20.0;   ///< a2 of (46)
  double k = 200.0;   ///< k of (46)
  bool sqrt_in_dhat = false;  ///< the printed (46) with |x − x̂|^{1/2} in the d̂ law
  // homogeneous observer of [31], (47)
  double tau = -0.1;                       ///< homogeneity degree τ
  std::array<double, 4> c{4.0, 6.0, 4.0, 1.0};  ///< c1..c4
  double L = 5.0;                          ///< gain L
  double B = 50.0;                         ///< saturation level of the last line, Sat_B
  double horizon = 10.0;                   ///< s
  double output_dt = 1e-3;                 ///< s
  model::IntegratorParams integrator{};
  Problems validate(std::string_view prefix = "fig3") const;
};

struct ScalarRecord {
  double t, x, d;
  double dhat_fdo;  ///< FDO (46) estimate of d
  double dhat_hom;  ///< [31]'s estimate x̂2 of d
};

struct ScalarResult {
  bool ok = true;
  std::string message;
  std::vector<ScalarRecord> records;
  model::IntegrationStats stats;
};

/// d(t) of the example and its rate.
double scalar_disturbance(const ScalarExampleParams& p, double t);

/// Simulates plant + both observers (7 states) with the configured integrator.
ScalarResult simulate_fig3(const ScalarExampleParams& p);

}  // namespace quadcert::controllers
