// The field tables (configs/fields.h) are the one statement of each scenario key's unit, paper
// symbol, default and rule. These tests hold the other statements to them: the Params headers'
// doc comments (equation numbers and units), the loader (defaults_applied prints the value the
// loaded Params holds), the schema (docs/CONFIG.md is generated from the tables) and the
// validation (each stated numeric rule is enforced for its field).
#include "configs/fields.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "configs/config.h"
#include "configs/schema.h"
#include "tests/configs/field_table_checks.h"

namespace quadcert::config {
namespace {

using ::testing::HasSubstr;
using testing::kMinimal;
using testing::load_error;
using testing::with_section;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The body of `struct name {` … `};` in header text `h` ("" when absent).
std::string struct_body(const std::string& h, const std::string& name) {
  const std::size_t a = h.find("struct " + name + " {");
  if (a == std::string::npos) return "";
  const std::size_t b = h.find("\n};", a);
  return h.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

// The doc comment of member `name` in a struct body: the trailing `///<` of its declaration, or
// the `///` lines right above it. "" when the member is not found.
std::string member_comment(const std::string& body, const std::string& name) {
  std::istringstream in(body);
  std::string line, above;
  const std::regex decl("^\\s*[A-Za-z0-9_:<>]+\\s+" + name + "\\s*(\\{|=|;)");
  while (std::getline(in, line)) {
    if (std::regex_search(line, decl)) {
      const std::size_t c = line.find("///<");
      return c != std::string::npos ? line.substr(c + 4) : above;
    }
    const std::size_t c = line.find("///");
    above = c != std::string::npos && line.find("///<") == std::string::npos ? above + " " + line.substr(c + 3) : "";
  }
  return "";
}

// Every "(N)" equation number of `symbol`.
std::vector<std::string> equations(const std::string& symbol) {
  std::vector<std::string> out;
  // "(14)", not the time argument of "x1(0)" (the paper numbers its equations from 1)
  const std::regex eq("\\([1-9]\\d*\\)");
  for (auto it = std::sregex_iterator(symbol.begin(), symbol.end(), eq); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[0]);
  return out;
}

struct Checked {
  int members = 0, equations = 0, units = 0;
};

template <class P>
void check_header(const std::vector<Field<P>>& fields, const std::string& header, const std::string& name,
                  Checked& n) {
  const std::string h = struct_body(slurp(std::string(QUADCERT_SOURCE_DIR) + "/" + header), name);
  ASSERT_FALSE(h.empty()) << header << ": no struct " << name;
  for (const Field<P>& f : fields) {
    if (!f.show || f.doc.key == "kind" || f.doc.key == "error_norm" || f.doc.key == "aux_sign") continue;  // enums
    const std::string c = member_comment(h, f.doc.key);
    ASSERT_FALSE(c.empty()) << header << ": no doc comment for " << f.doc.key;
    ++n.members;
    for (const std::string& e : equations(f.doc.symbol)) {
      EXPECT_THAT(c, HasSubstr(e)) << header << ": " << f.doc.key << " is " << f.doc.symbol << " in the table";
      ++n.equations;
    }
    for (const std::string& e : equations(c))
      EXPECT_THAT(f.doc.symbol, HasSubstr(e)) << header << ": " << f.doc.key << "'s comment cites " << e
                                              << ", the table's symbol is \"" << f.doc.symbol << "\"";
    if (!f.doc.unit.empty() && f.doc.unit != "1") {
      EXPECT_THAT(c, HasSubstr(f.doc.unit)) << header << ": " << f.doc.key << " has the unit " << f.doc.unit
                                            << " in the table";
      ++n.units;
    }
  }
}

TEST(Fields, TheParamsHeadersStateTheTablesEquationNumbersAndUnits) {
  Checked n;
  check_header(plant_fields(), "model/plant.h", "PlantParams", n);
  check_header(controller_fields(), "controllers/gains.h", "FacmGains", n);
  check_header(command_filter_fields(), "controllers/gains.h", "CommandFilterParams", n);
  check_header(observer_fields(), "controllers/fdo.h", "FdoParams", n);
  check_header(ccfntsm_fields(), "controllers/ccfntsm.h", "CcfntsmParams", n);
  check_header(initial_fields(), "controllers/closed_loop.h", "InitialState", n);
  check_header(simulation_fields(), "controllers/simulation.h", "SimulationParams", n);
  check_header(integrator_fields(), "model/integrator_params.h", "IntegratorParams", n);
  check_header(sampled_fields(), "controllers/closed_loop.h", "SampledParams", n);
  check_header(metrics_fields(), "analysis/metrics_params.h", "MetricsParams", n);
  // the comparison ran over every member (a header the regex cannot read would check nothing)
  EXPECT_EQ(n.members, 51);  // every field with a value, enums aside
  EXPECT_EQ(n.equations, 17);
  EXPECT_GE(n.units, 30);
}

// The paper's equations as MODEL.md restores them: C1, C2 in (14); C3, C4 in (16); K1, K2, b1
// in (12); K3, K4 in (13); A1 in (30), A2 in (31) (published wrongly in docs/CONFIG.md before).
TEST(Fields, TheGainsCiteTheEquationsThatUseThem) {
  std::map<std::string, std::string> sym;
  for (const auto& f : controller_fields()) sym[f.doc.key] = f.doc.symbol;
  EXPECT_EQ(sym["C1"], "C1 (14)");
  EXPECT_EQ(sym["C2"], "C2 (14)");
  EXPECT_EQ(sym["C3"], "C3 (16)");
  EXPECT_EQ(sym["C4"], "C4 (16)");
  EXPECT_EQ(sym["K1"], "K1 (12)");
  EXPECT_EQ(sym["K3"], "K3 (13)");
  EXPECT_EQ(sym["b1"], "b1 (12)");
  std::map<std::string, std::string> unit;
  for (const auto& f : controller_fields()) unit[f.doc.key] = f.doc.unit;
  EXPECT_EQ(unit["C2"], "rad^(1−α)/s");
  EXPECT_EQ(unit["C4"], "rad^(1−α)·s^(α−2)");
  std::map<std::string, std::string> fdo;
  for (const auto& f : observer_fields()) fdo[f.doc.key] = f.doc.unit;
  EXPECT_EQ(fdo["A1"], "(rad/s)^(1/2)/s");
  EXPECT_EQ(fdo["k"], "s/rad");
}

// The schema (hence docs/CONFIG.md) documents exactly the table's keys, with the default of a
// default-constructed Params.
TEST(Fields, TheSchemaIsMadeFromTheTables) {
  const SectionDoc& c = section_doc("controller");
  ASSERT_EQ(c.keys.size(), controller_fields().size());
  for (std::size_t i = 0; i < c.keys.size(); ++i) {
    EXPECT_EQ(c.keys[i].key, controller_fields()[i].doc.key);
    EXPECT_EQ(c.keys[i].unit, controller_fields()[i].doc.unit);
    EXPECT_EQ(c.keys[i].symbol, controller_fields()[i].doc.symbol);
  }
  const SectionDoc& plant = section_doc("plant");
  EXPECT_EQ(plant.keys.back().key, "cos_theta_min");
  EXPECT_EQ(plant.keys.back().def, show_value(model::PlantParams{}.cos_theta_min));
  const SectionDoc& integ = section_doc("simulation.integrator");
  ASSERT_EQ(integ.kinds.size(), 2u);
  EXPECT_EQ(integ.kinds[0].name, "dopri5");
  EXPECT_EQ(integ.kinds[0].keys.size(), 4u);  // rtol, atol, max_step, error_norm
  EXPECT_EQ(integ.keys.front().def, "dopri5");
}

// defaults_applied prints the value the loaded Params holds (changed in a default-constructed
// struct, the printed default follows; a copy of the schema's text would not).
TEST(Fields, DefaultsAppliedPrintTheValueUsed) {
  const Config c = parse_config(kMinimal, "minimal.yaml");
  auto has = [&](const std::string& d) {
    return std::find(c.defaults_applied.begin(), c.defaults_applied.end(), d) != c.defaults_applied.end();
  };
  EXPECT_TRUE(has("plant.cos_theta_min = " + show_value(c.loop.plant.cos_theta_min)))
      << ::testing::PrintToString(c.defaults_applied);
  EXPECT_TRUE(has("simulation.integrator.rtol = " + show_value(c.simulation.integrator.rtol)));
  EXPECT_TRUE(has("simulation.integrator.error_norm = rms"));
  EXPECT_TRUE(has("controller.aux_sign = error"));
  // xhat2 defaults to x2 (documented as "x2"): the value printed is x2's
  EXPECT_TRUE(has("initial.xhat2 = [0, 0, 0]"));
  EXPECT_TRUE(has("initial.lambda1 = [0, 0, 0]"));
  EXPECT_TRUE(has("metrics.settle_band = 0.01"));
}

// Each numeric rule the table states (violations: "finite, > 0", "≥ a", "in [a, b]", …) is
// enforced for the fields of `section`: a value just outside it is refused naming that field.
template <class P>
void check_rules(const std::vector<Field<P>>& fields, const std::string& section, int& checked) {
  auto error = [&](const std::string& key, const std::string& v) {
    YAML::Node one(YAML::NodeType::Map);
    one[key] = YAML::Load(v);
    return load_error([&] { return parse_config(with_section(section, one), "rule.yaml"); });
  };
  (void)testing::check_rules(fields, section, error, checked);
}

TEST(Fields, EveryStatedNumericRuleIsEnforced) {
  int checked = 0;
  check_rules(plant_fields(), "plant", checked);
  check_rules(observer_fields(), "observer", checked);
  check_rules(simulation_fields(), "simulation", checked);
  check_rules(sampled_fields(), "simulation.sampled", checked);
  check_rules(metrics_fields(), "metrics", checked);
  check_rules(command_filter_fields(), "controller.command_filter", checked);
  EXPECT_EQ(checked, 28);  // 26 bounds of "finite, > 0" and "in [a, b]", metrics' two "≥ 0"
}

// A printed default reads back as the same number (docs/CONFIG.md and defaults_applied are
// values a file may contain).
TEST(Fields, ShownValuesAreShortAndRoundTrip) {
  EXPECT_EQ(show_value(1e-6), "1e-6");
  EXPECT_EQ(show_value(1e-10), "1e-10");
  EXPECT_EQ(show_value(2.5e7), "2.5e7");  // shorter than 25000000
  EXPECT_EQ(show_value(1e22), "1e22");
  EXPECT_EQ(show_value(0.001), "0.001");
  EXPECT_EQ(show_value(Vec3d(0.004021, 0.004021, 0.006564)), "[0.004021, 0.004021, 0.006564]");
  for (double v : {1e-6, 1e-10, 0.1 + 0.2, 1e22, -3.5e-300}) EXPECT_EQ(std::stod(show_value(v)), v) << show_value(v);
}

}  // namespace
}  // namespace quadcert::config
