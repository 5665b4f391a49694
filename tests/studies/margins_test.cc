// studies/margins.h (what `quadcert margins` and `reproduce` write): one scan CSV and one
// edge CSV per margin, margins.json carries the result's numbers and its provenance, each scan
// CSV has one row per evaluation of the edge search, and with motors the torque distance.
#include "studies/margins.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/formats/csv_table.h"
#include "tests/apps/test_process.h"

namespace quadcert::studies {
namespace {

std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(MarginsResult, EveryMarginHasItsScanAndEdgeAndTheJsonCarriesTheResult) {
  const std::filesystem::path src(QUADCERT_SOURCE_DIR);
  std::string text = testing::without_section(text_of(src / "configs/paper_s2.yaml"), "margins");
  text.replace(text.find("horizon: 10.0"), 13, "horizon: 3.0");
  text += "\nmargins:\n  margins: [disturbance, torque_limit]\n  scan_points: 4\n  spec: {error_after: 1.0}\n" +
          text_of(src / "configs/airframes/crazyflie21.yaml");
  const config::Config cfg = config::parse_config(text, "s2.yaml");
  const MarginsResult f = run_margins(cfg, config::read_margins(cfg));
  ASSERT_EQ(f.result.margins.size(), 2u);
  const auto j = nlohmann::json::parse(f.files.at("margins.json"));
  EXPECT_EQ(j["config_sha256"], cfg.sha256);
  EXPECT_EQ(j["simulations"].get<int>(), f.result.simulations);
  ASSERT_EQ(j["margins"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& m = f.result.margins[i];
    const std::string name(analysis::to_string(m.kind));
    EXPECT_EQ(j["margins"][i]["id"], "M." + name);
    EXPECT_EQ(j["margins"][i]["simulations"].get<int>(), m.edge.evaluations);
    const std::string& scan = f.files.at("scans/" + name + ".csv");
    // header + one row per evaluation (scan points and bisection midpoints)
    EXPECT_EQ(std::count(scan.begin(), scan.end(), '\n'), 1 + static_cast<long>(m.edge.scan.size() + m.edge.bisection.size()));
    EXPECT_TRUE(f.files.count("edges/" + name + ".csv")) << name;
    // the numbers round-trip (reports/formats/csv_number.h): read back, the scan holds the same doubles
    reports::CsvParseOptions o;
    o.allow_infinite = true;
    o.text_columns = {"phase"};
    const reports::CsvTable t = reports::CsvTable::parse(scan, name, o);
    for (std::size_t k = 0; k < m.edge.scan.size(); ++k) {
      EXPECT_EQ(t.column("value")[k], m.edge.scan[k].value) << name << " row " << k;
      const double metric = m.edge.scan[k].eval.metric;
      if (std::isfinite(metric)) {
        EXPECT_EQ(t.column("metric")[k], metric) << name << " row " << k;
      }
    }
  }
  ASSERT_TRUE(f.files.count("torque_distance.csv"));
  EXPECT_EQ(f.files.at("torque_distance.csv").rfind("t,distance,u1_p,u1_q,u1_r\n", 0), 0u);
  EXPECT_NE(f.summary.find("disturbance"), std::string::npos) << f.summary;
}

// The first-failure refinement is written out: its grid points are rows of phase
// "refinement" of the scan CSV (read back as the same doubles) and margins.json states its step,
// its threshold and its count.
TEST(MarginsResult, TheRefinementGridIsInTheScanCsvAndTheJson) {
  const std::filesystem::path src(QUADCERT_SOURCE_DIR);
  std::string text = testing::without_section(text_of(src / "configs/paper_s2.yaml"), "margins");
  text.replace(text.find("horizon: 10.0"), 13, "horizon: 3.0");
  text += "\nmargins:\n  margins: [disturbance]\n  scan_points: 4\n  spec: {error_after: 1.0}\n"
          "  resolution: {disturbance: 0.1}\n";
  const config::Config cfg = config::parse_config(text, "s2.yaml");
  const MarginsResult f = run_margins(cfg, config::read_margins(cfg));
  const analysis::EdgeResult& e = f.result.margins.at(0).edge;
  ASSERT_FALSE(e.refinement.empty()) << e.message;
  const auto j = nlohmann::json::parse(f.files.at("margins.json"));
  const auto& r = j["margins"][0]["refinement"];
  EXPECT_EQ(r["resolution"].get<double>(), 0.1);
  EXPECT_EQ(r["near"].get<double>(), 0.35);
  EXPECT_EQ(r["simulations"].get<std::size_t>(), e.refinement.size());
  EXPECT_FALSE(r["truncated"].get<bool>());
  reports::CsvParseOptions o;
  o.allow_infinite = true;
  o.text_columns = {"phase"};
  const reports::CsvTable t = reports::CsvTable::parse(f.files.at("scans/disturbance.csv"), "scan", o);
  ASSERT_EQ(t.rows(), e.scan.size() + e.refinement.size() + e.bisection.size());
  for (std::size_t k = 0; k < e.refinement.size(); ++k) {
    const std::size_t row = e.scan.size() + k;
    EXPECT_EQ(t.text_column("phase")[row], "refinement") << row;
    EXPECT_EQ(t.column("value")[row], e.refinement[k].value) << row;
  }
}

}  // namespace
}  // namespace quadcert::studies
