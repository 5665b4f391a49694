// reports/margins_section.h: the 2-D outline of a projected polytope (known answers), and the
// section's refusal of a margins.json whose attainable set is not a 3-D polytope.
#include "reports/margins_section.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/errors.h"

namespace quadcert::reports {
namespace {

double shoelace_area(const std::vector<std::array<double, 2>>& ring) {
  double a = 0;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) a += ring[i][0] * ring[i + 1][1] - ring[i + 1][0] * ring[i][1];
  return 0.5 * a;
}

TEST(ProjectedOutline, CubeProjectsToItsSquareFace) {
  // the cube [-1, 1]^3: on every coordinate plane a square of area 4 with 4 corners (+ closure)
  std::vector<std::array<double, 3>> v;
  for (int i = 0; i < 8; ++i) v.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  for (auto [a, b] : {std::pair{0, 1}, {0, 2}, {1, 2}}) {
    const auto ring = projected_outline(v, a, b);
    ASSERT_EQ(ring.size(), 5u);
    EXPECT_EQ(ring.front(), ring.back());  // closed
    EXPECT_DOUBLE_EQ(shoelace_area(ring), 4.0);  // > 0: counter-clockwise
  }
}

TEST(ProjectedOutline, OctahedronInteriorVerticesAreDropped) {
  // octahedron ±e_j scaled by (1, 2, 3): on the (x, z) plane the rhombus |x| + |z|/3 <= 1, area
  // 2·1·3 = 6; the ±e_y vertices project onto the origin, inside it
  const std::vector<std::array<double, 3>> v = {{1, 0, 0}, {-1, 0, 0}, {0, 2, 0}, {0, -2, 0}, {0, 0, 3}, {0, 0, -3}};
  const auto ring = projected_outline(v, 0, 2);
  EXPECT_EQ(ring.size(), 5u);
  EXPECT_NEAR(shoelace_area(ring), 6.0, 1e-12);
}

TEST(MarginsSection, RefusesAnAttainableSetThatIsNotAPolytope) {
  MarginsInputs in;
  in.json = {{"margins", nlohmann::json::array()},
             {"motors", {{"vertices", {{0, 0, 0}, {1, 0, 0}}}, {"box_scale", 0.5}}}};
  EXPECT_THROW(margins_section(in), InputError);
  in.json["motors"]["vertices"] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, "x"}};
  EXPECT_THROW(margins_section(in), InputError);
}

}  // namespace
}  // namespace quadcert::reports
