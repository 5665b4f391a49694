// studies/reach.h: reach.json's rows and steps agree with reach.csv, and the two
// trajectory CSVs exist (the attack's only when the attack ran). Scenario 2's no-observer FACM
// run over a short horizon (about 1 s of tube).
#include "studies/reach.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace quadcert::studies {
namespace {

config::Config s2_with(const std::string& reach) {
  std::ifstream in(std::filesystem::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  const std::size_t at = s.find("\nreach:");
  if (at != std::string::npos) s.erase(at + 1, s.find("\n\n", at + 1) + 1 - at);  // the file's own section
  return config::parse_config(s + reach, "s2.yaml");
}

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

TEST(ReachResult, TheJsonTheTubeCsvAndTheTrajectoriesAgree) {
  for (const bool attack : {false, true}) {
    const config::Config cfg = s2_with(fmt::format(
        "reach:\n  run: facm\n  horizon: 0.5\n  step: 0.005\n  settle_by: 0.4\n  band: [0.6, 0.6, 0.6]\n  attack: {}\n"
        "  class: {{D: [3, 3, 2], L: [1, 1, 1]}}\n",
        attack));
    const ReachResult o = run_reach(cfg, config::read_reach(cfg));
    EXPECT_EQ(o.run, "FACM (no observer)");
    EXPECT_EQ(o.json["status"], "proved") << o.json["message"];
    EXPECT_EQ(o.json["rows"].size(), 13u);
    // one CSV line per recorded step, plus the header
    EXPECT_EQ(lines(o.csv), o.json["steps"]["t_hi"].size() + 1);
    EXPECT_EQ(o.csv.rfind("t_lo,t_hi,e1_p_lo,e1_p_hi", 0), 0u);
    EXPECT_EQ(o.run_csv.rfind("t,err_roll,err_pitch,err_yaw,u_ratio_roll", 0), 0u);
    EXPECT_GT(lines(o.run_csv), 10u);
    EXPECT_EQ(o.attack_csv.empty(), !attack);
    EXPECT_EQ(o.json["trajectories"]["attack"].is_null(), !attack);
    for (const auto& row : o.json["rows"]) EXPECT_EQ(row["attack"].is_null(), !attack) << row["id"];
  }
}

}  // namespace
}  // namespace quadcert::studies
