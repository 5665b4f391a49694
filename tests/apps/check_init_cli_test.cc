// `quadcert check` and `quadcert init`: init writes a file check accepts (every airframe), init
// refuses to overwrite without --force, check reports every problem with exit 2 and prints the
// plausibility warnings; check --markdown prints docs/CONFIG.md.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "configs/schema.h"
#include "tests/apps/test_process.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(CheckInit, InitThenCheckForEveryAirframe) {
  const fs::path dir = testing::scratch_dir("check_init");
  for (const char* airframe : {"paper", "crazyflie21"}) {
    const fs::path f = dir / (std::string(airframe) + ".yaml");
    auto r = testing::run_quadcert({"init", "--airframe", airframe, f.string()}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = testing::run_quadcert({"check", f.string()}, dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("ok: "));
    EXPECT_THAT(r.out, HasSubstr("(0 warnings"));
    EXPECT_EQ(r.err.find("warning:"), std::string::npos) << r.err;
  }
  fs::remove_all(dir);
}

TEST(CheckInit, InitRefusesToOverwriteUnlessForced) {
  const fs::path dir = testing::scratch_dir("init_force");
  const fs::path f = dir / "mine.yaml";
  testing::write_file(f, "keep me\n");
  auto r = testing::run_quadcert({"init", f.string()}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("exists; pass --force"));
  EXPECT_EQ(testing::read_file(f), "keep me\n");
  r = testing::run_quadcert({"init", "--force", f.string()}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(testing::read_file(f), HasSubstr("controller:"));
  r = testing::run_quadcert({"init", "--airframe", "dji", (dir / "x.yaml").string()}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "x.yaml"));
  fs::remove_all(dir);
}

TEST(CheckInit, CheckReportsEveryProblemAndTheWarnings) {
  const fs::path dir = testing::scratch_dir("check_bad");
  const fs::path good = dir / "good.yaml";
  ASSERT_EQ(testing::run_quadcert({"init", good.string()}, dir).exit_code, 0);
  std::string text = testing::read_file(good);
  // J = [11, 11, 21] kg·m² (implausible for a multirotor): valid, but warned about
  text.replace(text.find("J: [0.004021, 0.004021, 0.006564]"), 34, "J: [11, 11, 21]");
  text.replace(text.find("horizon: 10.0"), 13, "horizon: 0.05");  // the simulate below stays short
  testing::write_file(dir / "heavy.yaml", text);
  auto r = testing::run_quadcert({"check", (dir / "heavy.yaml").string()}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("warning: plant.J[0] = 11: outside 1e-05"));
  // the same warning is printed by the commands that run
  r = testing::run_quadcert({"simulate", (dir / "heavy.yaml").string(), "--out", (dir / "o").string()}, dir);
  EXPECT_THAT(r.err, HasSubstr("warning: plant.J[0] = 11"));
  // two problems in two sections, both reported
  text.replace(text.find("  K4: [0.1, 0.1, 0.1]\n"), 22, "");
  text += "worst_case: {tol: -1}\n";
  testing::write_file(dir / "bad.yaml", text);
  r = testing::run_quadcert({"check", (dir / "bad.yaml").string()}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("controller.K4: required key is missing"));
  EXPECT_THAT(r.err, HasSubstr("worst_case.tol"));
  EXPECT_TRUE(r.out.empty()) << r.out;
  fs::remove_all(dir);
}

TEST(CheckInit, MarkdownIsTheSchemasReference) {
  const fs::path dir = testing::scratch_dir("check_md");
  const auto r = testing::run_quadcert({"check", "--markdown"}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, config::config_markdown());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadcert
