// configs/sweep_section.h: the `sweep:` section read into the settings, every bad key or value of
// it refused when the file is loaded (with its line), and the settings' own rules listed together.
#include "configs/sweep_section.h"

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

TEST(SweepSection, AbsentGivesTheDefaults) {
  const SweepSettings s = read_sweep(parse_config(s2_with(""), "s2.yaml"));
  EXPECT_TRUE(s.params.empty());
  EXPECT_EQ(s.what, (std::vector<std::string>{"metrics"}));
  EXPECT_EQ(s.runner.jobs, 1);
  EXPECT_EQ(s.samples, 0);
}

TEST(SweepSection, EveryKeyIsRead) {
  const Config cfg = parse_config(s2_with("sweep:\n  params: [\"controller.C1[0]=2:8:7\", \"plant.J[2]=rel(±10%)\"]\n"
                                          "  samples: 100\n  seed: 9\n  sampler: random\n  what: [metrics, spec]\n"
                                          "  run: facm\n  chunk: 5\n  time_limit: 2.5\n  jobs: 2\n"),
                                  "s2.yaml");
  const SweepSettings s = read_sweep(cfg);
  EXPECT_EQ(s.params, (std::vector<std::string>{"controller.C1[0]=2:8:7", "plant.J[2]=rel(±10%)"}));
  EXPECT_EQ(s.samples, 100);
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.sampler, analysis::sweep::Sampler::kRandom);
  EXPECT_EQ(s.what, (std::vector<std::string>{"metrics", "spec"}));
  EXPECT_EQ(s.run, "facm");
  EXPECT_EQ(s.runner.chunk_size, 5);
  EXPECT_EQ(s.time_limit, 2.5);
  EXPECT_EQ(s.runner.jobs, 2);
}

TEST(SweepSection, BadSectionFailsTheLoadWithEveryProblem) {
  try {
    parse_config(s2_with("sweep:\n  params: [\"controller.C1[0]=3:1:4\", \"x\"]\n  what: [metric]\n  sampler: halton\n"
                         "  samples: -1\n  jobs: 0\n  time_limt: 3\n"),
                 "s2.yaml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    std::string all;
    for (const auto& p : e.problems()) all += p.str() + "\n";
    for (const char* what : {"sweep.params[0]", "lo must be <= hi", "sweep.params[1]", "PATH=SPEC", "sweep.what", "metric",
                             "sweep.sampler", "sweep.samples", "sweep.jobs", "time_limt"})
      EXPECT_THAT(all, HasSubstr(what)) << what << "\n" << all;
    EXPECT_THAT(all, HasSubstr("line "));
  }
}

TEST(SweepSection, SettingsRulesAreListedTogether) {
  SweepSettings s;
  s.what = {"metrics", "speed"};
  s.time_limit = -1;
  s.runner.jobs = 0;
  const Problems ps = s.validate();
  EXPECT_EQ(ps.size(), 4u);  // no --param, speed, time limit, jobs
}

// --- the field tables: one statement of each key --------------------------------------------

TEST(SweepSection, EveryKeyIsStatedOnceReadBackAndDefaultedAsPrinted) {
  const Values v = {{"params", "[metrics.settle_band=rel(±10%)]"}, {"samples", "100"}, {"seed", "9"}, {"sampler", "random"},
                    {"what", "[metrics, spec]"}, {"run", "facm"}, {"chunk", "5"}, {"time_limit", "2.5"}, {"jobs", "2"}};
  const SweepSettings s = read_sweep(parse_config(s2_with("sweep: " + flow(v) + "\n"), "s2.yaml"));
  const SweepSettings d = read_sweep(parse_config(s2_with(""), "s2.yaml"));
  check_table("sweep", sweep_fields(), v, s, d);
}

TEST(SweepSection, EveryStatedNumericRuleIsEnforcedNamingItsField) {
  const std::vector<RuleCase> cases = {
      {"samples", "samples: -1", "sweep.samples"}, {"seed", "seed: -1", "sweep.seed"}, {"chunk", "chunk: -1", "sweep.chunk"},
      {"time_limit", "time_limit: -1", "sweep.time_limit"}, {"jobs", "jobs: 0", "sweep.jobs"}, {"jobs", "jobs: 257", "sweep.jobs"},
  };
  expect_covered(expect_refused(s2_with(""), "sweep", cases), key_docs(sweep_fields()), "sweep");
}

}  // namespace
}  // namespace quadcert::config
