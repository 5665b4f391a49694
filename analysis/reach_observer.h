// The finite-time disturbance observer's error (32)–(33) in the reachable tube: what the attitude
// loop's tube (analysis/reach_quadrotor.h) takes as its bound on d − d̂ for fdoacm
// (docs/proofs/reach.md §5). Three bounds, all proved for every ḋ of the class and every start in
// the box:
//   - the observer's own affine tube (tight, but it lasts ~30 ms: the slope of |z1|^{1/2} spreads);
//   - Theorem 2's level sets of V_FDO (any horizon, down to the proved residual level c_res);
//   - from c_res on, a validated cell iteration of the 2-D error system that shrinks the set
//     towards the observer's true residual.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "analysis/reach_engine.h"
#include "analysis/reach_observer_params.h"
#include "controllers/fdo.h"
#include "proofs_numeric/theorem2_proof.h"

namespace quadcert::analysis {

/// The FDO's error dynamics (32)–(33) on one channel, z = (z1, z2) = (x2 − x̂2, d − d̂), input ḋ:
///   ż1 = −A1 |z1|^{1/2} tanh(k z1) + z2,   ż2 = ḋ − A2 tanh(k z1).
/// They do not depend on the rest of the loop (the observer sees the applied torque u1 that the
/// plant gets, so saturation cancels) — the observer's tube is computed on its own, by the affine
/// method (its linearisation at z = 0 is an undamped rotation at √(A2 k) rad/s, which no box
/// embedding can follow), and enters the attitude loop's tube as the bound on d − d̂.
struct ObserverErrorChannel {
  double A1 = 100.0, A2 = 300.0, k = 100.0;
  /// The right-hand side in interval arithmetic (reach_engine.h's IntervalField).
  void rhs(const Interval& t, std::span<const Interval> z, std::span<const Interval> w, std::span<Interval> dz) const;
  /// Its Jacobian ∂(ż1, ż2)/∂(z1, z2), enclosed (reach_engine.h's IntervalJacobian).
  void jacobian(const Interval& t, std::span<const Interval> z, std::span<const Interval> w, std::span<Interval> J) const;
  /// The same field in doubles (for simulations in tests).
  void rhs_point(double z1, double z2, double ddot, double& dz1, double& dz2) const;
};

/// The observer's error tubes, one per channel (state (z1, z2)).
using ObserverTubes = std::array<ReachResult, 3>;

/// The three channels' tubes from z1(0) = x2(0) − x̂2(0) ∈ z1_box, z2(0) = d(0) − d̂(0) ∈ z2_box,
/// for every ḋ with |ḋ_j| <= cls.L_j (reach_affine with `p`). Throws InputError for the printed
/// (46) variant (`observer.sqrt_in_dhat`), which the tube does not cover yet.
ObserverTubes observer_error_tubes(const controllers::FdoParams& fdo, const ReachDisturbanceClass& cls,
                                   const std::array<Interval, 3>& z1_box, const std::array<Interval, 3>& z2_box,
                                   const ReachParams& p);

/// A proved enclosure of z2_j = d_j − d̂_j over time spans, per channel, for the attitude loop's
/// tube (fdoacm with its observer).
class ObserverErrorBound {
 public:
  virtual ~ObserverErrorBound() = default;
  /// An enclosure of z2_j(t) for every t in [t_lo, t_hi] (entire where nothing is proved).
  virtual Interval over(int j, double t_lo, double t_hi) const = 0;
  /// The same for z1_j = x2_j − x̂2_j (the start of the next segment at a declared step).
  virtual Interval z1_over(int j, double t_lo, double t_hi) const = 0;
};

/// The bound from the observer's own tubes (observer_error_tubes).
class ObserverTubeBound final : public ObserverErrorBound {
 public:
  explicit ObserverTubeBound(ObserverTubes tubes) : tubes_(std::move(tubes)) {}
  Interval over(int j, double t_lo, double t_hi) const override;
  Interval z1_over(int j, double t_lo, double t_hi) const override;
  const ObserverTubes& tubes() const { return tubes_; }

