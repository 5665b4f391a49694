// configs/worst_case_section.h: the field tables of worst_case and its sub-sections (class,
// inertia, initial_attitude, resim) are the one statement of each key. These tests hold the reader
// and the schema to them: the schema documents exactly the tables' keys, each stated numeric rule
// is enforced for its field, every key is really read, and a printed default is the value of
// WorstCaseParams{}.
#include "configs/worst_case_section.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include <yaml-cpp/yaml.h>

#include "configs/schema.h"
#include "tests/configs/field_table_checks.h"

namespace quadcert::config {
namespace {

using ::testing::HasSubstr;
using testing::expect_defaults;
using testing::expect_pushed_sections_match;
using testing::expect_read_back;
using testing::keys_of;
using testing::load_error;
using testing::Values;
using testing::with_section;
using P = analysis::WorstCaseParams;

// kMinimal with `worst_case:` set to `section`.
std::string with_worst_case(const YAML::Node& section) { return with_section("worst_case", section); }

// Every numeric rule of `fields` (the keys of worst_case.<sub>, or of worst_case when sub is "")
// is enforced: a value just outside it is refused naming the field.
void check_rules(const std::vector<Field<P>>& fields, const std::string& sub, int& checked) {
  auto error = [&](const std::string& key, const std::string& v) {
    YAML::Node section(YAML::NodeType::Map);
    if (sub.empty()) section[key] = YAML::Load(v);
    else section[sub][key] = YAML::Load(v);
    return load_error([&] { return read_worst_case(parse_config(with_worst_case(section), "rule.yaml")); });
  };
  const std::string path = "worst_case" + (sub.empty() ? "" : "." + sub);
  // a key without a numeric rule is a choice, a flag or the list of step times
  for (const KeyDoc& d : testing::check_rules(fields, path, error, checked))
    EXPECT_THAT(d.rule, ::testing::AnyOf(HasSubstr(" | "), "S times inside the horizon")) << path << "." << d.key;
}

TEST(WorstCaseSection, TheSchemaDocumentsExactlyTheTablesKeys) {
  EXPECT_EQ(keys_of(section_doc("worst_case").keys), keys_of(worst_case_fields()));
  EXPECT_EQ(keys_of(section_doc("worst_case.class").keys), keys_of(worst_case_class_fields()));
  EXPECT_EQ(keys_of(section_doc("worst_case.inertia").keys), keys_of(worst_case_inertia_fields()));
  EXPECT_EQ(keys_of(section_doc("worst_case.initial_attitude").keys), keys_of(worst_case_initial_attitude_fields()));
  EXPECT_EQ(keys_of(section_doc("worst_case.resim").keys), keys_of(worst_case_resim_fields()));
  std::vector<SectionDoc> mine;
  add_worst_case_schema(mine);
  ASSERT_EQ(mine.size(), 5u);
  expect_pushed_sections_match(mine);
}

TEST(WorstCaseSection, EveryStatedNumericRuleIsEnforced) {
  int checked = 0;
  check_rules(worst_case_fields(), "", checked);
  check_rules(worst_case_class_fields(), "class", checked);
  check_rules(worst_case_inertia_fields(), "inertia", checked);
  check_rules(worst_case_initial_attitude_fields(), "initial_attitude", checked);
  check_rules(worst_case_resim_fields(), "resim", checked);
  EXPECT_EQ(checked, 50);  // every bound of the 28 numeric keys
}

// A value for every key, none of them the default, each written as show() prints it.
const Values kMain = {
    {"objective", "ise"}, {"method", "nlp"}, {"peak_method", "softmax"}, {"after", "1"}, {"sharpness", "50"},
    {"beta", "2"}, {"saturation_width", "0.05"}, {"horizon", "5"}, {"dt", "0.002"}, {"starts", "2"},
    {"screen", "8"}, {"structured", "false"}, {"global_evals", "0"}, {"jobs", "2"}, {"seed", "5"},
    {"max_iter", "30"}, {"tol", "1e-7"}, {"random_samples", "-1"}, {"confirm_rtol", "0.01"},
    {"confirm_atol", "1e-6"}, {"threshold", "0.5"}};
const Values kClass = {
    {"knots", "20"}, {"D", "[1, 2, 3]"}, {"rate", "[4, 4, 4]"}, {"steps", "1"}, {"step_height", "[0.5, 0.5, 0.5]"},
    {"step_times", "[2.5]"}};
const Values kInertia = {{"rel", "0.1"}};
const Values kAttitude = {{"box", "0.2"}};
const Values kResim = {{"rtol", "1e-8"}, {"atol", "1e-10"}, {"max_step", "0.1"}, {"dt", "1e-4"}};

void put(YAML::Node n, const Values& values) {
  for (const auto& [k, v] : values) n[k] = YAML::Load(v);
}

TEST(WorstCaseSection, EveryKeyIsRead) {
  YAML::Node section(YAML::NodeType::Map);
  section["controller"] = "facm";
  put(section, kMain);
  put(section["class"], kClass);
  put(section["inertia"], kInertia);
  put(section["initial_attitude"], kAttitude);
  put(section["resim"], kResim);
  section["ipopt"]["mu_strategy"] = "adaptive";
  const WorstCaseConfig wc = read_worst_case(parse_config(with_worst_case(section), "all.yaml"));
  EXPECT_EQ(wc.controller, "facm");
  expect_read_back("worst_case", worst_case_fields(), kMain, wc.params);
  expect_read_back("worst_case.class", worst_case_class_fields(), kClass, wc.params);
  expect_read_back("worst_case.inertia", worst_case_inertia_fields(), kInertia, wc.params);
  expect_read_back("worst_case.initial_attitude", worst_case_initial_attitude_fields(), kAttitude, wc.params);
  expect_read_back("worst_case.resim", worst_case_resim_fields(), kResim, wc.params);
  ASSERT_EQ(wc.params.ipopt_options.size(), 1u);
  EXPECT_EQ(wc.params.ipopt_options[0].first, "mu_strategy");
  EXPECT_EQ(wc.params.ipopt_options[0].second, "adaptive");
  // every class key given replaces the value derived from the file
  const analysis::ClassSources& g = wc.params.class_given;
  EXPECT_EQ(g.knots, "worst_case.class.knots");
  EXPECT_EQ(g.D, "worst_case.class.D");
  EXPECT_EQ(g.rate, "worst_case.class.rate");
  EXPECT_EQ(g.steps, "worst_case.class.steps");
  EXPECT_EQ(g.step_height, "worst_case.class.step_height");
  EXPECT_EQ(g.step_times, "worst_case.class.step_times");
}

TEST(WorstCaseSection, ANegativeSeedIsRefused) {
  YAML::Node section(YAML::NodeType::Map);
  section["seed"] = -3;
  try {
    (void)read_worst_case(parse_config(with_worst_case(section), "seed.yaml"));
    FAIL() << "a negative seed was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u) << e.what();
    EXPECT_EQ(e.problems()[0].field, "worst_case.seed");
    EXPECT_EQ(e.problems()[0].value, "-3");
    EXPECT_EQ(e.problems()[0].rule, "must be >= 0");
  }
}

// The default docs/CONFIG.md prints is the value of a default-constructed struct, and the reader
// holds it when the section only names the controller.
TEST(WorstCaseSection, DefaultsPrintTheStructsValues) {
  YAML::Node section(YAML::NodeType::Map);
  section["controller"] = "facm";
  const P read = read_worst_case(parse_config(with_worst_case(section), "defaults.yaml")).params;
  expect_defaults("worst_case", worst_case_fields(), read);
  expect_defaults("worst_case.class", worst_case_class_fields(), read);
  expect_defaults("worst_case.resim", worst_case_resim_fields(), read);
  const P d{};
  EXPECT_EQ(field_value(worst_case_fields(), "dt", d), "0.001");  // the schema's text said 1e-3
  EXPECT_EQ(field_value(worst_case_fields(), "objective", d), "peak_error");
  EXPECT_EQ(field_value(worst_case_resim_fields(), "rtol", d), "1e-10");  // WorstCaseParams::resim, not IntegratorParams{}
  // a text default stays the text; the value read there comes from the file
  const std::vector<KeyDoc> docs = key_docs(worst_case_fields());
  EXPECT_EQ(docs[8].key, "horizon");
  EXPECT_EQ(docs[8].def, "simulation.horizon");
  EXPECT_EQ(docs.back().def, "none");  // ipopt
}

}  // namespace
}  // namespace quadcert::config
