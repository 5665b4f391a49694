// analysis/tune_params.cc: TuneParams::validate (every problem with field, value and rule) and the
// objective names. The section reader's use of them is tested in tests/configs/tune_section_test.cc.
#include "analysis/tune.h"

#include <gtest/gtest.h>

#include <string>

namespace quadcert::analysis {
namespace {

TuneParams one_gain() {
  TuneParams p;
  p.free = {{"controller.C1", 1.0, 10.0, 3.75}};
  return p;
}

bool names(const Problems& ps, const std::string& field) {
  for (const auto& q : ps)
    if (q.field == field) return true;
  return false;
}

TEST(TuneParams, DefaultsWithOneGainAreValid) { EXPECT_TRUE(one_gain().validate("tune").empty()); }

TEST(TuneParams, EveryScalarRuleIsNamedAndAllAreListed) {
  TuneParams p = one_gain();
  p.margin = 1.0;          // [0, 1)
  p.u_margin = -0.1;       // [0, 1)
  p.max_ise_ratio = 0.9;   // >= 1
  p.starts = 0;            // [1, 256]
  p.max_iter = 0;          // >= 1
  p.backtracks = -1;       // >= 0
  p.refine = 21;           // [0, 20]
  p.candidates = 0;        // >= 1
  p.ise_evaluations = 9;   // >= 10
  p.jobs = 0;              // >= 1
  const Problems ps = p.validate("tune");
  for (const char* f : {"tune.margin", "tune.u_margin", "tune.max_ise_ratio", "tune.starts", "tune.max_iter",
                        "tune.backtracks", "tune.refine", "tune.candidates", "tune.ise_evaluations", "tune.jobs"})
    EXPECT_TRUE(names(ps, f)) << f;
  EXPECT_EQ(ps.size(), 10u);
}

TEST(TuneParams, BoundsMustBePositiveOrderedAndHoldTheFilesValue) {
  TuneParams p;
  p.free = {{"controller.C1", 0.0, 10.0, 3.75},    // lo <= 0
            {"controller.C2", 5.0, 2.0, 3.0},      // hi <= lo
            {"controller.C3", 1.0, 2.0, 15.0}};    // file value outside
  const Problems ps = p.validate("tune");
  EXPECT_TRUE(names(ps, "tune.free[0].lo"));
  EXPECT_TRUE(names(ps, "tune.free[1].hi"));
  EXPECT_TRUE(names(ps, "tune.free[2]"));
  EXPECT_EQ(ps.size(), 3u);
}

TEST(TuneParams, APathTwiceOrASharedPathWithItsEntryIsRefused) {
  TuneParams p;
  p.free = {{"controller.C1", 1, 10, 3.75}, {"controller.C1", 1, 10, 3.75}, {"controller.C1[0]", 1, 10, 3.75}};
  const Problems ps = p.validate("tune");
  EXPECT_TRUE(names(ps, "tune.free[1].path"));
  EXPECT_TRUE(names(ps, "tune.free[2].path"));
  EXPECT_EQ(ps.size(), 3u);  // free[2] overlaps free[0] and free[1]: one problem each
}

TEST(TuneParams, ObjectiveNamesRoundTripAndOthersAreRefused) {
  ASSERT_EQ(tune_objective_names().size(), 3u);
  for (const std::string& n : tune_objective_names()) {
    const auto o = parse_tune_objective(n);
    ASSERT_TRUE(o) << n;
    EXPECT_EQ(to_string(*o), n);
  }
  EXPECT_FALSE(parse_tune_objective("fastest"));
  EXPECT_FALSE(parse_tune_objective(""));
}

}  // namespace
}  // namespace quadcert::analysis
