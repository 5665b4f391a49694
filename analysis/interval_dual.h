// Forward-mode derivatives in interval arithmetic, for the affine reach method's Jacobian
// (analysis/reach_engine.h: reach_affine). IDual<N> carries an enclosure of a value and of its
// gradient with respect to N seeds; every operation applies the chain rule in interval arithmetic,
// so evaluating a right-hand side template on IDual over a box encloses its Jacobian over that
// box (the inclusion property of each operation carries through the rule).
#pragma once

#include <array>
#include <span>

#include "analysis/reach_engine.h"
#include "proofs_numeric/interval.h"

namespace quadcert::analysis {

template <int N>
struct IDual {
  Interval v;                  ///< the value
  std::array<Interval, N> d{}; ///< ∂v/∂seed_k (zero unless seeded)
  IDual() : v(0.0) { d.fill(Interval(0.0)); }
  IDual(double x) : v(x) { d.fill(Interval(0.0)); }  // NOLINT: implicit, as constants mix in
  IDual(const Interval& x) : v(x) { d.fill(Interval(0.0)); }  // NOLINT
};

template <int N>
IDual<N> operator+(const IDual<N>& a, const IDual<N>& b) {
  IDual<N> r(a.v + b.v);
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] + b.d[k];
  return r;
}
template <int N>
IDual<N> operator-(const IDual<N>& a, const IDual<N>& b) {
  IDual<N> r(a.v - b.v);
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] - b.d[k];
  return r;
}
template <int N>
IDual<N> operator-(const IDual<N>& a) {
  IDual<N> r(-a.v);
  for (int k = 0; k < N; ++k) r.d[k] = -a.d[k];
  return r;
}
template <int N>
IDual<N> operator*(const IDual<N>& a, const IDual<N>& b) {
  IDual<N> r(a.v * b.v);
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
  return r;
}
template <int N>
IDual<N> operator/(const IDual<N>& a, const IDual<N>& b) {
  IDual<N> r(a.v / b.v);
  const Interval b2 = proofs::sqr(b.v);
  for (int k = 0; k < N; ++k) r.d[k] = (a.d[k] * b.v - a.v * b.d[k]) / b2;
  return r;
}
template <int N>
IDual<N> sin(const IDual<N>& a) {
  IDual<N> r(proofs::sin(a.v));
  const Interval c = proofs::cos(a.v);
  for (int k = 0; k < N; ++k) r.d[k] = c * a.d[k];
  return r;
}
template <int N>
IDual<N> cos(const IDual<N>& a) {
  IDual<N> r(proofs::cos(a.v));
  const Interval s = -proofs::sin(a.v);
  for (int k = 0; k < N; ++k) r.d[k] = s * a.d[k];
  return r;
}
template <int N>
IDual<N> tan(const IDual<N>& a) {
  IDual<N> r(proofs::tan(a.v));
  const Interval sec2 = Interval(1.0) + proofs::sqr(r.v);
  for (int k = 0; k < N; ++k) r.d[k] = sec2 * a.d[k];
  return r;
}

/// The Jacobian of a system with a member-template rhs (reach_engine.h: interval_field) by forward
/// derivatives over the box: J(i, j) ⊇ {∂f_i/∂x_j}. N must equal the state dimension.
template <int N, class System>
IntervalJacobian dual_jacobian(const System& sys) {
  return [&sys](const Interval& t, std::span<const Interval> x, std::span<const Interval> w, std::span<Interval> J) {
    std::array<IDual<N>, N> xd, dx;
    for (int i = 0; i < N; ++i) {
      xd[i] = IDual<N>(x[i]);
      xd[i].d[i] = Interval(1.0);
    }
    std::vector<IDual<N>> wd(w.begin(), w.end());
    sys.template rhs<IDual<N>>(IDual<N>(t), std::span<const IDual<N>>(xd), std::span<const IDual<N>>(wd),
                               std::span<IDual<N>>(dx));
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) J[static_cast<std::size_t>(i * N + j)] = dx[i].d[j];
  };
}

}  // namespace quadcert::analysis
