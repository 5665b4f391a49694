// Small vector types and the signed power of the paper's Notation (MODEL.md §1).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace quadcert {

template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;
using Vec3d = Vec3<double>;
using Mat3d = Mat3<double>;

/// Channel names in the paper's order j ∈ {p, q, r} (roll, pitch, yaw).
inline constexpr const char* kChannel[3] = {"p", "q", "r"};
/// Euler-angle names of x1 = [φ θ ψ]ᵀ.
inline constexpr const char* kAngle[3] = {"phi", "theta", "psi"};

/// sign(v) ∈ {-1, 0, 1}.
template <class S>
inline double sign(const S& v) {
  return v > S(0) ? 1.0 : (v < S(0) ? -1.0 : 0.0);
}

/// Signed power \f$\mathrm{sig}^a(v) = |v|^a\,\mathrm{sign}(v)\f$ (MODEL.md §1), a > 0.
template <class S>
inline S sig(const S& v, double a) {
  using std::abs;
  using std::pow;
  if (v == S(0)) return S(0);
  return pow(abs(v), a) * sign(v);
}

/// \f$|a|^{\alpha}\,\mathrm{sign}(b)\f$: Definition 1 of the paper, one channel.
template <class S>
inline S pow_abs_sign(const S& a, double alpha, const S& b) {
  using std::abs;
  using std::pow;
  if (a == S(0)) return S(0);
  return pow(abs(a), alpha) * sign(b);
}

/// Elementwise sig^a on a 3-vector.
template <class S>
inline Vec3<S> sig(const Vec3<S>& v, double a) {
  return Vec3<S>(sig(v[0], a), sig(v[1], a), sig(v[2], a));
}

/// \f$\frac{d}{dv}\,\mathrm{sig}^a(v) = a\,\max(|v|,\varepsilon)^{a-1}\f$ — the guarded
/// derivative used for the analytic ẋ2d (MODEL.md §4). For a < 1 the true derivative is
/// infinite at v = 0; the guard ε bounds it (docs/DESIGN.md, "guard ε").
template <class S>
inline S dsig(const S& v, double a, double eps) {
  using std::abs;
  using std::pow;
  S m = abs(v);
  if (m < S(eps)) m = S(eps);
  return a * pow(m, a - 1.0);
}

/// sig^a(v) and its guarded derivative a·max(|v|, ε)^{a−1} with one pow() call.
template <class S>
inline void sig_and_dsig(const S& v, double a, double eps, S& s, S& ds) {
  using std::abs;
  using std::pow;
  const S m = abs(v);
  if (m < S(eps)) {
    s = m == S(0) ? S(0) : pow(m, a) * sign(v);
    ds = S(a * std::pow(eps, a - 1.0));
    return;
  }
  const S pa = pow(m, a);
  s = pa * sign(v);
  ds = a * pa / m;
}

/// True when every entry is finite.
template <class Derived>
inline bool all_finite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}

}  // namespace quadcert
