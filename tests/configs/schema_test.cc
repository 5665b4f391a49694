// The schema: docs/CONFIG.md is generated from it (and must match), and every kind's keys are
// keys the loader reads (a key in the schema that the loader refused would be a lie in the docs).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "configs/config.h"
#include "configs/schema.h"

namespace quadcert::config {
namespace {

using ::testing::HasSubstr;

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
  EXPECT_EQ(names("disturbance"), "zero, constant, table1, knots, sines");
  EXPECT_EQ(names("simulation.integrator"), "dopri5, rk4");
}

}  // namespace
}  // namespace quadcert::config
