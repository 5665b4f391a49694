// studies/roa.h: roa.json states what it describes (provenance with the resolved gains,
// evidence `sampled`, the certified estimate "not applicable" with its reason) and its numbers
// are the study's; roa_samples.csv has one row per box sample with its class; one cell CSV per
// slice with nx·ny rows.
#include "studies/roa.h"
#include "tests/shipped_configs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace quadcert::studies {
namespace {

config::Config small_s2(const std::string& extra = "") {
  std::string s = quadcert::testing::shipped_config_text("paper_s2");
  s += "roa:\n  samples: 40\n  slice_samples: 20\n  horizon: 3.0\n" + extra +
       "  slices:\n    - {name: roll, x: e_phi, y: p, x_range: [-1, 1], y_range: [-10, 10]}\n"
       "    - {name: yaw, x: e_psi, y: r, x_range: [-1, 1], y_range: [-10, 10]}\n"
       "  cells: {nx: 6, ny: 5, tau: 0.1}\n";
  return config::parse_config(s, "s2.yaml");
}

long lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

TEST(RoaResult, JsonStatesWhatItDescribesAndCarriesTheStudysNumbers) {
  const config::Config cfg = small_s2();
  const config::RoaConfig rc = config::read_roa(cfg);
  const RoaResult o = run_roa(cfg, rc);
  const auto& j = o.json;
  EXPECT_EQ(j["config_sha256"], cfg.sha256);
  EXPECT_EQ(j["resolved_parameters"]["controller"]["C1"][0].get<double>(), cfg.loop.gains.C1[0]);
  EXPECT_TRUE(j.contains("git_revision"));
  EXPECT_EQ(j["evidence"], "sampled");
  EXPECT_EQ(j["run"], o.run);
  EXPECT_EQ(j["certified"]["status"], "not_applicable");
  EXPECT_FALSE(j["certified"]["reason"].get<std::string>().empty());
  const auto& c = o.study.box.counts;
  EXPECT_EQ(j["box"]["counts"]["converged"].get<long>(), c[0]);
  EXPECT_EQ(j["box"]["counts"]["diverged"].get<long>(), c[1]);
  EXPECT_EQ(j["box"]["counts"]["singular"].get<long>(), c[2]);
  EXPECT_EQ(j["box"]["counts"]["undecided"].get<long>(), c[3]);
  EXPECT_EQ(c[0] + c[1] + c[2] + c[3], 40);
  ASSERT_EQ(j["slices"].size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& s = o.study.slices[k];
    EXPECT_EQ(j["slices"][k]["name"], s.spec.name);
    EXPECT_EQ(j["slices"][k]["inclusion"]["sampled_vs_cell_map_disagreement"].get<double>(), s.disagreement);
    EXPECT_EQ(j["slices"][k]["cell_map"]["basin_area"].get<double>(), s.cells.scm_basin_area);
  }
  EXPECT_EQ(lines(o.samples_csv), 41);  // header + one row per box sample
  std::istringstream rows(o.samples_csv);
  std::string row;
  std::getline(rows, row);
  EXPECT_EQ(row, "e_phi,e_theta,e_psi,p,q,r,class,t_converge");
  for (std::size_t i = 0; std::getline(rows, row); ++i) {
    const std::string cls(analysis::roa::to_string(o.study.box.outcome[i]));
    EXPECT_NE(row.find("," + cls + ","), std::string::npos) << row;
  }
  ASSERT_EQ(o.cell_csvs.size(), 2u);
  EXPECT_EQ(lines(o.cell_csvs.at("roa_cells_roll.csv")), 1 + 6 * 5);
  EXPECT_EQ(lines(o.cell_csvs.at("roa_cells_yaw.csv")), 1 + 6 * 5);
}

TEST(RoaResult, ZeroDisturbanceCarriesTheCertifiedEstimate) {
  // paper_s2 with roa.disturbance: zero — the certified block states status, method, level,
  // coefficients, evidence and the confirmation counts of the study; each slice its inclusion
  const config::Config cfg = small_s2("  disturbance: zero\n");
  const config::RoaConfig rc = config::read_roa(cfg);
  ASSERT_TRUE(rc.zero_disturbance);
  const RoaResult o = run_roa(cfg, rc);
  const auto& c = o.json["certified"];
  const auto& r = o.study.certified;
  ASSERT_EQ(c["status"], "certified") << c.dump(2);
  EXPECT_NE(c["method"].get<std::string>().find("theorem-1 V, sound form"), std::string::npos);
  EXPECT_EQ(c["level"].get<double>(), r.level);
  EXPECT_GT(r.level, 0.0);
  EXPECT_EQ(c["h1"].get<double>(), r.h1);
  EXPECT_EQ(c["theta_max"].get<double>(), 1.0);
  EXPECT_EQ(c["V_res"].get<double>(), 0.0);
  EXPECT_EQ(c["evidence"], "sampled");
  EXPECT_EQ(c["confirm"]["runs"].get<long>(), r.confirm_runs);
  EXPECT_EQ(c["confirm"]["counts"]["converged"].get<long>(), r.confirm_runs);
  EXPECT_EQ(c["confirm"]["failures"].get<long>(), 0);
  EXPECT_EQ(c["V_of_file_initial_state"].get<double>(), o.study.certified_v_base);
  EXPECT_NE(o.json["disturbance"].get<std::string>().find("zero"), std::string::npos);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& inc = o.json["slices"][k]["inclusion"]["certified_in_sampled"];
    EXPECT_EQ(inc["samples_inside_certified"].get<long>(), o.study.slices[k].certified_inside);
    EXPECT_TRUE(inc["holds"].get<bool>());
    EXPECT_EQ(o.json["slices"][k]["certified_mask"]["cells"].get<std::string>().size(), 48u * 48u);
  }
}

}  // namespace
}  // namespace quadcert::studies
