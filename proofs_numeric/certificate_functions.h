// The smooth quantities of the sound certificate as templates on the scalar type, so that one
// formula gives both the certificate's double value and its exact derivative (`quadcert tune`,
// analysis/tune.h: Stage 1 hands Ipopt these functions' gradients from forward-mode AD).
//
// T is `double` or `Eigen::AutoDiffScalar<Eigen::VectorXd>` (<unsupported/Eigen/AutoDiff>, which
// the caller includes; this header does not need it). Every function evaluates the same
// operations in the same order as the double code it mirrors (theorem1.cc's
// t1_sound_coefficients, sym2.h's Sym2, theorem2.cc's t2_Pi / t2_min_eig_on / t2_sound), so with
// T = double the values are those of the certificate itself, bitwise on IEEE hardware without
// fused multiply-add contraction (tests/proofs_numeric/certificate_functions_test.cc checks it
// to 1e-12 relative).
//
// Non-smooth spots. Where the double code takes max(0, ·) or max(|·|, |·|) (c_s, c_x of Theorem
// 2's boundary layer) the template takes the same branch, chosen by value: the function is
// piecewise smooth and the derivative returned is that of the active piece (as Eigen's own
// AutoDiffScalar min/max/abs do). λmin, λmax of a 2×2 symmetric matrix are smooth except where
// the two eigenvalues coincide (b = 0 and a = d), where the derivative returned is 0 for the
// square-root term (a sub-gradient-like choice; a set of measure zero never met by the
// certificate's matrices, whose diagonals differ by orders of magnitude).
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

namespace quadcert::proofs::smooth {

namespace detail {

/// The value of a scalar (double or AutoDiffScalar): used to choose branches.
template <class T>
double value_of(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(x);
  } else {
    return static_cast<double>(x.value());
  }
}

/// std::hypot(x, y) with its derivative (x dx + y dy)/hypot(x, y) (0 at x = y = 0). Eigen's
/// AutoDiff module has no hypot; the value is std::hypot's so that the double results match.
template <class T>
T hypot_of(const T& x, const T& y) {
  if constexpr (std::is_arithmetic_v<T>) {
    return std::hypot(x, y);
  } else {
    const double xv = value_of(x), yv = value_of(y);
    const double h = std::hypot(xv, yv);
    const double ih = h > 0 ? 1.0 / h : 0.0;
    T out(h);
    if (x.derivatives().size() == 0)
      out.derivatives() = y.derivatives() * (yv * ih);
    else if (y.derivatives().size() == 0)
      out.derivatives() = x.derivatives() * (xv * ih);
    else
      out.derivatives() = x.derivatives() * (xv * ih) + y.derivatives() * (yv * ih);
    return out;
  }
}

/// std::atanh(x) with its derivative 1/(1 − x²) (Eigen's AutoDiff module has no atanh).
template <class T>
T atanh_of(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return std::atanh(x);
  } else {
    const double xv = value_of(x);
    T out(std::atanh(xv));
    out.derivatives() = x.derivatives() * (1.0 / (1.0 - xv * xv));
    return out;
  }
}

/// std::max(a, b) with the branch chosen by value: b when a < b, else a (std::max's rule, so
/// ties give the same value as the double code).
template <class T>
T max_by_value(const T& a, const T& b) {
  return value_of(a) < value_of(b) ? b : a;
}

}  // namespace detail

/// One channel's gains of (12)–(16) (c1 = C1[j], …), as proofs::ChannelGains.
template <class T>
struct ChannelGainsT {
  T c1, c2, c3, c4, k1, k2, k3, k4, b1;
};

/// The free constants of the sound Theorem-1 form (proofs::T1Constants): Young weights ω1, ωb,
/// ω3, ωc, ωl, ωz and Lemma-3 constants d31, d32.
template <class T>
struct T1ConstantsT {
  T w1, wb, w3, wc, wl, wz, d31, d32;
};

