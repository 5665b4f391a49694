// The `quadcert` command end to end: exit codes (0 ok, 2 bad input, 3 numerical failure, 130
// interrupted), one clear message on stderr, and nothing written when a run does not finish.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <regex>

#include <nlohmann/json.hpp>

#include "apps/cli_flags.h"
#include "apps/interrupt.h"
#include "common/errors.h"
#include "reports/formats/output_dir.h"
#include "tests/apps/test_process.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::files_under;
using testing::read_file;
using testing::run_quadcert;
using testing::scratch_dir;
using testing::write_file;

const fs::path kS2 = fs::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml";

// paper_s2.yaml with `from` replaced by `to` (the substitution must apply).
std::string s2_with(const std::string& from, const std::string& to) {
  std::string s = read_file(kS2);
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "paper_s2.yaml no longer contains: " << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(testing::quadcert_binary())) << "build the quadcert target first";
    dir_ = scratch_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  testing::ProcessResult run(const std::vector<std::string>& args) { return run_quadcert(args, dir_); }
  fs::path config(const std::string& name, const std::string& text) {
    write_file(dir_ / name, text);
    return dir_ / name;
  }
  // simulate CONFIG --out DIR/out, expecting `code`, a single "error:" line and no output at all
  testing::ProcessResult refused(const std::vector<std::string>& args, int code) {
    const auto r = run(args);
    EXPECT_EQ(r.exit_code, code) << r.err;
    EXPECT_THAT(r.err, HasSubstr("error: "));
    EXPECT_TRUE(files_under(dir_ / "out").empty()) << "something was written";
    return r;
  }
  fs::path dir_;
};

