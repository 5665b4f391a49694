// CGAL hulls and alpha shapes on shapes of known measure.
#include "analysis/roa_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "analysis/roa_sampling.h"

namespace quadcert::analysis::roa {
namespace {

constexpr double kPi = std::numbers::pi;
// Areas, lengths and volumes of order 1 with exact answers (vertices on the shape): round-off.
constexpr double kRoundoffTol = 1e-12;

TEST(RoaGeometry, SquareWithCornersHasUnitHullArea) {
  // the convex hull of points in [0,1]² that include the four corners is the square: area 1
  // exactly up to round-off
  std::vector<double> in = {0, 0, 1, 0, 1, 1, 0, 1};
  const auto u = sobol_design(500, 2, 3);
  in.insert(in.end(), u.begin(), u.end());
  const std::vector<double> out = {0.5, 0.5, 2.0, 2.0, -0.1, 0.5};  // one inside, two outside
  const Hull2 h = hulls_2d(in, out);
  EXPECT_NEAR(h.convex_area, 1.0, kRoundoffTol);
  EXPECT_EQ(h.convex_vertices, 4);
  EXPECT_EQ(h.outside_in_convex, 1);
  EXPECT_EQ(h.alpha_components, 1);
  EXPECT_TRUE(h.alpha_optimal);
  EXPECT_GT(h.alpha_opt, 0.0);
  EXPECT_LE(h.alpha_area, h.convex_area + 1e-12);
  EXPECT_EQ(h.outside_in_alpha, h.alpha_area > 0 ? 1 : 0);
}

TEST(RoaGeometry, GridSquareOutlinesAreItsCornersAndItsPerimeter) {
  // an 11 x 11 grid on [0,1]^2: the hull polygon is the 4 corners (CGAL convex_hull_2 drops the
  // 36 collinear boundary points), and at alpha = 0.25 (radius 0.5, far above the spacing 0.1)
  // every Delaunay face is interior, so the alpha boundary is the perimeter: 40 segments of
  // length 0.1, total 4, every endpoint on the square's boundary, up to round-off.
  std::vector<double> in;
  for (int i = 0; i <= 10; ++i)
    for (int k = 0; k <= 10; ++k) {
      in.push_back(0.1 * i);
      in.push_back(0.1 * k);
    }
  const Hull2 h = hulls_2d(in, {}, 0.25);
  ASSERT_EQ(h.convex_hull.size(), 4u);
  double signed_area = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& a = h.convex_hull[i];
    const auto& b = h.convex_hull[(i + 1) % 4];
    EXPECT_TRUE((a[0] == 0.0 || a[0] == 1.0) && (a[1] == 0.0 || a[1] == 1.0)) << a[0] << " " << a[1];
    signed_area += 0.5 * (a[0] * b[1] - b[0] * a[1]);
  }
  EXPECT_NEAR(signed_area, 1.0, kRoundoffTol);  // counter-clockwise
  EXPECT_EQ(h.alpha_boundary.size(), 40u);
  double length = 0;
  for (const auto& e : h.alpha_boundary) {
    length += std::hypot(e[2] - e[0], e[3] - e[1]);
    for (int k = 0; k < 4; k += 2) {
      const double x = e[static_cast<std::size_t>(k)], y = e[static_cast<std::size_t>(k) + 1];
      EXPECT_LT(std::min({std::fabs(x), std::fabs(1 - x), std::fabs(y), std::fabs(1 - y)}), 1e-12) << x << " " << y;
    }
  }
  EXPECT_NEAR(length, 4.0, kRoundoffTol);
}

TEST(RoaGeometry, RegularPolygonOnTheCircle) {
  // n points on the unit circle: hull = regular n-gon, area (n/2) sin(2π/n)
  const int n = 360;
  std::vector<double> in;
  for (int k = 0; k < n; ++k) {
    in.push_back(std::cos(2 * kPi * k / n));
    in.push_back(std::sin(2 * kPi * k / n));
  }
  in.push_back(0.0);
  in.push_back(0.0);
  const Hull2 h = hulls_2d(in, {});
  EXPECT_NEAR(h.convex_area, 0.5 * n * std::sin(2 * kPi / n), kRoundoffTol);
  EXPECT_EQ(h.convex_vertices, n);
}

std::vector<double> annulus_points(int n, double r0, double r1, std::vector<double>* hole) {
  const auto u = sobol_design(n, 2, 5);
  std::vector<double> in;
  for (std::size_t i = 0; i < u.size(); i += 2) {
    const double x = 2 * r1 * u[i] - r1, y = 2 * r1 * u[i + 1] - r1, r = std::hypot(x, y);
    if (r >= r0 && r <= r1) {
      in.push_back(x);
      in.push_back(y);
    } else if (r < r0 && hole) {
      hole->push_back(x);
      hole->push_back(y);
    }
  }
  return in;
}

TEST(RoaGeometry, AlphaShapeSeesTheAnnulusHole) {
  // uniform points in the annulus 1 <= r <= 2 (area 3π); the hole's points are the "non-converged"
  std::vector<double> hole;
  const int n = 1 << 15;
  const std::vector<double> in = annulus_points(n, 1.0, 2.0, &hole);
  const Hull2 h = hulls_2d(in, hole);
  const double spacing = std::sqrt(16.0 / n);  // of the design in the box [-2, 2]²
  // The convex hull fills the hole: area ≈ 4π (the inscribed polygon through the outer points)
  EXPECT_NEAR(h.convex_area, 4 * kPi, 2 * kPi * 2 * spacing);
  EXPECT_EQ(h.outside_in_convex, static_cast<long>(hole.size() / 2));
  // The alpha shape at twice the optimal α keeps the hole: its area is 3π up to a boundary strip of
  // one point spacing along both circles (perimeter 2π·3)
  EXPECT_NEAR(h.alpha_area, 3 * kPi, 6 * kPi * spacing);
  EXPECT_EQ(h.alpha_components, 1);
  EXPECT_DOUBLE_EQ(h.alpha, 2 * h.alpha_opt);
  EXPECT_LT(h.alpha, 0.25);  // well below the hole's squared radius 1
  // At the optimal α itself the shape is just connected and keeps pinholes (Delaunay triangles
  // slightly above the threshold) inside the annulus: measured 8.66 against 3π = 9.42 — why the
  // rule doubles it.
  const Hull2 at_opt = hulls_2d(in, hole, 0.0, 1.0);
  std::printf("annulus 3π = %.4f: convex %.4f, alpha(2 α_opt = %.3g) %.4f, alpha(α_opt) %.4f; hole points in hull %ld, in alpha %ld\n",
              3 * kPi, h.convex_area, h.alpha, h.alpha_area, at_opt.alpha_area, h.outside_in_convex, h.outside_in_alpha);
  EXPECT_LT(at_opt.alpha_area, h.alpha_area);
  EXPECT_LT(h.outside_in_alpha, h.outside_in_convex / 50);  // the hole is (almost) all outside
  EXPECT_FALSE(h.alpha_boundary.empty());
  // a given α is used as given
  const Hull2 big = hulls_2d(in, hole, 4.0);
  EXPECT_FALSE(big.alpha_optimal);
  EXPECT_DOUBLE_EQ(big.alpha, 4.0);
  // α ≥ the hole's squared radius: no hole; only skinny triangles on the outer hull (circumradius²
  // above 4) stay out
  EXPECT_LE(big.alpha_area, big.convex_area);
  constexpr double kSkinnyTrianglesRelTol = 1e-3;  // the left-out outer triangles: below 0.1 % of the area
  EXPECT_NEAR(big.alpha_area, big.convex_area, kSkinnyTrianglesRelTol * big.convex_area);
}

TEST(RoaGeometry, CubeAndBallVolumes) {
  std::vector<double> cube = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 1, 0, 1, 0, 1, 1, 1, 1, 1};
  const auto u = sobol_design(4096, 3, 9);
  cube.insert(cube.end(), u.begin(), u.end());
  const Hull3 c = hulls_3d(cube, {0.5, 0.5, 0.5, 1.5, 0.5, 0.5});
  EXPECT_NEAR(c.convex_volume, 1.0, kRoundoffTol);
  EXPECT_EQ(c.outside_in_convex, 1);
  EXPECT_EQ(c.alpha_components, 1);
  EXPECT_LE(c.alpha_volume, 1.0 + 1e-12);
  EXPECT_GT(c.alpha_volume, 0.8);  // the solid cube minus a boundary layer of about one spacing (0.06)
  // ball of radius 1: points of a design in [-1,1]³ with r <= 1; hull volume below 4π/3 by a
  // surface layer of about one spacing h = (8/N)^{1/3}
  std::vector<double> ball;
  const int n = 1 << 14;
  const auto v = sobol_design(n, 3, 2);
  for (std::size_t i = 0; i < v.size(); i += 3) {
    const double x = 2 * v[i] - 1, y = 2 * v[i + 1] - 1, z = 2 * v[i + 2] - 1;
    if (x * x + y * y + z * z <= 1) ball.insert(ball.end(), {x, y, z});
  }
  const Hull3 b = hulls_3d(ball, {});
  const double h = std::cbrt(8.0 / n);
  EXPECT_LT(b.convex_volume, 4 * kPi / 3);
  EXPECT_GT(b.convex_volume, 4 * kPi / 3 - 4 * kPi * h);
  EXPECT_LE(b.alpha_volume, b.convex_volume + 1e-12);
}

TEST(RoaGeometry, DegenerateInputHasNoArea) {
  const Hull2 h = hulls_2d({0, 0, 1, 1, 2, 2}, {});  // collinear
  EXPECT_EQ(h.convex_area, 0.0);
  EXPECT_FALSE(h.message.empty());
  const Hull3 c = hulls_3d({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
  EXPECT_EQ(c.convex_volume, 0.0);
  EXPECT_FALSE(c.message.empty());
}

}  // namespace
}  // namespace quadcert::analysis::roa
