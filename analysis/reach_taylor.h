// A Taylor method of order K for the reach engine (docs/proofs/reach.md §3b): Lohner's algorithm on
// an affine set c + Q·R for AUTONOMOUS, input-free systems with a smooth right-hand side (the
// sign/|x|^α terms of the attitude loop are not; they stay with reach()).
//
// One substep of length h from X = c + QR, with B the box step's enclosure of every solution over
// the step (reach_engine.h: box_step):
//   x(h) ∈ Σ_{k≤K} h^k x_[k](c) + h^{K+1} x_[K+1](B) + (Σ_{k≤K} h^k ∂x_[k]/∂x(X))·(x0 − c)
// — x_[k] the Taylor coefficients of the solution through a point (analysis/taylor_series.h; for
// an autonomous field they are functions of the state), the remainder by Lagrange's form at a
// point of the trajectory (which lies in B), the polynomial part by the mean value theorem over the
// convex hull of X. The same with τ ∈ [0, h] in place of h encloses the whole step. The local
// error is O(h^{K+1}); the Jacobian's spread over X enters at second order in the set's size.
#pragma once

#include <vector>

#include "analysis/interval_dual.h"
#include "analysis/reach_engine.h"
#include "analysis/taylor_series.h"

namespace quadcert::analysis {

/// The Taylor coefficients x_[0..K] of the solution of ẋ = f(x) through x0 (coeff[i][k]).
template <class S, class System>
std::vector<std::vector<S>> ode_taylor_coefficients(const System& sys, const std::vector<S>& x0, int K) {
  const std::size_t n = x0.size();
  std::vector<Taylor<S>> x(n), dx(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = Taylor<S>(x0[i]);
  const std::vector<Taylor<S>> w;
  for (int k = 0; k < K; ++k) {
    sys.template rhs<Taylor<S>>(Taylor<S>(0.0), std::span<const Taylor<S>>(x), std::span<const Taylor<S>>(w),
                                std::span<Taylor<S>>(dx));
    for (std::size_t i = 0; i < n; ++i) x[i].c.push_back(dx[i].at(static_cast<std::size_t>(k)) / S(k + 1.0));
  }
  std::vector<std::vector<S>> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = x[i].c;
  return out;
}

/// The tube of the autonomous system `model` (member template rhs, ignoring t and w) of dimension
/// N from X0 by the Taylor method of order `order` (>= 1). `sys` is the same system for the box
/// steps (reach_engine.h; its W must be empty). Same settings and result as reach().
template <int N, class System>
ReachResult reach_taylor(const System& model, const ReachSystem& sys, const IBox& X0, const ReachParams& p, int order) {
  if (!sys.W.empty()) throw InputError("reach.W", std::to_string(sys.W.size()) + " inputs", "the Taylor method takes no inputs");
  if (sys.dim != N) throw InputError("reach.system.dim", std::to_string(sys.dim), "must equal the template dimension");
  if (order < 1 || order > 20) throw InputError("reach.order", std::to_string(order), "must be in [1, 20]");
  AffineSet set = AffineSet::from_box(X0);
  return reach_with(sys, X0, p, [&](double t, double t_next, IBox& over, IBox& end, int& component, std::int64_t& evals) {
    const IBox X = set.hull();
    IBox B, box_end;
    if (!box_step(sys, p, t, t_next, X, B, box_end, evals, component)) return false;
    const Interval h = Interval(t_next) - Interval(t), tau(0.0, h.hi);
    // Coefficients: the remainder's over B, the centre's at c, the Jacobians' over X.
    const auto cB = ode_taylor_coefficients<Interval>(model, std::vector<Interval>(B.begin(), B.end()), order + 1);
    std::vector<Interval> cpt(N);
    for (int i = 0; i < N; ++i) cpt[i] = Interval(set.c[i]);
    const auto cc = ode_taylor_coefficients<Interval>(model, cpt, order);
    std::vector<IDual<N>> xd(N);
    for (int i = 0; i < N; ++i) {
      xd[i] = IDual<N>(X[i]);
      xd[i].d[i] = Interval(1.0);
    }
    const auto cX = ode_taylor_coefficients<IDual<N>>(model, xd, order);
    evals += 3L * order;
    // Powers h^k and τ^k = [0, h^k].
    std::vector<Interval> hk(order + 2), tk(order + 2);
    hk[0] = tk[0] = Interval(1.0);
    for (int k = 1; k <= order + 1; ++k) hk[k] = hk[k - 1] * h, tk[k] = tk[k - 1] * tau;
    IBox C(N), Cover(N);
    std::vector<Interval> A(N * N, Interval(0.0)), Aover(N * N, Interval(0.0));
    for (int i = 0; i < N; ++i) {
      Interval v(0.0), vo(0.0);
      for (int k = 0; k <= order; ++k) v += hk[k] * cc[i][k], vo += tk[k] * cc[i][k];
      C[i] = v + hk[order + 1] * cB[i][order + 1];
      Cover[i] = vo + tk[order + 1] * cB[i][order + 1];
      for (int j = 0; j < N; ++j) {
        Interval a(0.0), ao(0.0);
        for (int k = 0; k <= order; ++k) a += hk[k] * cX[i][k].d[j], ao += tk[k] * cX[i][k].d[j];
        A[i * N + j] = a;
        Aover[i * N + j] = ao;
      }
    }
    // The whole step: Cover + Aover·(x0 − c), x0 − c ∈ Q·R.
    const IBox QR = [&] {
      AffineSet zero = set;
      zero.c.setZero();
      return zero.hull();
    }();
    IBox spread(N, Interval(0.0));
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) spread[i] += Aover[i * N + j] * QR[j];
    component = 0;
    if (!affine_map(set, C, A, /*parallelepiped=*/true)) return false;
    const IBox hull2 = set.hull();
    end.resize(N);
    over.resize(N);
    for (int i = 0; i < N; ++i) {
      const double e_lo = std::max(hull2[i].lo, box_end[i].lo), e_hi = std::min(hull2[i].hi, box_end[i].hi);
      const Interval moved = Cover[i] + spread[i];  // outward rounded, as every bound here
      const double o_lo = std::max(moved.lo, B[i].lo), o_hi = std::min(moved.hi, B[i].hi);
      // Two enclosures of the same solutions intersect; if rounding ever made them touch from
      // the wrong side, the substep is refused (halved) rather than an empty box recorded.
      if (!(e_lo <= e_hi) || !(o_lo <= o_hi)) return false;
      end[i] = Interval(e_lo, e_hi);
      over[i] = Interval(o_lo, o_hi);
    }
    component = -1;
    return true;
  });
}

}  // namespace quadcert::analysis
