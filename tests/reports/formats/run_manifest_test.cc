// One run directory, one run (reports/formats/run_manifest.h): with a run context, OutputDir
// refuses a directory holding another command's results, writes run.json with its files, and
// removes the files a previous run of the same command wrote and this one did not.
#include "reports/formats/run_manifest.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "common/errors.h"
#include "reports/formats/output_dir.h"

namespace quadcert::reports {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class RunManifest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(QUADCERT_BINARY_DIR) / "test_scratch" /
           (std::string("run_manifest.") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "." +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void run_as(const std::string& command, bool force, const std::vector<std::string>& files) {
    OutputDir out(dir_, RunContext{command, force, "cfg.yaml", std::string(64, 'a')});
    for (const auto& f : files) out.write(f, command + "\n");
    out.commit();
  }
  fs::path dir_;
};

TEST_F(RunManifest, WritesRunJsonListingTheFiles) {
  run_as("simulate", false, {"trajectory.csv", "summary.json"});
  const auto j = nlohmann::json::parse(slurp(dir_ / "run.json"));
  EXPECT_EQ(j["command"], "simulate");
  EXPECT_EQ(j["config"], "cfg.yaml");
  EXPECT_EQ(j["config_sha256"], std::string(64, 'a'));
  EXPECT_EQ(j["files"], nlohmann::json::array({"run.json", "summary.json", "trajectory.csv"}));  // itself too
  EXPECT_TRUE(j.contains("version"));
  EXPECT_TRUE(j.contains("git_revision"));
  EXPECT_EQ(manifest_files(dir_), (std::vector<std::string>{"run.json", "summary.json", "trajectory.csv"}));
}

TEST_F(RunManifest, AnotherCommandIsRefusedUnlessForced) {
  run_as("simulate", false, {"trajectory.csv", "summary.json"});
  EXPECT_NE(check_run_dir(dir_, "worst-case").find("quadcert simulate"), std::string::npos);
  EXPECT_THROW((OutputDir{dir_, RunContext{"worst-case", false, "", ""}}), InputError);
  EXPECT_EQ(slurp(dir_ / "trajectory.csv"), "simulate\n");  // untouched
  // --force: the worst case replaces the run, and simulate's summary.json goes with it
  run_as("worst-case", true, {"trajectory.csv", "worst_case.json"});
  EXPECT_EQ(slurp(dir_ / "trajectory.csv"), "worst-case\n");
  EXPECT_FALSE(fs::exists(dir_ / "summary.json"));
  EXPECT_EQ(manifest_files(dir_), (std::vector<std::string>{"run.json", "trajectory.csv", "worst_case.json"}));
}

TEST_F(RunManifest, TheSameCommandReplacesItsOwnRun) {
  run_as("margins", false, {"margins.json", "scans/a.csv", "scans/b.csv"});
  run_as("margins", false, {"margins.json", "scans/a.csv"});
  EXPECT_TRUE(fs::exists(dir_ / "scans/a.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "scans/b.csv")) << "a file of the previous run stayed beside the new one";
}

// `simulate --out DIR` over a run of another parameter file must not replace it silently: the same
// file (edited: another SHA-256) is a re-run, another file is refused unless --force.
TEST_F(RunManifest, AnotherFileOfTheSameCommandIsRefusedUnlessForced) {
  const auto run_file = [&](const std::string& config, bool force) {
    OutputDir out(dir_, RunContext{"simulate", force, config, std::string(64, 'b')});
    out.write("summary.json", config + "\n");
    out.commit();
  };
  run_file("a.yaml", false);
  const std::string why = check_run_dir(dir_, "simulate", "b.yaml");
  EXPECT_NE(why.find("on " + fs::absolute("a.yaml").string()), std::string::npos) << why;
  EXPECT_NE(why.find("one run of one file"), std::string::npos) << why;
  EXPECT_EQ(check_run_dir(dir_, "simulate", "./a.yaml"), "");  // the same file by another spelling
  EXPECT_EQ(check_run_dir(dir_, "simulate", fs::absolute("a.yaml").string()), "");
  EXPECT_THROW(run_file("b.yaml", false), InputError);
  EXPECT_EQ(slurp(dir_ / "summary.json"), "a.yaml\n");
  run_file("a.yaml", false);  // a re-run
  run_file("b.yaml", true);   // --force
  EXPECT_EQ(slurp(dir_ / "summary.json"), "b.yaml\n");
}

// The report of a run (a command without a run context) joins its index.html to the run's
// manifest, so the directory's next run removes it instead of leaving a page of the old run.
TEST_F(RunManifest, AReportsFilesGoWithTheNextRun) {
  run_as("simulate", false, {"trajectory.csv", "summary.json"});
  {
    OutputDir report(dir_);
    report.write("index.html", "<html>old run</html>");
    report.commit();
  }
  EXPECT_EQ(manifest_files(dir_), (std::vector<std::string>{"index.html", "run.json", "summary.json", "trajectory.csv"}));
  EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "run.json"))["command"], "simulate");  // still simulate's run
  run_as("simulate", false, {"trajectory.csv", "summary.json"});
  EXPECT_FALSE(fs::exists(dir_ / "index.html")) << "the old run's page stayed beside the new run";
}

TEST_F(RunManifest, ResultsWithoutManifestAreRefused) {
  std::ofstream(dir_ / "summary.json") << "{}";
  EXPECT_NE(check_run_dir(dir_, "simulate").find("without a run.json"), std::string::npos);
  std::ofstream(dir_ / "run.json") << "not json";
  EXPECT_NE(check_run_dir(dir_, "simulate").find("not a quadcert manifest"), std::string::npos);
  EXPECT_EQ(check_run_dir(dir_ / "missing", "simulate"), "");
  // a reproduce directory of a version before run.json says so in its summary.json
  fs::remove(dir_ / "run.json");
  std::ofstream(dir_ / "summary.json") << R"({"command": "quadcert reproduce"})";
  EXPECT_EQ(check_run_dir(dir_, "reproduce"), "");
  EXPECT_NE(check_run_dir(dir_, "simulate"), "");
}

TEST_F(RunManifest, WithoutContextNothingIsCheckedOrWritten) {
  std::ofstream(dir_ / "summary.json") << "{}";
  OutputDir out(dir_);
  out.write("x.csv", "1\n");
  out.commit();
  EXPECT_FALSE(fs::exists(dir_ / "run.json"));
}

// Each OutputDir carries its own run context (there is no process-wide one): two threads that
// write two runs at once — the Python module releases the GIL — each get their own manifest.
// With the old process-wide context, the second set_run_context() renamed the first thread's run.
TEST_F(RunManifest, TwoThreadsWriteTwoRunsWithTheirOwnManifests) {
  const std::vector<std::string> commands{"simulate", "margins"};
  std::vector<std::thread> threads;
  for (const std::string& c : commands)
    threads.emplace_back([&, c] {
      for (int i = 0; i < 20; ++i) {
        OutputDir out(dir_ / c, RunContext{c, false, c + ".yaml", std::string(64, 'c')});
        out.write("result.txt", c + "\n");
        out.commit();
      }
    });
  for (std::thread& t : threads) t.join();
  for (const std::string& c : commands) {
    const auto j = nlohmann::json::parse(slurp(dir_ / c / "run.json"));
    EXPECT_EQ(j["command"], c);
    EXPECT_EQ(j["config"], c + ".yaml");
  }
}

}  // namespace
}  // namespace quadcert::reports
