// Theorem 1 of the paper (anti-saturation tracking), MODEL.md §8: the printed per-channel
// conditions, the free constants of its proof, the true error vector field for the direct check,
// and the sound (channel-coupled) replacement derived in docs/proofs/theorem1.md.
//
// Printed (per channel, V_1 = ½e_1² + ½e_2², v = (m+n)/(2n)):
//   \dot V_1 \le -h_1 V_1 - h_2 V_1^{(m+n)/(2n)} + Ξ                                      (27)
//   h_1 = \min\{2c_1 - k_1^2 - b_1^2,\ 2c_3 - k_3^2\}
//   h_2 = 2^{(m+n)/(2n)} \min\{c_2 - k_2\frac{n}{m+n}d_{31}^{-m/n},\ c_4 - k_4\frac{n}{m+n}d_{32}^{-m/n}\}
//   Ξ = ½λ_1^2 + λ_2^2 + k_2\frac{m}{m+n}d_{31}|λ_1|^{(m+n)/n} + k_4\frac{m}{m+n}d_{32}|λ_2|^{(m+n)/n}
// With Young weights ω (k e λ <= (k²ω/2) e² + λ²/(2ω), Lemma 2 with p̃ = q̃ = 2; printed ω = 1):
//   h_1 = \min\{2c_1 - k_1^2ω_1 - b_1^2ω_b,\ 2c_3 - k_3^2ω_3\},
//   Ξ = \frac{λ_1^2}{2ω_1} + (\frac{1}{2ω_b} + \frac{1}{2ω_3})λ_2^2 + … (Lemma-3 terms as above).
//
// The proof uses ė1 = r1 (its eq. after (14)); on the true plant ė1 = r1 + A(x1)(e2 + λ2), which
// couples the channels. The sound form (docs/proofs/theorem1.md) takes V = Σ_j V_{1,j} and, on
// the attitude domain |θ| <= θ̄ where ‖A(x1)‖₂ <= a = sqrt(1 + sin θ̄)/cos θ̄, adds
//   e_1^T A e_2 <= a(ω_c|e_1|^2 + |e_2|^2/ω_c)/2,  e_1^T A λ_2 <= a(ω_l|e_1|^2 + |λ_2|^2/ω_l)/2,
//   e_2^T z <= (ω_z|e_2|^2 + |z|^2/ω_z)/2   (z = d − d̂, the estimate error of (16)):
//   h_1^s = \min_j\min\{2c_1 - k_1^2ω_1 - b_1^2ω_b - aω_c - aω_l,\ 2c_3 - k_3^2ω_3 - a/ω_c - ω_z\}
//   h_2^s = 2^{v}\min_j\min\{c_2 - k_2\frac{n}{m+n}d_{31}^{-m/n},\ c_4 - k_4\frac{n}{m+n}d_{32}^{-m/n}\}
//   Ξ^s = Σ_j [\frac{λ_1^2}{2ω_1} + (\frac{1}{2ω_b} + \frac{1}{2ω_3} + \frac{a}{2ω_l})λ_2^2 + \frac{z^2}{2ω_z}
//          + k_2\frac{m}{m+n}d_{31}|λ_1|^{(m+n)/n} + k_4\frac{m}{m+n}d_{32}|λ_2|^{(m+n)/n}].
#pragma once

#include <functional>
#include <vector>

#include "controllers/closed_loop.h"
#include "controllers/simulation.h"
#include "proofs_numeric/lemmas.h"

