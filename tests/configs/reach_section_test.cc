// configs/reach_section.h: defaults, keys, the class derived from a continuous disturbance and
// refused for one that jumps, and that every loader validates the section.
#include "configs/reach_section.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace quadcert::config {
namespace {
using ::testing::HasSubstr;

std::string s2_text() {
  std::ifstream in(std::filesystem::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  // without its own reach: section (the tests append theirs)
  const std::size_t at = s.find("\nreach:");
  if (at != std::string::npos) {
    const std::size_t end = s.find("\n\n", at + 1);
    s.erase(at + 1, end == std::string::npos ? std::string::npos : end + 1 - at);
  }
  if (!s.empty() && s.back() != '\n') s += '\n';
  return s;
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

TEST(ReachSection, TheClassComesFromAContinuousDisturbanceAndIsRefusedForOneThatJumps) {
  std::string text = s2_text();
  // Table 1 jumps at 2 and 6 s: the class must be declared.
  EXPECT_THAT(problems_of(text + "reach:\n  run: facm\n"), HasSubstr("reach.class"));
  // Over a horizon before the first jump, the file's own bounds are the class.
  const Config cfg = parse_config(text + "reach:\n  horizon: 1.5\n", "s2.yaml");
  const ReachConfig rc = read_reach(cfg);
  EXPECT_TRUE(rc.class_from_file);
  EXPECT_EQ(rc.study.disturbance.D[0], 3.0);  // |d_p| = 3 on [0, 2] s (Table 1)
  EXPECT_EQ(rc.study.disturbance.L[0], 0.0);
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

}  // namespace
}  // namespace quadcert::config
