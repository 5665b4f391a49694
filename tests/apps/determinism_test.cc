// Determinism: the same parameter file (and seed) gives byte-identical CSV/JSON on the same
// build, run after run, and with --jobs 2 as with --jobs 1 where a command has --jobs
// (docs/ROBUSTNESS.md, "Determinism"). Every CSV/JSON/XML file a command writes is compared byte
// for byte.
// The one documented exception: worst_case.json and margins.json carry measured durations
// (kTimingFields); for those files those fields, and only those, are removed before the
// comparison — everything else in them (objectives, knots, Ipopt progress, start order, margins,
// brackets, counts) must be identical.
//
// The runs are kept small (short horizons, few knots and starts) so that the whole file stays
// within a few seconds: determinism does not depend on the size of the problem, only on which
// code paths run (the threaded and the forked pools with --jobs 2 are exercised).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "tests/apps/test_process.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using testing::files_under;
using testing::read_file;
using testing::run_quadcert;
using testing::write_file;

const fs::path kConfigs = fs::path(QUADCERT_SOURCE_DIR) / "configs";

// The measured durations of worst_case.json (wall-clock seconds and their ratio), by key, at any
// depth. Documented in docs/ROBUSTNESS.md; nothing else may differ between runs.
const std::set<std::string> kTimingFields = {"wall_s", "ipopt_wall_s", "random_wall_s", "simulation_s", "gradient_s",
                                             "gradient_cost_ratio"};

void strip_timing(nlohmann::json& j) {
  if (j.is_object()) {
    for (const auto& k : kTimingFields) j.erase(k);
    for (auto& [k, v] : j.items()) strip_timing(v);
  } else if (j.is_array()) {
    for (auto& v : j) strip_timing(v);
  }
}

// Every CSV/JSON/XML file of `dir` (relative name -> bytes); worst_case.json with its timing
// fields removed. index.html is not part of the contract (it shows the worst case's measured
// durations as they are); everything it plots or tabulates comes from the CSV/JSON compared here.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& f : files_under(dir)) {
    if (fs::path(f).extension() == ".html") continue;
    std::string bytes = read_file(dir / f);
    if (fs::path(f).filename() == "worst_case.json" || fs::path(f).filename() == "margins.json") {
      auto j = nlohmann::json::parse(bytes);
      strip_timing(j);
      bytes = j.dump(2);
    }
    out[f] = bytes;
  }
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

// `text` with the first occurrence of `from` replaced (which must exist).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "the config no longer contains: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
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
    for (auto& x : args)  // "@OUT@" in an argument: this run's output directory
      if (const auto at = x.find("@OUT@"); at != std::string::npos) x.replace(at, 5, (dir_ / tag).string());
    args.insert(args.begin(), sub);
    args.push_back("--out");
    args.push_back((dir_ / tag).string());
    const auto r = run_quadcert(args, dir_);
    // certify exits 1 when a required check fails (a verdict, not an error); the others 0
    if (sub == "certify") EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << sub << ": " << r.err;
    else EXPECT_EQ(r.exit_code, 0) << sub << ": " << r.err;
    return snapshot(dir_ / tag);
  }
  // Twice with the same arguments; with `jobs`, also --jobs 1 against --jobs 2.
  void check(const std::string& sub, const std::vector<std::string>& args, bool jobs) {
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
  // configs/NAME made small, written into the scratch directory: a shorter horizon; with
  // `small_checks` also a direct check of 500 samples and 2 Ipopt starts (a `certify:` section,
  // unless the file has its own), a worst-case search of 6 knots, 4 screened samples, 2 starts
  // of 4 iterations (when the file has a `worst_case:` section) and margins with 3-point scans
  // bisected to 5 % (when it has a `margins:` section).
  fs::path small_config(const std::string& name, const std::string& horizon, bool small_checks) {
    std::string text = replaced(read_file(kConfigs / name), "horizon: 10.0", "horizon: " + horizon);
    if (small_checks) {
      if (text.find("\ncertify:") == std::string::npos)
        text += "\ncertify:\n  direct: {samples: 500, starts: 2, max_iter: 20}\n";
      if (text.find("\nworst_case:") != std::string::npos) {
        text = replaced(text, "    knots: 50 ", "    knots: 6 ");
        text = replaced(text, "  screen: 32 ", "  screen: 4 ");
        text = replaced(text, "  max_iter: 60 ", "  max_iter: 4 ");
      }
      if (text.find("\nmargins:") != std::string::npos) {
        text = replaced(text, "  scan_points: 16 ", "  scan_points: 3 ");
        // the first-failure refinement stays on, on a coarse grid (the defaults take ~400 runs)
        text = replaced(text, "  rtol: 0.002 ", "  resolution: {input_delay: 0.002, sampling_period: 0.0002}\n  rtol: 0.05 ");
        // the proved side (30 tubes on S2) is deterministic code of its own, tested in MarginProof.*
        text = replaced(text, "  proved: true ", "  proved: false ");
      }
    }
    fs::create_directories(dir_ / "configs");
    write_file(dir_ / "configs" / name, text);
    return dir_ / "configs" / name;
  }
  fs::path dir_;
};

