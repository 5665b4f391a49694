// The parameter-file loader: the shipped configs load; every kind of bad input is reported with
// field, value, rule, line and column — all problems at once.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "configs/config.h"
#include "configs/yaml_reader.h"

namespace quadcert::config {
namespace {

using ::testing::HasSubstr;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kMinimal =
    "name: t\n"
    "plant: {J: [0.004, 0.004, 0.006], u_max: 0.5}\n"
    "runs: [{controller: fdoacm}]\n";

// kMinimal plus every section that is certified (no defaults for those): a file that loads.
const std::string kSections =
    "disturbance: {kind: zero}\n"
    "controller: {C1: 3.75, C2: 1, C3: 15, C4: 1, K1: 5, K2: 1, K3: 2, K4: 0.1, b1: 0.05, m: 99, n: 103}\n"
    "observer: {A1: 100, A2: 300, k: 100}\n"
    "initial: {x1: [0, 0, 0.3], x2: 0}\n";
// reference: is required too (it decides the certified attitude domain)
const std::string kReference =
    "reference: {channels: [{kind: constant, offset: 0}, {kind: constant, offset: 0}, {kind: constant, offset: 0}]}\n";
const std::string kComplete = kMinimal + kSections + kReference;

// The problems of parsing `text` (empty when it parses).
Problems problems_of(const std::string& text) {
  try {
    parse_config(text, "test.yaml");
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

std::string all_of(const Problems& ps) {
  std::string s;
  for (const Problem& p : ps) s += p.str() + "\n";
  return s;
}

const Problem* find(const Problems& ps, const std::string& field) {
  for (const Problem& p : ps)
    if (p.field == field) return &p;
  return nullptr;
}

TEST(Config, ShippedConfigsLoad) {
  for (const char* name : {"paper_s1.yaml", "paper_s2.yaml", "paper_fig3.yaml"}) {
    const std::string path = std::string(QUADCERT_SOURCE_DIR) + "/configs/" + name;
    EXPECT_NO_THROW(load_config(path)) << path;
  }
}

TEST(Config, MinimalLoads) {
  const Config c = parse_config(kComplete, "t.yaml");
  EXPECT_EQ(c.name, "t");
  ASSERT_EQ(c.runs.size(), 1u);
  EXPECT_EQ(c.sha256.size(), 64u);
}

// A file without reference: must not be certified against a default (the paper's sinusoid, listed
// only under --defaults): the reference decides the certified attitude domain, so it is required.
TEST(Config, AMissingReferenceIsRefusedNotDefaulted) {
  const Problems ps = problems_of(kMinimal + kSections);
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_EQ(ps[0].field, "reference");
  EXPECT_THAT(ps[0].rule, HasSubstr("required"));
}

TEST(Config, SyntaxErrorHasLineAndColumn) {
  const Problems ps = problems_of("name: t\nplant: {J: 1, u_max: 1\nruns: []\n");
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_THAT(ps[0].rule, HasSubstr("YAML syntax error"));
  EXPECT_GT(ps[0].line, 0);
  EXPECT_GT(ps[0].column, 0);
}

TEST(Config, DuplicateKeysAtEveryLevelAndStyle) {
  // yaml-cpp keeps duplicates in the iteration; the loader must see them in block and flow maps
  const Problems ps = problems_of(
      "name: t\nname: u\nplant: {J: 1, u_max: 1, J: 2}\nruns: [{controller: ndi, controller: facm}]\n"
      "simulation:\n  horizon: 1\n  horizon: 2\n");
  const std::string s = all_of(ps);
  EXPECT_THAT(s, HasSubstr("name: duplicate key (first given on line 1) (line 2"));
  EXPECT_THAT(s, HasSubstr("plant.J: duplicate key"));
  EXPECT_THAT(s, HasSubstr("runs[0].controller: duplicate key"));
  EXPECT_THAT(s, HasSubstr("simulation.horizon: duplicate key (first given on line 6) (line 7"));
}

TEST(Config, UnknownKeySuggestsNearest) {
  const Problems ps = problems_of(kMinimal + "controller: {C1: 1, K11: 2}\nsimulaton: {horizon: 1}\n");
  const Problem* p = find(ps, "controller.K11");
  ASSERT_NE(p, nullptr) << all_of(ps);
  EXPECT_THAT(p->rule, HasSubstr("unknown key (did you mean 'K1'?)"));
  EXPECT_EQ(p->line, 4);
  p = find(ps, "simulaton");
  ASSERT_NE(p, nullptr) << all_of(ps);
  EXPECT_THAT(p->rule, HasSubstr("did you mean 'simulation'?"));
}

TEST(Config, MissingRequiredKeys) {
  const std::string s = all_of(problems_of("title: x\n"));
  EXPECT_THAT(s, HasSubstr("name: required key is missing"));
  EXPECT_THAT(s, HasSubstr("plant: required key is missing"));
  EXPECT_THAT(s, HasSubstr("runs: required key is missing"));
  const std::string s2 = all_of(problems_of("name: t\nplant: {J: 1}\nruns: [{dhat: zero}]\n"));
  EXPECT_THAT(s2, HasSubstr("plant.u_max: required key is missing"));
  EXPECT_THAT(s2, HasSubstr("runs[0].controller: required key is missing"));
}

TEST(Config, NonFiniteAndMalformedNumbers) {
  const Problems ps = problems_of(
      "name: t\nplant: {J: [1, .nan, -.inf], u_max: 1e999, cos_theta_min: \"0.1\"}\nruns: [{controller: ndi}]\n"
      "controller: {C1: 1.5x, K1: 0x10, m: 3.5, n: nan}\n");
  const std::string s = all_of(ps);
  EXPECT_THAT(s, HasSubstr("plant.J[1] = .nan: must be a finite number"));
  EXPECT_THAT(s, HasSubstr("plant.J[2] = -.inf: must be a finite number"));
  EXPECT_THAT(s, HasSubstr("plant.u_max = 1e999: must be a finite number within the range of a double"));
  EXPECT_THAT(s, HasSubstr("plant.cos_theta_min = 0.1: must be a number, not a quoted string"));
  EXPECT_THAT(s, HasSubstr("controller.C1 = 1.5x: must be a number"));
  EXPECT_THAT(s, HasSubstr("controller.K1 = 0x10: must be a number"));
  EXPECT_THAT(s, HasSubstr("controller.m = 3.5: must be a whole number"));
  EXPECT_THAT(s, HasSubstr("controller.n = nan: must be a finite number"));
}

TEST(Config, NumberSyntaxIsLocaleFreeAndStrict) {
  auto num = [](const std::string& text, double& v) {
    std::string why;
    return parse_number(YAML::Load("x: " + text)["x"], v, why);
  };
  double v = 0;
  EXPECT_TRUE(num("+1.5e3", v));
  EXPECT_EQ(v, 1500.0);
  EXPECT_TRUE(num("-2", v));
  EXPECT_EQ(v, -2.0);
  EXPECT_TRUE(num(".5", v));
  EXPECT_EQ(v, 0.5);
  for (const char* bad : {"1,5", "+-1", "--1", "1e", "e1", "0x1p3", "true", "[1]", "''", "1 2", "infinity", ".NaN"})
    EXPECT_FALSE(num(bad, v)) << bad;
}

TEST(Config, RangesAndCrossFieldRulesAllAtOnce) {
  const Problems ps = problems_of(
      "name: t\nplant: {J: [1, 1, 5], u_max: [0.5, 0, 0.5]}\nruns: [{controller: fdoacm, dhat: zero}]\n"
      "controller: {m: 4, n: 3, C1: -1}\nobserver: {A1: 0}\n"
      "simulation: {horizon: 100, output_dt: 1.0e-6}\n");
  const std::string s = all_of(ps);
  EXPECT_THAT(s, HasSubstr("plant.J[2] = 5: must not exceed the sum of the other two"));
  EXPECT_THAT(s, HasSubstr("plant.u_max[1] = 0: must be a finite number > 0"));
  EXPECT_THAT(s, HasSubstr("controller.m = 4: must be a positive odd integer"));
  EXPECT_THAT(s, HasSubstr("must be < n = 3"));
  EXPECT_THAT(s, HasSubstr("controller.C1[0] = -1: must be a finite number > 0"));
  EXPECT_THAT(s, HasSubstr("observer.A1[0] = 0"));
  EXPECT_THAT(s, HasSubstr("runs[0].dhat = zero: fdoacm uses its observer"));
  EXPECT_THAT(s, HasSubstr("simulation.output_dt = 1e-06: horizon / output_dt = 1e+08 rows exceeds the cap of 5000000"));
  // every problem located in the file
  for (const Problem& p : ps) EXPECT_GT(p.line, 0) << p.str();
}

TEST(Config, SchemaAndValueProblemsTogetherButNoneAboutDefaults) {
  // C1 is bad by type (kept its default); C2 is bad by value: both are reported, and nothing
  // about C1's default value is.
  const Problems ps = problems_of(kMinimal + "controller: {C1: abc, C2: -1}\n");
  const std::string s = all_of(ps);
  EXPECT_THAT(s, HasSubstr("controller.C1 = abc: must be a number"));
  EXPECT_THAT(s, HasSubstr("controller.C2[0] = -1: must be a finite number > 0"));
  EXPECT_THAT(s, ::testing::Not(HasSubstr("controller.C1[0]")));
}

TEST(Config, ReferenceChannelCountDoesNotStopTheRest) {
  const Problems ps = problems_of(kMinimal +
                                  "reference: {channels: [{kind: constant, offst: 1}]}\n"
                                  "fig3: {c: [1, 2], tau: 5}\n");
  const std::string s = all_of(ps);
  EXPECT_THAT(s, HasSubstr("reference.channels = a list of 1: must list exactly 3 channels"));
  EXPECT_THAT(s, HasSubstr("reference.channels[0].offst: unknown key (did you mean 'offset'?)"));
  EXPECT_THAT(s, HasSubstr("fig3.c = a list of 2: must list 4 numbers"));
  EXPECT_THAT(s, HasSubstr("fig3.tau = 5: must lie in"));
  // no bogus "unknown key" for sections that were simply not read yet
  EXPECT_THAT(s, ::testing::Not(HasSubstr("runs: unknown key")));
}

TEST(Config, ChoicesSuggestTheNearest) {
  const std::string s = all_of(problems_of(kMinimal + "simulation: {integrator: {kind: dopri}}\n"));
  EXPECT_THAT(s, HasSubstr("simulation.integrator.kind = dopri: must be one of dopri5, rk4 (did you mean 'dopri5'?)"));
}

TEST(Config, ResourceCapsSpanFields) {
  std::string s = all_of(problems_of(kMinimal + "simulation: {horizon: 100, integrator: {kind: rk4, dt: 1.0e-9}}\n"));
  EXPECT_THAT(s, HasSubstr("simulation.integrator.dt = 1e-09: simulation.horizon / dt = 1e+11 steps exceeds"));
  s = all_of(problems_of(kMinimal + "simulation: {horizon: 100, sampled: {enabled: true, rate_hz: 1.0e6}}\n"));
  EXPECT_THAT(s, HasSubstr("sample instants exceeds the cap"));
}

TEST(Config, NameIsAShortIdentifier) {
  EXPECT_THAT(all_of(problems_of("name: ../x\nplant: {J: 1, u_max: 1}\nruns: [{controller: ndi}]\n")),
              HasSubstr("name = ../x: must be 1 to 64 characters"));
  EXPECT_THAT(all_of(problems_of("name: ''\nplant: {J: 1, u_max: 1}\nruns: [{controller: ndi}]\n")),
              HasSubstr("name: must be 1 to 64 characters"));
}

TEST(Config, ValuesInMessagesArePrintableAndShort) {
  const std::string longv(500, 'x');
  const Problems ps = problems_of(kMinimal + "title: [1]\nsimulation: {horizon: \"a\\tb\"}\nmetrics: {settle_band: " +
                                  longv + "}\n");
  const Problem* p = find(ps, "metrics.settle_band");
  ASSERT_NE(p, nullptr) << all_of(ps);
  EXPECT_LT(p->value.size(), 100u);
  p = find(ps, "simulation.horizon");
  ASSERT_NE(p, nullptr) << all_of(ps);
  EXPECT_EQ(p->value, "a\\x09b");
  p = find(ps, "title");
  ASSERT_NE(p, nullptr) << all_of(ps);
  EXPECT_EQ(p->value, "a list of 1");
}

TEST(Config, NotAMappingAndEmpty) {
  EXPECT_THAT(all_of(problems_of("")), HasSubstr("the parameter file is empty"));
  EXPECT_THAT(all_of(problems_of("- a\n- b\n")), HasSubstr("must be a YAML mapping"));
  EXPECT_THAT(all_of(problems_of("name: t\nplant: 5\nruns: [{controller: ndi}]\n")),
              HasSubstr("plant = 5: must be a mapping of keys to values"));
}

TEST(Config, LoadConfigReportsUnreadableFiles) {
  try {
    load_config("/nonexistent/quadcert.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot be opened"));
  }
  try {
    load_config(QUADCERT_SOURCE_DIR);  // a directory
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("CONFIG"));
  }
}

TEST(Config, SameBytesSameHash) {
  const std::string text = slurp(std::string(QUADCERT_SOURCE_DIR) + "/configs/paper_s2.yaml");
  EXPECT_EQ(parse_config(text, "a").sha256, parse_config(text, "b").sha256);
  EXPECT_NE(parse_config(text, "a").sha256, parse_config(text + "\n", "a").sha256);
}

}  // namespace
}  // namespace quadcert::config

