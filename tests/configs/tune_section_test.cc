// configs/tune_section.h: the `tune:` section read into TuneParams — the default free list of each
// controller with the file's values and [v/4, 4v] bounds, every rule refused with its field (all
// problems of a file in one error, with lines), an unknown key with "did you mean".
#include "configs/tune_section.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "configs/schema.h"
#include "tests/configs/field_table_checks.h"
#include "tests/apps/test_process.h"

namespace quadcert::config {
namespace {

using namespace testing;  // the field-table checks (tests/configs/field_table_checks.h)

using ::testing::HasSubstr;

std::string s2_with(const std::string& section) {
  return quadcert::testing::read_file(std::filesystem::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml") + "\n" + section;
}

/// The problems of reading `section` (parse_config validates it at load, read_tune again: both
/// must refuse it with the same problems).
Problems problems_of(const std::string& section, const std::string& run = "") {
  try {
    (void)read_tune(parse_config(s2_with(section), "s2.yaml"), run);
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

const Problem* find(const Problems& ps, const std::string& field) {
  for (const auto& p : ps)
    if (p.field == field) return &p;
  return nullptr;
}

std::string all(const Problems& ps) {
  std::string s;
  for (const auto& p : ps) s += p.str() + "\n";
  return s;
}

TEST(TuneSection, AbsentGivesTheDefaultsWithTheFirstRunsGains) {
  const analysis::TuneParams p = read_tune(parse_config(s2_with(""), "s2.yaml"), "");
  // paper_s2's first run is fdoacm: controller C1..C4, K1..K4, b1 and observer A1, A2, k, shared
  ASSERT_EQ(p.free.size(), 12u);
  EXPECT_EQ(p.free[0].path, "controller.C1");
  EXPECT_DOUBLE_EQ(p.free[0].file_value, 3.75);  // paper_s2.yaml: C1 = [3.75, 3.75, 3.75]
  EXPECT_DOUBLE_EQ(p.free[0].lo, 3.75 / 4);
  EXPECT_DOUBLE_EQ(p.free[0].hi, 3.75 * 4);
  EXPECT_EQ(p.free[8].path, "controller.b1");
  EXPECT_DOUBLE_EQ(p.free[8].file_value, 0.05);
  EXPECT_EQ(p.free[11].path, "observer.k");
  EXPECT_DOUBLE_EQ(p.free[11].file_value, 100);
  EXPECT_EQ(p.objective, analysis::TuneObjective::kMargin);
  EXPECT_EQ(p.starts, 8);
  EXPECT_TRUE(p.validate().empty());
}

TEST(TuneSection, DefaultListFollowsTheRunController) {
  const Config cfg = parse_config(s2_with(""), "s2.yaml");
  EXPECT_EQ(read_tune(cfg, "facm").free.size(), 9u);
  EXPECT_EQ(read_tune(cfg, "ndi").free.size(), 4u);
  const auto c = read_tune(cfg, "ccfntsm").free;  // the list keys of paper_s2's ccfntsm section
  std::vector<std::string> paths;
  for (const auto& v : c) paths.push_back(v.path);
  EXPECT_EQ(paths, (std::vector<std::string>{"ccfntsm.beta1", "ccfntsm.beta2", "ccfntsm.gamma1", "ccfntsm.gamma2", "ccfntsm.k1",
                                             "ccfntsm.k2", "ccfntsm.L"}));
}

TEST(TuneSection, PerChannelDefaultsGiveThreeEntriesPerGain) {
  const analysis::TuneParams p = read_tune(parse_config(s2_with("tune:\n  per_channel: true\n"), "s2.yaml"), "");
  ASSERT_EQ(p.free.size(), 36u);
  EXPECT_EQ(p.free[0].path, "controller.C1[0]");
  EXPECT_EQ(p.free[2].path, "controller.C1[2]");
  EXPECT_EQ(p.free[35].path, "observer.k[2]");
  EXPECT_DOUBLE_EQ(p.free[35].file_value, 100);
}

TEST(TuneSection, EveryKeyIsRead) {
  const analysis::TuneParams p = read_tune(
      parse_config(s2_with("tune:\n  free:\n    - controller.C1\n    - observer.k[2]\n    - {path: controller.K1, lo: 1, hi: 20}\n"
                           "  objective: residual\n  margin: 0.1\n  u_margin: 0.2\n  max_ise_ratio: 1.5\n  starts: 4\n"
                           "  max_iter: 50\n  backtracks: 2\n  candidates: 5\n  ise_evaluations: 30\n  seed: 7\n  jobs: 2\n"),
                   "s2.yaml"),
      "");
  ASSERT_EQ(p.free.size(), 3u);
  EXPECT_EQ(p.free[1].path, "observer.k[2]");
  EXPECT_DOUBLE_EQ(p.free[1].lo, 25);
  EXPECT_DOUBLE_EQ(p.free[1].hi, 400);
  EXPECT_DOUBLE_EQ(p.free[2].file_value, 5);
  EXPECT_DOUBLE_EQ(p.free[2].lo, 1);
  EXPECT_DOUBLE_EQ(p.free[2].hi, 20);
  EXPECT_EQ(p.objective, analysis::TuneObjective::kResidual);
  EXPECT_DOUBLE_EQ(p.margin, 0.1);
  EXPECT_DOUBLE_EQ(p.u_margin, 0.2);
  EXPECT_DOUBLE_EQ(p.max_ise_ratio, 1.5);
  EXPECT_EQ(p.starts, 4);
  EXPECT_EQ(p.max_iter, 50);
  EXPECT_EQ(p.backtracks, 2);
  EXPECT_EQ(p.candidates, 5);
  EXPECT_EQ(p.ise_evaluations, 30);
  EXPECT_EQ(p.seed, 7u);
  EXPECT_EQ(p.jobs, 2);
}

TEST(TuneSection, ObjectiveNamesRoundTrip) {
  for (auto o : {analysis::TuneObjective::kMargin, analysis::TuneObjective::kResidual, analysis::TuneObjective::kIse})
    EXPECT_EQ(analysis::parse_tune_objective(analysis::to_string(o)), o);
  EXPECT_EQ(analysis::to_string(analysis::TuneObjective::kIse), "ise");
  EXPECT_FALSE(analysis::parse_tune_objective("margins"));
}

TEST(TuneSection, BadSectionFailsTheLoadWithEveryProblemAndItsLine) {
  // three problems in one file: all three in one error, each with its field and line
  const std::string section = "tune:\n  margin: 1.5\n  starts: 0\n  free: [controller.m]\n";
  try {
    (void)parse_config(s2_with(section), "s2.yaml");
    FAIL() << "a bad tune section must fail the load";
  } catch (const InputError& e) {
    const Problems& ps = e.problems();
    EXPECT_EQ(ps.size(), 3u) << all(ps);
    ASSERT_NE(find(ps, "tune.margin"), nullptr) << all(ps);
    EXPECT_THAT(find(ps, "tune.margin")->rule, HasSubstr("[0, 1)"));
    EXPECT_GT(find(ps, "tune.margin")->line, 0);
    ASSERT_NE(find(ps, "tune.starts"), nullptr) << all(ps);
    EXPECT_THAT(find(ps, "tune.starts")->rule, HasSubstr("[1, 256]"));
    ASSERT_NE(find(ps, "tune.free[0]"), nullptr) << all(ps);
    EXPECT_THAT(find(ps, "tune.free[0]")->rule, HasSubstr("must name a gain"));
    EXPECT_GT(find(ps, "tune.free[0]")->line, 0);
  }
}

TEST(TuneSection, EveryScalarRuleNamesItsField) {
  const Problems ps = problems_of(
      "tune:\n  margin: -0.1\n  u_margin: 1\n  max_ise_ratio: 0.5\n  starts: 257\n  max_iter: 0\n  backtracks: -1\n"
      "  candidates: 0\n  ise_evaluations: 9\n  jobs: 0\n  seed: -2\n");
  for (const char* f : {"tune.margin", "tune.u_margin", "tune.max_ise_ratio", "tune.starts", "tune.max_iter", "tune.backtracks",
                        "tune.candidates", "tune.ise_evaluations", "tune.jobs", "tune.seed"})
    EXPECT_NE(find(ps, f), nullptr) << f << " not refused:\n" << all(ps);
  EXPECT_EQ(ps.size(), 10u) << all(ps);
}

TEST(TuneSection, BoundaryValuesAreAccepted) {
  EXPECT_TRUE(problems_of("tune:\n  margin: 0\n  u_margin: 0\n  max_ise_ratio: 1\n  starts: 256\n  backtracks: 0\n"
                          "  ise_evaluations: 10\n")
                  .empty());
}

TEST(TuneSection, PathsMustBeGainsOfTheFile) {
  const Problems ps = problems_of(
      "tune:\n  free:\n    - controller.guard_eps\n    - plant.J\n    - observer.A3\n    - controller.C1[5]\n    - \"controller..C1\"\n"
      "    - ccfntsm.rho\n    - observer.A1[1]\n");
  for (const char* f : {"tune.free[0]", "tune.free[1]", "tune.free[2]", "tune.free[3]", "tune.free[4]"})
    EXPECT_NE(find(ps, f), nullptr) << f << " not refused:\n" << all(ps);
  EXPECT_THAT(find(ps, "tune.free[3]")->rule, HasSubstr("out of range"));
  // a numeric ccfntsm scalar and an indexed observer gain are gains
  EXPECT_EQ(find(ps, "tune.free[5]"), nullptr) << all(ps);
  EXPECT_EQ(find(ps, "tune.free[6]"), nullptr) << all(ps);
  EXPECT_EQ(ps.size(), 5u) << all(ps);
}

TEST(TuneSection, DuplicateAndOverlappingPathsAreRefused) {
  const Problems ps = problems_of("tune:\n  free:\n    - controller.C1\n    - controller.K1\n    - controller.C1[0]\n    - controller.K1\n");
  ASSERT_NE(find(ps, "tune.free[2].path"), nullptr) << all(ps);
  EXPECT_THAT(find(ps, "tune.free[2].path")->rule, HasSubstr("overlaps tune.free[0]"));
  ASSERT_NE(find(ps, "tune.free[3].path"), nullptr) << all(ps);
  EXPECT_THAT(find(ps, "tune.free[3].path")->rule, HasSubstr("listed twice (also tune.free[1])"));
  EXPECT_EQ(ps.size(), 2u) << all(ps);
}

TEST(TuneSection, IndicesNameTheFilesItemWhenAnEarlierItemFails) {
  // item 0 does not resolve; item 2 repeats item 1: the rule names the file's indices
  const Problems ps = problems_of("tune:\n  free: [plant.J, controller.K2, controller.K2]\n");
  ASSERT_NE(find(ps, "tune.free[2].path"), nullptr) << all(ps);
  EXPECT_THAT(find(ps, "tune.free[2].path")->rule, HasSubstr("also tune.free[1]"));
  EXPECT_EQ(ps.size(), 2u) << all(ps);
}

TEST(TuneSection, BoundsRules) {
  const Problems ps = problems_of(
      "tune:\n  free:\n    - {path: controller.C1, lo: 5, hi: 2}\n    - {path: controller.C2, lo: -1, hi: 2}\n"
      "    - {path: controller.C3, lo: 1, hi: 10}\n    - {path: controller.C4, lo: 0.5, hi: 3}\n");
  ASSERT_NE(find(ps, "tune.free[0].hi"), nullptr) << all(ps);
  EXPECT_THAT(find(ps, "tune.free[0].hi")->rule, HasSubstr("> lo"));
  ASSERT_NE(find(ps, "tune.free[1].lo"), nullptr) << all(ps);
  EXPECT_THAT(find(ps, "tune.free[1].lo")->rule, HasSubstr("> 0"));
  ASSERT_NE(find(ps, "tune.free[2]"), nullptr) << all(ps);  // C3 = 15 in the file, outside [1, 10]
  EXPECT_THAT(find(ps, "tune.free[2]")->rule, HasSubstr("file's value must lie in [lo, hi] = [1, 10]"));
  EXPECT_EQ(find(ps, "tune.free[3]"), nullptr) << all(ps);  // C4 = 1 in [0.5, 3]
  EXPECT_EQ(ps.size(), 3u) << all(ps);
  // one bound given: the other is the default
  const auto p = read_tune(parse_config(s2_with("tune:\n  free: [{path: controller.C1, lo: 1}]\n"), "s2.yaml"), "");
  EXPECT_DOUBLE_EQ(p.free[0].lo, 1);
  EXPECT_DOUBLE_EQ(p.free[0].hi, 15);
}

TEST(TuneSection, DifferingEntriesUnderASharedPathAreRefused) {
  std::string text = s2_with("");
  const std::string c1 = "C1: [3.75, 3.75, 3.75]";
  text.replace(text.find(c1), c1.size(), "C1: [3.75, 4.0, 3.75]");
  const Config cfg = parse_config(text, "s2.yaml");
  try {
    (void)read_tune(cfg, "");  // the default list uses the shared path controller.C1
    FAIL() << "differing entries under a shared path must be refused";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u) << all(e.problems());
    EXPECT_EQ(e.problems()[0].field, "tune.free");
    EXPECT_EQ(e.problems()[0].value, "controller.C1");
    EXPECT_THAT(e.problems()[0].rule, HasSubstr("entries differ"));
    EXPECT_THAT(e.problems()[0].rule, HasSubstr("per_channel: true"));
  }
}

TEST(TuneSection, ZeroFileValueNeedsBothBounds) {
  std::string text = s2_with("tune:\n  free: [controller.K4, {path: controller.K3, lo: 0.5}]\n");
  const std::string k4 = "K4: [0.1, 0.1, 0.1]";
  text.replace(text.find(k4), k4.size(), "K4: [0, 0, 0]");
  const std::string k3 = "K3: [2, 2, 2]";
  text.replace(text.find(k3), k3.size(), "K3: [0, 0, 0]");
  try {
    (void)parse_config(text, "s2.yaml");
    FAIL() << "a zero file value without both bounds must be refused";
  } catch (const InputError& e) {
    const Problems& ps = e.problems();
    ASSERT_NE(find(ps, "tune.free[0]"), nullptr) << all(ps);
    EXPECT_THAT(find(ps, "tune.free[0]")->rule, HasSubstr("give both lo and hi"));
    ASSERT_NE(find(ps, "tune.free[1]"), nullptr) << all(ps);
    EXPECT_THAT(find(ps, "tune.free[1]")->rule, HasSubstr("give both lo and hi"));
  }
}

TEST(TuneSection, UnknownKeySuggestsTheNearestOne) {
  const Problems ps = problems_of("tune:\n  max_iters: 10\n  free: [{path: controller.C1, hi: 5, lo: 1, hl: 3}]\n");
  ASSERT_NE(find(ps, "tune.max_iters"), nullptr) << all(ps);
  EXPECT_THAT(find(ps, "tune.max_iters")->rule, HasSubstr("did you mean 'max_iter'?"));
  EXPECT_GT(find(ps, "tune.max_iters")->line, 0);
  ASSERT_NE(find(ps, "tune.free[0].hl"), nullptr) << all(ps);
  EXPECT_THAT(find(ps, "tune.free[0].hl")->rule, HasSubstr("unknown key"));
}

TEST(TuneSection, MalformedItemsAreRefused) {
  const Problems ps = problems_of("tune:\n  free:\n    - \"\"\n    - {path: \"\"}\n    - {lo: 1}\n    - [controller.C1]\n    - ~\n");
  for (const char* f : {"tune.free[0]", "tune.free[1].path", "tune.free[2].path", "tune.free[3]", "tune.free[4]"})
    EXPECT_NE(find(ps, f), nullptr) << f << " not refused:\n" << all(ps);
  EXPECT_EQ(ps.size(), 5u) << all(ps);
  EXPECT_EQ(find(problems_of("tune:\n  free: []\n"), "tune.free")->value, "[]");
  EXPECT_NE(find(problems_of("tune:\n  free: controller.C1\n"), "tune.free"), nullptr);
}

TEST(TuneSection, PerChannelWithAFreeListIsRefused) {
  const Problems ps = problems_of("tune:\n  per_channel: true\n  free: [controller.C1]\n");
  ASSERT_EQ(ps.size(), 1u) << all(ps);
  EXPECT_EQ(ps[0].field, "tune.per_channel");
}

TEST(TuneSection, ParamsValidateListsEveryProblem) {
  analysis::TuneParams p;
  p.free = {{"controller.C1", 2, 1, 1.5}, {"controller.C1", 1, 4, 2}};
  p.jobs = 0;
  const Problems ps = p.validate("tune");
  // hi <= lo (the file's value is then not checked against an empty box), the repeat, jobs
  EXPECT_NE(find(ps, "tune.free[0].hi"), nullptr) << all(ps);
  EXPECT_NE(find(ps, "tune.free[1].path"), nullptr) << all(ps);
  EXPECT_NE(find(ps, "tune.jobs"), nullptr) << all(ps);
  EXPECT_EQ(ps.size(), 3u) << all(ps);
}

// --- the field tables: one statement of each key --------------------------------------------

TEST(TuneSection, EveryKeyIsStatedOnceReadBackAndDefaultedAsPrinted) {
  const Values v = {{"objective", "residual"}, {"margin", "0.1"}, {"u_margin", "0.1"}, {"max_ise_ratio", "3"}, {"starts", "4"},
                    {"max_iter", "50"}, {"backtracks", "2"}, {"refine", "3"}, {"candidates", "2"}, {"ise_evaluations", "100"},
                    {"seed", "5"}, {"jobs", "2"}};
  const analysis::TuneParams p = read_tune(parse_config(s2_with("tune: " + flow(v) + "\n"), "s2.yaml"), "");
  const analysis::TuneParams d = read_tune(parse_config(s2_with(""), "s2.yaml"), "");
  check_table("tune", tune_fields(), v, p, d);
}

TEST(TuneSection, EveryStatedNumericRuleIsEnforcedNamingItsField) {
  const std::vector<RuleCase> cases = {
      {"margin", "margin: -0.1", "tune.margin"}, {"margin", "margin: 1", "tune.margin"},
      {"u_margin", "u_margin: 1", "tune.u_margin"}, {"max_ise_ratio", "max_ise_ratio: 0.5", "tune.max_ise_ratio"},
      {"starts", "starts: 0", "tune.starts"}, {"starts", "starts: 257", "tune.starts"}, {"max_iter", "max_iter: 0", "tune.max_iter"},
      {"backtracks", "backtracks: -1", "tune.backtracks"}, {"refine", "refine: -1", "tune.refine"}, {"refine", "refine: 21", "tune.refine"},
      {"candidates", "candidates: 0", "tune.candidates"}, {"ise_evaluations", "ise_evaluations: 9", "tune.ise_evaluations"},
      {"seed", "seed: -1", "tune.seed"}, {"jobs", "jobs: 0", "tune.jobs"},
  };
  expect_covered(expect_refused(s2_with(""), "tune", cases), key_docs(tune_fields()), "tune");
}

}  // namespace
}  // namespace quadcert::config
