// Theorem 2 of the paper (finite-time disturbance observer), MODEL.md §8, per channel.
//
//   V_{FDO} = Ψ^T P Ψ,  Ψ = [sig^{1/2}(z_1), z_2]^T,  P = [[P_{11}, −a_1], [−a_1, 2]]          (35)
//   Π(r) = [[a_1 r P_{11} − 2a_1a_2 r − 2a_1ϑ,  −½(P_{11} + a_1^2 r + 4a_2 r + 4ϑ)],
//           [−½(P_{11} + a_1^2 r + 4a_2 r + 4ϑ),  a_1]],   r = tanh(k|z_1|)               (34)
//   \dot V_{FDO} \le −\frac{λ_{min}(Π) λ_{min}(P)^{1/2}}{λ_{max}(P)} V_{FDO}^{1/2}          (44)
//   T \le \frac{2λ_{max}(P)}{λ_{min}(Π)λ_{min}(P)^{1/2}} V_{FDO}(0)^{1/2}                     (45)
// (printed (44)–(45): λmin(P) in place of λmin(P)^{1/2}.)
// The exact derivative (docs/proofs/theorem2.md, step 1) has the cross coefficient
// P11 + (a1² − 4a2) r; the printed Π bounds it by the triangle inequality. The sound form
// Π_s(r) uses |P11 + (a1² − 4a2) r| + 4ϑ. Since Π(r) is affine in r (Π_s piecewise affine),
// {r : Π(r) ≻ 0} is an interval and λmin(Π(r)) is concave on each affine piece — so its
// minimum over an interval is at the piece endpoints (exact, no sampling).
// At r → 0, det Π → −2a1²ϑ − (P11/2 + 2ϑ)² < 0 for every P11: the printed condition "Π ≻ 0 for
// r ∈ (0, 1)" cannot hold; it holds only for r ≥ r_lo, i.e. |z1| ≥ atanh(r_lo)/k.
// Sound replacement (practical finite time, docs/proofs/theorem2.md): with r0 ∈ (r_lo, 1),
// δ = atanh(r0)/k, π0 = min_{r∈[r0,1]} λmin(Π_s(r)) > 0, γ = π0/λmax(P)^{1/2} (sharper than the
// paper's π0 λmin(P)^{1/2}/λmax(P), docs/proofs/theorem2.md step 4):
//   \dot V \le −γ V^{1/2} whenever V \ge V_b = δ(P_{11} + 2a_1ρ + 2ρ^2)  (= max of V on |z1| <= δ, |z2| <= ρ√δ),
//   ρ = \frac{(c_x + g) + \sqrt{(c_x+g)^2 + 4a_1(c_s+g)}}{2a_1},  g = γλ_{max}(P)^{1/2},
//   c_s = 2a_1ϑ + a_1 r_0 \max(0, 2a_2 − P_{11}),  c_x = \max(|P_{11}|, |P_{11} + (a_1^2−4a_2)r_0|) + 4ϑ,
// so V reaches {V ≤ V_b} within T_s = 2(V_0^{1/2} − V_b^{1/2})/γ and stays; there
// |z2| ≤ (V_b (P^{-1})_{22})^{1/2} = (V_b P11/det P)^{1/2},  |z1| ≤ V_b (P^{-1})_{11} = 2V_b/det P.
#pragma once

#include <string>
#include <vector>

#include "proofs_numeric/sym2.h"

