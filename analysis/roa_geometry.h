// Region of attraction: geometry of the converged samples (ANALYSIS.md §D), by CGAL.
// This header is plain; roa_geometry.cc is the only translation unit of the ROA code that
// includes CGAL (~17 s and ~1 GB per TU, docs/DEPENDENCIES.md).
//
// For the converged points C of a sampled estimate:
//  - convex hull conv(C): area (2-D) / volume (3-D), the union of the finite Delaunay simplices;
//  - alpha shape (CGAL Alpha_shape_2 / Alpha_shape_3, REGULARIZED mode) at α (CGAL's α is a
//    SQUARED radius): area / volume of the simplices classified INTERIOR. Rule for α when the
//    caller gives none (alpha <= 0): CGAL's find_optimal_alpha(1), the smallest α for which the
//    shape has one solid component and every point is on its boundary or inside, times
//    `optimal_factor` (default 2). At the optimum itself the shape is just connected and keeps
//    pinholes inside (on 3π of annulus samples: 8.66 at α_opt, 9.24 at 2α_opt; see the test), so
//    the default doubles it — still at the scale of the point spacing;
//  - how far each overstates the basin: the number of NON-converged samples that fall inside it
//    (located in the Delaunay triangulation of C). A hull is not the basin: a positive count is a
//    measured overstatement, zero is only "no counterexample among the samples".
#pragma once

#include <array>
#include <string>
#include <vector>

namespace quadcert::analysis::roa {

struct Hull2 {
  int points = 0;                 ///< converged points used
  double convex_area = 0.0;       ///< |conv(C)|
  int convex_vertices = 0;        ///< hull vertices (neighbours of the infinite Delaunay vertex)
  /// The convex hull as a polygon, counter-clockwise, without collinear points (CGAL
  /// convex_hull_2), in slice coordinates, for the report's plot.
  std::vector<std::array<double, 2>> convex_hull;
  double alpha = 0.0;             ///< α used (squared radius)
  double alpha_opt = 0.0;         ///< CGAL's optimal α for one solid component
  bool alpha_optimal = false;     ///< α chosen by the rule (optimal_factor · alpha_opt)
  double alpha_area = 0.0;        ///< area of the regularized alpha shape
  int alpha_components = 0;       ///< solid components at α
  long outside_in_convex = 0;     ///< non-converged samples inside conv(C)
  long outside_in_alpha = 0;      ///< non-converged samples inside the alpha shape
  /// Boundary of the alpha shape as segments (x0, y0, x1, y1) in slice coordinates (CGAL's
  /// REGULAR edges at α: each bounds one INTERIOR face), for the report's plot.
  std::vector<std::array<double, 4>> alpha_boundary;
  std::string message;            ///< why a result is empty (fewer than 3 affinely independent points)
};

struct Hull3 {
  int points = 0;
  double convex_volume = 0.0;
  double alpha = 0.0;
  double alpha_opt = 0.0;
  bool alpha_optimal = false;
  double alpha_volume = 0.0;
  int alpha_components = 0;
  long outside_in_convex = 0;
  long outside_in_alpha = 0;
  std::string message;
};

/// `inside`: converged points (x, y) row-major; `outside`: the non-converged ones. alpha <= 0: the
/// rule above (optimal_factor · CGAL's optimal α).
Hull2 hulls_2d(const std::vector<double>& inside, const std::vector<double>& outside, double alpha = 0.0,
               double optimal_factor = 2.0);
/// The same in 3-D (points (x, y, z) row-major).
Hull3 hulls_3d(const std::vector<double>& inside, const std::vector<double>& outside, double alpha = 0.0,
               double optimal_factor = 2.0);

}  // namespace quadcert::analysis::roa