 private:
  ObserverTubes tubes_;
};

/// Theorem 2's proved level sets on one channel (proofs_numeric/theorem2_proof.h, docs/proofs/theorem2.md §9)
/// turned into a bound on |z2| that holds for every ḋ with |ḋ| <= L and every start in the box:
///   V_{FDO}(t) \le c_k\ \forall t \ge t_0 + T_k,\qquad |z_2| \le (c_k P_{11}/\det P)^{1/2}\ \text{on}\ \{V \le c_k\}
/// with T_k = t2_level_time(V0 → c_k), V0 the interval upper bound of V over the start box.
struct ObserverLevelChannel {
  bool proved = false;               ///< the level-set proof holds from V0 (else z2 is not bounded)
  double a1 = 0.0;                   ///< A1 of the channel (P12 = −a1 in (35))
  double P11 = 0.0;                  ///< P11 of (35)
  double V0 = 0.0;                   ///< upper bound of V_FDO over the start box
  proofs::T2LevelResult levels;      ///< the proof
  std::vector<double> t;             ///< absolute times t_0 + T_k, s (increasing, t[0] = t0)
  std::vector<double> z2;            ///< |z2(t')| <= z2[k] for every t' >= t[k], rad/s² (nonincreasing)
  std::vector<double> level;         ///< V_FDO(t') <= level[k] for every t' >= t[k] (decreasing)
  std::string message;
};

/// The bound from Theorem 2's level sets: a nonincreasing step function of t per channel.
/// Unlike the observer's tube it lasts to any horizon; it stops decreasing at the proved residual
/// level c_res (practical finite time: the FDO's tanh(k z1) is not exact near z1 = 0).
class ObserverLevelBound final : public ObserverErrorBound {
 public:
  explicit ObserverLevelBound(std::array<ObserverLevelChannel, 3> ch) : ch_(std::move(ch)) {}
  Interval over(int j, double t_lo, double t_hi) const override;
  /// |z1| <= 2c/det P on {V <= c} (det P = 2 P11 − a1²), c the level at t_lo.
  Interval z1_over(int j, double t_lo, double t_hi) const override;
  const std::array<ObserverLevelChannel, 3>& channels() const { return ch_; }

 private:
  std::array<ObserverLevelChannel, 3> ch_;
};

/// The level-set bound of each channel from z1(t0) ∈ z1_box, z2(t0) ∈ z2_box, |ḋ_j| <= cls.L_j.
/// P11 is the sound replacement's (t2_optimise_sound over (a1²/2, 100 a1²]); the top level is
/// max(V0, 4 V_b) so that a start at z = 0 still has an invariant level. Throws InputError as
/// observer_error_tubes does.
ObserverLevelBound observer_level_bound(const controllers::FdoParams& fdo, const ReachDisturbanceClass& cls,
                                        const std::array<Interval, 3>& z1_box, const std::array<Interval, 3>& z2_box,
                                        double t0);

/// z2 ⊆ `z2` and z1 ⊆ `z1` for every t in [t_lo, t_hi].
struct ObserverCellPhase {
  double t_lo = 0.0, t_hi = 0.0;
  Interval z2;
  Interval z1 = Interval::entire();
};

/// One channel: Theorem 2's level sets until they stop, then the cell iteration.
///
/// Soundness (docs/proofs/reach.md §5). After T* (the level bound's last time) every error lies
/// in G_0, the bounding box of the invariant level set {V <= c}. The error system is autonomous
/// with ḋ ∈ [−L, L], so the box method's tube from a cell C over [0, τ] gives E(C) ∋ z(t + τ) and
/// H(C) ∋ z(t + s), s ∈ [0, τ], for every solution with z(t) ∈ C. With G a box that holds every
/// error at the times T_m = T_0 + mτ, and S_m a set of G's cells whose union holds them at T_m:
///   S_{m+1} = {cells of G meeting E(C) ∩ G, C ∈ S_m},   z2(t) ∈ ∪_{C∈S_m} H(C)_{z2}, t ∈ [T_m, T_{m+1}].
/// When S_{m+1} ⊆ S_m the union U = ∪S_m holds the errors at every later T_m (invariant), and
/// ∪_{C∈U} H(C)_{z2} bounds z2 for all t >= T_m; the hull of U then becomes the next G (finer cells).
struct ObserverCellChannel {
  double from = std::numeric_limits<double>::infinity();  ///< T*: where the iteration starts (∞: not run)
  std::vector<ObserverCellPhase> phases;  ///< contiguous periods from T* (the transients)
  double tail_from = std::numeric_limits<double>::infinity();  ///< z2 ∈ tail for every t >= tail_from
  Interval tail = Interval::entire();
  Interval tail_z1 = Interval::entire();  ///< z1 ∈ tail_z1 for every t >= tail_from
  int grids = 0;       ///< grids iterated (each ends in an invariant set or the budget)
  int periods = 0;     ///< periods iterated
  long cell_tubes = 0; ///< box-method tubes computed (one per cell and grid)
  std::string message;
};

/// The level bound continued by the cell iteration: per channel the intersection of both.
class ObserverCellBound final : public ObserverErrorBound {
 public:
  ObserverCellBound(ObserverLevelBound levels, std::array<ObserverCellChannel, 3> cells)
      : levels_(std::move(levels)), cells_(std::move(cells)) {}
  Interval over(int j, double t_lo, double t_hi) const override;
  /// The same from the cells' z1 (the hull of H(C)_{z1}), met with the level sets'.
  Interval z1_over(int j, double t_lo, double t_hi) const override;
  const ObserverLevelBound& levels() const { return levels_; }
  const std::array<ObserverCellChannel, 3>& cells() const { return cells_; }

