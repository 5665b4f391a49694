// configs/param_path.h: path syntax, resolution on the paper's file (scalars, list entries, whole
// lists, keys inside a list of mappings), every refusal with its reason, and values written back
// that the loader reads bit for bit.
#include "configs/param_path.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "configs/config.h"
#include "tests/apps/test_process.h"

namespace quadcert::config {
namespace {

using ::testing::HasSubstr;

const std::string& s2_text() {
  static const std::string t = testing::read_file(std::filesystem::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml");
  return t;
}

ParamPath path_of(const std::string& text) {
  Problems ps;
  ParamPath p = parse_param_path(text, "--param", ps);
  EXPECT_TRUE(ps.empty()) << text;
  return p;
}

TEST(ParamPath, SyntaxErrorsAreNamed) {
  for (const char* bad : {"", "controller.", ".C1", "C1[", "C1[x]", "C1[-1]", "a..b", "a b", "C1]0["}) {
    Problems ps;
    const ParamPath p = parse_param_path(bad, "--param", ps);
    EXPECT_EQ(ps.size(), 1u) << bad;
    EXPECT_TRUE(p.steps.empty()) << bad;
  }
  const ParamPath p = path_of("reference.channels[1].amplitude");
  ASSERT_EQ(p.steps.size(), 3u);
  EXPECT_EQ(p.steps[1].key, "channels");
  EXPECT_EQ(*p.steps[1].index, 1u);
}

TEST(ParamPath, ResolvesScalarsEntriesListsAndNestedKeys) {
  const YAML::Node root = YAML::Load(s2_text());
  const Config cfg = parse_config(s2_text(), "s2.yaml");
  Problems ps;
  const auto c1 = numeric_values(root, path_of("controller.C1"), ps);
  ASSERT_TRUE(c1) << ps.front().str();
  EXPECT_EQ(c1->size(), 3u);
  const auto c1_0 = numeric_values(root, path_of("controller.C1[0]"), ps);
  ASSERT_TRUE(c1_0);
  ASSERT_EQ(c1_0->size(), 1u);
  EXPECT_EQ((*c1_0)[0], cfg.loop.gains.C1[0]);
  const auto j2 = numeric_values(root, path_of("plant.J[2]"), ps);
  ASSERT_TRUE(j2);
  EXPECT_EQ((*j2)[0], cfg.loop.plant.J[2]);
  EXPECT_TRUE(ps.empty());
}

TEST(ParamPath, RefusalsSayWhy) {
  const YAML::Node root = YAML::Load(s2_text());
  struct Case {
    const char* path;
    const char* why;
  };
  for (const Case& c : {Case{"controller.C9", "did you mean 'C1'"}, Case{"controler.C1", "did you mean 'controller'"},
                        Case{"plant.J[3]", "out of range"}, Case{"controller.C1[0].x", "not a section"},
                        Case{"controller.aux_sign", "not a number"}, Case{"controller[0]", "not a list"}}) {
    Problems ps;
    EXPECT_FALSE(numeric_values(root, path_of(c.path), ps)) << c.path;
    ASSERT_EQ(ps.size(), 1u) << c.path;
    EXPECT_EQ(ps[0].field, c.path);
    EXPECT_THAT(ps[0].rule, HasSubstr(c.why)) << c.path;
  }
}

TEST(ParamPath, ValuesWrittenBackAreReadBitForBit) {
  const YAML::Node root = YAML::Load(s2_text());
  const double odd = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
  const std::string text = with_values(root, {path_of("controller.C1[1]"), path_of("plant.J")}, {odd, 0.0123456789012345});
  const Config cfg = parse_config(text, "swept.yaml");
  EXPECT_EQ(cfg.loop.gains.C1[1], odd);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(cfg.loop.plant.J[k], 0.0123456789012345);  // a whole list is set
  const Config orig = parse_config(s2_text(), "s2.yaml");
  EXPECT_EQ(cfg.loop.gains.C1[0], orig.loop.gains.C1[0]);  // the rest unchanged
  EXPECT_EQ(cfg.loop.gains.C3, orig.loop.gains.C3);
  // the original tree is not modified
  Problems ps;
  EXPECT_EQ((*numeric_values(root, path_of("controller.C1[1]"), ps))[0], orig.loop.gains.C1[1]);
}

}  // namespace
}  // namespace quadcert::config
