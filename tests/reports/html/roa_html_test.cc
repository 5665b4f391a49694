// reports/html/roa_html.h: the slice plots draw what roa.json carries — the CGAL convex hull
// polygon and the alpha-shape boundary of the converged samples (one SVG vertex per hull vertex
// of roa.json), and the certified level set when there is one.
#include "reports/html/roa_html.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "reports/formats/csv_table.h"
#include "studies/roa.h"
#include "tests/shipped_configs.h"

namespace quadcert::reports {
namespace {

config::Config small_s2(const std::string& extra = "") {
  std::string s = quadcert::testing::shipped_config_text("paper_s2");
  s += "roa:\n  samples: 16\n  slice_samples: 64\n  horizon: 3.0\n" + extra +
       "  slices:\n    - {name: roll, x: e_phi, y: p, x_range: [-1, 1], y_range: [-10, 10]}\n"
       "  cells: {nx: 4, ny: 4, tau: 0.1}\n";
  return config::parse_config(s, "s2.yaml");
}

RoaInputs inputs_of(const studies::RoaResult& o) {
  RoaInputs in;
  in.json = o.json;
  for (const auto& [file, text] : o.cell_csvs) in.cells["roll"] = CsvTable::parse(text, file);
  for (const auto& [file, text] : o.slice_csvs) in.samples["roll"] = CsvTable::parse(text, file);
  return in;
}

std::size_t count(const std::string& h, const std::string& what) {
  std::size_t n = 0;
  for (auto at = h.find(what); at != std::string::npos; at = h.find(what, at + 1)) ++n;
  return n;
}

TEST(RoaSection, SlicePlotDrawsTheHullAndTheAlphaBoundaryOfRoaJson) {
  const config::Config cfg = small_s2();
  const studies::RoaResult o = studies::run_roa(cfg, config::read_roa(cfg));
  const auto& hu = o.json["slices"][0]["sampled"]["hulls"];
  ASSERT_GE(hu["convex_hull_vertices"].size(), 3u) << "the fixture must have converged samples to outline";
  ASSERT_FALSE(hu["alpha_boundary_edges"].empty());
  EXPECT_EQ(hu["convex_hull_vertices"].size(), o.study.slices[0].hulls.convex_hull.size());
  EXPECT_EQ(hu["alpha_boundary_edges"].size(), o.study.slices[0].hulls.alpha_boundary.size());
  const std::string h = roa_section(inputs_of(o)).html;
  EXPECT_EQ(count(h, "<polygon class=\"convex-hull\""), 1u);
  EXPECT_EQ(count(h, "<path class=\"alpha-boundary\""), 1u);
  // one "x,y" pair per hull vertex in the polygon's points attribute
  const auto p0 = h.find("points=\"", h.find("<polygon class=\"convex-hull\"")) + 8;
  const std::string pts = h.substr(p0, h.find('"', p0) - p0);
  EXPECT_EQ(count(pts, ","), hu["convex_hull_vertices"].size());
  // one move-to per alpha-boundary edge
  const auto d0 = h.find("d=\"", h.find("<path class=\"alpha-boundary\"")) + 3;
  EXPECT_EQ(count(h.substr(d0, h.find('"', d0) - d0), "M"), hu["alpha_boundary_edges"].size());
  EXPECT_NE(h.find("dashed: convex hull of the converged samples"), std::string::npos);
}

TEST(RoaSection, CertifiedMaskBoundaryIsDrawnCellEdgeByCellEdge) {
  // a hand-made 4 x 4 mask with the 2 x 2 block (1..2, 1..2) inside: its boundary is 8 cell edges
  // (2 per side); on the slice [-1, 1]² of the 360 x 300 plot (pad 40) the block spans
  // x in [-0.5, 0.5] -> [110, 250] px
  const config::Config cfg = small_s2();
  RoaInputs in = inputs_of(studies::run_roa(cfg, config::read_roa(cfg)));
  auto& sl = in.json["slices"][0];
  sl["x_range"] = {-1.0, 1.0};
  sl["y_range"] = {-1.0, 1.0};
  sl["certified_mask"] = {{"n", 4}, {"cells", "0000011001100000"}};
  const std::string h = roa_section(in).html;
  const auto p0 = h.find("<path class=\"certified-level\"");
  ASSERT_NE(p0, std::string::npos);
  const auto d0 = h.find("d=\"", p0) + 3;
  const std::string d = h.substr(d0, h.find('"', d0) - d0);
  EXPECT_EQ(count(d, "M"), 8u) << d;
  EXPECT_NE(d.find("M110.00 "), std::string::npos) << d;
  EXPECT_NE(d.find("L250.00 "), std::string::npos) << d;
  EXPECT_EQ(d.find("M40.00 "), std::string::npos) << "no edge on the outside cells: " << d;
  EXPECT_NE(h.find("blue: the certified level set"), std::string::npos);
  // an all-zero mask draws nothing
  sl["certified_mask"] = {{"n", 4}, {"cells", std::string(16, '0')}};
  EXPECT_EQ(roa_section(in).html.find("<path class=\"certified-level\""), std::string::npos);
}

}  // namespace
}  // namespace quadcert::reports
