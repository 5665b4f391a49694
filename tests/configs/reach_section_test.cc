// configs/reach_section.h: defaults, keys, the class derived from the file's disturbance (its
// jumps as declared steps), declared steps and membership, and that every loader validates the section.
#include "configs/reach_section.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "analysis/reach_study.h"
#include "configs/schema.h"
#include "tests/configs/field_table_checks.h"
#include "tests/shipped_configs.h"

namespace quadcert::config {
namespace {

using namespace testing;  // the field-table checks (tests/configs/field_table_checks.h)

using ::testing::HasSubstr;

std::string s2_text() {
  std::string s = quadcert::testing::shipped_config_text("paper_s2");
  // without its own reach: section (the tests append theirs)
  const std::size_t at = s.find("\nreach:");
  if (at != std::string::npos) {
    const std::size_t end = s.find("\n\n", at + 1);
    s.erase(at + 1, end == std::string::npos ? std::string::npos : end + 1 - at);
  }
  if (!s.empty() && s.back() != '\n') s += '\n';
  return s;
}

/// The file's disturbance (with a reach: section, which its margins.proved needs).
model::DisturbanceParams cfg_disturbance(const std::string& text) {
  return parse_config(text + "reach:\n  run: fdoacm\n", "s2.yaml").loop.disturbance;
}

std::string problems_of(const std::string& text) {
  try {
    const Config cfg = parse_config(text, "s2.yaml");
    (void)read_reach(cfg);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReachSection, KeysAreReadAndDefaultsFollowTheFile) {
  const Config cfg = parse_config(
      s2_text() + "reach:\n  run: facm\n  horizon: 4\n  step: 0.002\n  band: [0.1, 0.2, 0.3]\n  theta_max: 1.2\n"
                  "  class: {D: [1, 2, 3], L: [4, 5, 6]}\n  start: {attitude: [0.01, 0, 0], rates: [0, 0.1, 0]}\n",
      "s2.yaml");
  const ReachConfig rc = read_reach(cfg);
  EXPECT_EQ(rc.run, "facm");
  EXPECT_EQ(rc.study.horizon, 4.0);
  EXPECT_EQ(rc.study.step, 0.002);
  EXPECT_EQ(rc.study.settle_by, 2.0);  // default: half the horizon
  EXPECT_EQ(rc.study.band[2], 0.3);
  EXPECT_EQ(rc.study.disturbance.L[1], 5.0);
  EXPECT_EQ(rc.study.start_rates[1], 0.1);
  EXPECT_FALSE(rc.class_from_file);
}

TEST(ReachSection, TheClassComesFromTheFilesDisturbanceWithItsJumpsAsDeclaredSteps) {
  std::string text = s2_text();
  // Table 1 jumps at 2 and 6 s: they become the class's declared steps, each channel's height the
  // larger of its two jumps (MODEL.md §7 with table1_sign −1: at 6 s d_p goes −8 → 6 − 2 sin 0.6π,
  // d_q 6 → 2 + 10 sin 1.2π, d_r −6 → 8.4).
  {
    const ReachConfig rc = read_reach(parse_config(text + "reach:\n  run: facm\n", "s2.yaml"));
    EXPECT_TRUE(rc.class_from_file);
    ASSERT_EQ(rc.study.disturbance.step_times.size(), 2u);
    EXPECT_DOUBLE_EQ(rc.study.disturbance.step_times[0], 2.0);
    EXPECT_DOUBLE_EQ(rc.study.disturbance.step_times[1], 6.0);
    constexpr double kAnalytic = 1e-12;  // sines evaluated in double
    EXPECT_NEAR(rc.study.disturbance.step_height[0], 14.0 - 2.0 * std::sin(0.6 * std::numbers::pi), kAnalytic);
    EXPECT_NEAR(rc.study.disturbance.step_height[1], 4.0 - 10.0 * std::sin(1.2 * std::numbers::pi), kAnalytic);
    EXPECT_NEAR(rc.study.disturbance.step_height[2], 14.4, kAnalytic);
    std::string note;
    EXPECT_TRUE(analysis::disturbance_in_class(cfg_disturbance(text), rc.study.disturbance, 0.0, 10.0, note)) << note;
  }
  // Over a horizon before the first jump, the file's own bounds are the class, without steps.
  const Config cfg = parse_config(text + "reach:\n  horizon: 1.5\n", "s2.yaml");
  const ReachConfig rc = read_reach(cfg);
  EXPECT_TRUE(rc.class_from_file);
  EXPECT_EQ(rc.study.disturbance.D[0], 3.0);  // |d_p| = 3 on [0, 2] s (Table 1)
  EXPECT_EQ(rc.study.disturbance.L[0], 0.0);
  EXPECT_TRUE(rc.study.disturbance.step_times.empty());
}

TEST(ReachSection, DeclaredStepsAreReadAndCheckedAndAreMembershipsConditions) {
  const std::string text = s2_text();
  const ReachConfig rc = read_reach(parse_config(
      text + "reach:\n  class: {D: [8, 8, 8.4], L: [0.63, 6.3, 1.9], steps: {times: [2, 6], height: [12.1, 9.9, 14.4]}}\n",
      "s2.yaml"));
  EXPECT_EQ(rc.study.disturbance.step_times, (std::vector<double>{2.0, 6.0}));
  EXPECT_EQ(rc.study.disturbance.step_height[2], 14.4);
  std::string note;
  EXPECT_TRUE(analysis::disturbance_in_class(cfg_disturbance(text), rc.study.disturbance, 0.0, 10.0, note)) << note;
  // A step height below Table 1's jump, or a jump at a time not declared: not a member, and why.
  analysis::ReachDisturbanceClass low = rc.study.disturbance;
  low.step_height[2] = 14.0;
  EXPECT_FALSE(analysis::disturbance_in_class(cfg_disturbance(text), low, 0.0, 10.0, note));
  EXPECT_THAT(note, HasSubstr("step height"));
  analysis::ReachDisturbanceClass one = rc.study.disturbance;
  one.step_times = {2.0};
  EXPECT_FALSE(analysis::disturbance_in_class(cfg_disturbance(text), one, 0.0, 10.0, note));
  EXPECT_THAT(note, HasSubstr("6 s is not"));
  // Bad steps: times not increasing, a negative height, a half-given steps map.
  const std::string m = problems_of(
      text + "reach:\n  class: {D: [8, 8, 8.4], L: [1, 1, 1], steps: {times: [6, 2], height: [1, -1, 1]}}\n");
  for (const char* f : {"reach.class.steps.times[1]", "reach.class.steps.height[1]"}) EXPECT_THAT(m, HasSubstr(f)) << m;
  EXPECT_THAT(problems_of(text + "reach:\n  class: {D: [8, 8, 8.4], L: [1, 1, 1], steps: {times: [2]}}\n"),
              HasSubstr("reach.class.steps.height"));
}

TEST(ReachSection, EveryBadValueIsReportedAtLoad) {
  const std::string m = problems_of(s2_text() +
                                    "reach:\n  horizon: 2\n  step: 3\n  settle_by: 2\n  band: [0.1, -1, 0.1]\n  record_every: 0\n"
                                    "  class: {D: [1, 1, 1], L: [1, 1, -1]}\n  start: {attitude: [0, -0.1, 0]}\n  colour: red\n");
  for (const char* f : {"reach.step", "reach.settle_by", "reach.band[1]", "reach.record_every", "reach.class.L[2]",
                        "reach.start.attitude[1]", "colour"})
    EXPECT_THAT(m, HasSubstr(f)) << m;
  // A misspelt section key is caught by any loader (the section is validated at load).
  EXPECT_THROW(parse_config(s2_text() + "reach:\n  horizn: 2\n", "s2.yaml"), InputError);
}

// --- the field tables: one statement of each key --------------------------------------------

TEST(ReachSection, EveryKeyIsStatedOnceReadBackAndDefaultedAsPrinted) {
  const Values top = {{"run", "facm"}, {"certify", "false"}, {"horizon", "4"}, {"step", "0.002"}, {"observer_bound", "levels"},
                      {"observer_step", "2e-4"}, {"record_every", "5"}, {"time_limit", "300"}, {"band", "[0.1, 0.2, 0.3]"},
                      {"settle_by", "1.5"}, {"theta_max", "1.2"}, {"attack", "false"}, {"attack_knots", "20"}};
  const Values cells = {{"cells", "16"}, {"tau", "0.002"}, {"substeps", "4"}, {"max_periods", "100"},
                        {"max_grids", "10"}, {"shrink", "0.5"}, {"time_limit", "60"}};
  const Values steps = {{"times", "[1, 2]"}, {"height", "[0.5, 0.5, 0.5]"}};
  Values cls = {{"D", "[1, 2, 3]"}, {"L", "[4, 5, 6]"}};
  const Values start = {{"attitude", "[0.01, 0, 0]"}, {"rates", "[0, 0.1, 0]"}};
  Values all = top;
  all["observer_cells"] = flow(cells);
  cls["steps"] = flow(steps);
  all["class"] = flow(cls);
  all["start"] = flow(start);
  const ReachConfig rc = read_reach(parse_config(s2_text() + "reach: " + flow(all) + "\n", "s2.yaml"));
  const ReachConfig d = read_reach(parse_config(s2_text() + "reach:\n  run: fdoacm\n", "s2.yaml"));
  check_table("reach", reach_fields(), top, rc, d);
  check_table("reach.observer_cells", reach_observer_cells_fields(), cells, rc.study.observer_cells, d.study.observer_cells);
  check_table("reach.class", reach_class_fields(), cls, rc.study.disturbance, d.study.disturbance);
  check_table("reach.class.steps", reach_class_steps_fields(), steps, rc.study.disturbance, d.study.disturbance);
  check_table("reach.start", reach_start_fields(), start, rc.study, d.study);
}

TEST(ReachSection, EveryStatedNumericRuleIsEnforcedNamingItsField) {
  const std::vector<RuleCase> cases = {
      {"horizon", "horizon: 0", "reach.horizon"}, {"step", "step: 0", "reach.step"}, {"step", "horizon: 1\n  step: 2", "reach.step"},
      {"observer_step", "observer_step: 0", "reach.observer_step"}, {"record_every", "record_every: 0", "reach.record_every"},
      {"time_limit", "time_limit: 0", "reach.time_limit"}, {"band", "band: [0.1, 0, 0.1]", "reach.band[1]"},
      {"settle_by", "settle_by: -1", "reach.settle_by"}, {"settle_by", "horizon: 2\n  settle_by: 2", "reach.settle_by"},
      {"theta_max", "theta_max: 1.6", "reach.theta_max"}, {"attack_knots", "attack_knots: 1", "reach.attack_knots"},
      {"cells", "observer_cells: {cells: 1}", "reach.observer_cells.cells"},
      {"cells", "observer_cells: {cells: 2001}", "reach.observer_cells.cells"},
      {"tau", "observer_cells: {tau: 0}", "reach.observer_cells.tau"},
      {"substeps", "observer_cells: {substeps: 0}", "reach.observer_cells.substeps"},
      {"max_periods", "observer_cells: {max_periods: -1}", "reach.observer_cells.max_periods"},
      {"max_grids", "observer_cells: {max_grids: 0}", "reach.observer_cells.max_grids"},
      {"shrink", "observer_cells: {shrink: 1}", "reach.observer_cells.shrink"},
      {"time_limit", "observer_cells: {time_limit: 0}", "reach.observer_cells.time_limit"},
      {"D", "class: {D: [1, -1, 1], L: [1, 1, 1]}", "reach.class.D[1]"},
      {"L", "class: {D: [1, 1, 1], L: [1, 1, -1]}", "reach.class.L[2]"},
      {"times", "class: {D: [9, 9, 9], L: [9, 9, 9], steps: {times: [2, 1], height: [1, 1, 1]}}", "reach.class.steps.times[1]"},
      {"height", "class: {D: [9, 9, 9], L: [9, 9, 9], steps: {times: [2], height: [-1, 0, 0]}}", "reach.class.steps.height[0]"},
      {"attitude", "start: {attitude: [-0.1, 0, 0]}", "reach.start.attitude[0]"},
      {"rates", "start: {rates: [0, 0, -0.1]}", "reach.start.rates[2]"},
  };
  const std::set<std::string> covered = expect_refused(s2_text(), "reach", cases);
  expect_covered(covered, key_docs(reach_fields()), "reach");
  expect_covered(covered, key_docs(reach_observer_cells_fields()), "reach.observer_cells");
  expect_covered(covered, key_docs(reach_class_fields()), "reach.class");
  expect_covered(covered, key_docs(reach_class_steps_fields()), "reach.class.steps");
  expect_covered(covered, key_docs(reach_start_fields()), "reach.start");
}

}  // namespace
}  // namespace quadcert::config
