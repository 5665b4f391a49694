// Validated settling-time bounds from the comparison lemma (docs/proofs/theorem1.md, section 7).
//
// If an absolutely continuous V >= 0 satisfies \dot V \le φ(V) with
//   φ(v) = −h_1 v − h_2 v^{ν} + Δ,   h_1 > 0, h_2 >= 0, 0 < ν < 1, Δ >= 0      (Lemma 4's premise)
// and V(0) <= V_0, then V(t) <= v(t), the solution of \dot v = φ(v), v(0) = V_0 (comparison
// lemma, Khalil, Nonlinear Systems, 3rd ed., Lemma 3.4; φ is locally Lipschitz on v > 0).
// For a target level v_t > v_eq (φ(v_eq) = 0, the equilibrium) v decreases monotonically and
// reaches v_t at
//   T(V_0 \to v_t) = \int_{v_t}^{V_0} \frac{dv}{D(v)},\qquad D(v) = h_1 v + h_2 v^{ν} − Δ,
// and {V <= v_t} is invariant afterwards (φ(v_t) < 0). D is increasing, so on a partition
// v_t = u_0 < u_1 < … < u_N = V_0
//   \sum_i \frac{u_{i+1} − u_i}{D(u_{i+1})} \le T \le \sum_i \frac{u_{i+1} − u_i}{D(u_i)}
// (monotone enclosure of the integrand). The code integrates in s = ln v, where the integrand
// E(v) = v/D(v) = 1/(h_1 + h_2 v^{ν−1} − Δ/v) is bounded (and nearly constant for small v):
//   \sum_i \ln(u_{i+1}/u_i)\,\underline{E}_i \le T \le \sum_i \ln(u_{i+1}/u_i)\,\overline{E}_i,
// with [\underline E_i, \overline E_i] the interval enclosure of E over [u_i, u_{i+1}]; each piece
// takes the tighter of this and the monotone enclosure, and the pieces with the largest gap are
// bisected until the gap of the sum is <= rel_tol (every term in interval arithmetic, the upper
// sum rounded up, the lower down). With Δ = 0 and v_t = 0 the first piece [0, u_1]
// uses D(v) >= h_2 v^ν: ∫_0^{u_1} dv/D <= u_1^{1−ν}/(h_2(1−ν)) (u_1 tiny: this tail is ≈ 1e-6 s);
// the exact value is then the
// finite-time formula of Yu et al. 2005, ln((h_1V_0^{1−ν} + h_2)/h_2)/(h_1(1−ν)).
//
// Exponential phase: for V >= V_θ = Δ/((1−θ)h_1), θ ∈ (0, 1), φ(V) <= −θh_1V − h_2V^ν <= −θh_1V,
// so V reaches v_t >= V_θ within ln(V_0/v_t)/(θh_1).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "common/errors.h"
#include "proofs_numeric/box_prover.h"

namespace quadcert::proofs {

/// \dot v = −h1 v − h2 v^ν + Δ.
struct ComparisonOde {
  double h1 = 1.0;     ///< h1 of (27) / Lemma 4, 1/s
  double h2 = 1.0;     ///< h2 of (27) / Lemma 4 (0: the linear comparison v̇ = −h1v + Δ), V^{1−ν}/s
  double nu = 0.5;     ///< v = (m+n)/(2n) of (27), in (0, 1), 1
  double delta = 0.0;  ///< Δ = sup Ξ of Lemma 4, V/s
  Problems validate(std::string_view prefix) const;
};

struct ComparisonParams {
  int pieces = 2000;        ///< initial pieces, of equal length in ln v, of [v_t, V0], 1
  int max_pieces = 200000;  ///< budget of the adaptive refinement, 1
  double rel_tol = 1e-4;    ///< refine until (upper − lower) <= rel_tol·upper, 1
  Problems validate(std::string_view prefix) const;
};

struct ComparisonBound {
  /// proved: time_upper is a validated bound; kUndecided: not applicable (target <= v_eq, …).
  Evidence evidence = Evidence::kUndecided;
  double v_eq = 0;         ///< an upper bound of the equilibrium level (D(v_eq) >= 0)
  double target = 0;       ///< v_t
  double time_upper = 0;   ///< validated: V(t) <= v_t for all t >= time_upper, s
  double time_lower = 0;   ///< the comparison solution needs at least this long, s (tightness; 0: not computed)
  int pieces = 0;
  std::string message;
};

/// The time for the comparison solution from V0 to reach `target` (validated upper and lower).
ComparisonBound comparison_time(const ComparisonOde& ode, double V0, double target, const ComparisonParams& params);

/// A guaranteed envelope of V(t) for plotting against the simulated V: for each level c in
/// `levels` (each in [target-able range]: above v_eq, below V0) the pair (t_c, c) with
/// t_c = comparison_time(ode, V0, c).time_upper, i.e. V(t) <= c for every t >= t_c. Levels that
/// cannot be reached are left out.
struct EnvelopePoint {
  double t;      ///< s
  double level;  ///< V's bound from t on
};
std::vector<EnvelopePoint> comparison_envelope(const ComparisonOde& ode, double V0, const std::vector<double>& levels,
                                               const ComparisonParams& params);

/// The exponential-phase bound ln(V0/target)/(θh1) (kUndecided when target < Δ/((1−θ)h1)).
ComparisonBound exponential_phase_time(const ComparisonOde& ode, double theta, double V0, double target);

}  // namespace quadcert::proofs
