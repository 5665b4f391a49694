// The FDO error system (32)–(33) and V_FDO (35) of Theorem 2 written once for any scalar type
// T (double for sampling, Interval for the proofs of theorem2_proof.h), in the coordinates the
// proofs use (docs/proofs/theorem2.md, step 1 and "Level-set bounds"):
//   w = |z_1|^{1/2} > 0 on the half-plane z_1 > 0; the other half follows by the symmetry
//   V(−z_1, −z_2) = V(z_1, z_2),  \dot V(−z_1, −z_2, −\dot d) = \dot V(z_1, z_2, \dot d)
// (every term of step 1's \dot V is invariant under s → −s, z_2 → −z_2, \dot d → −\dot d).
//   V = P_{11}w^2 − 2a_1 z_2 w + 2z_2^2 = P_{11}(w − \tfrac{a_1}{P_{11}} z_2)^2 + (2 − \tfrac{a_1^2}{P_{11}}) z_2^2
//   \dot V = a_1 r w (2a_2 − P_{11}) + z_2 (P_{11} + (a_1^2 − 4a_2) r) − a_1 z_2^2 / w
//            + \dot d (4 z_2 − 2 a_1 w),        r = \tanh(k w^2)
//   \sup_{|\dot d| \le ϑ} \dot V = … + ϑ |4 z_2 − 2 a_1 w|     (linear in \dot d: exact)
// The constants are converted to T before any arithmetic, so with T = Interval every rounding
// (a1/P11, a1², …) is enclosed.
#pragma once

#include <cmath>

#include "proofs_numeric/interval.h"
#include "proofs_numeric/theorem2.h"

namespace quadcert::proofs {

inline double sqr(double x) { return x * x; }
inline double sign(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

/// V_FDO (35) at z1 = w² > 0 (completed-square form, fewer interval dependencies).
template <class T>
T t2_V_w(double a1, double P11, const T& w, const T& z2) {
  const T A1(a1), P(P11);
  const T q = A1 / P;
  return P * sqr(w - q * z2) + (T(2.0) - A1 * q) * sqr(z2);
}

/// sup over |ḋ| <= ϑ of dV_FDO/dt at z1 = w² > 0 on the true error system (32)–(33).
template <class T>
T t2_Vdot_sup_w(const T2Channel& c, double P11, const T& w, const T& z2) {
  using std::abs;
  using std::tanh;
  const T A1(c.a1), A2(c.a2), P(P11), K(c.k), th(c.vartheta);
  const T r = tanh(K * sqr(w));
  return A1 * r * w * (T(2.0) * A2 - P) + z2 * (P + (A1 * A1 - T(4.0) * A2) * r) - A1 * sqr(z2) / w +
         th * abs(T(4.0) * z2 - T(2.0) * A1 * w);
}

/// The gradient (d/dw, d/dz2) of t2_Vdot_sup_w (w > 0), r_w = 2kw(1 − r²):
///   ∂_w = a1(2a2 − P11)(r + w r_w) + z2(a1² − 4a2) r_w + a1 z2²/w² − 2a1ϑσ,
///   ∂_{z2} = P11 + (a1² − 4a2) r − 2a1 z2/w + 4ϑσ,      σ = sign(4z2 − 2a1w)
/// (|·| is Lipschitz with Clarke gradient [−1, 1] at 0, which sign(Interval) encloses, so the
/// mean-value form stays valid across the kink).
template <class T>
void t2_Vdot_sup_w_grad(const T2Channel& c, double P11, const T& w, const T& z2, T& d_w, T& d_z2) {
  using std::tanh;
  const T A1(c.a1), A2(c.a2), P(P11), K(c.k), th(c.vartheta);
  const T r = tanh(K * sqr(w));
  const T r_w = T(2.0) * K * w * (T(1.0) - sqr(r));
  const T s = sign(T(4.0) * z2 - T(2.0) * A1 * w);
  const T cx = A1 * A1 - T(4.0) * A2;
  d_w = A1 * (T(2.0) * A2 - P) * (r + w * r_w) + z2 * cx * r_w + A1 * sqr(z2) / sqr(w) - T(2.0) * A1 * th * s;
  d_z2 = P + cx * r - T(2.0) * A1 * z2 / w + T(4.0) * th * s;
}

}  // namespace quadcert::proofs
