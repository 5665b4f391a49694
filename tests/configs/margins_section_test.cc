// configs/margins_section.h: the margins: and motors: sections read into MarginsParams, with the
// first-failure refinement per margin (margins.resolution, margins.refine_near) and
// every problem of both sections at once; the field tables that state each key once.
#include "configs/margins_section.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include <yaml-cpp/yaml.h>

#include "configs/config.h"
#include "configs/schema.h"
#include "tests/configs/field_table_checks.h"

namespace quadcert::config {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::expect_schema_keys;
using testing::flow;
using testing::kMinimalFdoacm;
using testing::load_error;
using testing::Values;
using testing::with_section;

const std::string& kFile = kMinimalFdoacm;

std::string problems_text(const std::string& text) {
  try {
    read_margins(parse_config(text, "m.yaml"));
  } catch (const InputError& e) {
    std::string s;
    for (const Problem& p : e.problems()) s += p.str() + "\n";
    return s;
  }
  return "";
}

TEST(MarginsSection, AbsentSectionGivesTheDefaultResolutions) {
  const MarginsConfig mc = read_margins(parse_config(kFile, "m.yaml"));
  EXPECT_EQ(mc.params.resolution, analysis::default_resolutions());
  EXPECT_EQ(mc.params.resolution[static_cast<std::size_t>(analysis::MarginKind::kInputDelay)], 5e-5);
  EXPECT_EQ(mc.params.resolution[static_cast<std::size_t>(analysis::MarginKind::kSamplingPeriod)], 1e-6);
  EXPECT_EQ(mc.params.resolution[static_cast<std::size_t>(analysis::MarginKind::kDisturbance)], 0.0);
  EXPECT_EQ(mc.params.refine_near, 0.35);
}

TEST(MarginsSection, ResolutionPerMarginAndRefineNearAreRead) {
  const MarginsConfig mc = read_margins(parse_config(
      kFile + "margins:\n  resolution: {disturbance: 0.01, input_delay: 0}\n  refine_near: 0.2\n", "m.yaml"));
  EXPECT_EQ(mc.params.resolution[static_cast<std::size_t>(analysis::MarginKind::kDisturbance)], 0.01);
  EXPECT_EQ(mc.params.resolution[static_cast<std::size_t>(analysis::MarginKind::kInputDelay)], 0.0);
  EXPECT_EQ(mc.params.resolution[static_cast<std::size_t>(analysis::MarginKind::kSamplingPeriod)], 1e-6);  // kept
  EXPECT_EQ(mc.params.refine_near, 0.2);
}

TEST(MarginsSection, EveryBadRefinementKeyIsReportedAtOnce) {
  const std::string err = problems_text(
      kFile + "margins:\n  resolution: {input_delay: -1, sampling_period: 1, gain: 0.1}\n  refine_near: 1.5\n"
              "  thresholds: {disturbance: -1}\n");
  EXPECT_THAT(err, HasSubstr("margins.resolution.input_delay = -1: must lie in [0, 0.5)"));
  EXPECT_THAT(err, HasSubstr("margins.resolution.sampling_period = 1: must lie in [0, 0.5)"));
  EXPECT_THAT(err, HasSubstr("margins.resolution.gain"));  // not a margin
  EXPECT_THAT(err, HasSubstr("margins.refine_near = 1.5"));
  EXPECT_THAT(err, HasSubstr("margins.thresholds.disturbance = -1"));
}

TEST(MarginsSection, ProvedSideTakesTheReachSectionsClassAndStartBox) {
  const MarginsConfig mc = read_margins(parse_config(
      kFile + "margins:\n  proved: true\n  proved_rtol: 0.05\n  proved_max_proofs: 4\n  evidence: proved\n"
              "  thresholds: {disturbance: 1.2}\n"
              "reach:\n  class: {D: [1, 2, 3], L: [0.1, 0.2, 0.3]}\n  start: {attitude: [0.01, 0.01, 0.01]}\n"
              "  step: 0.005\n  settle_by: 1.0\n",
      "m.yaml"));
  ASSERT_TRUE(mc.params.proved.has_value());
  EXPECT_EQ(mc.params.proved->rtol, 0.05);
  EXPECT_EQ(mc.params.proved->max_proofs, 4);
  EXPECT_EQ(mc.params.proved->reach.disturbance.D, Vec3d(1, 2, 3));
  EXPECT_EQ(mc.params.proved->reach.start_attitude, Vec3d::Constant(0.01));
  EXPECT_EQ(mc.params.proved->reach.step, 0.005);
  EXPECT_EQ(mc.evidence, proofs::CheckEvidence::kProved);
  // absent: simulated only
  const MarginsConfig plain = read_margins(parse_config(kFile, "m.yaml"));
  EXPECT_FALSE(plain.params.proved.has_value());
  EXPECT_EQ(plain.evidence, proofs::CheckEvidence::kSimulated);
}

TEST(MarginsSection, EveryBadProvedKeyIsReportedAtOnce) {
  // proved without reach:, an evidence that is no choice
  const std::string no_reach = problems_text(kFile + "margins:\n  proved: true\n  evidence: sampled\n");
  EXPECT_THAT(no_reach, HasSubstr("margins.proved = true: needs a reach: section"));
  EXPECT_THAT(no_reach, HasSubstr("margins.evidence"));
  // settings of the proved side without it; evidence proved on a margin the tube cannot carry
  const std::string unused = problems_text(kFile + "margins:\n  proved_rtol: 0.1\n");
  EXPECT_THAT(unused, HasSubstr("margins.proved_rtol: is used only with margins.proved: true or margins.evidence: proved"));
  const std::string delay = problems_text(
      kFile + "margins:\n  evidence: proved\n  proved_rtol: 0\n  thresholds: {input_delay: 0.01, disturbance: 1.1}\n"
              "reach:\n  class: {D: [1, 1, 1], L: [1, 1, 1]}\n  settle_by: 1.0\n");
  EXPECT_THAT(delay, HasSubstr("margins.thresholds.input_delay: cannot have evidence proved"));
  EXPECT_THAT(delay, HasSubstr("margins.proved_rtol = 0: must be in (0, 1)"));
  EXPECT_THAT(delay, Not(HasSubstr("margins.thresholds.disturbance")));
}

// --- the field tables (configs/fields.h): each key of margins, its sub-sections and motors stated once

TEST(MarginsFields, TheSchemaDocumentsTheTablesKeys) {
  expect_schema_keys("margins", margins_fields());
  expect_schema_keys("margins.resolution", margin_resolution_fields());
  expect_schema_keys("margins.spec", margin_spec_fields());
  expect_schema_keys("margins.thresholds", margin_threshold_fields());
  expect_schema_keys("motors", motors_fields());
  // add_margins_schema pushes the four margins sections in docs/CONFIG.md's order
  std::vector<SectionDoc> s;
  add_margins_schema(s);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].path, "margins");
  EXPECT_EQ(s[1].path, "margins.resolution");
  EXPECT_EQ(s[2].path, "margins.spec");
  EXPECT_EQ(s[3].path, "margins.thresholds");
  for (const SectionDoc& d : s) {
    EXPECT_EQ(d.doc, section_doc(d.path).doc);
    EXPECT_EQ(d.presence, section_doc(d.path).presence);
  }
  EXPECT_EQ(motors_schema().doc, section_doc("motors").doc);
  EXPECT_EQ(motors_schema().presence, section_doc("motors").presence);
}