/// The four entries of channel j's sound Theorem-1 form, whose minima are the rows T1s.h1 and
/// T1s.h2: {h1_e1, h1_e2, h2_e1, h2_e2}, the h2 entries before the factor 2^v, exactly as
/// proofs::t1_sound_coefficients computes them (docs/proofs/theorem1.md §3, the sound
/// replacement of (27); `a` = ‖A(x1)‖₂ bound on |θ| <= θ̄, proofs::a_norm(θ̄); `with_z`: the law
/// uses an estimate d̂ ≠ d, which adds the Young term ωz of e2ᵀz):
/// \f[
///   h_{1,e1} = 2c_1 - k_1^2ω_1 - b_1^2ω_b - aω_c - aω_l,\qquad
///   h_{1,e2} = 2c_3 - k_3^2ω_3 - a/ω_c - [\text{with\_z}]\,ω_z,
/// \f]
/// \f[
///   h_{2,e1} = c_2 - k_2\frac{n}{m+n}d_{31}^{-m/n},\qquad
///   h_{2,e2} = c_4 - k_4\frac{n}{m+n}d_{32}^{-m/n},
/// \f]
/// so that h_1^s = min_j min{h_{1,e1}, h_{1,e2}} and h_2^s = 2^{(m+n)/(2n)} min_j min{h_{2,e1},
/// h_{2,e2}} of \dot V \le -h_1^s V - h_2^s V^{(m+n)/(2n)} + Ξ^s. Each entry is smooth (a
/// polynomial in the gains, a rational / power function of the constants > 0); the min is left
/// to the caller (one constraint per entry keeps the tune problem smooth).
template <class T>
std::array<T, 4> t1s_entries(const ChannelGainsT<T>& g, int m, int n, const T1ConstantsT<T>& k, double a,
                             bool with_z) {
  using std::pow;
  T h1_e1 = 2.0 * g.c1 - g.k1 * g.k1 * k.w1 - g.b1 * g.b1 * k.wb - a * k.wc - a * k.wl;
  T h1_e2 = 2.0 * g.c3 - g.k3 * g.k3 * k.w3 - a / k.wc;
  if (with_z) h1_e2 = h1_e2 - k.wz;  // the double code subtracts 0.0 otherwise: the same value
  // Lemma-3 entries of (23)–(26): mn = m/n, w = n/(m+n), as theorem1.cc's lemma3_entries.
  const double mn = static_cast<double>(m) / n, w = static_cast<double>(n) / (m + n);
  const T h2_e1 = g.c2 - g.k2 * w * pow(k.d31, -mn);
  const T h2_e2 = g.c4 - g.k4 * w * pow(k.d32, -mn);
  return {h1_e1, h1_e2, h2_e1, h2_e2};
}

/// λmax of the symmetric matrix [[a, b], [b, d]] (closed form, as Sym2::lambda_max):
/// \f[ λ_{max} = \tfrac{a+d}{2} + \sqrt{\left(\tfrac{a-d}{2}\right)^2 + b^2}. \f]
template <class T>
T sym2_lambda_max(const T& a, const T& b, const T& d) {
  const T half_diff = 0.5 * (a - d);
  return 0.5 * (a + d) + detail::hypot_of(half_diff, b);
}

/// λmin of [[a, b], [b, d]] (closed form, as Sym2::lambda_min): (a+d)/2 − √(((a−d)/2)² + b²),
/// computed as det/λmax = (ad − b²)/λmax when |λmin| < 10⁻³ λmax (no cancellation near a
/// singular matrix). Both branches are the same analytic function, so the switch between them
/// is not a kink: the derivative is continuous across it.
template <class T>
T sym2_lambda_min(const T& a, const T& b, const T& d) {
  using std::abs;
  const T half_sum = 0.5 * (a + d);
  const T half_diff = 0.5 * (a - d);
  const T root = detail::hypot_of(half_diff, b);
  const T hi = half_sum + root;
  const T lo = half_sum - root;
  const double hv = detail::value_of(hi);
  if (hv > 0 && std::abs(detail::value_of(lo)) < 1e-3 * hv) {
    const T det = a * d - b * b;
    return det / hi;
  }
  return lo;
}

