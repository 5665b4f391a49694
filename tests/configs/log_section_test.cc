// Parameter files that replay a flight log (reference/disturbance kind log) and the `log:` section.
#include "configs/log_section.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "configs/config.h"
#include "configs/margins_section.h"
#include "configs/schema.h"
#include "tests/configs/field_table_checks.h"
#include "analysis/ulog.h"
#include "model/reference.h"

namespace quadcert::config {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::check_rules;
using testing::expect_read_back;
using testing::expect_schema_keys;
using testing::flow;
using testing::kMinimalFdoacm;
using testing::load_error;
using testing::with_section;

const fs::path kHopConfig = fs::path(QUADCERT_SOURCE_DIR) / "examples/flight_log/hop.yaml";
const std::string kHop = (fs::path(QUADCERT_SOURCE_DIR) / "tests/data/ulog/sample_log_small.ulg").string();

std::string hop_text() {
  std::ifstream in(kHopConfig);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The hop's file with its reference and disturbance replaced by `sections`.
std::string hop_with(const std::string& sections) {
  std::string t = hop_text();
  std::vector<std::string> keys{"reference:", "disturbance:"};
  if (sections.find("\nlog:") != std::string::npos || sections.rfind("log:", 0) == 0) keys.push_back("log:");
  for (const std::string& key : keys) {
    const auto a = t.find("\n" + key);
    auto b = t.find("\n\n", a + 1);
    t.erase(a, b - a);
  }
  return t + "\n" + sections;
}

std::vector<std::string> fields_of(const std::string& text) {
  try {
    (void)parse_config(text, kHopConfig.string());
  } catch (const InputError& e) {
    std::vector<std::string> f;
    for (const Problem& p : e.problems()) f.push_back(p.field + ": " + p.rule);
    return f;
  }
  return {};
}

TEST(LogSection, ReplaysTheLoggedSetpointAndTheIdentifiedDisturbance) {
  const Config c = parse_config(hop_with("reference: {kind: log, file: " + kHop + ", from: 2.4, to: 3.4}\n"
                                         "disturbance: {kind: log, file: " + kHop + ", from: 2.4, to: 3.4}\n"),
                                kHopConfig.string());
  ASSERT_TRUE(c.loop.reference.sampled);
  EXPECT_EQ(c.loop.reference.sampled->params().points.size(), 51u);  // 1 s every 0.02 s
  EXPECT_EQ(c.loop.disturbance.kind, model::DisturbanceKind::kKnots);
  EXPECT_EQ(c.loop.disturbance.knot_times.size(), 251u);              // 1 s at 250 Hz
  EXPECT_EQ(c.loop.disturbance.knot_times.front(), 0.0);
  EXPECT_EQ(c.reference_log, fs::path(kHop).lexically_normal().string());
  // the reference at t = 0 is the B-spline of the setpoint held at 2.40 s and 2.42 s: (5 c0 + c1)/6
  // (the first control point repeated before it), c_k = yaw_body of the last sample at or before t
  const analysis::UlogFile log = analysis::read_ulog(kHop);
  const analysis::UlogTopic* sp = log.topic("vehicle_attitude_setpoint");
  ASSERT_NE(sp, nullptr);
  auto held = [&](double t) {
    double v = std::nan("");
    for (std::size_t k = 0; k < sp->size(); ++k)
      if ((static_cast<double>(sp->timestamp[k]) - static_cast<double>(log.start_timestamp)) / 1e6 <= t) v = (*sp->column("yaw_body"))[k];
    return v;
  };
  const double c0 = held(2.4), c1 = held(2.42);
  ASSERT_TRUE(std::isfinite(c0) && std::isfinite(c1));
  // the branch: ψd is shifted by 2πk onto the attitude's branch (here k = 0, |ψ| < 0.3 rad)
  // the log's samples are float32: their ulp at |ψ| < 0.3 rad is ~3e-8, so the reference built
  // from them and this double average of the same samples agree to a few of those
  constexpr double kFloat32SampleTol = 1e-7;
  EXPECT_NEAR(model::evaluate(c.loop.reference, 0.0).x1d[2], (5 * c0 + c1) / 6, kFloat32SampleTol);
}

TEST(LogSection, RelativePathsAreResolvedAgainstTheParameterFile) {
  // examples/flight_log/ → ../../tests/data/ulog/sample_log_small.ulg
  const Config c = parse_config(hop_with("reference: {kind: log, file: ../../tests/data/ulog/sample_log_small.ulg, from: 2.4, to: 3.4}\n"
                                         "disturbance: {kind: constant, constant: [0, 0, 0]}\n"),
                                kHopConfig.string());
  EXPECT_TRUE(c.loop.reference.sampled);
}

TEST(LogSection, EveryProblemNamesItsField) {
  const auto f = fields_of(hop_with("reference: {kind: log, file: nowhere.ulg, from: 2.4, to: 3.4, channels: []}\n"
                                    "disturbance: {kind: log, file: " + kHop + ", from: 3.0, to: 2.0, units: torque, constant: 1}\n"
                                    "log: {rate_hz: 0, torque_scale: [1, -1, 1], quantiles: [2], bogus: 1}\n"));
  auto has = [&](const std::string& s) { return std::any_of(f.begin(), f.end(), [&](const std::string& x) { return x.find(s) != std::string::npos; }); };
  EXPECT_TRUE(has("reference.file: cannot be read as a ULog file")) << ::testing::PrintToString(f);
  EXPECT_TRUE(has("reference.channels")) << ::testing::PrintToString(f);        // a key of kind channels
  EXPECT_TRUE(has("disturbance.constant")) << ::testing::PrintToString(f);      // a key of kind constant
  EXPECT_TRUE(has("disturbance.units: kind log")) << ::testing::PrintToString(f);
  EXPECT_TRUE(has("log.rate_hz")) << ::testing::PrintToString(f);
  EXPECT_TRUE(has("log.torque_scale[1]")) << ::testing::PrintToString(f);
  EXPECT_TRUE(has("log.quantiles[0]")) << ::testing::PrintToString(f);
  EXPECT_TRUE(has("log.bogus")) << ::testing::PrintToString(f);
  // a window outside the logged span names the key
  const auto g = fields_of(hop_with("reference: {kind: log, file: " + kHop + ", from: 2.4, to: 99}\n"
                                    "disturbance: {kind: log, file: " + kHop + "}\n"));
  EXPECT_TRUE(std::any_of(g.begin(), g.end(), [](const std::string& x) { return x.rfind("reference.to:", 0) == 0; })) << ::testing::PrintToString(g);
  EXPECT_TRUE(std::any_of(g.begin(), g.end(), [](const std::string& x) { return x.rfind("disturbance.from:", 0) == 0; })) << ::testing::PrintToString(g);
}

TEST(LogSection, AirframeFilesReadOnlyWhatTheIdentificationNeeds) {
  const Airframe a = read_airframe("name: quad\nplant: {J: [0.01, 0.01, 0.02], u_max: 0.2}\nmotors: {mixer: quad_x, thrust_max: 4.0}\n"
                                   "log: {torque_scale: 0.2}\n",
                                   "quad.yaml");
  EXPECT_EQ(a.J, Vec3d(0.01, 0.01, 0.02));
  EXPECT_EQ(a.log.params.thrust_max, 4.0);  // motors.thrust_max is its default
  EXPECT_EQ(a.log.params.torque_scale, Vec3d::Constant(0.2));
  try {
    (void)read_airframe("plant: {J: [0.01, -1, 0.02]}\ninitial: {x1: [0, 0, 0]}\n", "quad.yaml");
    FAIL();
  } catch (const InputError& e) {
    std::string all;
    for (const Problem& p : e.problems()) all += p.str() + "\n";
    EXPECT_THAT(all, HasSubstr("plant.J"));
    EXPECT_THAT(all, HasSubstr("initial"));
    EXPECT_THAT(all, HasSubstr("is not read from an airframe file"));
  }
}

// --- the field table of `log:` (configs/fields.h): each key stated once

const std::string& kMinimal = kMinimalFdoacm;

TEST(LogFields, TheSchemaDocumentsTheTablesKeys) {
  expect_schema_keys("log", log_fields());
  const SectionDoc& d = section_doc("log");
  // add_log_schema pushes log, then motors (its table is configs/margins_section.h's)
  std::vector<SectionDoc> s;
  add_log_schema(s);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].path, "log");
  EXPECT_EQ(s[0].doc, d.doc);
  EXPECT_EQ(s[0].presence, d.presence);
  EXPECT_EQ(s[1].path, "motors");
  ASSERT_EQ(s[1].keys.size(), section_doc("motors").keys.size());
  for (std::size_t i = 0; i < s[1].keys.size(); ++i) EXPECT_EQ(s[1].keys[i].key, section_doc("motors").keys[i].key);
}