TEST_F(Cli, HelpAndUsageErrors) {
  EXPECT_EQ(run({"--help"}).exit_code, 0);
  EXPECT_EQ(run({"simulate", "--help"}).exit_code, 0);
  auto r = run({});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = run({"no-such-command"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = run({"simulate"});  // CONFIG missing
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("CONFIG"));
  r = run({"simulate", kS2.string(), "--no-such-flag"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(Cli, SimulateWritesItsOutputsAndNoTemporaries) {
  const auto r = run({"simulate", kS2.string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(files_under(dir_ / "out"), (std::vector<std::string>{"run.json", "summary.json", "trajectory.csv"}));
}

TEST_F(Cli, VersionPrintsVersionAndRevision) {
  const auto r = run({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(quadcert 0\.1\.0 \(git ([0-9a-f]{7,}|unknown)\))"))) << r.out;
}

// summary.json states what ran, and its metrics do not depend on --dt-out (they are at full rate)
TEST_F(Cli, SummaryStatesTheParametersAndFullRateMetrics) {
  const auto cfg = config("s2.yaml", s2_with("C1: [3.75, 3.75, 3.75]", "C1: [3.5, 3.75, 3.75]"));
  const auto a = run({"simulate", cfg.string(), "--out", (dir_ / "a").string()});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = run({"simulate", cfg.string(), "--out", (dir_ / "b").string(), "--dt-out", "0.5"});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto ja = nlohmann::json::parse(read_file(dir_ / "a/summary.json"));
  const auto jb = nlohmann::json::parse(read_file(dir_ / "b/summary.json"));
  EXPECT_EQ(ja["resolved_parameters"]["controller"]["C1"][0].get<double>(), 3.5);
  EXPECT_EQ(ja["resolved_parameters"]["plant"]["u_max"].size(), 3u);
  EXPECT_TRUE(ja["git_revision"].is_string());
  EXPECT_TRUE(ja["defaults_applied"].is_array());
  EXPECT_TRUE(ja["warnings"].is_array());
  EXPECT_EQ(ja["config_sha256"].get<std::string>().size(), 64u);
  // metrics taken on the output grid would move with it: at --dt-out 0.5, roll IAE 0.178 → 0.203,
  // overshoot 0.026 → 0.006, peak |u| 0.30 → 0.09
  constexpr double kTol = 1e-8;  // the integrator's rtol
  for (const char* ch : {"p", "q", "r"})
    for (const char* m : {"iae", "ise", "overshoot", "peak_u", "time_saturated"}) {
      const double x = ja["metrics"][ch][m].get<double>(), y = jb["metrics"][ch][m].get<double>();
      EXPECT_NEAR(x, y, kTol * std::max(1.0, std::abs(x))) << ch << " " << m;
    }
}

// one run directory, one run
TEST_F(Cli, AnOutDirOfAnotherCommandIsRefusedUnlessForced) {
  fs::create_directories(dir_ / "out");
  write_file(dir_ / "out/run.json", R"({"command": "certify", "files": ["certificate.json", "run.json"]})");
  write_file(dir_ / "out/certificate.json", "{}");
  auto r = run({"simulate", kS2.string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("quadcert certify"));
  EXPECT_THAT(r.err, HasSubstr("--force"));
  EXPECT_EQ(files_under(dir_ / "out"), (std::vector<std::string>{"certificate.json", "run.json"}));
  r = run({"certify", kS2.string(), "--out", (dir_ / "out").string(), "--force", "--help"});
  EXPECT_EQ(r.exit_code, 0) << "every command with --out has --force: " << r.err;
  r = run({"simulate", kS2.string(), "--out", (dir_ / "out").string(), "--force"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(files_under(dir_ / "out"), (std::vector<std::string>{"run.json", "summary.json", "trajectory.csv"}));
  const auto m = nlohmann::json::parse(read_file(dir_ / "out/run.json"));
  EXPECT_EQ(m["command"], "simulate");
  EXPECT_EQ(m["config"], kS2.string());
  EXPECT_EQ(m["config_sha256"].get<std::string>().size(), 64u);
  // the same command again is a re-run, not another command's results
  r = run({"simulate", kS2.string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // results without a manifest (an older version, or by hand) are not silently replaced either
  // (a summary.json that names its command, as simulate's and reproduce's do now, is recognised)
  fs::remove(dir_ / "out/run.json");
  r = run({"simulate", kS2.string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  fs::remove(dir_ / "out/run.json");
  write_file(dir_ / "out/summary.json", R"({"scenario": "paper_s2"})");  // an older simulate's, no "command"
  r = run({"simulate", kS2.string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("without a run.json"));
}

TEST_F(Cli, MissingOrUnreadableConfig) {
  auto r = refused({"simulate", (dir_ / "nope.yaml").string(), "--out", (dir_ / "out").string()}, 2);
  EXPECT_THAT(r.err, HasSubstr("cannot be opened"));
  r = refused({"simulate", dir_.string(), "--out", (dir_ / "out").string()}, 2);
  EXPECT_THAT(r.err, HasSubstr("is a directory"));
}

// 1-based line and column of the first occurrence of `needle` in `text`.
std::pair<int, int> position_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) return {0, 0};
  const auto line_start = text.rfind('\n', at);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  const int column = static_cast<int>(at - (line_start == std::string::npos ? 0 : line_start + 1)) + 1;
  return {line, column};
}

TEST_F(Cli, OneProblemIsOneLineManyAreAList) {
  // the position is that of the offending element in the file as edited (not a hard-coded line)
  const std::string text = s2_with("C1: [3.75, 3.75, 3.75]", "C1: [3.75, -1, 3.75]");
  const auto [line, column] = position_of(text, "-1, 3.75]");
  ASSERT_GT(line, 0);
  auto r = refused({"simulate", config("a.yaml", text).string(), "--out", (dir_ / "out").string()}, 2);
  EXPECT_EQ(r.err, "error: controller.C1[1] = -1: must be a finite number > 0 (line " + std::to_string(line) +
                       ", column " + std::to_string(column) + ")\n");
  r = refused({"simulate", config("b.yaml", s2_with("m: 99", "m: 98") + "extra: 1\n").string(), "--out", (dir_ / "out").string()}, 2);
  EXPECT_THAT(r.err, HasSubstr("error: 2 problems in the input:\n"));
  EXPECT_THAT(r.err, HasSubstr("  extra: unknown key"));
  EXPECT_THAT(r.err, HasSubstr("  controller.m = 98: must be a positive odd integer"));
}

TEST_F(Cli, HugeProblemListsAreCut) {
  std::string text = read_file(kS2);
  for (int i = 0; i < 300; ++i) text += "junk" + std::to_string(i) + ": 1\n";
  const auto r = refused({"simulate", config("junk.yaml", text).string(), "--out", (dir_ / "out").string()}, 2);
  EXPECT_THAT(r.err, HasSubstr("300 problems in the input"));
  EXPECT_THAT(r.err, HasSubstr("... and 250 more"));
}

TEST_F(Cli, ControllerFlag) {
  auto r = refused({"simulate", kS2.string(), "--controller", "pid", "--out", (dir_ / "out").string()}, 2);
  EXPECT_THAT(r.err, HasSubstr("--controller"));
  r = refused({"simulate", kS2.string(), "--controller", "ndi", "--out", (dir_ / "out").string()}, 2);  // not a run of s2
  EXPECT_THAT(r.err, HasSubstr("is not a run of this parameter file"));
}

TEST_F(Cli, DtOutFlagIsValidated) {
  for (const char* bad : {"0", "abc", "1e999", "100"}) {
    const auto r = refused({"simulate", kS2.string(), "--dt-out", bad, "--out", (dir_ / "out").string()}, 2);
    EXPECT_THAT(r.err, HasSubstr("--dt-out")) << bad;
  }
  // far below the memory cap of recorded rows
  refused({"simulate", kS2.string(), "--dt-out", "1e-9", "--out", (dir_ / "out").string()}, 2);
}

// Flags that the sentinel-style checks of a command must not let through silently. Owned by the
// subcommand (apps/cmd_simulate.cc); see docs/ROBUSTNESS.md.
TEST_F(Cli, DtOutRejectsNegativeAndNaN) {
  for (const char* bad : {"-1", "-0.5", "nan", "inf"}) {
    const auto r = run({"simulate", kS2.string(), "--dt-out", bad, "--out", (dir_ / "out").string()});
    EXPECT_EQ(r.exit_code, 2) << "--dt-out " << bad << " was accepted: " << r.err;
    EXPECT_TRUE(files_under(dir_ / "out").empty()) << bad;
    fs::remove_all(dir_ / "out");
  }
}

// Every numeric flag of every subcommand: refused while the command line is parsed (before
// any file is read or written), exit 2, one line naming the flag, the value and the rule.
// (`report` has no numeric flag.)
TEST_F(Cli, EveryNumericFlagOfEverySubcommandIsValidated) {
  struct Case {
    std::vector<std::string> cmd;  // subcommand and its required arguments
    std::string flag, rule;
    std::vector<std::string> bad;
  };
  const std::string s2 = kS2.string();
  const std::vector<std::string> reals = {"-1", "-0.5", "0", "nan", "NaN", "inf", "-inf", "1e999", "0x10", "1,5", "abc", ""};
  const std::vector<Case> cases = {
      {{"simulate", s2}, "--dt-out", "must be a finite number > 0", reals},
      {{"certify", s2}, "--samples", "must be a whole number in [1, 100000000]", {"0", "-1", "-5", "1.5", "1e3", "0x10", "nan", "999999999999999999999", ""}},
      {{"reproduce"}, "--jobs", "must be a whole number in [1, 64]", {"0", "-1", "65", "2.0", "nan", "010x"}},
      {{"worst-case", s2}, "--knots", "must be a whole number in [2, 100000]", {"-1", "1", "100001", "nan", "1e2"}},
      {{"worst-case", s2}, "--starts", "must be a whole number in [1, 10000]", {"-1", "0", "10001", "inf"}},
      {{"worst-case", s2}, "--screen", "must be a whole number in [0, 1000000]", {"-1", "1000001", "x"}},
      {{"worst-case", s2}, "--max-iter", "must be a whole number in [0, 100000]", {"-1", "100001", "0.5"}},
      {{"worst-case", s2}, "--jobs", "must be a whole number in [1, 1024]", {"-1", "0", "1025", "nan"}},
      {{"worst-case", s2}, "--seed", "must be a whole number in [0, ", {"-1", "-2", "1.5", "0x7", "99999999999999999999"}},
      {{"worst-case", s2}, "--horizon", "must be a finite number > 0", {"-1", "0", "nan", "inf", "1e999"}},
  };
  for (const Case& c : cases) {
    for (const std::string& v : c.bad) {
      auto args = c.cmd;
      args.insert(args.end(), {c.flag, v, "--out", (dir_ / "out").string()});
      const auto r = run(args);
      const std::string what = c.cmd[0] + " " + c.flag + " '" + v + "'";
      EXPECT_EQ(r.exit_code, 2) << what << " was not refused: " << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << ": " << r.err;
      EXPECT_THAT(r.err, HasSubstr("error: " + c.flag)) << what;
      EXPECT_THAT(r.err, HasSubstr(c.rule)) << what;
      EXPECT_FALSE(fs::exists(dir_ / "out")) << what << ": something was written";
      fs::remove_all(dir_ / "out");
    }
  }
}

// The validators accept what they should (the flags' boundaries are inclusive where stated).
TEST(CliFlags, AcceptedValues) {
  for (const char* v : {"1", "0.001", "+2.5", ".5", "1e-3", "1E+2", "10"}) EXPECT_EQ(apps::flags::check_number(v, 0, false, 1e300), "") << v;
  EXPECT_EQ(apps::flags::check_number("0", 0, true, 1), "");
  EXPECT_EQ(apps::flags::check_number("1", 0, true, 1), "");
  EXPECT_NE(apps::flags::check_number("1.0000001", 0, true, 1), "");
  EXPECT_NE(apps::flags::check_number("1e-400", 0, false, 1e300), "");  // underflows to 0
  for (const char* v : {"0", "7", "-3", "64"}) EXPECT_EQ(apps::flags::check_integer(v, -3, 64), "") << v;
  for (const char* v : {"65", "-4", "+1", "1.0", " 1", "1 ", "", "-"}) EXPECT_NE(apps::flags::check_integer(v, -3, 64), "") << v;
}

// A --junit path that cannot be written is refused before the certificate is computed, so no
// certificate.json is left without its JUnit file.
TEST_F(Cli, CertifyJunitPathIsCheckedBeforeTheRun) {
  write_file(dir_ / "a_file", "x");
  for (const std::string& bad : {(dir_ / "a_file/j.xml").string(), dir_.string()}) {
    const auto r = refused({"certify", kS2.string(), "--junit", bad, "--out", (dir_ / "out").string()}, 2);
    EXPECT_THAT(r.err, HasSubstr("error: --junit = " + bad)) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out"));
  }
  // a JUnit file inside an --out that does not exist yet is fine
  // (the tube's rows are left out: this is about the path, and they would double the run)
  std::string text = s2_with("horizon: 10.0", "horizon: 3.0");
  const auto reach_on = text.find("\n  certify: true ");
  ASSERT_NE(reach_on, std::string::npos) << "paper_s2.yaml's reach section no longer says certify: true";
  text.replace(reach_on, 16, "\n  certify: false");
  const fs::path small = config("small.yaml", text + "\ncertify:\n  direct: {samples: 200, starts: 1, max_iter: 10}\n");
  const auto r = run({"certify", small.string(), "--junit", (dir_ / "out/sub/j.xml").string(), "--out", (dir_ / "out").string()});
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "out/sub/j.xml"));
  EXPECT_TRUE(fs::exists(dir_ / "out/certificate.json"));
}

// simulate into a directory holding a simulate-and-report of another file must not replace the
// data and leave the other airframe's index.html beside it: refused (exit 2, nothing changed);
// --force replaces the whole run, its page included; the same file again is a plain re-run.
TEST_F(Cli, ARunDirectoryHoldsOneRunOfOneFile) {
  const fs::path a = config("a.yaml", s2_with("horizon: 10.0", "horizon: 3.0"));
  const fs::path b = config("b.yaml", s2_with("horizon: 10.0", "horizon: 3.5"));
  const std::string out = (dir_ / "out").string();
  ASSERT_EQ(run({"simulate", a.string(), "--out", out}).exit_code, 0);
  ASSERT_EQ(run({"report", out}).exit_code, 0);
  const std::string page = read_file(dir_ / "out/index.html"), data = read_file(dir_ / "out/trajectory.csv");
  auto r = run({"simulate", b.string(), "--out", out});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("holds the results of `quadcert simulate` on "));
  EXPECT_THAT(r.err, HasSubstr("a.yaml"));
  EXPECT_EQ(read_file(dir_ / "out/trajectory.csv"), data);
  EXPECT_EQ(read_file(dir_ / "out/index.html"), page);
  r = run({"simulate", b.string(), "--out", out, "--force"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out/index.html")) << "the other file's page stayed beside the new run";
  EXPECT_NE(read_file(dir_ / "out/trajectory.csv"), data);
  EXPECT_EQ(run({"simulate", b.string(), "--out", out}).exit_code, 0);  // a re-run of the same file
}

// A tumbling quad (a disturbance torque above u_max) must not simulate to exit 0 without a word:
// summary.json says lost_control, stderr says how, and the exit is 1 unless allowed.
TEST_F(Cli, SimulateStatesALostControlAndExits1UnlessAllowed) {
  const fs::path f = config("weak.yaml", s2_with("u_max: [0.5, 0.5, 0.5]", "u_max: [0.01, 0.5, 0.5]"));
  const std::string out = (dir_ / "out").string();
  auto r = run({"simulate", f.string(), "--out", out});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("simulate: LOST CONTROL — the roll error is "));
  EXPECT_THAT(r.err, HasSubstr("--allow-lost-control to accept"));
  auto j = nlohmann::json::parse(read_file(dir_ / "out/summary.json"));  // the data is the finding: written
  EXPECT_EQ(j["control"]["status"], "lost_control");
  EXPECT_GT(std::abs(j["control"]["final_error"][0].get<double>()), 1.5707963267948966);
  EXPECT_TRUE(fs::exists(dir_ / "out/trajectory.csv"));
  r = run({"simulate", f.string(), "--out", out, "--allow-lost-control"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("(--allow-lost-control: exit 0)"));
  // the paper's S2 tracks
  r = run({"simulate", kS2.string(), "--out", (dir_ / "s2").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("LOST CONTROL")));
  j = nlohmann::json::parse(read_file(dir_ / "s2/summary.json"));
  EXPECT_EQ(j["control"]["status"], "tracking");
}

TEST_F(Cli, OutIsAFile) {
  write_file(dir_ / "file", "x");
  const auto r = run({"simulate", kS2.string(), "--out", (dir_ / "file").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("exists and is not a directory"));
  EXPECT_EQ(read_file(dir_ / "file"), "x");
}

// A --out that cannot be a directory is refused while the command line is parsed — one line,
// exit 2 — for every subcommand that has --out, before anything runs.
TEST_F(Cli, EveryOutIsCheckedBeforeTheRun) {
  write_file(dir_ / "file", "x");
  const std::string s2 = kS2.string();
  for (const std::vector<std::string>& cmd : std::vector<std::vector<std::string>>{
           {"simulate", s2}, {"certify", s2}, {"worst-case", s2}, {"reproduce"}}) {
    for (const auto& [out, rule] : std::vector<std::pair<std::string, std::string>>{
             {(dir_ / "file").string(), "exists and is not a directory"},
             {(dir_ / "file/sub").string(), "is not a directory"},
             {"", "must name a directory"}}) {
      auto args = cmd;
      args.insert(args.end(), {"--out", out});
      const auto r = run(args);
      EXPECT_EQ(r.exit_code, 2) << cmd[0] << " --out '" << out << "': " << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << cmd[0] << ": ran before refusing: " << r.err;
      EXPECT_THAT(r.err, HasSubstr("error: --out")) << cmd[0];
      EXPECT_THAT(r.err, HasSubstr(rule)) << cmd[0];
    }
  }
  EXPECT_EQ(read_file(dir_ / "file"), "x");
}

// ---- numerical trouble: exit 3, a message naming time and variable, nothing written ----------

TEST_F(Cli, EulerSingularityExits3) {
  // a fast initial pitch rate with almost no torque drives theta to pi/2
  std::string text = s2_with("  x2: [0.0, 0.0, 0.0]", "  x2: [0.0, 40.0, 0.0]");
  text.replace(text.find("u_max: [0.5, 0.5, 0.5]"), 22, "u_max: [0.001, 0.001, 0.001]");
  text.replace(text.find("cos_theta_min: 1.0e-6"), 21, "cos_theta_min: 1.0e-3");
  const auto r = refused({"simulate", config("euler.yaml", text).string(), "--out", (dir_ / "out").string()}, 3);
  EXPECT_THAT(r.err, HasSubstr("error: numerical failure: Euler singularity"));
  EXPECT_THAT(r.err, ::testing::ContainsRegex("at t = [0-9.e-]+ s"));
  EXPECT_THAT(r.err, HasSubstr("theta"));
}

TEST_F(Cli, NonFiniteStateExits3) {
  // a disturbance that overflows to infinity
  std::string t = s2_with("  kind: table1 ", "  kind: constant\n  constant: [1.0e308, 0, 0]\n ");
  t.replace(t.find("  scale: 1.0                          # factor on the whole"), 58, "  scale: 10.0 #");
  t.erase(t.find("  table1_sign: -1"), t.find('\n', t.find("  table1_sign: -1")) + 1 - t.find("  table1_sign: -1"));  // a key of kind table1 only
  const auto r = refused({"simulate", config("inf.yaml", t).string(), "--out", (dir_ / "out").string()}, 3);
  EXPECT_THAT(r.err, HasSubstr("error: numerical failure: non-finite state"));
  EXPECT_THAT(r.err, ::testing::ContainsRegex("= (nan|inf|-inf) at t = "));
}

TEST_F(Cli, StepSizeUnderflowExits3) {
  // the tightest tolerances and a step budget far too small (ccfntsm with dopri5, which used to
  // be the example here, is now refused at load with exit 2: tests/configs/config_test.cc)
  const std::string text = s2_with("  - {controller: fdoacm, dhat: observer, label: \"FDOACM\"}",
                                   "  - {controller: fdoacm, dhat: observer, label: \"FDOACM\", integrator: {kind: dopri5, "
                                   "max_step: 0, rtol: 1.0e-14, atol: 1.0e-16, max_steps: 1000}}");
  const auto r = refused({"simulate", config("under.yaml", text).string(), "--controller", "fdoacm", "--out",
                          (dir_ / "out").string()},
                         3);
  EXPECT_THAT(r.err, ::testing::ContainsRegex("step-size underflow|exceeded max_steps"));
  EXPECT_THAT(r.err, HasSubstr("at t = "));
}

// ---- interrupts: exit 130, no temporary or partial file, a message saying what did not finish --

// S2 with fixed-step RK4 at a tiny step (~1e9 steps, far longer than a test waits) as DIR/slow.yaml.
void write_slow_config(const fs::path& dir) {
  std::string text = read_file(kS2);
  const std::string from = "- {controller: fdoacm, dhat: observer, label: \"FDOACM\"}";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(),
               "- {controller: fdoacm, dhat: observer, label: \"FDOACM\", integrator: {kind: rk4, dt: 1.0e-8, max_steps: 2000000000}}");
  write_file(dir / "slow.yaml", text);
}

void interrupted_run_leaves_nothing(const fs::path& dir, int sig) {
  write_slow_config(dir);
  const fs::path out = dir / "out";
  fs::create_directories(out);  // the directory exists: it must stay empty
  testing::Child c({"simulate", (dir / "slow.yaml").string(), "--out", out.string()}, dir);
  ASSERT_TRUE(c.started());
  // wait until it is integrating (it says so on stderr), then interrupt it
  for (int i = 0; i < 200 && c.err_so_far().find("simulate:") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_TRUE(c.running()) << "the slow run finished before it could be interrupted";
  c.signal(sig);
  const auto r = c.wait();
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_THAT(r.err, HasSubstr(sig == SIGINT ? "interrupted by SIGINT" : "interrupted by SIGTERM"));
  EXPECT_THAT(r.err, HasSubstr("did not finish `quadcert simulate"));
  EXPECT_THAT(r.err, HasSubstr("no output of this run was completed"));
  EXPECT_TRUE(files_under(out).empty()) << "files were left in --out";
}

// An interrupted margins (which opens --out before its long run) must not leave an empty --out
// behind: the directories quadcert created for the run go with it; one that existed stays.
TEST_F(Cli, AnInterruptedRunLeavesNoDirectoryItCreated) {
  write_slow_config(dir_);
  const fs::path out = dir_ / "new" / "out";
  testing::Child c({"margins", (dir_ / "slow.yaml").string(), "--out", out.string()}, dir_);
  ASSERT_TRUE(c.started());
  for (int i = 0; i < 200 && !fs::exists(out); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_TRUE(c.running()) << "the slow run finished before it could be interrupted";
  ASSERT_TRUE(fs::exists(out)) << "margins opens --out before its run";
  c.signal(SIGTERM);
  const auto r = c.wait();
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "new")) << "the directories created for the run stayed behind";
  EXPECT_TRUE(fs::exists(dir_ / "slow.yaml"));
}

TEST_F(Cli, SigtermLeavesNoPartialFiles) { interrupted_run_leaves_nothing(dir_, SIGTERM); }
TEST_F(Cli, SigintLeavesNoPartialFiles) { interrupted_run_leaves_nothing(dir_, SIGINT); }

// Where the system BLAS is OpenBLAS's pthread build, threads exist before main() blocks the signals
// and a SIGTERM may be delivered to one of them: with a sigwait()-only watcher that killed quadcert
// with exit 143 and no message. The preloaded library does the same on every machine; the signal
// must still reach the watcher, several times over (the kernel's choice of thread varies).
TEST_F(Cli, InterruptsReachTheWatcherWithThreadsStartedBeforeMain) {
  ASSERT_TRUE(fs::exists(QUADCERT_THREAD_BEFORE_MAIN_LIB));
  ::setenv("LD_PRELOAD", QUADCERT_THREAD_BEFORE_MAIN_LIB, 1);
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string saved_asan = asan ? asan : "";
  // under the sanitizers the preloaded library precedes the ASan runtime (harmless here)
  ::setenv("ASAN_OPTIONS", (saved_asan.empty() ? std::string("verify_asan_link_order=0") : saved_asan + ":verify_asan_link_order=0").c_str(), 1);
  for (int sig : {SIGTERM, SIGINT, SIGTERM}) interrupted_run_leaves_nothing(dir_, sig);
  ::unsetenv("LD_PRELOAD");
  if (saved_asan.empty()) ::unsetenv("ASAN_OPTIONS"); else ::setenv("ASAN_OPTIONS", saved_asan.c_str(), 1);
}

// PIDs of live processes whose command line mentions `needle`.
std::vector<int> processes_mentioning(const std::string& needle) {
  std::vector<int> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.empty() || !std::all_of(name.begin(), name.end(), ::isdigit)) continue;
    std::string cmd = read_file(e.path() / "cmdline");
    std::replace(cmd.begin(), cmd.end(), '\0', ' ');
    const std::string stat = read_file(e.path() / "stat");
    const bool zombie = stat.find(") Z ") != std::string::npos;
    if (!zombie && cmd.find(needle) != std::string::npos) out.push_back(std::stoi(name));
  }
  return out;
}

// The worst-case search with --jobs 2 runs its Ipopt starts in forked workers: an interrupt
// ends the command (exit 130, the message, nothing in --out) and no worker outlives it.
TEST_F(Cli, InterruptedWorstCaseLeavesNoFilesAndNoWorkers) {
  const fs::path cfg = config("wc_slow.yaml", read_file(kS2));  // a unique path to find the workers by
  const fs::path out = dir_ / "out";
  testing::Child c({"worst-case", cfg.string(), "--knots", "400", "--screen", "2", "--starts", "2", "--max-iter",
                    "100000", "--jobs", "2", "--out", out.string()},
                   dir_);
  ASSERT_TRUE(c.started());
  for (int i = 0; i < 400 && c.err_so_far().find("screened") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  // wait until both forked Ipopt workers exist (polled: under the sanitizers forking takes longer
  // than a fixed sleep allowed — the ASan+UBSan suite once saw only 1 worker after 300 ms)
  std::size_t seen = 0;
  for (int i = 0; i < 400 && seen < 3 && c.running(); ++i) {
    seen = processes_mentioning(cfg.string()).size();
    if (seen < 3) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  ASSERT_TRUE(c.running()) << "the search finished before it could be interrupted";
  EXPECT_GE(seen, 3u) << "expected the command and 2 workers";
  c.signal(SIGTERM);
  const auto r = c.wait();
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_THAT(r.err, HasSubstr("interrupted by SIGTERM: did not finish `quadcert worst-case"));
  EXPECT_THAT(r.err, HasSubstr("no output of this run was completed"));
  EXPECT_TRUE(files_under(out).empty());
  std::vector<int> left;
  for (int i = 0; i < 100; ++i) {  // the workers get SIGKILL when their parent exits
    left = processes_mentioning(cfg.string());
    if (left.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(left.empty()) << left.size() << " worker(s) outlived the interrupted command";
  for (int pid : left) ::kill(pid, SIGKILL);
}

// ---- atomic output, in process -----------------------------------------------------------

TEST(OutputDir, NothingVisibleBeforeCommitNothingLeftWithoutIt) {
  const fs::path d = scratch_dir("outputdir");
  {
    reports::OutputDir out(d / "o");
    out.write("a.csv", "1,2\n");
    out.write("sub/b.json", "{}\n");
    EXPECT_EQ(reports::staged_count(), 2u);
    for (const auto& f : files_under(d / "o")) {
      const std::string base = fs::path(f).filename().string();
      EXPECT_TRUE(base[0] == '.' && base.find(".tmp.") != std::string::npos) << f << " is visible before commit";
    }
    EXPECT_FALSE(fs::exists(d / "o/a.csv"));
  }  // destroyed uncommitted: temporaries removed
  EXPECT_TRUE(files_under(d / "o").empty());
  EXPECT_EQ(reports::staged_count(), 0u);
  {
    reports::OutputDir out(d / "o");
    out.write("a.csv", "1,2\n");
    out.write("sub/b.json", "{}\n");
    out.commit();
  }
  EXPECT_EQ(files_under(d / "o"), (std::vector<std::string>{"a.csv", "sub/b.json"}));
  EXPECT_EQ(read_file(d / "o/a.csv"), "1,2\n");
  fs::remove_all(d);
}

TEST(OutputDir, RefusesNamesOutsideTheDirectory) {
  const fs::path d = scratch_dir("outputdir_names");
  reports::OutputDir out(d);
  EXPECT_THROW(out.write("../escape.txt", "x"), InputError);
  EXPECT_THROW(out.write("/tmp/abs.txt", "x"), InputError);
  EXPECT_THROW(out.write("", "x"), InputError);
  EXPECT_FALSE(fs::exists(d.parent_path() / "escape.txt"));
  fs::remove_all(d);
}

TEST(OutputDir, AbandonRemovesStagedFilesAndBlocksLaterWrites) {
  // The registry is process-wide: with the default ("fast", fork-only) style the child would
  // inherit the files that earlier tests of this executable committed. "threadsafe" re-runs the
  // executable for this test alone, so the counts below are this test's own.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const fs::path d = scratch_dir("outputdir_abandon");
  EXPECT_EXIT(
      {
        reports::OutputDir done(d / "done");
        done.write("kept.txt", "k");
        done.commit();
        reports::OutputDir out(d / "o");
        out.write("a.csv", "partial");
        const auto rep = reports::abandon_all_staged();
        // (checked here: the re-run executable has its own scratch directory)
        const bool ok = rep.removed.size() == 1 && rep.committed.size() == 1 && files_under(d / "o").empty() &&
                        read_file(d / "done/kept.txt") == "k";
        std::fprintf(stderr, "%s", apps::interrupt::message(SIGTERM, rep.removed, rep.committed).c_str());
        fs::remove_all(d);
        std::_Exit(ok ? 7 : 1);
      },
      ::testing::ExitedWithCode(7), "removed 1 partial output file.*\n.*1 output file\\(s\\) completed before the interrupt are kept");
  fs::remove_all(d);
}

TEST(SavedResults, ReadJsonFileNamesTheFileAndPosition) {
  const fs::path d = scratch_dir("saved");
  write_file(d / "ok.json", "{\"a\": 1}");
  EXPECT_EQ(reports::read_json_file(d / "ok.json")["a"], 1);
  write_file(d / "bad.json", "{\n  \"a\": 1,\n  oops\n}");
  try {
    reports::read_json_file(d / "bad.json");
    FAIL();
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_THAT(e.problems()[0].rule, HasSubstr("is not valid JSON"));
    EXPECT_EQ(e.problems()[0].line, 3);
  }
  EXPECT_THROW(reports::read_json_file(d / "missing.json"), InputError);
  EXPECT_THROW(reports::read_json_file(d), InputError);
  write_file(d / "big.json", std::string(2000, ' '));
  EXPECT_THROW(reports::read_json_file(d / "big.json", 1000), InputError);
  fs::remove_all(d);
}

}  // namespace
}  // namespace quadcert
