// studies/worst_case.h (what `quadcert worst-case` writes, as a library call): the JSON
// states its provenance and the result's numbers; worst_disturbance.csv holds every knot with
// shortest round-trip numbers, so the knots read back are the search's point and lie in the
// class exactly (at 10 digits they would break the rate bound by 1.6e-8).
#include "studies/worst_case.h"
#include "tests/shipped_configs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace quadcert::studies {
namespace {

config::Config s2() { return quadcert::testing::shipped_config("paper_s2"); }

TEST(WorstCaseOutputs, JsonStatesTheResultAndTheCsvKnotsLieInTheClassExactly) {
  const config::Config cfg = s2();
  config::WorstCaseConfig wc = config::read_worst_case(cfg);
  wc.params.disturbance_class.knots = 6;
  wc.params.horizon = 3.0;
  wc.params.screen = 4;
  wc.params.starts = 1;
  wc.params.max_iter = 3;
  wc.params.structured = false;
  wc.params.random_samples = -1;
  std::vector<std::string> lines;
  const WorstCaseResult f = run_worst_case(cfg, wc, [&](const std::string& l) { lines.push_back(l); });
  ASSERT_TRUE(f.result.ok) << f.result.message;
  EXPECT_FALSE(lines.empty());
  EXPECT_EQ(f.json["config_sha256"], cfg.sha256);
  EXPECT_TRUE(f.json.contains("resolved_parameters"));
  EXPECT_EQ(f.json["objective"].get<double>(), f.result.objective);
  EXPECT_EQ(f.json["confirmed"].get<bool>(), f.result.confirmed);
  ASSERT_EQ(f.result.z.size(), 18);
  EXPECT_EQ(f.json["verdict"], f.result.confirmed ? "confirmed" : "inconclusive");
  // the CSV: header + one row per knot (no steps in this class); 3 channels per row
  std::istringstream in(f.disturbance_csv);
  std::string row;
  std::getline(in, row);
  EXPECT_EQ(row, "t,d_p,d_q,d_r");
  std::vector<std::array<double, 4>> knots;
  while (std::getline(in, row)) {
    std::array<double, 4> v{};
    ASSERT_EQ(std::sscanf(row.c_str(), "%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3]), 4) << row;
    knots.push_back(v);
  }
  ASSERT_EQ(knots.size(), 6u);
  const auto& dc = wc.params.disturbance_class;
  for (std::size_t i = 0; i < knots.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      // read back bit for bit: the search's point itself (knot-major per channel: z[c·N + i])
      EXPECT_EQ(knots[i][static_cast<std::size_t>(c) + 1], f.result.z[c * 6 + static_cast<long>(i)]) << i << " " << c;
      EXPECT_LE(std::abs(knots[i][static_cast<std::size_t>(c) + 1]), dc.bound[c]) << i;
      if (i > 0) {
        const double dy = std::abs(knots[i][static_cast<std::size_t>(c) + 1] - knots[i - 1][static_cast<std::size_t>(c) + 1]);
        // |Δy| <= ϑ·h within the class's own feasibility tolerance (DisturbanceClass::max_violation
        // <= 1e-12, the criterion the search's result is held to); 10-digit output broke it by 1.6e-8
        EXPECT_LE(dy - dc.rate[c] * (knots[i][0] - knots[i - 1][0]), 1e-12) << "knot " << i << " channel " << c;
      }
    }
  EXPECT_FALSE(f.trajectory_csv.empty());
  EXPECT_FALSE(f.progress_csv.empty());
}

}  // namespace
}  // namespace quadcert::studies