/// det P of (35), P = [[P_{11}, −a_1], [−a_1, 2]]: \f$ \det P = 2P_{11} - a_1^2 \f$ (P ≻ 0 ⇔ det P
/// > 0, row T2s.P), evaluated as Sym2::det, P11·2 − (−a1)(−a1).
template <class T>
T t2s_det_P(const T& a1, const T& P11) {
  return P11 * 2.0 - a1 * a1;
}

/// λmin(P) of (35) (P as in t2s_det_P).
template <class T>
T t2s_P_lambda_min(const T& a1, const T& P11) {
  return sym2_lambda_min(P11, T(-a1), T(2.0));
}

/// λmax(P) of (35); γ of the sound (44) is π0/λmax(P)^{1/2} (theorem2.h).
template <class T>
T t2s_P_lambda_max(const T& a1, const T& P11) {
  return sym2_lambda_max(P11, T(-a1), T(2.0));
}

/// The four λmin of the sound Π_s of (34) restricted to one sign of its cross term, at the ends of
/// [r0, 1], in the order {(+, r0), (+, 1), (−, r0), (−, 1)}:
/// \f[
///   M_s(r) = \begin{bmatrix} a_1 r P_{11} - 2a_1a_2 r - 2a_1ϑ & β_s(r) \\ β_s(r) & a_1 \end{bmatrix},\quad
///   β_s(r) = -\tfrac12\big(s\,ℓ(r) + 4ϑ\big),\qquad
///   ℓ(r) = P_{11} + (a_1^2 - 4a_2) r,\quad s \in \{+1, -1\},
/// \f]
/// the same diagonal as theorem2.cc's t2_Pi(c, P11, r, /*sound=*/true), whose off-diagonal is
/// −½(|ℓ(r)| + 4ϑ) (docs/proofs/theorem2.md, steps 1 and 3).
///
/// Why their minimum is the row T2s.Pi, π0 = min_{r∈[r0,1]} λmin(Π_s(r)) =
/// proofs::t2_min_eig_on(c, P11, r0, 1, /*sound=*/true), with no max and no abs left:
///  1. |x| + 4ϑ = max_s |s x + 4ϑ| for ϑ >= 0 (the sign s = sign x attains it, the other gives
///     |−|x| + 4ϑ| <= |x| + 4ϑ).
///  2. For a fixed diagonal, λmin([[p, b], [b, q]]) = (p+q)/2 − √(((p−q)/2)² + b²) decreases in
///     |b|; so by 1., λmin(Π_s(r)) = min_s λmin(M_s(r)).
///  3. Each M_s(r) is affine in r, and λmin of an affine matrix function is concave (a minimum of
///     the linear functions r ↦ uᵀM_s(r)u over unit u); a concave function on [r0, 1] has its
///     minimum at an end, so min_{r∈[r0,1]} λmin(M_s(r)) = min(λmin M_s(r0), λmin M_s(1)).
///  Hence π0 = min_s min_r λmin(M_s(r)) = the minimum of the four entries. Each entry is a
///  smooth function of (a1, a2, P11, r0) (λmin of a 2×2 symmetric matrix with distinct
///  eigenvalues), so "π0 >= margin" becomes four smooth constraints. The active-sign entries at
///  r0 and 1 are computed with exactly t2_Pi's operations (s·ℓ = |ℓ| exactly for the sign of ℓ).
template <class T>
std::array<T, 4> t2s_pi_lambda_mins(const T& a1, const T& a2, double vartheta, const T& P11, const T& r0) {
  const auto entry = [&](double s, const T& r) {
    // Operation order of t2_Pi: a1·r·P11 − 2·a1·a2·r − 2·a1·ϑ and P11 + (a1² − 4a2)·r.
    const T pi11 = a1 * r * P11 - 2.0 * a1 * a2 * r - 2.0 * a1 * vartheta;
    const T ell = P11 + (a1 * a1 - 4.0 * a2) * r;
    const T off = s * ell + 4.0 * vartheta;
    const T b = -0.5 * off;
    return sym2_lambda_min(pi11, b, a1);
  };
  const T one(1.0);
  return {entry(+1.0, r0), entry(+1.0, one), entry(-1.0, r0), entry(-1.0, one)};
}