TEST_F(Determinism, SimulateIsByteIdentical) {
  const fs::path s2 = small_config("paper_s2.yaml", "3.0", false);
  for (const char* c : {"fdoacm", "facm", "ccfntsm"}) check("simulate", {s2.string(), "--controller", c}, false);
}

TEST_F(Determinism, SimulateEveryRunOfScenario1) {
  const fs::path s1 = small_config("paper_s1.yaml", "3.0", false);
  for (const char* c : {"ndi", "facm"}) check("simulate", {s1.string(), "--controller", c, "--dt-out", "0.01"}, false);
}

// Every check of the certificate (sampling, Ipopt direct checks, bounds against simulation),
// with a small direct check; --junit as well.
TEST_F(Determinism, CertifyIsByteIdentical) {
  const fs::path s2 = small_config("paper_s2.yaml", "3.0", true);
  check("certify", {s2.string(), "--junit", "@OUT@/junit.xml"}, false);
}

// Scenario 1, Scenario 2 and Fig. 3 on short horizons (with whatever reproduce adds: the
// certificates, a worst case — made small), on one thread and on two: every CSV, every JSON and
// index.html must be the same bytes.
TEST_F(Determinism, ReproduceIsByteIdenticalWithOneOrTwoJobs) {
  small_config("paper_s1.yaml", "1.0", true);
  const fs::path s2 = small_config("paper_s2.yaml", "3.0", true);  // worst_case.after = 2 s must lie inside the horizon
  // without the tube's rows R.*: CertifyIsByteIdentical certifies them twice (the tube runs in one
  // process, whichever worker reproduce gives the certificate), and they took half of this test
  write_file(s2, replaced(read_file(s2), "  certify: true ", "  certify: false"));
  small_config("paper_fig3.yaml", "1.0", false);
  // --roa none: roa.json carries measured durations; the ROA study is deterministic in --jobs on
  // its own (RoaCli.WritesEveryFileAndIsDeterministicInJobs)
  check("reproduce", {"--configs", (dir_ / "configs").string(), "--roa", "none"}, true);
}

// A tiny search (6 knots, 4 screened samples, 2 starts of 4 iterations, T = 3 s) exercises the
// screening, the forked start pool with --jobs 2, the confirmation and the random search.
TEST_F(Determinism, WorstCaseIsByteIdenticalWithOneOrTwoJobs) {
  check("worst-case",
        {(kConfigs / "paper_s2.yaml").string(), "--seed", "7", "--knots", "6", "--screen", "4", "--starts", "2",
         "--max-iter", "4", "--horizon", "3"},
        true);
}

// The exclusion is by name only: a worst_case.json that differs in anything else is caught.
TEST(DeterminismHelpers, TimingExclusionIsByNameOnly) {
  auto j = nlohmann::json::parse(R"({"wall_s": 1, "objective": 2, "starts": [{"wall_s": 3, "iterations": 4}],
                                     "cost": {"gradient_s": 5, "gradient_cost_ratio": 6, "note": "x"}})");
  strip_timing(j);
  EXPECT_EQ(j.dump(), R"({"cost":{"note":"x"},"objective":2,"starts":[{"iterations":4}]})");
}

}  // namespace
}  // namespace quadcert
