// Motor level of the saturation margins (ANALYSIS.md §E): the body torques four
// thrust-limited rotors can produce at the hover collective thrust, as a convex polytope (CGAL),
// and the signed distance of a commanded torque to its boundary along a run.
//
// Rotor i sits at (x_i, y_i) in the body plane (x forward, y right, z down), thrust T_i along −z,
// spin s_i = ±1; its torque is r_i × (0, 0, −T_i) plus the yaw reaction −s_i c_τ T_i:
//   τ = M T,   M = \begin{bmatrix} −y_i \\ x_i \\ −s_i c_τ \end{bmatrix}_{i=1..4},
//   quad-X: (x, y) = (l/√2)(+1,+1), (−1,−1), (+1,−1), (−1,+1), s = (+1, +1, −1, −1);
//   quad-+: (x, y) = (l, 0), (−l, 0), (0, l), (0, −l),          s = (+1, +1, −1, −1).
// The attainable set at hover is  A = { M T : T ∈ [T_min, T_max]^4,  Σ_i T_i = m g }.
// Restriction to the hover collective: A is the image of the slice of the 4-box by the hyperplane
// Σ T_i = m g. The slice is a 3-polytope whose vertices lie on edges of the box: three thrusts at a
// bound (2³ choices for each of 4 free rotors), the fourth T_f = m g − Σ_{i≠f} T_i kept when
// T_min <= T_f <= T_max. M is linear, so A = conv{M T_v} over those vertices: CGAL::convex_hull_3.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/simulation.h"
#include "common/errors.h"
#include "model/math.h"
#include "analysis/attainable_moments_params.h"

namespace quadcert::analysis {

/// The 3×4 torque rows M of the mixer (throws InputError for an unknown mixer).
Eigen::Matrix<double, 3, 4> torque_map(const MotorsParams& m);

/// One facet plane of A: n·τ <= offset with |n| = 1 (outward).
struct Facet {
  Vec3d normal;
  double offset;
};

struct AttainableSet {
  std::vector<Vec3d> vertices;  ///< hull vertices, N·m
  std::vector<Facet> facets;    ///< one per hull triangle (coplanar triangles repeat a plane)
  double volume = 0.0;          ///< (N·m)³
  double hover_thrust = 0.0;    ///< m g, N
  /// Largest s with the box s·[−u_max, u_max] inside A (the paper's box is producible iff s >= 1):
  /// s* = min_f offset_f / Σ_j |n_{f,j}| u_max,j.
  double box_scale = 0.0;
  /// Largest cube [−a, a]³ inside A, N·m.
  double cube_half_side = 0.0;
  /// Largest |τ_j| alone (the others 0) along ±e_j, N·m.
  Vec3d axis_reach = Vec3d::Zero();
};

/// A at the hover collective, with box_scale against `u_max`. Throws InputError for bad `m`,
/// NumericalError when the slice is degenerate (hover at a thrust bound: A is not 3-D).
AttainableSet attainable_moments(const MotorsParams& m, const Vec3d& u_max);

/// Signed distance of τ to ∂A: inside, min_f (offset_f − n_f·τ) (exact); outside, the same
/// expression is negative and its magnitude is the largest facet-plane violation (a lower bound
/// on the Euclidean distance to A, equal to it when the nearest point is inside a facet).
double signed_distance(const AttainableSet& a, const Vec3d& tau);

struct TorqueDistance {
  std::vector<double> t, distance;  ///< on the records' grid, s and N·m
  double min_distance = 0.0;        ///< N·m (negative: some torque is not producible)
  double time_of_min = 0.0;         ///< s
  double time_outside = 0.0;        ///< measure of {t : distance < 0}, crossings interpolated, s
};
/// The signed distance of the saturated command u1 = sat(u) of every record (the torque the
/// controller asks the rotors for).
TorqueDistance torque_distance(const AttainableSet& a, const std::vector<controllers::Record>& records);

}  // namespace quadcert::analysis
