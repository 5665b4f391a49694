// Truncated Taylor series in a scalar type S (double, proofs::Interval, IDual<N>), for the Taylor
// method of the reach engine (analysis/reach_taylor.h). A series a(τ) = Σ_k a_k τ^k is stored by
// its coefficients; a constant has one. The operations are the standard recurrences of automatic
// differentiation (Griewank & Walther, "Evaluating Derivatives", 2nd ed., §13.2):
//   (ab)_k = Σ_{i≤k} a_i b_{k−i},   (a/b)_k = (a_k − Σ_{1≤i≤k} b_i (a/b)_{k−i}) / b_0,
//   sin/cos: s_k = (1/k) Σ_{1≤j≤k} j a_j c_{k−j},  c_k = −(1/k) Σ_{1≤j≤k} j a_j s_{k−j}.
// With S = Interval every coefficient is an enclosure (each operation is).
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "proofs_numeric/interval.h"

namespace quadcert::analysis {

template <class S>
struct Taylor {
  std::vector<S> c;  ///< coefficients a_0, a_1, …
  Taylor() : c{S(0.0)} {}
  Taylor(double v) requires(!std::is_same_v<S, double>) : c{S(v)} {}  // NOLINT: implicit, as constants mix in
  Taylor(const S& v) : c{v} {}   // NOLINT
  explicit Taylor(std::vector<S> coeffs) : c(std::move(coeffs)) {}
  std::size_t size() const { return c.size(); }
  /// a_k (0 beyond the stored ones).
  S at(std::size_t k) const { return k < c.size() ? c[k] : S(0.0); }
};

namespace taylor_detail {
template <class S>
S scale(const S& a, double k) {
  return a * S(k);
}
}  // namespace taylor_detail

template <class S>
Taylor<S> operator+(const Taylor<S>& a, const Taylor<S>& b) {
  std::vector<S> r(std::max(a.size(), b.size()));
  for (std::size_t k = 0; k < r.size(); ++k) r[k] = a.at(k) + b.at(k);
  return Taylor<S>(std::move(r));
}
template <class S>
Taylor<S> operator-(const Taylor<S>& a, const Taylor<S>& b) {
  std::vector<S> r(std::max(a.size(), b.size()));
  for (std::size_t k = 0; k < r.size(); ++k) r[k] = a.at(k) - b.at(k);
  return Taylor<S>(std::move(r));
}
template <class S>
Taylor<S> operator-(const Taylor<S>& a) {
  std::vector<S> r(a.size());
  for (std::size_t k = 0; k < r.size(); ++k) r[k] = -a.c[k];
  return Taylor<S>(std::move(r));
}
template <class S>
Taylor<S> operator*(const Taylor<S>& a, const Taylor<S>& b) {
  if (a.size() == 1 || b.size() == 1) {  // a constant factor: no convolution
    const Taylor<S>& s = a.size() == 1 ? a : b;
    const Taylor<S>& v = a.size() == 1 ? b : a;
    std::vector<S> r(v.size());
    for (std::size_t k = 0; k < r.size(); ++k) r[k] = s.c[0] * v.c[k];
    return Taylor<S>(std::move(r));
  }
  const std::size_t n = std::max(a.size(), b.size());
  std::vector<S> r(n, S(0.0));
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i <= k; ++i) r[k] = r[k] + a.at(i) * b.at(k - i);
  return Taylor<S>(std::move(r));
}
template <class S>
Taylor<S> operator/(const Taylor<S>& a, const Taylor<S>& b) {
  const std::size_t n = std::max(a.size(), b.size());
  std::vector<S> q(n, S(0.0));
  for (std::size_t k = 0; k < n; ++k) {
    S num = a.at(k);
    for (std::size_t i = 1; i <= k; ++i) num = num - b.at(i) * q[k - i];
    q[k] = num / b.c[0];
  }
  return Taylor<S>(std::move(q));
}
/// sin and cos of a together (their recurrences are coupled).
template <class S>
void sin_cos(const Taylor<S>& a, Taylor<S>& s, Taylor<S>& co) {
  using std::cos;
  using std::sin;
  const std::size_t n = a.size();
  std::vector<S> sv(n, S(0.0)), cv(n, S(0.0));
  sv[0] = sin(a.c[0]);
  cv[0] = cos(a.c[0]);
  for (std::size_t k = 1; k < n; ++k) {
    S ss(0.0), cc(0.0);
    for (std::size_t j = 1; j <= k; ++j) {
      const S ja = taylor_detail::scale(a.c[j], static_cast<double>(j));
      ss = ss + ja * cv[k - j];
      cc = cc + ja * sv[k - j];
    }
    sv[k] = ss / S(static_cast<double>(k));
    cv[k] = -(cc / S(static_cast<double>(k)));
  }
  s = Taylor<S>(std::move(sv));
  co = Taylor<S>(std::move(cv));
}
template <class S>
Taylor<S> sin(const Taylor<S>& a) {
  Taylor<S> s, c;
  sin_cos(a, s, c);
  return s;
}
template <class S>
Taylor<S> cos(const Taylor<S>& a) {
  Taylor<S> s, c;
  sin_cos(a, s, c);
  return c;
}

}  // namespace quadcert::analysis
