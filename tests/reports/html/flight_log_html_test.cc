// The report's flight-log section from log.json and flight_signals.csv (reports/html/flight_log_html.h).
#include "reports/html/flight_log_html.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace quadcert::reports {
namespace {
using ::testing::HasSubstr;
using ::testing::Not;

nlohmann::json log_json(bool identified) {
  nlohmann::json j = {{"file", {{"path", "flight.ulg"}, {"version", 1}, {"duration_s", 12.5}, {"messages", nlohmann::json::array()},
                                {"events", nlohmann::json::array()}, {"parameters", nlohmann::json::object()},
                                {"dropouts", nlohmann::json::array()}, {"warnings", nlohmann::json::array()}}},
                      {"topics", {{"vehicle_attitude", {{"count", 3}}}}},
                      {"segments", {{{"what", "in_air"}, {"from", 1.0}, {"to", 2.0}}}},
                      {"identification", nullptr}};
  if (!identified) return j;
  j["identification"] = {{"window", {{"from", 1.0}, {"to", 2.0}}}, {"grid", {{"rate_hz", 250}}}, {"sources", nlohmann::json::object()},
                         {"differentiator", {{"method", "centred Savitzky–Golay, quadratic"}, {"points", 7}, {"bandwidth_hz", 21.1}}},
                         {"d_noise_floor", {0.02, 0.02, 0.02}}, {"notes", {"a note"}}};
  j["class"] = {{"D", {1.0, 2.0, 3.0}}, {"rate", {10, 20, 30}}, {"rate_including_steps", {10, 20, 30}},
                {"quantiles", nlohmann::json::array()}, {"steps", nlohmann::json::array()}, {"step_height", {0, 0, 0}}};
  j["envelope"] = {{"config", "gains.yaml"}, {"inside", false}, {"summary", "outside: disturbance[q] from t = 0.500 s (2 vs 1.5)"},
                   {"evidence", "measured"},
                   {"items", {{{"what", "disturbance"}, {"axis", 1}, {"inside", false}, {"flight", 2.0}, {"bound", 1.5}, {"first_time", 0.5},
                               {"fraction_outside", 0.1}, {"note", ""}},
                              {{"what", "torque"}, {"axis", 0}, {"inside", true}, {"flight", 0.1}, {"bound", 0.5}, {"first_time", nullptr},
                               {"fraction_outside", 0.0}, {"note", ""}}}}};
  return j;
}

CsvTable signals() {
  std::string csv = "t,t_log,phi,theta,psi,p,q,r,phi_d,theta_d,psi_d,omega_dot_p,omega_dot_q,omega_dot_r,tau_p,tau_q,tau_r,d_p,d_q,d_r,"
                    "d_rate_p,d_rate_q,d_rate_r,in_air,armed\n";
  for (int k = 0; k < 5; ++k)
    csv += std::to_string(0.004 * k) + ",1,0,0,0,0,0,0,0,0,0,0,0,0,0.1,0,0,1," + std::to_string(0.5 * k) + ",3,0,0,0,1,1\n";
  return CsvTable::parse(csv, "flight_signals.csv");
}

TEST(FlightLogSection, IdentifiedFlightHasPlotsClassAndEnvelope) {
  FlightLogInputs in{log_json(true), signals()};
  const Section s = flight_log_section(in);
  EXPECT_EQ(s.id, "flight_log");
  EXPECT_THAT(s.html, HasSubstr("<code>flight.ulg</code>"));
  EXPECT_THAT(s.html, HasSubstr("in_air [1, 2] s"));
  EXPECT_THAT(s.html, HasSubstr("The class that covers the flight"));
  EXPECT_THAT(s.html, HasSubstr("outside: disturbance[q] from t = 0.500 s"));
  EXPECT_THAT(s.html, HasSubstr("<b>measured</b>"));                 // what the numbers are
  EXPECT_THAT(s.html, HasSubstr("data-quantity=\"|d̂_q|\""));         // one histogram per axis
  ASSERT_TRUE(s.datasets.contains("flight"));
  EXPECT_EQ(s.datasets["flight"]["columns"]["d_q"].size(), 5u);
  // the d̂_q panel carries the identified ±D (2) and the certified ±D (1.5) as lines
  bool found = false;
  for (const auto& p : s.figures[0]["panels"])
    if (p["id"] == "log_d_q") {
      found = true;
      ASSERT_EQ(p["hlines"].size(), 4u);
      EXPECT_EQ(p["hlines"][0]["y"], 2.0);
      EXPECT_EQ(p["hlines"][2]["y"], 1.5);
    }
  EXPECT_TRUE(found);
}

TEST(FlightLogSection, AFileReadWithoutAConfigSaysWhatIsMissing) {
  FlightLogInputs in{log_json(false), std::nullopt};
  const Section s = flight_log_section(in);
  EXPECT_THAT(s.html, HasSubstr("Not identified"));
  EXPECT_THAT(s.html, Not(HasSubstr("Envelope check")));
  EXPECT_TRUE(s.figures.empty());
}

}  // namespace
}  // namespace quadcert::reports