/// The sound Theorem-2 ultimate bound (theorem2.h's header comment, docs/proofs/theorem2.md
/// steps 4–6), for a given rate constant g.
template <class T>
struct T2sBoundT {
  T delta;     ///< δ = atanh(r0)/k, the boundary layer |z1| < δ, rad/s
  T c_s;       ///< c_s = 2a1ϑ + a1 r0 max(0, 2a2 − P11)
  T c_x;       ///< c_x = max(|P11|, |P11 + (a1² − 4a2) r0|) + 4ϑ
  T rho;       ///< ρ: V̇ <= −γV^{1/2} for |z2| >= ρ δ^{1/2} inside the layer
  T V_b;       ///< V_b = δ(P11 + 2a1ρ + 2ρ²), the level set reached
  T z2_bound;  ///< |z2| = |d − d̂| <= (V_b P11/det P)^{1/2} on {V <= V_b}, rad/s²
  T z1_bound;  ///< |z1| <= 2V_b/det P on {V <= V_b}, rad/s
};

/// The sound replacement of (44): with π0 = min_{r∈[r0,1]} λmin(Π_s(r)) > 0 (t2s_pi_lambda_mins)
/// and γ = π0/λmax(P)^{1/2}, \dot V \le -γV^{1/2} holds wherever V \ge V_b, where (g = γ
/// λmax(P)^{1/2} >= 0, which is π0 itself for the γ of t2_sound)
/// \f[
///   δ = \frac{\operatorname{atanh} r_0}{k},\quad
///   c_s = 2a_1ϑ + a_1 r_0 \max(0, 2a_2 - P_{11}),\quad
///   c_x = \max(|P_{11}|, |P_{11} + (a_1^2 - 4a_2) r_0|) + 4ϑ,
/// \f]
/// \f[
///   ρ = \frac{(c_x + g) + \sqrt{(c_x + g)^2 + 4a_1(c_s + g)}}{2a_1},\quad
///   V_b = δ(P_{11} + 2a_1ρ + 2ρ^2),
/// \f]
/// \f[
///   |z_2| \le \sqrt{V_b P_{11}/\det P},\qquad |z_1| \le 2V_b/\det P \quad\text{on } \{V \le V_b\},
///   \qquad \det P = 2P_{11} - a_1^2 \text{ of (35)}.
/// \f]
/// The same operations in the same order as proofs::t2_sound (theorem2.cc), which also requires
/// P ≻ 0, r0 ∈ (0, 1) and π0 > 0 (the caller's constraints; not checked here). c_s and c_x are
/// piecewise smooth: the branch of each max is chosen by value, and the derivative is the
/// active piece's (c_s switches at P11 = 2a2, c_x where |P11| = |P11 + (a1² − 4a2) r0|).
template <class T>
T2sBoundT<T> t2s_ultimate_bound(const T& a1, const T& a2, const T& k, double vartheta, const T& P11, const T& r0,
                                const T& g) {
  using std::abs;
  using std::sqrt;
  T2sBoundT<T> out;
  out.delta = detail::atanh_of(r0) / k;
  const T slack = 2.0 * a2 - P11;
  const T slack_pos = detail::max_by_value(T(0.0), slack);
  out.c_s = 2.0 * a1 * vartheta + a1 * r0 * slack_pos;
  const T ell0 = P11 + (a1 * a1 - 4.0 * a2) * r0;
  const T abs_P11 = abs(P11);
  const T abs_ell0 = abs(ell0);
  out.c_x = detail::max_by_value(abs_P11, abs_ell0) + 4.0 * vartheta;
  const T cxg = out.c_x + g;
  const T csg = out.c_s + g;
  const T disc = cxg * cxg + 4.0 * a1 * csg;
  out.rho = (cxg + sqrt(disc)) / (2.0 * a1);
  out.V_b = out.delta * (P11 + 2.0 * a1 * out.rho + 2.0 * out.rho * out.rho);
  const T det = t2s_det_P(a1, P11);
  const T z2sq = out.V_b * P11 / det;
  out.z2_bound = sqrt(z2sq);
  out.z1_bound = 2.0 * out.V_b / det;
  return out;
}

}  // namespace quadcert::proofs::smooth
