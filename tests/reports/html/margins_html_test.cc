// reports/html/margins_html.h: the 2-D outline of a projected polytope (known answers), and the
// section's refusal of a margins.json whose attainable set is not a 3-D polytope.
#include "reports/html/margins_html.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.h"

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
  constexpr double kShoelaceTol = 1e-12;  // integer vertices: the area sum is exact but for round-off
  EXPECT_NEAR(shoelace_area(ring), 6.0, kShoelaceTol);
}

TEST(MarginsSection, RefusesAnAttainableSetThatIsNotAPolytope) {
  MarginsInputs in;
  in.json = {{"margins", nlohmann::json::array()},
             {"motors", {{"vertices", {{0, 0, 0}, {1, 0, 0}}}, {"box_scale", 0.5}}}};
  EXPECT_THROW(margins_section(in), InputError);
  in.json["motors"]["vertices"] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, "x"}};
  EXPECT_THROW(margins_section(in), InputError);
}

// One margin of margins.json with its proved side (studies/margins.cc's shape): the table
// gets the proved column with the edge and status, the note the proved search's message, and the
// scan plot the tubes' proved metrics and both edges as vertical lines — the bracket.
MarginsInputs one_margin(bool with_proved) {
  MarginsInputs in;
  nlohmann::json m = {{"id", "M.disturbance"}, {"margin", "disturbance"}, {"unit", "1"}, {"status", "found"},
                      {"value", 1.5}, {"bracket", {1.5, 1.51}}, {"tolerance", 0.003}, {"simulations", 5},
                      {"evidence", "simulated"}, {"scan_csv", "scans/disturbance.csv"}};
  if (with_proved)
    m["proved"] = {{"status", "found"}, {"message", "proved at 1.2, not at 1.25 (4 tubes)"}, {"edge", 1.2},
                   {"not_proved", 1.25}, {"evidence", "proved"}, {"comparable", true},
                   {"tubes", {{{"value", 1.0}, {"proved", true}, {"metric", 0.5}, {"why", ""}},
                              {{"value", 1.25}, {"proved", false}, {"metric", 1.1}, {"why", "proved error bound"}},
                              {{"value", 1.2}, {"proved", true}, {"metric", 0.97}, {"why", ""}}}}};
  in.json = {{"margins", nlohmann::json::array({m})}};
  in.scans.emplace("scans/disturbance.csv",
                   CsvTable::parse("value,metric,pass,phase\n1,0.3,1,scan\n2,1.4,0,scan\n1.5,0.99,1,bisection\n", "scan",
                                   CsvParseOptions{true, {"phase"}}));
  return in;
}

TEST(MarginsSection, TheProvedSideIsAColumnAndTheBracketIsDrawn) {
  const Section s = margins_section(one_margin(true));
  EXPECT_NE(s.html.find("<th>proved</th>"), std::string::npos);
  EXPECT_NE(s.html.find("1.2<br><span class=\"note\">found</span>"), std::string::npos) << s.html;
  EXPECT_NE(s.html.find("Proved side: proved at 1.2, not at 1.25"), std::string::npos);
  ASSERT_TRUE(s.datasets.contains("proved_disturbance"));
  EXPECT_EQ(s.datasets["proved_disturbance"]["t"].size(), 3u);  // the tubes, sorted by v
  EXPECT_EQ(s.datasets["proved_disturbance"]["t"][0], 1.0);
  const auto& panel = s.figures[0]["panels"][0];
  EXPECT_EQ(panel["series"].size(), 4u);
  ASSERT_EQ(panel["vlines"].size(), 2u);
  EXPECT_EQ(panel["vlines"][0]["label"], "simulated edge");
  EXPECT_EQ(panel["vlines"][1]["label"], "proved edge");
  EXPECT_EQ(panel["vlines"][1]["x"], 1.2);
  // without it: no column, one line
  const Section plain = margins_section(one_margin(false));
  EXPECT_EQ(plain.html.find("<th>proved</th>"), std::string::npos);
  EXPECT_EQ(plain.figures[0]["panels"][0]["vlines"].size(), 1u);
  // a file's disturbance outside the class is said in the cell
  MarginsInputs outside = one_margin(true);
  outside.json["margins"][0]["proved"]["comparable"] = false;
  EXPECT_NE(margins_section(outside).html.find("the file's disturbance is not in the class"), std::string::npos);
}

}  // namespace
}  // namespace quadcert::reports
