// The paper's configs are found from any working directory (studies/paper/data_dirs.h): a
// binary of the build tree falls back to the source tree's configs/ (the installed layout,
// <prefix>/share/quadcert/configs, is exercised by tests/install/run_install_test.sh).
#include "studies/paper/data_dirs.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/errors.h"

namespace quadcert::studies {
namespace {
namespace fs = std::filesystem;

TEST(DataDirs, ThePaperConfigsAreFoundFromAnotherWorkingDirectory) {
  const fs::path before = fs::current_path();
  const fs::path tmp = fs::temp_directory_path();
  fs::current_path(tmp);
  fs::path found;
  EXPECT_NO_THROW(found = paper_configs_dir());
  fs::current_path(before);
  EXPECT_TRUE(fs::is_regular_file(found / "paper_s2.yaml")) << found;
  EXPECT_TRUE(found.is_absolute()) << found;
  // the installed layout comes first: <exe>/../share/quadcert/configs
  const auto c = paper_config_candidates();
  ASSERT_GE(c.size(), 2u);
  EXPECT_EQ(c.front().filename(), "configs");
  EXPECT_EQ(c.front().parent_path().filename(), "quadcert");
}

}  // namespace
}  // namespace quadcert::studies
