// Lemmas 1–5 of the paper (Section 2), as numeric functions: each returns the two sides of the
// inequality the lemma states, so tests can spot-check them on random inputs and the theorem
// checks can use the bounds (Lemma 4 gives the practical finite-time settling bound, Lemma 5
// the finite-time bound).
#pragma once

#include <span>

namespace quadcert::proofs {

/// Both sides of an inequality lhs <= rhs.
struct Sides {
  double lhs;
  double rhs;
};

/// Lemma 1 (1), 0 < v1 <= 1:
///   \f$(\sum_i |g_i|)^{v_1} \le \sum_i |g_i|^{v_1} \le n^{1-v_1}(\sum_i |g_i|)^{v_1}\f$.
/// Returns {left, middle} (first) and {middle, right} (second).
Sides lemma1_sub_lower(std::span<const double> g, double v1);
Sides lemma1_sub_upper(std::span<const double> g, double v1);
/// Lemma 1 (2), v2 > 1:
///   \f$\sum_i |g_i|^{v_2} \le (\sum_i |g_i|)^{v_2} \le n^{v_2-1}\sum_i |g_i|^{v_2}\f$.
Sides lemma1_super_lower(std::span<const double> g, double v2);
Sides lemma1_super_upper(std::span<const double> g, double v2);

/// Lemma 2 (Young), \f$(p̃-1)(q̃-1) = 1\f$, ξ > 0:
///   \f$|a b| \le \frac{ξ^{p̃}}{p̃}|a|^{p̃} + \frac{1}{q̃ ξ^{q̃}}|b|^{q̃}\f$.
Sides lemma2_young(double a, double b, double xi, double p);

/// Lemma 3 (weighted Young), ζ1, ζ2, ζ3 > 0:
///   \f$|φ|^{ζ_1}|γ|^{ζ_2} \le \frac{ζ_1}{ζ_1+ζ_2} ζ_3 |φ|^{ζ_1+ζ_2}
///       + \frac{ζ_2}{ζ_1+ζ_2} ζ_3^{-ζ_1/ζ_2} |γ|^{ζ_1+ζ_2}\f$.
Sides lemma3(double phi, double gamma, double z1, double z2, double z3);

/// The practical finite-time bound of Lemma 4 in the standard form of MODEL.md §8: if
///   \f$\dot V \le -h_1 V - h_2 V^{v} + Δ\f$, h1, h2 > 0, 0 < v < 1, Δ >= 0,
/// then for θ ∈ (0, 1) V reaches
///   \f$\{V \le V_{res}\},\ V_{res} = \min(Δ/((1-θ)h_1),\ (Δ/((1-θ)h_2))^{1/v})\f$ within
///   \f$T \le \max\{\frac{\ln((θh_1V_0^{1-v}+h_2)/h_2)}{θh_1(1-v)},
///                 \frac{\ln((h_1V_0^{1-v}+θh_2)/(θh_2))}{h_1(1-v)}\}\f$
/// (Δ = 0: the finite-time bound of Yu et al. 2005; then V_res = 0 and the first term is used
/// with θ = 1, i.e. T = ln((h1 V0^{1−v} + h2)/h2)/(h1(1−v))).
struct PracticalBound {
  bool applicable = false;  ///< h1 > 0, h2 > 0, 0 < v < 1, Δ >= 0, 0 < θ < 1
  double residual = 0.0;    ///< V_res
  double time = 0.0;        ///< T, s (0 when V0 <= V_res)
  /// The max{…} of T evaluated at V0 even when V0 <= V_res (what an optimiser of the free
  /// constants must see: with `time` it would jump to 0 exactly where the bound turns vacuous).
  double time_formula = 0.0;
};
PracticalBound lemma4_bound(double h1, double h2, double v, double delta, double theta, double V0);

/// Lemma 5: \f$\dot V \le -γ V^{p}\f$, γ > 0, 0 < p < 1 ⇒ V = 0 after
///   \f$T \le \frac{V_0^{1-p}}{γ(1-p)}\f$.
double lemma5_time(double gamma, double p, double V0);

}  // namespace quadcert::proofs