namespace quadcert::config {
namespace {

// No silent defaults for what is certified. Each of these sections, left out of an
// otherwise complete file, is refused by name.
TEST(Config, CertifiedSectionsAreRequired) {
  for (const char* section : {"disturbance", "controller", "initial"}) {
    std::string text = kComplete;
    const std::size_t at = text.find("\n" + std::string(section) + ":") + 1;
    text.erase(at, text.find('\n', at) + 1 - at);
    EXPECT_THAT(all_of(problems_of(text)), HasSubstr(std::string(section) + ": required key is missing")) << section;
  }
  // a gain left out of controller: is named, not taken from the paper
  std::string text = kComplete;
  text.replace(text.find("K4: 0.1, "), 9, "");
  EXPECT_THAT(all_of(problems_of(text)), HasSubstr("controller.K4: required key is missing"));
}

TEST(Config, ObserverRequiredOnlyWhenARunUsesTheFdo) {
  std::string text = kComplete;
  text.erase(text.find("observer:"), text.find('\n', text.find("observer:")) + 1 - text.find("observer:"));
  EXPECT_THAT(all_of(problems_of(text)), HasSubstr("observer: required key is missing: runs[0] (fdoacm, dhat: observer)"));
  text.replace(text.find("{controller: fdoacm}"), 20, "{controller: facm, dhat: zero}");
  EXPECT_TRUE(problems_of(text).empty()) << all_of(problems_of(text));
}

TEST(Config, DefaultsAppliedAreListed) {
  const Config c = parse_config(kComplete, "t.yaml");
  auto has = [&](const std::string& d) { return std::find(c.defaults_applied.begin(), c.defaults_applied.end(), d) != c.defaults_applied.end(); };
  EXPECT_TRUE(has("simulation.horizon = 10")) << ::testing::PrintToString(c.defaults_applied);
  EXPECT_TRUE(has("simulation.integrator.rtol = 1e-8"));  // the value used, printed shortest round-trip
  EXPECT_TRUE(has("initial.lambda1 = [0, 0, 0]"));
  EXPECT_TRUE(has("runs[0].dhat = observer"));
  // the schema's default strings are the structs' defaults
  EXPECT_DOUBLE_EQ(c.simulation.horizon, 10.0);
  EXPECT_DOUBLE_EQ(c.simulation.integrator.rtol, 1e-8);
  EXPECT_DOUBLE_EQ(c.metrics.settle_band, 0.01);
  // a key given in the file is not a default
  const Config s2 = load_config(std::string(QUADCERT_SOURCE_DIR) + "/configs/paper_s2.yaml");
  for (const std::string& d : s2.defaults_applied) EXPECT_THAT(d, ::testing::Not(HasSubstr("simulation.horizon"))) << d;
}

// Keys of another kind are refused: silently unused, they would leave φd ≡ 0, d ≡ 0.
TEST(Config, KeysOfAnotherKindAreRefused) {
  std::string s = all_of(problems_of(kMinimal + kSections +
                                     "reference: {channels: [{kind: smooth_step, amplitude: 0.3, start: 0.5}, "
                                     "{kind: constant, offset: 0}, {kind: constant, offset: 0}]}\n"));
  EXPECT_THAT(s, HasSubstr("reference.channels[0].amplitude = 0.3: is a key of kind sinusoid, not of kind smooth_step "
                           "(kind smooth_step accepts: kind, from, to, start, duration)"));
  std::string text = kComplete;
  text.replace(text.find("disturbance: {kind: zero}"), 25, "disturbance: {kind: sines, constant: [1, 2, 3]}");
  s = all_of(problems_of(text));
  EXPECT_THAT(s, HasSubstr("disturbance.constant = a list of 3: is a key of kind constant, not of kind sines"));
  EXPECT_THAT(s, HasSubstr("sine_offset, sines)"));
  s = all_of(problems_of(kComplete + "simulation: {integrator: {kind: rk4, dt: 1.0e-4, rtol: 1.0e-6}}\n"));
  EXPECT_THAT(s, HasSubstr("simulation.integrator.rtol = 1.0e-6: is a key of kind dopri5, not of kind rk4"));
  // keys shared by every kind stay allowed
  EXPECT_TRUE(problems_of(kComplete + "simulation: {integrator: {kind: rk4, dt: 1.0e-4, max_steps: 1000000}}\n").empty());
}

// Every command validates every section, also those it does not use.
TEST(Config, WorstCaseAndMarginsSectionsAreValidatedAtLoad) {
  EXPECT_THAT(all_of(problems_of(kComplete + "worst_case: {tol: -1}\n")), HasSubstr("worst_case.tol"));
  EXPECT_THAT(all_of(problems_of(kComplete + "margins: {scan_ponts: 3}\n")), HasSubstr("margins.scan_ponts: unknown key"));
  EXPECT_THAT(all_of(problems_of(kComplete + "motors: {mixer: hexa}\n")), HasSubstr("motors.mixer"));
}

// The CCFNTSM observer chatters; dopri5 would run ~60 s into max_steps.
TEST(Config, CcfntsmWithAdaptiveIntegratorIsRefusedWithTheFix) {
  const std::string text = kComplete + "ccfntsm: {}\n";
  std::string t = text;
  t.replace(t.find("runs: [{controller: fdoacm}]"), 28, "runs: [{controller: ccfntsm}]");
  const std::string s = all_of(problems_of(t));
  EXPECT_THAT(s, HasSubstr("runs[0].controller = ccfntsm: a ccfntsm run cannot use the adaptive dopri5 integrator"));
  EXPECT_THAT(s, HasSubstr("fix: runs[0].integrator: {kind: rk4, dt: 1e-5}"));
  t.replace(t.find("runs: [{controller: ccfntsm}]"), 29, "runs: [{controller: ccfntsm, integrator: {kind: rk4, dt: 1.0e-5}}]");
  EXPECT_TRUE(problems_of(t).empty()) << all_of(problems_of(t));
}

// disturbance.units: torque gives d in N·m; the loader stores d = J⁻¹ τ_d (rad/s², MODEL.md §2).
TEST(Config, DisturbanceGivenAsTorqueIsDividedByJ) {
  std::string text = kComplete;
  text.replace(text.find("disturbance: {kind: zero}"), 25,
               "disturbance: {kind: constant, units: torque, constant: [0.002, 0.004, 0.003], "
               "steps: [{time: 1, height: [0.004, 0, 0]}]}");
  // τ/J of decimal values not exact in binary: one division, a few ulps of values <= 1.5
  constexpr double kDivisionTol = 1e-15;
  const Config c = parse_config(text, "t.yaml");  // J = [0.004, 0.004, 0.006]
  EXPECT_NEAR(c.loop.disturbance.constant[0], 0.5, kDivisionTol);
  EXPECT_NEAR(c.loop.disturbance.constant[1], 1.0, kDivisionTol);
  EXPECT_NEAR(c.loop.disturbance.constant[2], 0.5, kDivisionTol);
  EXPECT_NEAR(c.loop.disturbance.steps.at(0).height[0], 1.0, kDivisionTol);
  text.replace(text.find("units: torque"), 13, "units: acceleration");
  EXPECT_DOUBLE_EQ(parse_config(text, "t.yaml").loop.disturbance.constant[0], 0.002);
  std::string sines = kComplete;
  sines.replace(sines.find("disturbance: {kind: zero}"), 25,
                "disturbance: {kind: sines, units: torque, sine_offset: 0.006, sines: [{channel: r, amplitude: 0.003, omega: 1}]}");
  const Config cs = parse_config(sines, "t.yaml");
  EXPECT_NEAR(cs.loop.disturbance.sine_offset[0], 1.5, kDivisionTol);
  EXPECT_NEAR(cs.loop.disturbance.sine_offset[2], 1.0, kDivisionTol);
  EXPECT_NEAR(cs.loop.disturbance.sines.at(0).amplitude, 0.5, kDivisionTol);
}

}  // namespace
}  // namespace quadcert::config
