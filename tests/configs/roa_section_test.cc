// configs/roa_section.h: the roa: section's defaults, its keys, and that every command's loader
// validates it (a bad roa: section used to pass `quadcert simulate` and `check`, exit 0).
#include "configs/roa_section.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "configs/schema.h"
#include "tests/configs/field_table_checks.h"
#include "tests/shipped_configs.h"

namespace quadcert::config {
namespace {

using namespace testing;  // the field-table checks (tests/configs/field_table_checks.h)

std::string s2_text() { return quadcert::testing::shipped_config_text("paper_s2"); }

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

// --- the field tables: one statement of each key --------------------------------------------

TEST(RoaSection, EveryKeyIsStatedOnceReadBackAndDefaultedAsPrinted) {
  const Values top = {{"controller", "fdoacm"}, {"samples", "100"}, {"slice_samples", "50"}, {"seed", "7"}, {"jobs", "3"},
                      {"horizon", "5"}, {"dwell", "0.5"}, {"divergence_bound", "500"}, {"rtol", "1e-5"}, {"atol", "1e-7"},
                      {"max_step", "0.02"}, {"alpha", "0.3"}, {"disturbance", "zero"}};
  const Values proved = {{"max_tubes", "5"}, {"min_width", "0.5"}, {"time_limit", "20"}};
  const Values certified = {{"theta_max", "1.2"}, {"directions", "5"}, {"times", "3"}, {"confirm_samples", "7"}, {"grid", "9"}};
  const Values box = {{"lo", "[-1, -1, -1, -5, -5, -5]"}, {"hi", "[1, 1, 1, 5, 5, 5]"}};
  const Values cells = {{"nx", "7"}, {"ny", "9"}, {"tau", "0.2"}, {"gcm_samples", "3"}, {"gcm_amplitude", "0.5"}};
  Values all = top;
  all["proved"] = flow(proved);
  all["certified"] = flow(certified);
  all["box"] = flow(box);
  all["cells"] = flow(cells);
  const RoaConfig rc = read_roa(parse_config(s2_text() + "roa: " + flow(all) + "\n", "s2.yaml"));
  const RoaConfig d = read_roa(parse_config(s2_text() + "roa:\n  proved: {}\n", "s2.yaml"));
  ASSERT_TRUE(rc.proved && d.proved);
  check_table("roa", roa_fields(), top, rc, d);
  check_table("roa.proved", roa_proved_fields(), proved, *rc.proved, *d.proved);
  check_table("roa.certified", roa_certified_fields(), certified, rc, d);
  check_table("roa.box", roa_box_fields(), box, rc, d);
  check_table("roa.cells", roa_cells_fields(), cells, rc, d);
}

// (b) every numeric key with a stated rule: a value breaking it is refused naming the field (the
// trajectory's keys are named as the study's: roa.trajectory.*).
TEST(RoaSection, EveryStatedNumericRuleIsEnforcedNamingItsField) {
  const std::vector<RuleCase> cases = {
      {"samples", "samples: 0", "roa.samples"}, {"slice_samples", "slice_samples: 0", "roa.slice_samples"},
      {"seed", "seed: -1", "roa.seed"}, {"jobs", "jobs: 0", "roa.jobs"},
      {"horizon", "horizon: 0", "roa.trajectory.horizon"}, {"dwell", "dwell: -1", "roa.trajectory.dwell"},
      {"divergence_bound", "divergence_bound: 0", "roa.divergence_bound"}, {"rtol", "rtol: 0", "roa.trajectory.rtol"},
      {"atol", "atol: 0", "roa.trajectory.atol"}, {"max_step", "max_step: 0", "roa.trajectory.max_step"},
      {"alpha", "alpha: 0", "roa.alpha"},
      {"max_tubes", "proved: {max_tubes: 0}", "roa.proved.max_tubes"}, {"min_width", "proved: {min_width: 1.5}", "roa.proved.min_width"},
      {"time_limit", "proved: {time_limit: 0}", "roa.proved.time_limit"},
      {"theta_max", "certified: {theta_max: 1.6}", "roa.certified.theta_max"},
      {"directions", "certified: {directions: 0}", "roa.certified.directions"}, {"times", "certified: {times: 0}", "roa.certified.times"},
      {"confirm_samples", "certified: {confirm_samples: -1}", "roa.certified.confirm_samples"},
      {"grid", "certified: {grid: 1}", "roa.certified.grid"}, {"grid", "certified: {grid: 1001}", "roa.certified.grid"},
      {"lo", "box: {lo: [0, 0, 0, 0, 0]}", "roa.box"}, {"hi", "box: {lo: [0, 0, 0, 0, 0, 0], hi: [1, 1, 0, 1, 1, 1]}", "roa.box.hi[2]"},
      {"nx", "cells: {nx: 1}", "roa.cells.nx"}, {"nx", "cells: {nx: 2001, ny: 2000}", "roa.cells.nx"}, {"ny", "cells: {ny: 1}", "roa.cells.ny"},
      {"tau", "cells: {tau: 0}", "roa.cells.tau"}, {"gcm_samples", "cells: {gcm_samples: -1}", "roa.cells.gcm_samples"},
      {"gcm_amplitude", "cells: {gcm_amplitude: -1}", "roa.cells.gcm_amplitude"},
  };
  const std::set<std::string> covered = expect_refused(s2_text(), "roa", cases);
  expect_covered(covered, key_docs(roa_fields()), "roa");
  expect_covered(covered, key_docs(roa_proved_fields()), "roa.proved");
  expect_covered(covered, key_docs(roa_certified_fields()), "roa.certified");
  expect_covered(covered, key_docs(roa_box_fields()), "roa.box");
  expect_covered(covered, key_docs(roa_cells_fields()), "roa.cells");
}

}  // namespace
}  // namespace quadcert::config
