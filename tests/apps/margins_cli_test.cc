// `quadcert margins` end to end: bad margins:/motors: input exits 2 with every problem listed and
// writes nothing; a small run writes margins.json, the scans, the edge trajectories and the
// motor-level torque distance.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "tests/apps/test_process.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::files_under;
using testing::read_file;
using testing::run_quadcert;
using testing::scratch_dir;
using testing::write_file;

const fs::path kS2 = fs::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml";
const fs::path kCrazyflie = fs::path(QUADCERT_SOURCE_DIR) / "configs/airframes/crazyflie21.yaml";

// paper_s2.yaml without its own margins: section (the tests write theirs), plus `extra`.
std::string s2_with(const std::string& extra) {
  std::string s = testing::without_section(read_file(kS2), "margins");
  if (!s.empty() && s.back() != '\n') s += '\n';
  return s + extra;
}

TEST(MarginsCli, BadSectionsExitTwoWithEveryProblem) {
  const fs::path dir = scratch_dir("margins_bad");
  write_file(dir / "bad.yaml", s2_with("margins:\n  margins: [disturbance, gain]\n  spec: {error_bound: -1}\n"
                                       "motors:\n  mixer: hexa\n  arm_length: -0.1\n  yaw_coefficient: 0.01\n"
                                       "  thrust_min: 2\n  thrust_max: 1\n  mass: 1\n"));
  const auto r = run_quadcert({"margins", (dir / "bad.yaml").string(), "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const char* f : {"margins.margins[1]", "margins.spec.error_bound", "motors.mixer", "motors.arm_length",
                        "motors.thrust_min"})
    EXPECT_THAT(r.err, HasSubstr(f));
  EXPECT_TRUE(files_under(dir / "out").empty());
  // the proved side needs a reach: section (the class and start box the tube proves)
  write_file(dir / "no_reach.yaml", testing::without_section(s2_with(""), "reach"));
  const auto p = run_quadcert({"margins", (dir / "no_reach.yaml").string(), "--proved", "--out", (dir / "out2").string()}, dir);
  EXPECT_EQ(p.exit_code, 2) << p.err;
  EXPECT_THAT(p.err, HasSubstr("--proved"));
  EXPECT_THAT(p.err, HasSubstr("needs a reach: section"));
  EXPECT_TRUE(files_under(dir / "out2").empty());
}

TEST(MarginsCli, SmallRunWritesEveryFile) {
  const fs::path dir = scratch_dir("margins_ok");
  std::string motors = read_file(kCrazyflie);
  // the delay's first-failure search is off here (Margins.Scenario2DelayAndZoh* tests it; on this
  // 4-point scan it would grid 1–63 ms at 50 µs): this test is about the files
  write_file(dir / "s2.yaml", s2_with("margins:\n  margins: [torque_limit, input_delay]\n  scan_points: 4\n  jobs: 2\n"
                                      "  resolution: {input_delay: 0}\n" + motors));
  const auto r = run_quadcert({"margins", (dir / "s2.yaml").string(), "--out", (dir / "out").string(), "--jobs", "2"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto files = files_under(dir / "out");
  for (const char* f : {"margins.json", "scans/torque_limit.csv", "scans/input_delay.csv", "edges/torque_limit.csv",
                        "edges/input_delay.csv", "torque_distance.csv"})
    EXPECT_NE(std::find(files.begin(), files.end(), f), files.end()) << f;
  const auto j = nlohmann::json::parse(read_file(dir / "out/margins.json"));
  ASSERT_EQ(j["margins"].size(), 2u);
  for (const auto& m : j["margins"]) {
    EXPECT_EQ(m["status"], "found") << m.dump();
    EXPECT_EQ(m["evidence"], "simulated");
    EXPECT_GT(m["simulations"].get<int>(), 4);
  }
  EXPECT_EQ(j["margins"][0]["id"], "M.torque_limit");
  EXPECT_FALSE(j["motors"]["box_producible"].get<bool>());  // a Crazyflie cannot make 0.5 N·m
  EXPECT_LT(j["motors"]["min_torque_distance"].get<double>(), 0.0);
  EXPECT_TRUE(j["nominal"]["pass"].get<bool>());
}

TEST(MarginsCli, ProvedSideOfScenario2WithAMemberOfItsClassNeverPassesTheSimulatedEdge) {
  // proved ⊆ simulated on the shipped Scenario 2 with its reach: class: Table 1 jumps at
  // 2 s and 6 s and is no member of that class (the shipped run says "not comparable"), so d(t) is
  // replaced by smooth sines inside the class (|d| <= (8, 8, 8.4), |d'| <= (0.63, 6.3, 1.9)):
  // every simulated run of each margin is then one solution the tube covers, and a proved edge
  // beyond the simulated failure would be a bug. 3 s (the spec holds from 2 s), 4 tubes per margin.
  const fs::path dir = scratch_dir("margins_proved_member");
  std::string text = testing::without_section(s2_with(""), "disturbance");
  const auto at = text.find("horizon: 10.0");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 13, "horizon: 3.0");
  text += "disturbance:\n  kind: sines\n  sines:\n"
          "    - {channel: p, amplitude: 7.9, omega: 0.079, phase: 0.5}\n"
          "    - {channel: q, amplitude: 7.9, omega: 0.79, phase: 1.0}\n"
          "    - {channel: r, amplitude: 8.3, omega: 0.22, phase: 0.0}\n"
          "margins:\n  margins: [disturbance, manoeuvre, torque_limit, input_delay]\n  scan_points: 6\n  rtol: 0.01\n"
          "  resolution: {input_delay: 0}\n  proved: true\n  proved_rtol: 0.1\n  proved_max_proofs: 4\n"
          "  spec: {error_bound: 0.05, error_after: 2.0}\n";
  write_file(dir / "s2.yaml", text);
  const auto r = run_quadcert({"margins", (dir / "s2.yaml").string(), "--out", (dir / "out").string()}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(dir / "out/margins.json"));
  ASSERT_EQ(j["margins"].size(), 4u);
  for (const auto& m : j["margins"]) {
    SCOPED_TRACE(m["margin"].get<std::string>());
    const auto& p = m["proved"];
    ASSERT_TRUE(p.is_object());
    if (m["margin"] == "input_delay") {
      EXPECT_EQ(p["status"], "not_supported");
      EXPECT_TRUE(p["edge"].is_null());
      continue;
    }
    EXPECT_TRUE(p["comparable"].get<bool>()) << p["class_note"];
    EXPECT_NE(p["status"], "contradiction") << p["message"];
    ASSERT_TRUE(p["edge"].is_number()) << p["message"];
    const double proved = p["edge"].get<double>(), simulated = m["bracket"][1].get<double>();  // the first failure
    if (m["margin"] == "torque_limit") {
      EXPECT_GT(proved, simulated);
    } else {
      EXPECT_LT(proved, simulated);
    }
    EXPECT_EQ(p["evidence"], "proved");
  }
  EXPECT_THAT(r.err, HasSubstr("bracket ["));
  EXPECT_THAT(r.err, Not(HasSubstr("CONTRADICTION")));
}

}  // namespace
}  // namespace quadcert
