// configs/certify_section.h: the field tables of certify, certify.t1_proof, certify.box and
// certify.direct are the one statement of each key. These tests hold the reader and the schema to
// them: the schema documents exactly the tables' keys, each stated numeric rule is enforced for
// its field, every key is really read, and a printed default is the value of CertifyParams{}.
#include "configs/certify_section.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include <yaml-cpp/yaml.h>

#include "configs/schema.h"
#include "tests/configs/field_table_checks.h"

namespace quadcert::config {
namespace {

using testing::expect_defaults;
using testing::expect_pushed_sections_match;
using testing::expect_read_back;
using testing::keys_of;
using testing::load_error;
using testing::Values;

// Every numeric rule of `fields` (the keys of certify.<sub>, or of certify when sub is "") is
// enforced: a value just outside it is refused naming the field.
template <class P>
void check_rules(const std::vector<Field<P>>& fields, const std::string& sub, int& checked) {
  auto error = [&](const std::string& key, const std::string& v) {
    YAML::Node root;
    if (sub.empty()) root[key] = YAML::Load(v);
    else root[sub][key] = YAML::Load(v);
    return load_error([&] { return read_certify(root, "rule.yaml"); });
  };
  // a key without a numeric rule is not a number (require, run)
  for (const KeyDoc& d : testing::check_rules(fields, sub.empty() ? "certify" : "certify." + sub, error, checked))
    EXPECT_TRUE(d.key == "require" || d.key == "run") << d.key << ": rule " << d.rule;
}

TEST(CertifySection, TheSchemaDocumentsExactlyTheTablesKeys) {
  EXPECT_EQ(keys_of(section_doc("certify").keys), keys_of(certify_fields()));
  EXPECT_EQ(keys_of(section_doc("certify.t1_proof").keys), keys_of(certify_t1_proof_fields()));
  EXPECT_EQ(keys_of(section_doc("certify.box").keys), keys_of(certify_box_fields()));
  EXPECT_EQ(keys_of(section_doc("certify.direct").keys), keys_of(certify_direct_fields()));
  std::vector<SectionDoc> mine;
  add_certify_schema(mine);
  ASSERT_EQ(mine.size(), 4u);
  expect_pushed_sections_match(mine);
}

TEST(CertifySection, EveryStatedNumericRuleIsEnforced) {
  int checked = 0;
  check_rules(certify_fields(), "", checked);
  check_rules(certify_t1_proof_fields(), "t1_proof", checked);
  check_rules(certify_box_fields(), "box", checked);
  check_rules(certify_direct_fields(), "direct", checked);
  EXPECT_EQ(checked, 39);  // every bound of the 24 numeric keys
}

// A value for every key, none of them the default, each written as show() prints it.
const Values kMain = {
    {"require", "[printed]"}, {"run", "fdoacm"}, {"d31", "2"}, {"d32", "3"}, {"lemma4_theta", "0.25"},
    {"theta_max", "1.2"}, {"p11_min", "0.5"}, {"p11_max_factor", "50"}, {"z2_target", "0.1"}, {"t2_start_factor", "8"}};
const Values kT1Proof = {{"eta", "0.02"}, {"max_boxes", "1000"}, {"max_depth", "30"}};
const Values kBox = {{"phi", "0.7"}, {"theta", "0.9"}, {"psi", "3"}, {"e2", "2.5"},
                     {"lambda1", "0.3"}, {"lambda2", "1.5"}, {"z1", "0.4"}, {"z2", "40"}};
const Values kDirect = {{"samples", "500"}, {"starts", "3"}, {"max_iter", "20"}, {"seed", "7"}, {"tolerance", "1e-8"}};

void put(YAML::Node n, const Values& values) {
  for (const auto& [k, v] : values) n[k] = YAML::Load(v);
}

TEST(CertifySection, EveryKeyIsRead) {
  YAML::Node root(YAML::NodeType::Map);
  put(root, kMain);
  put(root["t1_proof"], kT1Proof);
  put(root["box"], kBox);
  put(root["direct"], kDirect);
  const proofs::CertifyParams s = read_certify(root, "all.yaml");
  expect_read_back("certify", certify_fields(), kMain, s);
  expect_read_back("certify.t1_proof", certify_t1_proof_fields(), kT1Proof, s.t1_proof);
  expect_read_back("certify.box", certify_box_fields(), kBox, s);
  expect_read_back("certify.direct", certify_direct_fields(), kDirect, s.direct);
}

TEST(CertifySection, ANegativeSeedIsRefusedNotWrapped) {
  YAML::Node root;
  root["direct"]["seed"] = -3;
  try {
    (void)read_certify(root, "seed.yaml");
    FAIL() << "a negative seed was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u) << e.what();
    EXPECT_EQ(e.problems()[0].field, "certify.direct.seed");
    EXPECT_EQ(e.problems()[0].value, "-3");
    EXPECT_EQ(e.problems()[0].rule, "must be >= 0");
  }
}

// The default docs/CONFIG.md prints is the value of a default-constructed struct, and the reader
// holds it when the section is absent.
TEST(CertifySection, DefaultsPrintTheStructsValues) {
  const proofs::CertifyParams s = read_certify(YAML::Node(), "absent.yaml");
  expect_defaults("certify", certify_fields(), s);
  expect_defaults("certify.t1_proof", certify_t1_proof_fields(), s.t1_proof);
  expect_defaults("certify.box", certify_box_fields(), s);
  expect_defaults("certify.direct", certify_direct_fields(), s.direct);
  const proofs::CertifyParams d{};
  EXPECT_EQ(field_value(certify_fields(), "require", d), "[sound, -T2s.time_bound, -T1s.invariant_domain]");
  EXPECT_EQ(field_value(certify_box_fields(), "psi", d), show_value(d.box_psi));
  EXPECT_EQ(field_value(certify_direct_fields(), "tolerance", d.direct), "1e-9");
  EXPECT_EQ(field_value(certify_t1_proof_fields(), "max_boxes", d.t1_proof), "4000000");
  // a text default stays the text
  EXPECT_EQ(key_docs(certify_fields())[8].key, "z2_target");
  EXPECT_EQ(key_docs(certify_fields())[8].def, "0 (none)");
}

}  // namespace
}  // namespace quadcert::config