 private:
  Interval from_cells(int j, double t_lo, double t_hi, const Interval& levels, Interval ObserverCellPhase::*phase,
                      Interval ObserverCellChannel::*tail) const;
  ObserverLevelBound levels_;
  std::array<ObserverCellChannel, 3> cells_;
};

/// A bound restarted at each declared step of the class (reach.md §11): segment k holds on
/// [τ_k, τ_{k+1}] (τ_0 = t0, the last one to ∞) and starts from z1 ∈ the previous segment's z1 at
/// τ_k and z2 ∈ its z2 at τ_k widened by the jump, [−H_j, H_j] (the jump moves d, not x2 or x̂2 or
/// d̂, so z2 = d − d̂ jumps by the same amount and z1 is continuous). At τ_k itself both segments'
/// bounds apply (the hull is taken: z2(τ_k) is the value on one side).
class SteppedObserverBound final : public ObserverErrorBound {
 public:
  /// `from[k]` is segment k's start (increasing, from[0] = t0); `segments` as many bounds.
  SteppedObserverBound(std::vector<double> from, std::vector<std::shared_ptr<const ObserverErrorBound>> segments);
  Interval over(int j, double t_lo, double t_hi) const override;
  Interval z1_over(int j, double t_lo, double t_hi) const override;
  const std::vector<double>& from() const { return from_; }
  const std::vector<std::shared_ptr<const ObserverErrorBound>>& segments() const { return segments_; }

 private:
  template <class F>
  Interval hull_of(double t_lo, double t_hi, F&& part) const;
  std::vector<double> from_;
  std::vector<std::shared_ptr<const ObserverErrorBound>> segments_;
};

/// observer_level_bound, then on each proved channel the cell iteration from its last level; with
/// `cells_from_start`, the iteration starts at t0 from the cells of {V <= max(V0, c_res)} that meet
/// the start box (used at a declared step, where the level sets' ellipse around the restart box
/// is far wider than the box; reach.md §11).
ObserverCellBound observer_cell_bound(const controllers::FdoParams& fdo, const ReachDisturbanceClass& cls,
                                      const std::array<Interval, 3>& z1_box, const std::array<Interval, 3>& z2_box,
                                      double t0, const ObserverCellParams& p = {}, bool cells_from_start = false);

}  // namespace quadcert::analysis
