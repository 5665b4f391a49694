// `quadcert roa` end to end on a small problem: the files it writes, determinism with
// --jobs 1 vs --jobs 2, and bad roa: input (exit 2, every problem listed, nothing written).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "tests/apps/test_process.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::read_file;
using testing::run_quadcert;
using testing::scratch_dir;
using testing::write_file;

const fs::path kS2 = fs::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml";

std::string with_roa(const std::string& roa) {
  std::string s = read_file(kS2);
  if (!s.empty() && s.back() != '\n') s += '\n';
  return s + roa;
}

const char* kSmall =
    "roa:\n"
    "  samples: 64\n"
    "  slice_samples: 32\n"
    "  horizon: 4.0\n"
    "  slices:\n"
    "    - {name: roll, x: e_phi, y: p, x_range: [-1, 1], y_range: [-10, 10]}\n"
    "  cells: {nx: 12, ny: 10, tau: 0.1}\n";

TEST(RoaCli, WritesEveryFileAndIsDeterministicInJobs) {
  const fs::path dir = scratch_dir("roa_cli");
  write_file(dir / "s2.yaml", with_roa(kSmall));
  const auto a = run_quadcert({"roa", (dir / "s2.yaml").string(), "--out", (dir / "j1").string(), "--jobs", "1"}, dir);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = run_quadcert({"roa", (dir / "s2.yaml").string(), "--out", (dir / "j2").string(), "--jobs", "2"}, dir);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  for (const char* f : {"roa.json", "roa_samples.csv", "roa_cells_roll.csv"}) {
    ASSERT_TRUE(fs::exists(dir / "j1" / f)) << f;
    ASSERT_TRUE(fs::exists(dir / "j2" / f)) << f;
  }
  EXPECT_EQ(read_file(dir / "j1/roa_samples.csv"), read_file(dir / "j2/roa_samples.csv"));
  EXPECT_EQ(read_file(dir / "j1/roa_cells_roll.csv"), read_file(dir / "j2/roa_cells_roll.csv"));
  const auto j = nlohmann::json::parse(read_file(dir / "j1/roa.json"));
  long total = 0;
  for (const auto& [k, v] : j["box"]["counts"].items()) total += v.get<long>();
  EXPECT_EQ(total, 64);
  EXPECT_EQ(j["slices"].size(), 1u);
  EXPECT_EQ(j["slices"][0]["cell_map"]["nx"], 12);
  // the cell map's warnings are on stderr, not only in the file (this slice's samples
  // start from the file's state, its cell map from zero off the slice: they disagree)
  const auto& warnings = j["slices"][0]["cell_map"]["warnings"];
  ASSERT_FALSE(warnings.empty());
  for (const auto& w : warnings)
    EXPECT_NE(a.err.find("roa: WARNING: slice roll: cell map: " + w.get<std::string>()), std::string::npos) << a.err;
  EXPECT_EQ(j["certified"]["status"], "not_applicable");
  // roa_samples.csv: header + 64 rows
  const std::string csv = read_file(dir / "j1/roa_samples.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 65);
}

TEST(RoaCli, ZeroDisturbanceIsCertifiedWithTheoremOnesV) {
  // roa.disturbance: zero -> the certified estimate applies (z = 0): exit 0, roa.json's certified
  // block with status, level and the confirmation, and the command says so on stderr
  const fs::path dir = scratch_dir("roa_cli_zero");
  std::string small = kSmall;
  small.insert(small.find("  slices:"), "  disturbance: zero\n  certified: {confirm_samples: 12}\n");
  write_file(dir / "s2.yaml", with_roa(small));
  const auto r = run_quadcert({"roa", (dir / "s2.yaml").string(), "--out", (dir / "out").string()}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("certified (theorem-1 V): certified"));
  const auto j = nlohmann::json::parse(read_file(dir / "out/roa.json"));
  EXPECT_EQ(j["certified"]["status"], "certified");
  EXPECT_GT(j["certified"]["level"].get<double>(), 0.0);
  EXPECT_EQ(j["certified"]["confirm"]["runs"], 12);
  EXPECT_EQ(j["certified"]["confirm"]["failures"], 0);
  EXPECT_EQ(j["certified"]["evidence"], "sampled");
  EXPECT_TRUE(j["slices"][0]["inclusion"]["certified_in_sampled"]["holds"].get<bool>());
}

TEST(RoaCli, ProvedCellsAreInRoaJsonOnStderrAndInTheReport) {
  // roa.proved on a small roll slice of S2 with its reach: class: the tubes from cells
  // of ±0.1 rad × ±1 rad/s prove convergence for every disturbance of the class; roa.json has the
  // partition, stderr the line, and the report draws the cells under the samples.
  const fs::path dir = scratch_dir("roa_cli_proved");
  std::string small = kSmall;
  small.replace(small.find("x_range: [-1, 1], y_range: [-10, 10]"), 36, "x_range: [-0.2, 0.2], y_range: [-2, 2]");
  small += "  proved: {max_tubes: 6, min_width: 0.5}\n";
  write_file(dir / "s2.yaml", with_roa(small));
  const auto r = run_quadcert({"roa", (dir / "s2.yaml").string(), "--out", (dir / "out").string()}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("roa: slice roll: proved cells: "));
  const auto j = nlohmann::json::parse(read_file(dir / "out/roa.json"));
  const auto& p = j["slices"][0]["proved"];
  ASSERT_TRUE(p.is_object());
  EXPECT_EQ(p["status"], "ok");
  EXPECT_GT(p["certified"].get<double>(), 0.0) << p["message"];
  // the three fractions partition the slice: they sum to 1 up to the round-off of their sums
  constexpr double kFractionSumTol = 1e-12;
  EXPECT_NEAR(p["certified"].get<double>() + p["refuted"].get<double>() + p["undecided"].get<double>(), 1.0, kFractionSumTol);
  EXPECT_LE(p["tubes"].get<int>(), 6);
  EXPECT_EQ(p["contradictions"], 0);
  EXPECT_FALSE(p["comparable"].get<bool>());  // Table 1 jumps at 2 s
  EXPECT_THAT(p["class_note"].get<std::string>(), HasSubstr("jumps at 2 s"));
  ASSERT_FALSE(p["cells"].empty());
  for (const auto& c : p["cells"]) EXPECT_TRUE(c.contains("x") && c.contains("y") && c.contains("verdict"));
  const auto rep = run_quadcert({"report", (dir / "out").string()}, dir);
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  const std::string html = read_file(dir / "out/index.html");
  EXPECT_THAT(html, HasSubstr("class=\"proved-cell certified\""));
  EXPECT_THAT(html, HasSubstr("Proved cells</b> of roll"));
}

TEST(RoaCli, BadRoaSectionListsEveryProblem) {
  const fs::path dir = scratch_dir("roa_cli_bad");
  write_file(dir / "bad.yaml", with_roa("roa:\n"
                                        "  samples: 0\n"
                                        "  alpha: -1\n"
                                        "  disturbance: gusty\n"
                                        "  box: {lo: [0, 0, 0, 0, 0, 0], hi: [0, 1, 1, 1, 1, -1]}\n"
                                        "  slices:\n"
                                        "    - {name: s, x: e_phi, y: omega, x_range: [1, 0], y_range: [0, 1]}\n"));
  const auto r = run_quadcert({"roa", (dir / "bad.yaml").string(), "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("roa.samples"));
  EXPECT_THAT(r.err, HasSubstr("roa.alpha"));
  EXPECT_THAT(r.err, HasSubstr("roa.disturbance"));
  EXPECT_THAT(r.err, HasSubstr("roa.box.hi[0]"));       // lo == hi: empty
  EXPECT_THAT(r.err, HasSubstr("the box is empty"));
  EXPECT_THAT(r.err, HasSubstr("roa.box.hi[5]"));       // lo > hi
  EXPECT_THAT(r.err, HasSubstr("unknown state"));
  EXPECT_THAT(r.err, HasSubstr("roa.slices[0].x_range"));
  EXPECT_FALSE(fs::exists(dir / "out" / "roa.json"));
}

}  // namespace
}  // namespace quadcert
