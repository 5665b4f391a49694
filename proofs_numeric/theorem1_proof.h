// The interval-arithmetic proof of the sound Theorem-1 premise (docs/proofs/theorem1.md §8).
//
// Claim (the premise (27)-sound of the comparison bound, with the proof margin η):
//   \dot V \le -h_1^p V - h_2^s V^{v} + Ξ^s   on   S = \{ v_t \le V \le c_{top} \}
//   ∩ \{|θ| \le θ̄\} ∩ \{|λ_{1,j}| \le \bar λ_1, |λ_{2,j}| \le \bar λ_2, |z_j| \le \bar z_j\},
//   h_1^p = (1 - \tfrac32 η) h_1^s,   V = Σ_j(½e_{1,j}^2 + ½e_{2,j}^2).
//
// The proof has five steps; (i)–(iv) are exact, (v) is the interval branch-and-bound:
//  (i)   identity on the true loop (plant (7)–(8), aux (12)–(13), law (14)–(16)):
//        \dot V = Σ_j Φ_j + e_1^T A(x_1)(e_2 + λ_2),
//        Φ_j = e_{1,j} r_{1,j} + e_{2,j}(\dot e_{2,j}\text{ of (17)}) + e_{2,j} z_j;
//        checked against the simulator's field by t1_identity_residual (tests, and certify at the
//        falsifier's samples);
//  (ii)  e_1^T A w \le ‖A‖_2 |e_1||w| \le a|e_1|(|e_2| + |λ_2|) (Cauchy–Schwarz, triangle,
//        ‖A‖_2 \le a on |θ| \le θ̄, theorem1.md step 2);
//  (iii) Young with ω_c, ω_l: a|e_1||e_2| \le \tfrac a2(ω_c|e_1|^2 + |e_2|^2/ω_c), same for λ_2;
//  (iv)  Lemma 1 (0 < v < 1): V^v \le Σ_j((½e_{1,j}^2)^v + (½e_{2,j}^2)^v);
//  so  \dot V + (1-η)h_1V + h_2V^v - Ξ^s \le Σ_j G_j,   with the per-channel function
//        G_j = Φ_j + \tfrac a2(ω_c+ω_l)e_1^2 + \tfrac{a}{2ω_c}e_2^2 + \tfrac{a}{2ω_l}λ_2^2
//              + \tfrac{(1-η)h_1}{2}(e_1^2+e_2^2) + h_2 2^{-v}(|e_1|^{2v} + |e_2|^{2v}) - Ξ_j
//  (v)   PROVED here by interval branch-and-bound, for each channel on its box:
//        G_j \le ε := η h_1 v_t / 6.
//        Then \dot V + (1-η)h_1V + h_2V^v - Ξ^s \le 3ε = \tfrac12 η h_1 v_t \le \tfrac12 η h_1 V on
//        V \ge v_t, which is the claim with h_1^p = (1 - \tfrac32η)h_1.
// Step (v) does NOT reuse Young's inequality or Lemma 3: G_j contains the cross terms
// k_1e_1λ_1, k_2|λ_1|^α|e_1|, −b_1e_1λ_2, k_3e_2λ_2, k_4|λ_2|^α|e_2|, e_2z themselves, so the
// branch-and-bound checks that the collected coefficients h_1, h_2, Ξ of (25)–(27)-sound are right.
// Without the margin η the claim is tight (G_j = 0 at the origin and on the rays where every Young
// step is an equality in the channel that sets the minimum) and no interval method can prove it.
#pragma once

#include <array>
#include <string>

#include "controllers/closed_loop.h"
#include "controllers/gains.h"
#include "proofs_numeric/box_prover.h"
#include "proofs_numeric/theorem1.h"
#include "proofs_numeric/theorem1_proof_params.h"

namespace quadcert::proofs {

/// The half-widths of one channel's box (centred at 0) for step (v).
struct T1ChannelBox {
  double e1 = 0, e2 = 0;            ///< |e1,j|, |e2,j| <= (2 c_top)^{1/2}: rad, rad/s
  double lambda1 = 0, lambda2 = 0;  ///< λ̄1 rad, λ̄2 rad/s
  double z = 0;                     ///< z̄_j rad/s² (0 when the law uses d̂ = d)
};

/// Everything step (v) needs of the sound form (the joint h1ˢ, h2ˢ are minima over channels).
struct T1ProofInput {
  controllers::FacmGains gains;
  T1Constants constants;
  double a = 1.0;           ///< ‖A(x1)‖₂ bound on |θ| <= θ̄, 1
  bool with_z = false;      ///< the law uses an estimate d̂ ≠ d
  double h1 = 0, h2 = 0;    ///< h1ˢ, h2ˢ (joint), 1/s
  double v_target = 0;      ///< v_t > 0: the claim holds on V >= v_t, rad²
  double c_top = 0;         ///< c_top >= v_t: the claim holds on V <= c_top (gives e1, e2 of the boxes), rad²
  double lambda1 = 0, lambda2 = 0;  ///< λ̄1, λ̄2
  Vec3d z = Vec3d::Zero();          ///< z̄ per channel
};

struct T1ProofResult {
  Evidence evidence = Evidence::kUndecided;  ///< proved iff every channel is proved
  double h1_proved = 0;   ///< h1ᵖ = (1 − 1.5η)h1ˢ of the proved premise, 1/s
  double eps = 0;         ///< ε = η h1 v_t / 6 of step (v)
  std::array<ProverResult, 3> channels{};
  std::array<T1ChannelBox, 3> boxes{};
  long boxes_evaluated = 0;
  std::string message;    ///< one line: the claim, the set, the evidence, the budget used
};

/// The per-channel function of step (v) minus ε on an interval box (e1, e2, λ1, λ2, z), an interval
/// extension (every term's coefficient is enclosed in interval arithmetic, then each monomial is
/// evaluated once): F ⊇ {G_j − ε}. `grad` (optional, size 5) receives an enclosure of the Clarke
/// generalised gradient (entire() for ∂/∂λ where |λ|^{α−1} is unbounded on the box).
/// `shear` s: the fifth coordinate is w = z − s·e2 instead of z (t1_prove_sound uses s = ωz).
Interval t1_channel_excess(const T1ProofInput& in, int j, double eta, double eps, std::span<const Interval> y,
                           std::span<Interval> grad = {}, double shear = 0.0);

/// Step (v) for the three channels (symmetry G_j(−y) = G_j(y): only e1 >= 0 is searched).
/// Throws InputError on invalid params or input (v_t <= 0, c_top < v_t, h1 <= 0, ...).
T1ProofResult t1_prove_sound(const T1ProofInput& in, const T1ProofParams& params);

/// Step (i) at one point of the true loop: |V̇_true − (Σ_j Φ_j + e1ᵀA(x1)(e2 + λ2))| divided by
/// (|V̇_true| + Σ_j|Φ_j| + |e1ᵀA(e2+λ2)|) (0 at a point where all vanish). `q` is t1_true_field at x1.
double t1_identity_residual(const controllers::FacmGains& g, const Vec3d& x1, const T1Point& q);

}  // namespace quadcert::proofs
