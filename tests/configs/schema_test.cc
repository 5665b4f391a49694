// The schema: docs/CONFIG.md is generated from it (and must match), and every kind's keys are
// keys the loader reads (a key in the schema that the loader refused would be a lie in the docs).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/errors.h"
#include "configs/config.h"
#include "configs/schema.h"
#include "configs/yaml_reader.h"

namespace quadcert::config {
namespace {

using ::testing::HasSubstr;

TEST(Schema, AnUnknownSectionIsAnInternalErrorNotTheFirstSection) {
  // It used to assert (compiled out in Release) and return the first section silently.
  EXPECT_THROW(section_doc("no_such_section"), InternalError);
  EXPECT_EQ(section_doc("plant").path, "plant");
}

TEST(Schema, CheckedInConfigMdIsTheGeneratedOne) {
  std::ifstream in(std::string(QUADCERT_SOURCE_DIR) + "/docs/CONFIG.md", std::ios::binary);
  ASSERT_TRUE(in) << "docs/CONFIG.md is missing";
  std::ostringstream ss;
  ss << in.rdbuf();
  EXPECT_TRUE(ss.str() == config_markdown())
      << "docs/CONFIG.md differs from the schema: regenerate it with\n  quadcert check --markdown > docs/CONFIG.md";
}

TEST(Schema, MarkdownListsEverySectionKindAndKey) {
  const std::string md = config_markdown();
  for (const SectionDoc& s : schema()) {
    EXPECT_THAT(md, HasSubstr("## `" + s.path + "`"));
    for (const KeyDoc& k : s.keys) EXPECT_THAT(md, HasSubstr("| `" + k.key + "` |")) << s.path << "." << k.key;
    for (const KindDoc& k : s.kinds) EXPECT_THAT(md, HasSubstr("### kind `" + k.name + "`"));
  }
  EXPECT_THAT(md, HasSubstr("| `J` | kg·m² | J = diag(Jx, Jy, Jz), G = J⁻¹ (2) | required |"));
}

TEST(Schema, KindsAreTheLoadersChoices) {
  // the loader's kind choices (config.cc) and the schema's kinds are the same lists
  auto names = [](const std::string& path) {
    std::string s;
    for (const KindDoc& k : section_doc(path).kinds) s += (s.empty() ? "" : ", ") + k.name;
    return s;
  };
  EXPECT_EQ(names("reference.channels[]"), "sinusoid, constant, smooth_step");
  EXPECT_EQ(names("disturbance"), "zero, constant, table1, knots, sines, log");
  EXPECT_EQ(names("reference"), "channels, log");
  EXPECT_EQ(names("simulation.integrator"), "dopri5, rk4");
}

TEST(Schema, EveryKeyOfTheAnalysisSectionsIsAKeyTheLoaderReads) {
  // For each documented key K of the sections below, a file with the misspelt key K + "x" is
  // refused with "unknown key (did you mean 'K'?)": the loader's suggestion comes from the keys
  // it reads, so K is one of them (a documented key the loader ignored would be a lie).
  const std::filesystem::path src(QUADCERT_SOURCE_DIR);
  const std::filesystem::path tmp = std::filesystem::temp_directory_path() / "quadcert_schema_keys.yaml";
  struct Case {
    std::string section, file;
  };
  const std::vector<Case> cases{{"certify", "paper_s2.yaml"},    {"certify.box", "paper_s2.yaml"},
                                {"certify.direct", "paper_s2.yaml"}, {"worst_case", "paper_s2.yaml"},
                                {"worst_case.class", "paper_s2.yaml"}, {"worst_case.resim", "paper_s2.yaml"},
                                {"motors", "airframes/crazyflie21.yaml"}, {"fig3", "paper_fig3.yaml"},
                                {"margins", "paper_s2.yaml"},        {"margins.spec", "paper_s2.yaml"},
                                {"roa", "paper_s2.yaml"},            {"roa.box", "paper_s2.yaml"},
                                {"roa.cells", "paper_s2.yaml"},      {"tune", "paper_s2.yaml"}};
  int keys = 0;
  for (const Case& c : cases) {
    const SectionDoc& d = section_doc(c.section);
    ASSERT_FALSE(d.keys.empty()) << c.section << " has no key table";
    for (const KeyDoc& k : d.keys) {
      YAML::Node root = YAML::LoadFile((src / "configs" / c.file).string());
      YAML::Node at = root;
      std::stringstream path(c.section);
      for (std::string part; std::getline(path, part, '.');) {
        if (!at[part] || !at[part].IsMap()) at[part] = YAML::Node(YAML::NodeType::Map);
        at.reset(at[part]);
      }
      at[k.key + "x"] = 1;
      {
        std::ofstream out(tmp);
        out << YAML::Dump(root) << "\n";
      }
      std::string err;
      try {
        (void)load_config(tmp.string());
      } catch (const InputError& e) {
        err = e.what();
      }
      // the suggestion is the key, or another documented key of the section exactly as close to
      // the misspelling (e.g. "nyx" is one edit from both nx and ny)
      const std::string want = "did you mean '";
      const auto at_s = err.find(want);
      ASSERT_NE(at_s, std::string::npos) << c.section << "." << k.key << ": " << err;
      const std::string sugg = err.substr(at_s + want.size(), err.find('\'', at_s + want.size()) - at_s - want.size());
      const bool documented = std::any_of(d.keys.begin(), d.keys.end(), [&](const KeyDoc& o) { return o.key == sugg; });
      EXPECT_TRUE(sugg == k.key || (documented && edit_distance(k.key + "x", sugg) == edit_distance(k.key + "x", k.key)))
          << c.section << "." << k.key << ": " << err;
      ++keys;
    }
  }
  std::filesystem::remove(tmp);
  EXPECT_GE(keys, 80);
}

}  // namespace
}  // namespace quadcert::config