// A file with both runs, a reach: section (for the proved side) and a complete motors: section.
const std::string kRulesFile =
    "name: t\n"
    "plant: {J: [0.004, 0.004, 0.006], u_max: 0.5}\n"
    "runs: [{controller: fdoacm}, {controller: facm}]\n"
    "disturbance: {kind: zero}\n"
    "controller: {C1: 3.75, C2: 1, C3: 15, C4: 1, K1: 5, K2: 1, K3: 2, K4: 0.1, b1: 0.05, m: 99, n: 103}\n"
    "observer: {A1: 100, A2: 300, k: 100}\n"
    "initial: {x1: [0, 0, 0.3], x2: 0}\n"
    "reference: {channels: [{kind: constant, offset: 0}, {kind: constant, offset: 0}, {kind: constant, offset: 0}]}\n"
    "reach: {class: {D: [1, 1, 1], L: [1, 1, 1]}, settle_by: 1.0}\n"
    "motors: {mixer: quad_x, arm_length: 0.046, yaw_coefficient: 0.005964552, thrust_max: 0.159166285, mass: 0.027}\n";

// kRulesFile with `section`.`key` set to `value` (YAML); `extra` (key: YAML) set beside it.
std::string with_value(const std::string& section, const std::string& key, const std::string& value,
                       const Values& extra = {}) {
  YAML::Node n(YAML::NodeType::Map);
  for (const auto& [k, v] : extra) n[k] = YAML::Load(v);
  n[key] = YAML::Load(value);
  return with_section(section, n, kRulesFile);
}

