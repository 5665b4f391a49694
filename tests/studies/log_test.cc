// What `quadcert log` computes, as a library call (studies/log.h), on the real hop.
#include "studies/log.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "common/errors.h"

namespace quadcert::studies {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kHop = (fs::path(QUADCERT_SOURCE_DIR) / "tests/data/ulog/sample_log_small.ulg").string();

TEST(FlightLogOutputs, TopicsAreKeyedByNameAndInstance) {
  const analysis::UlogFile f = analysis::read_ulog(kHop);
  const nlohmann::json t = topics_json(f);
  EXPECT_EQ(t["actuator_outputs"]["multi_id"], 0);
  EXPECT_EQ(t["actuator_outputs/1"]["multi_id"], 1);
  EXPECT_EQ(t["vehicle_attitude"]["count"], f.topic("vehicle_attitude")->size());
  EXPECT_EQ(t["vehicle_attitude"]["fields"][1], "q[0]");
}

TEST(FlightLogOutputs, AnAirframeFileIdentifiesButChecksNoEnvelope) {
  const fs::path dir = fs::temp_directory_path() / ("qc_flight_outputs." + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path af = dir / "airframe.yaml";
  std::ofstream(af) << "name: hop_airframe\nplant: {J: [0.008, 0.008, 0.013]}\nlog: {torque_source: actuator_controls_0, torque_scale: 1.0}\n";
  LogOptions o;
  o.ulog = kHop;
  o.config = af.string();
  const LogResult out = run_log(o);
  ASSERT_TRUE(out.id);
  EXPECT_FALSE(out.envelope);
  EXPECT_TRUE(out.log_json["envelope"].is_null());
  ASSERT_EQ(out.notes.size(), 1u);
  EXPECT_THAT(out.notes[0], HasSubstr("airframe file: no envelope check"));
  EXPECT_THAT(out.class_yaml, HasSubstr("worst_case:\n  class:"));
  // the CSV has one row per grid point and the header of flight_signals.csv
  EXPECT_EQ(std::count(out.signals_csv.begin(), out.signals_csv.end(), '\n'), static_cast<long>(out.id->signals.size()) + 1);
  // --emit needs the gains
  o.emit = (dir / "e.yaml").string();
  EXPECT_THROW((void)run_log(o), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadcert::studies
