// `quadcert reach` end to end: Scenario 2's FACM run with d̂ = d over a short horizon is proved,
// a band it cannot meet exits 1 with the row named, bad input exits 2 and writes nothing.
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

/// paper_s2.yaml with its FACM run switched to d̂ = d (known) and the given reach: section.
std::string s2_with(const std::string& reach) {
  std::string s = read_file(fs::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml");
  if (!s.empty() && s.back() != '\n') s += '\n';
  return s + reach;
}

const char* kShort =
    "reach:\n  run: facm\n  horizon: 1.0\n  step: 0.002\n  settle_by: 0.8\n  band: [0.6, 0.6, 0.6]\n"
    "  class: {D: [3, 3, 2], L: [1, 1, 1]}\n";

TEST(ReachCli, ProvesABandTheNoObserverLoopMeetsAndWritesTheTube) {
  const fs::path dir = scratch_dir("reach_ok");
  write_file(dir / "s2.yaml", s2_with(kShort));
  const auto r = run_quadcert({"reach", (dir / "s2.yaml").string(), "--out", (dir / "out").string()}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("PROVED"));
  const auto j = nlohmann::json::parse(read_file(dir / "out/reach.json"));
  EXPECT_EQ(j["status"], "proved");
  EXPECT_EQ(j["tube"]["status"], "complete");
  bool saw = false;
  for (const auto& row : j["rows"])
    if (row["id"] == "R.peak_error[0]") {
      saw = true;
      EXPECT_EQ(row["evidence"], "proved");
      EXPECT_LT(row["value"].get<double>(), 0.6);
    }
  EXPECT_TRUE(saw);
  const std::string csv = read_file(dir / "out/reach.csv");
  EXPECT_THAT(csv, HasSubstr("t_lo,t_hi,e1_p_lo"));
  EXPECT_EQ(j["steps"]["t_hi"].size(), static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n') - 1));
}

TEST(ReachCli, ABandItCannotMeetIsUndecidedExitOne) {
  const fs::path dir = scratch_dir("reach_band");
  std::string cfg = s2_with(kShort);
  cfg.replace(cfg.find("band: [0.6, 0.6, 0.6]"), 21, "band: [0.01, 0.6, 0.6]");
  write_file(dir / "s2.yaml", cfg);
  const auto r = run_quadcert({"reach", (dir / "s2.yaml").string(), "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("UNDECIDED: R.peak_error[0]"));
  EXPECT_TRUE(fs::exists(dir / "out/reach.json"));
}

TEST(ReachCli, BadInputExitsTwoNamingTheFieldAndWritesNothing) {
  const fs::path dir = scratch_dir("reach_bad");
  // The file's Table 1 disturbance jumps: without reach.class the class cannot be derived.
  write_file(dir / "jumps.yaml", s2_with("reach:\n  run: facm\n"));
  auto r = run_quadcert({"reach", (dir / "jumps.yaml").string(), "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("reach.class"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  write_file(dir / "bad.yaml", s2_with("reach:\n  step: -1\n  theta_max: 3\n  class: {D: [1, 1, 1], L: [1, 1]}\n"));
  r = run_quadcert({"reach", (dir / "bad.yaml").string(), "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("reach.step"));
  EXPECT_THAT(r.err, HasSubstr("reach.theta_max"));
  EXPECT_THAT(r.err, HasSubstr("reach.class.L"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  // ccfntsm is not supported by the tube.
  write_file(dir / "ccf.yaml", s2_with(kShort));
  r = run_quadcert({"reach", (dir / "ccf.yaml").string(), "--run", "ccfntsm", "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("controller.kind"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace quadcert