// Each value outside a key's rule (and each of `more`) is refused naming that key.
template <class P>
void check_rules(const std::vector<Field<P>>& fields, const std::string& section,
                 const std::map<std::string, std::vector<std::string>>& more, int& checked) {
  auto error = [&](const std::string& key, const std::string& v) {
    // the proved side's settings are read only with it
    Values extra;
    if (key.rfind("proved_", 0) == 0) extra["proved"] = "true";
    return load_error([&] { return read_margins(parse_config(with_value(section, key, v, extra), "rule.yaml")); });
  };
  (void)testing::check_rules(fields, section, error, checked, more);
}

TEST(MarginsFields, EveryStatedNumericRuleIsEnforced) {
  // the file is valid as it stands (else every case below would pass for the wrong reason)
  EXPECT_NO_THROW((void)read_margins(parse_config(with_value("margins", "proved", "true"), "rule.yaml")));
  int checked = 0;
  check_rules(margins_fields(), "margins", {}, checked);
  check_rules(margin_resolution_fields(), "margins.resolution", {}, checked);
  check_rules(margin_spec_fields(), "margins.spec", {{"divergence_bound", {"0.01"}}}, checked);  // ≤ error_bound 0.05
  check_rules(margin_threshold_fields(), "margins.thresholds", {}, checked);
  // thrust_min above thrust_max; a hover thrust m g above 4 T_max
  check_rules(motors_fields(), "motors", {{"thrust_min", {"1"}}, {"mass", {"1"}}}, checked);
  // margins: scan_points, rtol, jobs, refine_near, proved_rtol 2 each, proved_max_proofs 1 (11);
  // 15 resolutions (30); spec: error_bound, settle_band, max_steps 2 each, divergence_bound 3,
  // error_after, settle_by 1 each (11); 15 thresholds (30); motors: arm_length, thrust_max,
  // gravity 2 each, mass 3, thrust_min 2, yaw_coefficient 1 (12)
  EXPECT_EQ(checked, 11 + 30 + 11 + 30 + 12);
}

// A file setting every key of the tables to a value other than the default reads it back.
TEST(MarginsFields, EveryKeyReadsBack) {
  const std::map<std::string, std::string> top = {
      {"controller", "facm"}, {"margins", "[disturbance, input_delay]"}, {"scan_points", "20"}, {"rtol", "0.01"},
      {"jobs", "3"}, {"refine_near", "0.5"}, {"proved", "true"}, {"proved_rtol", "0.05"}, {"proved_max_proofs", "4"},
      {"evidence", "proved"}};
  const std::map<std::string, std::string> spec = {
      {"error", "false"}, {"error_bound", "0.1"}, {"error_after", "1"}, {"settle", "true"}, {"settle_band", "0.02"},
      {"settle_by", "4"}, {"divergence_bound", "1"}, {"max_steps", "1000"}};
  // evidence proved: thresholds only on the margins the tube carries
  const std::map<std::string, std::string> thresholds = {{"disturbance", "1.5"}, {"manoeuvre", "2"}, {"torque_limit", "0.5"}};
  const std::map<std::string, std::string> motors = {
      {"mixer", "quad_plus"}, {"arm_length", "0.1"}, {"yaw_coefficient", "0.01"}, {"thrust_min", "0.01"},
      {"thrust_max", "2"}, {"mass", "0.5"}, {"gravity", "9.8"}, {"source", "bench"}};
  std::map<std::string, std::string> resolution;
  for (int i = 0; i < analysis::kMarginKinds; ++i) {
    const analysis::BisectionParams b = analysis::default_scan(static_cast<analysis::MarginKind>(i));
    resolution[std::string(analysis::to_string(static_cast<analysis::MarginKind>(i)))] = show_value(std::abs(b.limit - b.start) / 4);
  }
  std::string file = kRulesFile;
  file.erase(file.find("motors:"));
  file += "motors: " + flow(motors) + "\nmargins:\n";
  for (const auto& [k, v] : top) file += "  " + k + ": " + v + "\n";
  file += "  spec: " + flow(spec) + "\n  resolution: " + flow(resolution) + "\n  thresholds: " + flow(thresholds) + "\n";
  const MarginsConfig mc = read_margins(parse_config(file, "every.yaml"));
  MarginsKeys keys;
  keys.config = mc;
  ASSERT_TRUE(mc.params.proved.has_value());
  keys.proved = true;
  keys.proved_params = *mc.params.proved;
  auto expect_read = [](const auto& fields, const std::map<std::string, std::string>& written, const auto& read,
                        const auto& defaults, const std::string& section) {
    for (const auto& f : fields) {
      if (!f.show) continue;
      const auto it = written.find(f.doc.key);
      if (it == written.end()) {
        // every margin has a threshold key; evidence proved allows three of them
        EXPECT_EQ(section, "margins.thresholds") << section << "." << f.doc.key << " is not set by the test";
        continue;
      }
      EXPECT_EQ(f.show(read), it->second) << section << "." << f.doc.key;
      EXPECT_NE(f.show(defaults), it->second) << section << "." << f.doc.key << ": the test sets its default";
    }
  };
  expect_read(margins_fields(), top, keys, MarginsKeys{}, "margins");
  expect_read(margin_spec_fields(), spec, mc.params.spec, analysis::MarginSpec{}, "margins.spec");
  expect_read(margin_resolution_fields(), resolution, mc.params, analysis::MarginsParams{}, "margins.resolution");
  expect_read(margin_threshold_fields(), thresholds, mc.thresholds, analysis::MarginThresholds{}, "margins.thresholds");
  ASSERT_TRUE(mc.motors.has_value());
  expect_read(motors_fields(), motors, *mc.motors, analysis::MotorsParams{}, "motors");
  // the fifteen other thresholds read back too (evidence simulated)
  std::map<std::string, std::string> all;
  for (int i = 0; i < analysis::kMarginKinds; ++i) {
    const analysis::BisectionParams b = analysis::default_scan(static_cast<analysis::MarginKind>(i));
    all[std::string(analysis::to_string(static_cast<analysis::MarginKind>(i)))] = show_value((b.start + b.limit) / 2);
  }
  const MarginsConfig every = read_margins(parse_config(kFile + "margins:\n  thresholds: " + flow(all) + "\n", "every.yaml"));
  for (const auto& f : margin_threshold_fields()) EXPECT_EQ(f.show(every.thresholds), all.at(f.doc.key)) << f.doc.key;
}

