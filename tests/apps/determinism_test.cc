// Determinism: the same parameter file (and seed) gives byte-identical CSV/JSON on the same
// build, run after run, and with --jobs 2 as with --jobs 1 where a command has --jobs. Commands
// that do not exist in this build are skipped (each test checks `quadcert SUB --help` first).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "tests/apps/test_process.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using testing::files_under;
using testing::read_file;
using testing::run_quadcert;

const fs::path kConfigs = fs::path(QUADCERT_SOURCE_DIR) / "configs";

// Every file of `dir` (relative name -> bytes).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& f : files_under(dir)) out[f] = read_file(dir / f);
  return out;
}

void expect_same(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b,
                 const std::string& what) {
  ASSERT_FALSE(a.empty()) << what << ": nothing was written";
  ASSERT_EQ(a.size(), b.size()) << what;
  for (const auto& [name, bytes] : a) {
    const auto it = b.find(name);
    ASSERT_NE(it, b.end()) << what << ": " << name << " only in the first run";
    if (bytes != it->second) {
      std::size_t at = 0;
      while (at < bytes.size() && at < it->second.size() && bytes[at] == it->second[at]) ++at;
      ADD_FAILURE() << what << ": " << name << " differs first at byte " << at << ": ..."
                    << bytes.substr(at > 40 ? at - 40 : 0, 80) << "... vs ..." << it->second.substr(at > 40 ? at - 40 : 0, 80);
    }
  }
}

bool has_flag(const std::string& sub, const std::string& flag, const fs::path& dir) {
  const auto r = run_quadcert({sub, "--help"}, dir);
  return r.exit_code == 0 && r.out.find(flag) != std::string::npos;
}

class Determinism : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(testing::quadcert_binary())) << "build the quadcert target first";
    dir_ = testing::scratch_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `quadcert sub args... --out DIR/<tag>` and returns what it wrote.
  std::map<std::string, std::string> run(const std::string& sub, std::vector<std::string> args, const std::string& tag) {
    args.insert(args.begin(), sub);
    args.push_back("--out");
    args.push_back((dir_ / tag).string());
    const auto r = run_quadcert(args, dir_);
    EXPECT_EQ(r.exit_code, 0) << sub << ": " << r.err;
    return snapshot(dir_ / tag);
  }
  // Twice with the same arguments; and with --jobs 1 vs --jobs 2 when the command has --jobs.
  void check(const std::string& sub, const std::vector<std::string>& args) {
    if (!testing::has_subcommand(sub, dir_)) GTEST_SKIP() << "no `quadcert " << sub << "` in this build";
    const bool jobs = has_flag(sub, "--jobs", dir_);
    auto with_jobs = [&](const char* n) {
      auto a = args;
      if (jobs) {
        a.push_back("--jobs");
        a.push_back(n);
      }
      return a;
    };
    const auto a = run(sub, with_jobs("1"), "a");
    const auto b = run(sub, with_jobs("1"), "b");
    expect_same(a, b, sub + " run twice");
    if (jobs) {
      const auto c = run(sub, with_jobs("2"), "c");
      expect_same(a, c, sub + " --jobs 1 vs --jobs 2");
    }
  }
  fs::path dir_;
};

TEST_F(Determinism, SimulateIsByteIdentical) {
  check("simulate", {(kConfigs / "paper_s2.yaml").string()});
}

TEST_F(Determinism, SimulateEveryRunOfScenario1) {
  check("simulate", {(kConfigs / "paper_s1.yaml").string(), "--dt-out", "0.01"});
}

TEST_F(Determinism, CertifyIsByteIdentical) {
  check("certify", {(kConfigs / "paper_s2.yaml").string()});
}

TEST_F(Determinism, WorstCaseIsByteIdentical) {
  if (!has_flag("worst-case", "--seed", dir_)) GTEST_SKIP() << "worst-case has no --seed in this build";
  check("worst-case", {(kConfigs / "paper_s2.yaml").string(), "--seed", "7"});
}

}  // namespace
}  // namespace quadcert
