// Theorem 2 (FDO, per channel) proved by interval branch-and-bound (box_prover.h) on the true
// error system (32)–(33), in the coordinates of theorem2_field.h (docs/proofs/theorem2.md,
// sections 8–10).
//
// 1. The sound decrease inequality of T2s (step 7) on its set:
//      \sup_{|\dot d|\le ϑ}\dot V + γ V^{1/2} \le 0  on  \{0 < |z_1| \le \bar z_1,\ |z_2| \le \bar z_2,\ V \ge V_b\}.
// 2. Level-set bounds. With levels c_max = c_0 > c_1 > … > c_N = c_res, prove on each slab
//    S_k = \{c_{k+1} \le V \le c_k\} (all z1 ≠ 0, z2, |ḋ| <= ϑ) the bound
//      \dot V \le −w_k,\quad w_k = −\overline{\max}_{S_k}\sup_{\dot d}\dot V > 0
//    (\overline{\max}: the rigorous upper bound of bound_maximum). Then V is strictly decreasing
//    on {c_res <= V <= c_max}: {V <= c} is invariant for each level c in it, and from V(0) <= c_max
//      T(c_max → c_res) \le \sum_k (c_k − c_{k+1}) / w_k
//    (V spends at most ΔV_k/w_k in slab k; the sum is rounded upward). c_res is the smallest
//    level reached: the slabs go down geometrically until one is not proved, whose lower end is
//    then refined by bisection; finally the slab with the largest share ΔV_k/w_k of the time is
//    split in two, `split_rounds` times (w_k of a half >= w_k of the whole). On {V <= c_res}: |z2| <= (c_res P11/det P)^{1/2},
//    |z1| <= 2c_res/det P (the extreme values of Ψ on the ellipse).
#pragma once

#include <string>
#include <vector>

#include "proofs_numeric/box_prover.h"
#include "proofs_numeric/theorem2.h"

namespace quadcert::proofs {

/// The claim of T2s.direct proved on its set.
struct T2DecreaseProof {
  ProverResult prover;  ///< evidence, boxes, the refuting point (w = |z1|^{1/2}, z2) or the worst box
  double z1_max = 0, z2_max = 0;  ///< the set's box, rad/s and rad/s²
  std::string message;
};
/// Proves sup_{|ḋ|<=ϑ} V̇ + γV^{1/2} <= 0 on {0 < |z1| <= z1_max, |z2| <= z2_max, V >= V_b} with
/// the constants of `s` (t2_sound). Coordinates of a refuting point: (w, z2), z1 = w².
T2DecreaseProof t2_prove_sound_decrease(const T2Channel& c, const T2Sound& s, double z1_max, double z2_max,
                                        const ProverParams& params);

struct T2LevelParams {
  double c_max = 0.0;     ///< top level V0 of the slabs (required), (rad/s²)²
  double ratio = 0.8;     ///< c_{k+1}/c_k of the geometric slabs, in (0, 1)
  double c_floor = 0.0;   ///< lowest level tried (0: c_max·1e-6), (rad/s²)²
  int refine_steps = 10;  ///< bisections of the lowest proved level, 1
  int split_rounds = 24;  ///< times the slab with the largest ΔV_k/w_k is split in two, 1
  MaxParams max{40000, 80, 0.0, 0.002};  ///< per-slab budget and tolerance of max V̇
  bool centred = true;    ///< use the mean-value form with t2_Vdot_sup_w_grad (prover.md §3)
  Problems validate(std::string_view prefix) const;
};

struct T2Slab {
  double c_lo = 0, c_hi = 0;     ///< the slab {c_lo <= V <= c_hi}
  double vdot_upper = 0;         ///< rigorous: V̇ <= vdot_upper on the slab (proved when < 0)
  double vdot_lower = 0;         ///< V̇ at a point of the slab (verified), for the slack
  long boxes = 0;
};

struct T2LevelResult {
  Evidence evidence = Evidence::kUndecided;  ///< proved: V̇ < 0 on {c_res <= V <= c_max};
                                             ///< refuted: V̇ >= 0 verified at a point of the top slab
  double P11 = 0;
  double c_max = 0;
  double c_res = 0;          ///< the smallest level from which V̇ < 0 is proved
  double z2_bound = 0;       ///< |z2| = |d − d̂| <= z2_bound on {V <= c_res}, rad/s²
  double z1_bound = 0;       ///< |z1| <= z1_bound on {V <= c_res}, rad/s
  double time_bound = 0;     ///< T(c_max → c_res), s (upward-rounded sum)
  std::vector<T2Slab> slabs; ///< proved slabs, top first (consecutive: slabs[k].c_lo = slabs[k+1].c_hi)
  long boxes = 0;
  std::string message;
};
/// The level-set bounds for V_FDO with P11 (P ≻ 0 needs 2P11 > a1²; InputError otherwise).
T2LevelResult t2_level_set_bounds(const T2Channel& c, double P11, const T2LevelParams& params);

/// The proved time from V(0) = V0 <= c_max to {V <= level}, level >= c_res:
/// Σ_k |[c_lo,k, c_hi,k] ∩ [level, V0]| / w_k, rounded upward (NaN if level < c_res or V0 > c_max).
double t2_level_time(const T2LevelResult& r, double V0, double level);

/// The guaranteed envelope of V_FDO(t) from V(0) = V0 (for plotting against the simulated V):
/// the pairs (t2_level_time(r, V0, c), c) for the slab boundaries c in [c_res, V0], top first.
struct T2EnvelopePoint {
  double t;      ///< s
  double level;  ///< V_FDO <= level for every t >= this time
};
std::vector<T2EnvelopePoint> t2_level_envelope(const T2LevelResult& r, double V0);

/// A falsifier's point (z1, z2) (z1 ≠ 0) in the prover's coordinates (w, z2) of
/// t2_prove_sound_decrease, using the symmetry (z1, z2) → (−z1, −z2): {|z1|^{1/2}, sign(z1) z2}.
std::vector<double> t2_prover_point(double z1, double z2);

}  // namespace quadcert::proofs
