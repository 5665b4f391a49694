// `quadcert report RUN_DIR` on a sweep's run directory, from the hand-written files of
// tests/reports/sweep_fixture.h (the engine is not needed): the page is written with the sweep
// section, and a corrupt or missing sweep.csv gives exit 2 naming it, index.html not written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/apps/test_process.h"
#include "tests/reports/html/sweep_fixture.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::read_file;
using testing::run_quadcert;
using testing::write_file;

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

class ReportSweep : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(testing::quadcert_binary())) << "build the quadcert target first";
    dir_ = testing::scratch_dir(std::string("repsw_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write_run(reports::FileTexts files) {
    files["run.json"] = reports::testing::sweep_manifest();
    const fs::path out = dir_ / "run";
    fs::create_directories(out);
    for (const auto& [f, text] : files) write_file(out / f, text);
    return out;
  }
  void expect_refused(const fs::path& out, const std::string& file, const std::string& what) {
    fs::remove(out / "index.html");
    const auto r = run_quadcert({"report", out.string()}, dir_);
    EXPECT_EQ(r.exit_code, 2) << what << " was accepted: " << r.err;
    EXPECT_THAT(r.err, HasSubstr(file)) << what;
    EXPECT_FALSE(fs::exists(out / "index.html")) << what << ": index.html was written";
  }
  fs::path dir_;
};

TEST_F(ReportSweep, GridDirectoryGetsAPageWithTheHeatMaps) {
  const fs::path out = write_run(reports::testing::sweep_grid_2d());
  const auto r = run_quadcert({"report", out.string()}, dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("the sweep"));
  const std::string h = read_file(out / "index.html");
  EXPECT_THAT(h, HasSubstr("<section id=\"sweep\">"));
  EXPECT_THAT(h, HasSubstr("<a href=\"#sweep\">Sweep</a>"));
  EXPECT_EQ(count(h, "<td class=\"cell "), 3u * 6u);  // 3 quantities × 6 grid points
  EXPECT_EQ(count(h, "<td class=\"cell failed\""), 3u);
  EXPECT_THAT(h, HasSubstr("<section id=\"configuration\">"));  // provenance from run.json

  write_file(out / "sweep.csv", read_file(out / "sweep.csv").substr(0, 40));  // truncated
  expect_refused(out, "sweep.csv", "a truncated sweep.csv");
  fs::remove(out / "sweep.csv");
  expect_refused(out, "sweep.csv", "a missing sweep.csv");  // run.json lists it
}

TEST_F(ReportSweep, MonteCarloDirectoryGetsHistogramsAndTheProbability) {
  const fs::path out = write_run(reports::testing::sweep_monte_carlo());
  const auto r = run_quadcert({"report", out.string()}, dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string h = read_file(out / "index.html");
  EXPECT_EQ(count(h, "<figure class=\"histogram\""), 3u);
  EXPECT_THAT(h, HasSubstr("<td class=\"num\">14 / 18</td>"));
  EXPECT_EQ(h.find("class=\"mismatch\""), std::string::npos);
}

}  // namespace
}  // namespace quadcert