namespace quadcert::proofs {

/// One channel's gains of (12)–(16) (c1 = C1[j], …).
struct ChannelGains {
  double c1, c2, c3, c4, k1, k2, k3, k4, b1;
  static ChannelGains of(const controllers::FacmGains& g, int j);
};

/// The free constants of the proof of Theorem 1.
struct T1Constants {
  double w1 = 1.0;   ///< Young weight ω1 of k1 e1 λ1, (20) (printed: 1), 1
  double wb = 1.0;   ///< Young weight ωb of b1 e1 λ2, (21) (printed: 1), 1
  double w3 = 1.0;   ///< Young weight ω3 of k3 e2 λ2, (22) (printed: 1), 1
  double d31 = 1.0;  ///< d31 of Lemma 3 in (23), 1
  double d32 = 1.0;  ///< d32 of Lemma 3 in (24), 1
  double wc = 1.0;   ///< sound form: Young weight ωc of e1ᵀA e2, 1
  double wl = 1.0;   ///< sound form: Young weight ωl of e1ᵀA λ2, 1
  double wz = 1.0;   ///< sound form: Young weight ωz of e2ᵀz, 1
  Problems validate(std::string_view prefix) const;
};

/// The entries whose minima are h1, h2 (per channel), and h1, h2.
struct T1Coefficients {
  double h1_e1 = 0, h1_e2 = 0;  ///< the e1²- and e2²-entries of h1
  double h2_e1 = 0, h2_e2 = 0;  ///< the entries of h2 before the factor 2^v
  double h1 = 0, h2 = 0;
};

/// v = (m+n)/(2n), the exponent of (27).
inline double t1_exponent(int m, int n) { return (m + n) / (2.0 * n); }

/// h1, h2 of (27) with the constants `k` (printed: T1Constants{}).
T1Coefficients t1_printed_coefficients(const ChannelGains& g, int m, int n, const T1Constants& k);
/// Ξ of (27) at λ1, λ2 of the channel.
double t1_printed_xi(const ChannelGains& g, int m, int n, const T1Constants& k, double lambda1, double lambda2);

/// One channel's entries of the sound form (h1, h2 are that channel's minima; the joint h1, h2
/// are the minima over channels). `with_z`: the law uses an estimate d̂ ≠ d.
T1Coefficients t1_sound_coefficients(const ChannelGains& g, int m, int n, const T1Constants& k, double a, bool with_z);
/// One channel's term of Ξ^s.
double t1_sound_xi(const ChannelGains& g, int m, int n, const T1Constants& k, double a, bool with_z, double lambda1,
                   double lambda2, double z);

/// ‖A(x1)‖₂ = sqrt(1 + |sin θ|)/|cos θ| (A(x1) = N(θ)·blkdiag(1, R(φ)) with R orthogonal, so the
/// norm does not depend on φ or ψ; it increases with |θ|). docs/proofs/theorem1.md, step 2.
double a_norm(double theta);

/// The loop analysed for Theorem 1: the configured plant/reference/gains under the facm law
/// (λ on, analytic ẋ2d, continuous control), with d̂ = d − z supplied through the observer slot.
controllers::ClosedLoopParams t1_analysis_loop(const controllers::ClosedLoopParams& loop);

/// e1, e2 and their TRUE time derivatives (plant (7)–(8), aux (12)–(13), law (14)–(16)) at time
/// t, attitude x1, e2, λ1, λ2 and estimate error z = d − d̂ (x2 = x2d + λ2 + e2).
struct T1Point {
  Vec3d e1, e2, lambda1, lambda2, z;
  Vec3d e1_dot, e2_dot;
};
T1Point t1_true_field(const controllers::ClosedLoopParams& analysis_loop, double t, const Vec3d& x1, const Vec3d& e2,
                      const Vec3d& lambda1, const Vec3d& lambda2, const Vec3d& z);

/// sup over the records of `xi(record)` (Δ of Lemma 4 along the simulated trajectory).
double sup_over(const std::vector<controllers::Record>& records,
                const std::function<double(const controllers::Record&)>& xi);
/// The first recorded time after which value(record) <= level up to the end (0 when it holds
/// throughout, NaN when the last record is still above).
double time_in_for_good(const std::vector<controllers::Record>& records,
                        const std::function<double(const controllers::Record&)>& value, double level);

/// The result of the search over the free constants.
struct T1Optimum {
  T1Constants constants;
  T1Coefficients coefficients;
  double delta = 0.0;  ///< Δ along the trajectory with these constants
  PracticalBound bound;
  double objective = 0.0;
  int evals = 0;
};

/// Objective (printed form, channel j): minimise  V_res · max(1, T/T_max)  over
/// (ω1, ωb, ω3, d31, d32) > 0 subject to h1 > 0, h2 > 0, where V_res and T are Lemma 4's residual
/// set and settling-time formula at V0 (PracticalBound::time_formula, also where V0 <= V_res: a
/// T that drops to 0 there would stall the search on V_res = V0); infeasible points are penalised
/// by 1e6 − min(h1, h2). The factor keeps
/// the settling bound within T_max (without it the min in V_res lets h2 → 0 and T → ∞); each
/// constant is searched in [1e-4, 1e4] (log scale); when
/// Δ = 0 (V_res = 0) T is minimised instead.
T1Optimum optimise_t1_printed(const ChannelGains& g, int m, int n, const std::vector<controllers::Record>& records,
                              int j, double theta, double V0, double T_max);
/// The same objective for the sound joint form over (ω1, ωb, ω3, ωc, ωl, ωz, d31, d32).
T1Optimum optimise_t1_sound(const controllers::FacmGains& g, double a, bool with_z,
                            const std::vector<controllers::Record>& records, double theta, double V0, double T_max);
/// Joint sound coefficients (minima over channels) and Δ^s along the records.
T1Coefficients t1_sound_joint(const controllers::FacmGains& g, const T1Constants& k, double a, bool with_z);
double t1_sound_delta(const controllers::FacmGains& g, const T1Constants& k, double a, bool with_z,
                      const std::vector<controllers::Record>& records);

}  // namespace quadcert::proofs