namespace quadcert::proofs {

/// One channel of the FDO (30)–(31) and Assumption 1.
struct T2Channel {
  double a1 = 100;      ///< a1 of (30), (rad/s)^(1/2)/s
  double a2 = 300;      ///< a2 of (31), rad/s³
  double k = 100;       ///< k of (30)–(31), s/rad
  double vartheta = 0;  ///< ϑ of Assumption 1, |ḋ| <= ϑ, rad/s³
};

/// P of (35).
Sym2 t2_P(double a1, double P11);
/// Π(r) of (34) (sound = false) or Π_s(r) (sound = true).
Sym2 t2_Pi(const T2Channel& c, double P11, double r, bool sound);

struct RInterval {
  bool empty = true;
  double lo = 0.0, hi = 0.0;  ///< Π(r) ≻ 0 for r ∈ (lo, hi) ∩ (0, 1)
};
/// {r ∈ (0, 1) : Π(r) ≻ 0}, exactly (roots of the quadratic det Π(r)).
RInterval t2_pd_interval(const T2Channel& c, double P11, bool sound);
/// min over r ∈ [lo, hi] of λmin(Π(r)) (exact: endpoints of the affine pieces).
double t2_min_eig_on(const T2Channel& c, double P11, double lo, double hi, bool sound);

/// Where the printed conditions stand for the best P11.
struct T2Printed {
  double P11 = 0;          ///< best P11: smallest failing part r_lo + (1 − r_hi) of (0, 1)
  RInterval r;             ///< where Π ≻ 0 for that P11
  double z1_lo = 0;        ///< |z1| >= z1_lo = atanh(r.lo)/k is where it holds (inf: nowhere)
  double z1_hi = 0;        ///< … and |z1| < atanh(r.hi)/k (inf when r.hi = 1)
  double det_at_0 = 0;     ///< lim_{r→0} det Π = −2a1²ϑ − (P11/2 + 2ϑ)² (Π11(0) = −2a1ϑ, Π22 = a1)
  double r_ref = 0;        ///< the r maximising λmin(Π(r)) (the most favourable constant)
  double pi_ref = 0;       ///< λmin(Π(r_ref))
  bool holds_on_all = false;  ///< Π ≻ 0 on all of (0, 1) for some P11 (never: see det_at_0)
  std::string why;
};
/// Searches P11 ∈ [P11_min, P11_max] (P11_min is raised to just above a1²/2 so that P ≻ 0).
T2Printed t2_analyse_printed(const T2Channel& c, double P11_min, double P11_max);

/// The sound replacement for given P11 and r0.
struct T2Sound {
  bool ok = false;     ///< P ≻ 0 and π0 > 0
  double P11 = 0, r0 = 0;
  double delta = 0;    ///< δ = atanh(r0)/k, rad/s
  double pi0 = 0;      ///< min_{r∈[r0,1]} λmin(Π_s(r))
  double gamma = 0;    ///< γ of the sound (44): π0/λmax(P)^{1/2}
  double rho = 0;
  double V_b = 0;      ///< the level set reached
  double z2_bound = 0; ///< |z2| <= sqrt(V_b P11/det P) on {V <= V_b}, rad/s²
  double z1_bound = 0; ///< |z1| <= 2 V_b/det P on {V <= V_b}, rad/s
  std::string why;
};
T2Sound t2_sound(const T2Channel& c, double P11, double r0);
/// Objective: the smallest ultimate bound z2_bound among the pairs (P11, r0) whose rate γ is
/// within a factor 10 of the largest achievable (γ >= γ_max/10; minimising z2_bound alone drives
/// r0 → r_lo and γ → 0), over P11 ∈ [P11_min, P11_max] (log grid) × r0 ∈ (r_lo, 1) (grid).
T2Sound t2_optimise_sound(const T2Channel& c, double P11_min, double P11_max);

/// V_FDO of (35).
double t2_V(double a1, double P11, double z1, double z2);
/// dV_FDO/dt on the true error system (32)–(33) at (z1, z2) with ḋ (z1 ≠ 0).
double t2_Vdot(const T2Channel& c, double P11, double z1, double z2, double d_dot);

/// (45): derived form 2λmax(P)/(π λmin(P)^{1/2}) V0^{1/2}; printed form with λmin(P).
double t2_time_bound(double a1, double P11, double pi, double V0, bool printed_form);
/// The observer error (32)–(33) simulated from (z1, z2) with constant ḋ (RK4, step h, up to
/// t_max): the time after which V_FDO <= level for good (NaN: still above at t_max or non-finite).
double t2_simulated_entry(const T2Channel& c, double P11, double z1, double z2, double d_dot, double level,
                          double t_max, double h);
/// The same run with V_FDO(t) recorded for plotting (bound_series.h): the steps are split into
/// at most `max_points` buckets of consecutive steps and each bucket keeps its step with the
/// largest V (time and value; the start V(0) is the first sample), so no peak is lost.
/// `entry` is t2_simulated_entry's result (identical arithmetic).
struct T2SimulatedRun {
  double entry = 0;           ///< s (NaN: still above `level` at t_max or non-finite)
  std::vector<double> t, V;   ///< recorded samples, s and V_FDO
};
T2SimulatedRun t2_simulate(const T2Channel& c, double P11, double z1, double z2, double d_dot, double level,
                           double t_max, double h, std::size_t max_points);

/// Sound: 2(V0^{1/2} − V_b^{1/2})/γ (0 when V0 <= V_b).
double t2_sound_time(const T2Sound& s, double V0);

}  // namespace quadcert::proofs