// kMinimal with log.`key` set to `value` (YAML): the problems' text ("" when accepted).
std::string log_problems(const std::string& key, const std::string& value) {
  YAML::Node log(YAML::NodeType::Map);
  log[key] = YAML::Load(value);
  return load_error([&] { return parse_config(with_section("log", log, kMinimal), "rule.yaml"); });
}

// Each rule the table states as "finite, > 0" or "in [a, b]", and the three it states in
// words (window, quantiles, start_tolerance): a value outside it is refused naming the key.
TEST(LogFields, EveryStatedNumericRuleIsEnforced) {
  const std::map<std::string, std::vector<std::string>> worded = {
      {"window", {"1.5", "0.001"}},  // 0.001 < 2/rate_hz = 0.008
      {"quantiles", {"[0.5, 0]", "[1]"}},
      {"start_tolerance", {"[0.01, -1]", "[0.01]"}}};
  int checked = 0;
  const std::vector<KeyDoc> unbounded = check_rules(log_fields(), "log", log_problems, checked, worded);
  EXPECT_TRUE(unbounded.size() == 1 && unbounded[0].key == "torque_source") << unbounded.size();  // a choice
  // torque_scale, thrust_max 2 each; rate_hz, torque_delay, reference_dt, step_factor 2 each;
  // window, quantiles, start_tolerance 2 each
  EXPECT_EQ(checked, 4 + 8 + 6);
  EXPECT_EQ(log_problems("rate_hz", "500"), "");  // the file is valid as it stands
}

