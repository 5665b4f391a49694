// The disturbance class of Assumption 1 that the worst-case search explores (ANALYSIS.md §C).
//
// Per channel j ∈ {p, q, r}: d_j is piecewise linear on N equally spaced knots t_i = t0 + iΔt,
// Δt = T/(N−1), with knot values c_{j,i}. On such a function
//   |d_j(t)| ≤ D_j  ⇔  |c_{j,i}| ≤ D_j  for every i            (variable bounds), and
//   |ḋ_j(t)| ≤ ϑ_j  ⇔  |c_{j,i+1} − c_{j,i}| ≤ ϑ_j Δt  for every i   (linear constraints),
// exactly, because both extremes of a piecewise-linear function are attained at knots.
// Optionally S steps at fixed times τ_s with heights |H_{s,j}| ≤ H̄_j are added on top (the Table-1
// kind). A step has an infinite ḋ: a class with steps BREAKS Assumption 1, and |d| may then exceed
// D_j by Σ_s |H_{s,j}|; breaks_assumption1() says so and every report repeats it.
//
// Optionally (inertia_rel = ρ > 0: the joint worst case over uncertain inertia) three more
// variables θ_j ∈ [−1, 1] give the PLANT's inertia J_{p,j} = J_j (1 + ρ θ_j), J the file's (the
// controller and observer keep J); θ = 0 is the nominal plant.
//
// Optionally (attitude_box = a > 0) three more variables ψ_j ∈ [−1, 1] give the initial attitude
// x1_j(t0) = x1_j,file + a ψ_j (rad).
//
// Parameter vector z (size 3N + 3S [+ 3] [+ 3]): z[j·N + i] = c_{j,i}; z[3N + 3s + j] = H_{s,j};
// then θ_j (with inertia), then ψ_j (with the attitude box).
#pragma once

#include <cstdint>
#include <random>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "model/disturbance.h"
#include "common/errors.h"
#include "model/math.h"
#include "analysis/disturbance_class_params.h"

namespace quadcert::analysis {

/// The class on a concrete horizon and time grid. Immutable.
class DisturbanceClass {
 public:
  /// `grid_h`: the fixed step of the discretised simulation; knot spacing Δt must be a whole
  /// multiple of it (use steps_per_interval()); step times are snapped to multiples of it.
  DisturbanceClass(DisturbanceClassParams p, double t0, double horizon, double grid_h);

  const DisturbanceClassParams& params() const { return p_; }
  int knots() const { return p_.knots; }
  int num_steps() const { return p_.steps; }
  int size() const { return 3 * p_.knots + 3 * p_.steps + (has_inertia() ? 3 : 0) + (has_attitude() ? 3 : 0); }
  /// The initial attitude is a decision variable (attitude_box > 0).
  bool has_attitude() const { return p_.attitude_box > 0; }
  int attitude_index(int j) const { return 3 * p_.knots + 3 * p_.steps + (has_inertia() ? 3 : 0) + j; }
  /// a ψ_j per axis: the offset of the initial attitude at z, rad (0 without attitude variables).
  Vec3d attitude_offset(const Eigen::VectorXd& z) const;
  /// The plant's inertia is a decision variable (inertia_rel > 0).
  bool has_inertia() const { return p_.inertia_rel > 0; }
  int inertia_index(int j) const { return 3 * p_.knots + 3 * p_.steps + j; }
  /// 1 + ρ θ_j per axis: the plant's inertia factor J_p / J at z (1 without inertia variables).
  Vec3d inertia_factor(const Eigen::VectorXd& z) const;
  double t0() const { return t0_; }
  double horizon() const { return T_; }
  double knot_spacing() const { return dt_; }
  double grid_h() const { return h_; }
  const std::vector<double>& knot_times() const { return tk_; }
  const std::vector<double>& step_times() const { return ts_; }
  /// Grid indices of the step times (τ_s = t0 + k_s h).
  const std::vector<long>& step_grid() const { return ks_; }
  bool breaks_assumption1() const;

  int knot_index(int j, int i) const { return j * p_.knots + i; }
  int step_index(int s, int j) const { return 3 * p_.knots + 3 * s + j; }

  /// Variable bounds (|c| ≤ D, |H| ≤ H̄).
  Eigen::VectorXd lower() const;
  Eigen::VectorXd upper() const;
  /// Number of linear rate constraints, 3(N−1): g_{j,i} = c_{j,i+1} − c_{j,i}, row j(N−1)+i.
  int num_constraints() const { return 3 * (p_.knots - 1); }
  Eigen::VectorXd constraints(const Eigen::VectorXd& z) const;
  /// Bound ϑ_j Δt of constraint row r (the row's range is [−b, b]).
  double constraint_bound(int row) const;
  /// Largest violation of any bound or constraint (0: feasible).
  double max_violation(const Eigen::VectorXd& z) const;

  /// d(t) for the grid step that starts at grid index k (t in [t0 + k h, t0 + (k+1) h]): the knot
  /// interval and the active steps are those of that step (the integration segment's own side).
  Vec3d value(const Eigen::VectorXd& z, double t, long k) const;
  /// ∂d_j/∂z at the same point: d_j = Σ w·z[idx] over the returned (idx, w) pairs of channel j.
  void basis(double t, long k, int j, std::vector<std::pair<int, double>>& out) const;

  /// The same disturbance as a model::DisturbanceParams (kind knots + steps), for the
  /// error-controlled re-simulation and for trajectory output.
  model::DisturbanceParams to_params(const Eigen::VectorXd& z) const;

  /// A random feasible member: per channel a random walk of the knots, start U(−D, D), each
  /// increment U(−ϑΔt, ϑΔt), reflected into [−D, D]; step heights U(−H̄, H̄); θ_j U(−1, 1)
  /// and ψ_j U(−1, 1) (drawn after everything else, so a class without them draws the same numbers
  /// as before).
  Eigen::VectorXd random_walk(std::mt19937_64& rng) const;
  /// A bang-bang member: d moves at the rate limit ±ϑΔt per interval between ±D, reversing at
  /// random (mean dwell of a quarter horizon) and when it reaches a bound (after a random hold);
  /// step heights ±H̄ at random; θ_j = ±1, then ψ_j = ±1 at random (drawn last).
  Eigen::VectorXd bang_bang(std::mt19937_64& rng) const;

 private:
  DisturbanceClassParams p_;
  double t0_, T_, dt_, h_;
  long m_;  // grid steps per knot interval
  std::vector<double> tk_, ts_;
  std::vector<long> ks_;
};

/// Grid steps per knot interval so that h = Δt/m ≤ dt_max.
long steps_per_interval(double horizon, int knots, double dt_max);

/// A uniform double in [lo, hi) from a 64-bit generator (53 random bits; the same on every platform).
double uniform(std::mt19937_64& rng, double lo, double hi);

/// Makes z feasible: knots clamped into [−D, D] and, channel by channel from the first knot,
/// into [c_{i−1} − ϑΔt, c_{i−1} + ϑΔt]; step heights clamped. Identity on feasible points.
Eigen::VectorXd repair(const DisturbanceClass& cls, Eigen::VectorXd z);

}  // namespace quadcert::analysis
