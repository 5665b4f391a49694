// `quadcert log` end to end on a real PX4 hop (tests/data/ulog/sample_log_small.ulg): the file read,
// the flight identified with the example parameter file, the envelope check, a replaying parameter
// file written with --emit and simulated, the report section; bad input exits 2 and writes nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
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

const fs::path kHop = fs::path(QUADCERT_SOURCE_DIR) / "tests/data/ulog/sample_log_small.ulg";
const fs::path kHopConfig = fs::path(QUADCERT_SOURCE_DIR) / "examples/flight_log/hop.yaml";

TEST(LogCli, ReadsTheFileWithoutAConfig) {
  const fs::path dir = scratch_dir("log_plain");
  const auto r = run_quadcert({"log", kHop.string(), "--out", (dir / "out").string()}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(dir / "out/log.json"));
  // counts of the file itself (pyulog's ulog_info of sample_log_small.ulg)
  EXPECT_EQ(j["topics"]["vehicle_attitude"]["count"], 1298);
  EXPECT_EQ(j["topics"]["actuator_outputs/1"]["multi_id"], 1);
  EXPECT_EQ(j["file"]["messages"].size(), 3u);
  EXPECT_TRUE(j["identification"].is_null());
  EXPECT_FALSE(fs::exists(dir / "out/flight_signals.csv"));
  EXPECT_THAT(r.err, HasSubstr("no --config"));
}

TEST(LogCli, IdentifiesTheHopChecksTheEnvelopeAndReplaysIt) {
  const fs::path dir = scratch_dir("log_hop");
  const fs::path emitted = dir / "hop_flight.yaml";
  const auto r = run_quadcert({"log", kHop.string(), "--config", kHopConfig.string(), "--out", (dir / "out").string(), "--emit",
                               emitted.string()},
                              dir);
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;  // 1: the flight left the envelope
  const auto j = nlohmann::json::parse(read_file(dir / "out/log.json"));
  // the window defaults to the time in the air (vehicle_land_detected: 2.36 s to 3.51 s); its
  // edges are that topic's µs time stamps, written here to 4 decimals: 1 ms pins them to the
  // landed/in-air switches without depending on the stamps' last digits
  constexpr double kWindowEdgeTol = 1e-3;
  EXPECT_NEAR(j["identification"]["window"]["from"].get<double>(), 2.3647, kWindowEdgeTol);
  EXPECT_NEAR(j["identification"]["window"]["to"].get<double>(), 3.5134, kWindowEdgeTol);
  for (int a = 0; a < 3; ++a) {
    const double D = j["class"]["D"][a].get<double>();
    EXPECT_TRUE(std::isfinite(D) && D > 0) << a;
  }
  // the envelope verdict and the exit code agree; hop.yaml (certified, as Scenario 2) assumes
  // Table 1's |ḋ| <= 2π rad/s³ between its jumps, and the real flight's d̂ changes far faster
  ASSERT_TRUE(j["envelope"].is_object());
  EXPECT_EQ(j["envelope"]["inside"].get<bool>(), r.exit_code == 0);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(j["envelope"]["summary"].get<std::string>(), HasSubstr("disturbance_rate[p]"));
  EXPECT_THAT(r.out, HasSubstr(j["envelope"]["summary"].get<std::string>()));
  // class.yaml and the emitted file load; the emitted one replays the flight through simulate
  ASSERT_TRUE(fs::exists(dir / "out/class.yaml"));
  ASSERT_TRUE(fs::exists(emitted));
  const std::string text = read_file(emitted);
  EXPECT_THAT(text, HasSubstr("kind: log"));
  // hop.yaml's worst_case.after (2 s) and margins.spec (error after 2 s, settled by 5 s) lie beyond
  // the 1.15-s flight: moved inside it, and said so
  EXPECT_THAT(text, HasSubstr("# worst_case.after moved from 2 s to 0.574 s"));
  EXPECT_THAT(text, HasSubstr("# margins.spec.error_after moved from 2 s to 0.574 s"));
  EXPECT_THAT(text, HasSubstr("# margins.spec.settle_by moved from 5 s to 0.574 s"));
  const auto s = run_quadcert({"simulate", emitted.string(), "--out", (dir / "sim").string()}, dir);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto summary = nlohmann::json::parse(read_file(dir / "sim/summary.json"));
  // the replayed horizon is to − from: the two edges' tolerances added
  constexpr double kHorizonTol = 2e-3;
  EXPECT_NEAR(summary["horizon"].get<double>(), 3.5134 - 2.3647, kHorizonTol);
  // the report of the log's run directory has the flight-log section
  const auto rep = run_quadcert({"report", (dir / "out").string()}, dir);
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  const std::string html = read_file(dir / "out/index.html");
  EXPECT_THAT(html, HasSubstr("id=\"flight_log\""));
  EXPECT_THAT(html, HasSubstr("Envelope check"));
}

TEST(LogCli, BadInputExitsTwoNamingTheFieldAndWritesNothing) {
  const fs::path dir = scratch_dir("log_bad");
  struct Case {
    std::vector<std::string> args;
    const char* field;
  };
  write_file(dir / "notulog.ulg", "not a ULog file at all");
  write_file(dir / "noscale.yaml", "name: x\nplant: {J: [0.03, 0.03, 0.05]}\n");
  write_file(dir / "extra.yaml", "name: x\nplant: {J: [0.03, 0.03, 0.05]}\ninitial: {x1: [0, 0, 0]}\n");
  const std::vector<Case> cases = {
      {{"log", (dir / "missing.ulg").string()}, "missing.ulg"},
      {{"log", (dir / "notulog.ulg").string()}, "ulog"},
      {{"log", "/dev/zero"}, "not a regular file"},  // a device is refused before it is read (no endless read)
      {{"log", kHop.string(), "--config", (dir / "noscale.yaml").string()}, "log.torque_source"},
      {{"log", kHop.string(), "--config", (dir / "extra.yaml").string()}, "initial"},
      {{"log", kHop.string(), "--config", kHopConfig.string(), "--from", "3", "--to", "2"}, "--to"},
      {{"log", kHop.string(), "--config", kHopConfig.string(), "--from", "1", "--to", "60"}, "--to"},
      {{"log", kHop.string(), "--from", "-1"}, "--from"},
      {{"log", kHop.string(), "--emit", (dir / "e.yaml").string()}, "--emit"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> a = c.args;
    a.insert(a.end(), {"--out", (dir / "out").string()});
    const auto r = run_quadcert(a, dir);
    EXPECT_EQ(r.exit_code, 2) << c.field << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.field));
    EXPECT_FALSE(fs::exists(dir / "out/log.json")) << c.field;
    EXPECT_FALSE(fs::exists(dir / "e.yaml"));
  }
}

}  // namespace
}  // namespace quadcert