// A file setting every key to a value other than the default reads it back.
TEST(LogFields, EveryKeyReadsBack) {
  const std::map<std::string, std::string> written = {
      {"torque_source", "actuator_motors"}, {"torque_scale", "[0.1, 0.2, 0.3]"}, {"thrust_max", "2"},
      {"rate_hz", "500"}, {"window", "0.04"}, {"torque_delay", "0.01"}, {"reference_dt", "0.05"},
      {"quantiles", "[0.25, 0.75]"}, {"step_factor", "10"}, {"start_tolerance", "[0.02, 0.1]"}};
  const Config c = parse_config(kMinimal + "log: " + flow(written) + "\n", "every.yaml");
  EXPECT_TRUE(c.log.present);
  for (const Field<LogSection>& f : log_fields()) ASSERT_TRUE(f.show) << f.doc.key;
  expect_read_back("log", log_fields(), written, c.log);
  // motors.thrust_max is log.thrust_max's default
  const Config m = parse_config(kMinimal + "motors: {mixer: quad_x, arm_length: 0.046, yaw_coefficient: 0.005964552, "
                                           "thrust_max: 0.5, mass: 0.027}\n",
                                "motors.yaml");
  EXPECT_EQ(m.log.params.thrust_max, 0.5);
  EXPECT_FALSE(m.log.present);
}

// The printed default of a key is the value the reader leaves when the file leaves it out.
TEST(LogFields, PrintedDefaultsAreTheValuesApplied) {
  const Config c = parse_config(kMinimal, "defaults.yaml");
  int n = 0;
  for (const Field<LogSection>& f : log_fields())
    if (f.doc.def.empty()) {
      EXPECT_EQ(f.default_text(), f.show(c.log)) << f.doc.key;
      ++n;
    }
  EXPECT_EQ(n, 8);  // all but torque_scale ("none") and thrust_max ("motors.thrust_max")
  std::map<std::string, std::string> def;
  for (const KeyDoc& k : key_docs(log_fields())) def[k.key] = k.def;
  EXPECT_EQ(def["torque_source"], "auto");
  EXPECT_EQ(def["torque_scale"], "none");
  EXPECT_EQ(def["thrust_max"], "motors.thrust_max");
  EXPECT_EQ(def["rate_hz"], "250");
  EXPECT_EQ(def["window"], "0.02");
  EXPECT_EQ(def["torque_delay"], "0");
  EXPECT_EQ(def["quantiles"], "[0.5, 0.9, 0.99]");
  EXPECT_EQ(def["step_factor"], "20");
  EXPECT_EQ(def["start_tolerance"], "[0.01, 0.05]");
}

}  // namespace
}  // namespace quadcert::config