// The printed default of a key is the value the reader leaves when the file leaves it out.
TEST(MarginsFields, PrintedDefaultsAreTheValuesApplied) {
  const MarginsConfig mc = read_margins(parse_config(kRulesFile, "defaults.yaml"));
  MarginsKeys keys;
  keys.config = mc;
  auto expect_defaults = [](const auto& fields, const auto& read, const std::string& section) {
    int n = 0;
    for (const auto& f : fields)
      if (f.doc.def.empty() && f.show) {
        EXPECT_EQ(f.default_text(), f.show(read)) << section << "." << f.doc.key;
        ++n;
      }
    return n;
  };
  EXPECT_EQ(expect_defaults(margins_fields(), keys, "margins"), 8);  // scan_points … refine_near, proved … evidence
  EXPECT_EQ(expect_defaults(margin_spec_fields(), mc.params.spec, "margins.spec"), 7);  // all but divergence_bound (π/2)
  EXPECT_EQ(expect_defaults(margin_resolution_fields(), mc.params, "margins.resolution"), analysis::kMarginKinds);
  ASSERT_TRUE(mc.motors.has_value());
  EXPECT_EQ(expect_defaults(motors_fields(), *mc.motors, "motors"), 2);  // thrust_min, gravity
  // the numbers as docs/CONFIG.md prints them
  std::map<std::string, std::string> def;
  for (const KeyDoc& k : key_docs(margins_fields())) def["margins." + k.key] = k.def;
  for (const KeyDoc& k : key_docs(margin_spec_fields())) def["spec." + k.key] = k.def;
  for (const KeyDoc& k : key_docs(margin_resolution_fields())) def["resolution." + k.key] = k.def;
  for (const KeyDoc& k : key_docs(motors_fields())) def["motors." + k.key] = k.def;
  EXPECT_EQ(def["margins.scan_points"], "16");
  EXPECT_EQ(def["margins.rtol"], "0.002");
  EXPECT_EQ(def["margins.proved_rtol"], "0.01");
  EXPECT_EQ(def["margins.proved_max_proofs"], "10");
  EXPECT_EQ(def["margins.evidence"], "simulated");
  EXPECT_EQ(def["margins.controller"], "the first run");
  EXPECT_EQ(def["spec.error_after"], "2");
  EXPECT_EQ(def["spec.max_steps"], "500000");
  EXPECT_EQ(def["spec.divergence_bound"], "π/2");
  EXPECT_EQ(analysis::MarginSpec{}.divergence_bound, std::numbers::pi / 2);  // what "π/2" states
  EXPECT_EQ(def["resolution.input_delay"], "5e-5");
  EXPECT_EQ(def["motors.gravity"], "9.81");
  EXPECT_EQ(def["motors.mass"], "required");
}

}  // namespace
}  // namespace quadcert::config
