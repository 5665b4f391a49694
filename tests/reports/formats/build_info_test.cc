// reports/formats/build_info.h: the version is CMake's PROJECT_VERSION and the git
// revision is either a short hexadecimal hash or "unknown" (a tree without git).
#include "reports/formats/build_info.h"

#include <gtest/gtest.h>

#include <regex>

namespace quadcert::reports {
namespace {

TEST(BuildInfo, VersionIsTheProjectsAndRevisionIsAShortHashOrUnknown) {
  EXPECT_EQ(tool_version(), "0.1.0");  // CMakeLists.txt: project(quadcert VERSION 0.1.0)
  const std::string rev = git_revision();
  EXPECT_TRUE(rev == "unknown" || std::regex_match(rev, std::regex("[0-9a-f]{7,40}(-dirty)?"))) << rev;
}

}  // namespace
}  // namespace quadcert::reports
