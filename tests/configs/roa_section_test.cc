// configs/roa_section.h: the roa: section's defaults, its keys, and that every command's loader
// validates it (a bad roa: section used to pass `quadcert simulate` and `check`, exit 0).
#include "configs/roa_section.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace quadcert::config {
namespace {

std::string s2_text() {
  std::ifstream in(std::filesystem::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  if (!s.empty() && s.back() != '\n') s += '\n';
  return s;
}

TEST(RoaSection, DefaultsWithoutTheSection) {
  const Config cfg = parse_config(s2_text(), "s2.yaml");
  const RoaConfig rc = read_roa(cfg);
  EXPECT_EQ(rc.controller, "");
  ASSERT_EQ(rc.slices.size(), 3u);
  EXPECT_EQ(rc.slices[0].name, "roll");
  EXPECT_EQ(rc.lo.size(), 6u);
  EXPECT_EQ(rc.hi[3], 20.0);
  EXPECT_EQ(rc.system.settle_band, cfg.metrics.settle_band);  // the metrics' band decides "converged"
  EXPECT_EQ(rc.cells.jobs, rc.box_params.jobs);
}

TEST(RoaSection, KeysAreRead) {
  const Config cfg = parse_config(
      s2_text() + "roa:\n  controller: fdoacm\n  samples: 77\n  seed: 9\n  jobs: 3\n  alpha: 0.5\n"
                  "  box: {lo: [-1, -1, -1, -5, -5, -5], hi: [1, 1, 1, 5, 5, 5]}\n"
                  "  slices: [{name: a, x: e_theta, y: q, x_range: [-0.5, 0.5], y_range: [-2, 2]}]\n"
                  "  cells: {nx: 7, ny: 9, tau: 0.2}\n",
      "s2.yaml");
  const RoaConfig rc = read_roa(cfg);
  EXPECT_EQ(rc.controller, "fdoacm");
  EXPECT_EQ(rc.box_params.samples, 77);
  EXPECT_EQ(rc.box_params.seed, 9u);
  EXPECT_EQ(rc.cells.seed, 9u);
  EXPECT_EQ(rc.cells.jobs, 3);
  ASSERT_TRUE(rc.alpha.has_value());
  EXPECT_EQ(*rc.alpha, 0.5);
  EXPECT_EQ(rc.hi[5], 5.0);
  ASSERT_EQ(rc.slices.size(), 1u);
  EXPECT_EQ(rc.slices[0].y, "q");
  EXPECT_EQ(rc.slices[0].y_range[1], 2.0);
  EXPECT_EQ(rc.cells.ny, 9);
  EXPECT_FALSE(rc.zero_disturbance);  // default: the file's d(t)
  const RoaConfig z = read_roa(parse_config(
      s2_text() + "roa:\n  disturbance: zero\n  certified: {theta_max: 1.2, directions: 5, times: 3, confirm_samples: 7, grid: 9}\n",
      "s2.yaml"));
  EXPECT_TRUE(z.zero_disturbance);
  EXPECT_EQ(z.certified.theta_max, 1.2);
  EXPECT_EQ(z.certified.directions, 5);
  EXPECT_EQ(z.certified.times, 3);
  EXPECT_EQ(z.certified.confirm_samples, 7);
  EXPECT_EQ(z.certified_grid, 9);
}

TEST(RoaSection, TheLoaderRefusesABadSectionWithEveryProblem) {
  try {
    (void)parse_config(s2_text() + "roa:\n  samples: -5\n  smaples: 3\n  disturbance: windy\n  certified: {theta_max: 2}\n  box: {lo: [0, 0, 0, 0, 0, 0], hi: [1, 1, 0, 1, 1, 1]}\n",
                       "s2.yaml");
    FAIL() << "a bad roa: section was accepted at load";
  } catch (const InputError& e) {
    std::vector<std::string> fields;
    for (const Problem& p : e.problems()) fields.push_back(p.field);
    EXPECT_THAT(fields, ::testing::IsSupersetOf({"roa.samples", "roa.smaples", "roa.disturbance", "roa.certified.theta_max", "roa.box.hi[2]"})) << e.what();
  }
}

TEST(RoaSection, ProvedCellsTakeTheReachSectionAndNeedIt) {
  // paper_s2.yaml has a reach: section: roa.proved takes its class and step
  const RoaConfig rc = read_roa(parse_config(s2_text() + "roa:\n  proved: {max_tubes: 5, min_width: 0.5, time_limit: 20}\n", "s2.yaml"));
  ASSERT_TRUE(rc.proved.has_value());
  EXPECT_EQ(rc.proved->max_tubes, 5);
  EXPECT_EQ(rc.proved->min_width, 0.5);
  EXPECT_EQ(rc.proved->time_limit, 20.0);
  EXPECT_EQ(rc.proved->reach.disturbance.D, Vec3d(8.0, 8.0, 8.4));
  EXPECT_EQ(rc.proved->reach.step, 0.01);
  EXPECT_FALSE(read_roa(parse_config(s2_text(), "s2.yaml")).proved.has_value());
  // without reach: exit 2 naming roa.proved; bad settings name their fields
  std::string bare = s2_text();
  const auto at = bare.find("\nreach:");
  ASSERT_NE(at, std::string::npos);
  auto end = bare.find("\n", at + 1);
  while (end != std::string::npos && end + 1 < bare.size() && (bare[end + 1] == ' ' || bare[end + 1] == '#')) end = bare.find("\n", end + 1);
  bare.erase(at, end == std::string::npos ? std::string::npos : end - at);
  try {
    (void)parse_config(bare + "roa:\n  proved: {max_tubes: 5}\n", "s2.yaml");
    FAIL() << "roa.proved without reach: was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("roa.proved: needs a reach: section"));
  }
  try {
    (void)parse_config(s2_text() + "roa:\n  proved: {max_tubes: 0, min_width: 2, tubes: 3}\n", "s2.yaml");
    FAIL() << "bad roa.proved settings were accepted";
  } catch (const InputError& e) {
    std::vector<std::string> fields;
    for (const Problem& p : e.problems()) fields.push_back(p.field);
    EXPECT_THAT(fields, ::testing::IsSupersetOf({"roa.proved.max_tubes", "roa.proved.min_width", "roa.proved.tubes"})) << e.what();
  }
}

}  // namespace
}  // namespace quadcert::config
