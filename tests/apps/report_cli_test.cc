// `quadcert report RUN_DIR` reading saved results, end to end: a run directory with a missing,
// truncated or corrupt CSV/JSON is refused with exit code 2 and one line naming the file (and
// the field or line) and the rule; index.html is neither created nor replaced.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "tests/apps/test_process.h"
#include "tests/reports/html/report_fixture.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::read_file;
using testing::run_quadcert;
using testing::write_file;

class ReportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(testing::quadcert_binary())) << "build the quadcert target first";
    dir_ = testing::scratch_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A synthetic run directory (tests/reports/report_fixture.h) with `edit` applied to its texts.
  fs::path run_dir(const std::string& name, const std::function<void(reports::FileTexts&)>& edit) {
    auto files = reports::testing::synthetic_run();
    files["certificate_paper_s2.json"] = reports::testing::synthetic_certificate(2);
    edit(files);
    const fs::path d = dir_ / name;
    fs::create_directories(d);
    for (const auto& [f, text] : files) write_file(d / f, text);
    return d;
  }
  fs::path dir_;
};

TEST_F(ReportCli, AValidRunDirectoryIsRendered) {
  const fs::path d = run_dir("ok", [](reports::FileTexts&) {});
  const auto r = run_quadcert({"report", d.string()}, dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(fs::file_size(d / "index.html"), 1000u);
}

TEST_F(ReportCli, MissingTruncatedOrCorruptFilesExit2AndWriteNothing) {
  struct Case {
    std::string name;
    std::function<void(reports::FileTexts&)> edit;
    std::vector<std::string> want;  // substrings of the one error line
  };
  auto cut = [](std::string& s, double frac) { s.resize(static_cast<std::size_t>(static_cast<double>(s.size()) * frac)); };
  const std::vector<Case> cases = {
      {"no_summary", [](auto& f) { f.erase("summary.json"); }, {"summary.json", "missing"}},
      {"summary_truncated", [&](auto& f) { cut(f["summary.json"], 0.5); }, {"summary.json", "not valid JSON"}},
      {"summary_empty", [](auto& f) { f["summary.json"] = ""; }, {"summary.json"}},
      {"summary_not_object", [](auto& f) { f["summary.json"] = "[1, 2]"; }, {"summary.json", "must be a JSON object"}},
      {"summary_no_runs",
       [](auto& f) {
         auto s = nlohmann::json::parse(f["summary.json"]);
         s.erase("runs");
         f["summary.json"] = s.dump();
       },
       {"summary.json.runs", "missing"}},
      {"summary_csv_escapes",
       [](auto& f) {
         auto s = nlohmann::json::parse(f["summary.json"]);
         s["runs"][1]["csv"] = "../../x.csv";
         f["summary.json"] = s.dump();
       },
       {"runs[1].csv", "inside the run directory"}},
      {"csv_missing", [](auto& f) { f.erase("s2_facm.csv"); }, {"s2_facm.csv", "missing"}},
      {"csv_truncated_mid_row", [&](auto& f) { cut(f["s1_ndi.csv"], 0.5); }, {"s1_ndi.csv"}},
      {"csv_truncated_in_last_row", [](auto& f) {
         std::string& s = f["s1_facm.csv"];
         s.resize(s.rfind('\n', s.size() - 2) + 1 + 3);  // the last row keeps 3 characters
       },
       {"s1_facm.csv"}},
      {"csv_truncated_in_last_number", [](auto& f) {
         // every field is still there, the last number lost its last digit and the newline:
         // only the missing final newline (every writer ends each row with one) tells
         std::string& s = f["s1_facm.csv"];
         s.resize(s.size() - 2);
       },
       {"s1_facm.csv", "newline"}},
      {"csv_header_only", [](auto& f) { f["s2_fdoacm.csv"] = f["s2_fdoacm.csv"].substr(0, f["s2_fdoacm.csv"].find('\n') + 1); }, {"s2_fdoacm.csv", "no data rows"}},
      {"csv_not_a_number", [](auto& f) { f["fig3.csv"] += "1,2,abc,4,5\n"; }, {"fig3.csv", "is not a number"}},
      {"csv_infinite", [](auto& f) { f["fig3.csv"] += "1,2,inf,4,5\n"; }, {"fig3.csv", "inf"}},
      {"csv_binary", [](auto& f) { f["s2_ccfntsm.csv"] = std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10); }, {"s2_ccfntsm.csv"}},
      {"certificate_corrupt", [](auto& f) { f["certificate_paper_s2.json"] = "{\"checks\": [1, "; }, {"certificate_paper_s2.json", "not valid JSON"}},
      {"certificate_no_checks", [](auto& f) { f["certificate_paper_s2.json"] = "{\"config\": \"x\"}"; }, {"certificate_paper_s2.json", "checks"}},
      {"worst_case_corrupt", [](auto& f) { f["worst_case.json"] = "{\"objective\": "; }, {"worst_case.json", "not valid JSON"}},
      {"worst_case_not_object", [](auto& f) { f["worst_case.json"] = "42"; }, {"worst_case.json"}},
  };
  for (const Case& c : cases) {
    const fs::path d = run_dir(c.name, c.edit);
    const auto r = run_quadcert({"report", d.string()}, dir_);
    EXPECT_EQ(r.exit_code, 2) << c.name << " was accepted: " << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << c.name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": " << r.err;
    for (const auto& w : c.want) EXPECT_THAT(r.err, HasSubstr(w)) << c.name;
    EXPECT_FALSE(fs::exists(d / "index.html")) << c.name << ": index.html was written";
    for (const auto& f : testing::files_under(d)) EXPECT_EQ(f.find(".tmp."), std::string::npos) << c.name << ": " << f;
  }
}

TEST_F(ReportCli, AFailedRebuildLeavesThePreviousReportInPlace) {
  const fs::path d = run_dir("keep", [](reports::FileTexts&) {});
  ASSERT_EQ(run_quadcert({"report", d.string()}, dir_).exit_code, 0);
  const std::string before = read_file(d / "index.html");
  write_file(d / "s1_ndi.csv", "t,x\n1,");  // now corrupt
  const auto r = run_quadcert({"report", d.string()}, dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(read_file(d / "index.html"), before);
}

TEST_F(ReportCli, RunDirThatIsNotADirectory) {
  auto r = run_quadcert({"report", (dir_ / "nope").string()}, dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("RUN_DIR"));
  write_file(dir_ / "file", "x");
  r = run_quadcert({"report", (dir_ / "file").string()}, dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("is not a directory"));
}

}  // namespace
}  // namespace quadcert
