// `quadcert worst-case` end to end on a small Scenario-2 problem (8 knots, 3 s, 4 screened samples):
// configured Ipopt options are user input for both methods (exit 2, one line, nothing written,
// nothing on stdout); Ipopt prints nothing; a search in which no start succeeded is "inconclusive"
// with its reason, Ipopt statuses come with sentences, and a search with no usable point exits 3.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "tests/apps/test_process.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using testing::files_under;
using testing::read_file;
using testing::run_quadcert;
using testing::scratch_dir;
using testing::write_file;

const fs::path kS2 = fs::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml";

void replace(std::string& s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  ASSERT_NE(at, std::string::npos) << "paper_s2.yaml no longer contains: " << from;
  s.replace(at, from.size(), to);
}

// paper_s2.yaml made small (its worst_case: section is the last one of the file), plus `extra`
// lines appended inside worst_case:.
std::string small_s2(const std::string& extra = "") {
  std::string s = read_file(kS2);
  replace(s, "    knots: 50 ", "    knots: 8  ");
  replace(s, "  screen: 32 ", "  screen: 4  ");
  replace(s, "  max_iter: 60 ", "  max_iter: 8  ");
  if (!s.empty() && s.back() != '\n') s += '\n';
  return s + extra;
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::size_t a = 0;
  while (a < s.size()) {
    const auto b = s.find('\n', a);
    out.push_back(s.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  return out;
}

class WorstCaseCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(testing::quadcert_binary())) << "build the quadcert target first";
    dir_ = scratch_dir(std::string("wc_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  testing::ProcessResult run(const std::string& yaml, const std::vector<std::string>& flags = {}) {
    write_file(dir_ / "c.yaml", yaml);
    std::vector<std::string> args{"worst-case", (dir_ / "c.yaml").string(), "--horizon", "3", "--out", (dir_ / "out").string()};
    args.insert(args.end(), flags.begin(), flags.end());
    return run_quadcert(args, dir_);
  }
  nlohmann::json result_json() { return nlohmann::json::parse(read_file(dir_ / "out" / "worst_case.json")); }
  fs::path dir_;
};

TEST_F(WorstCaseCli, EveryIpoptOptionIsCheckedAsInputForBothMethods) {
  struct Bad {
    const char* name;
    const char* value;
    const char* rule;
  };
  const Bad bad[] = {
      {"no_such_optoin", "3", "is not an Ipopt option"},         // misspelt: slp accepted it before (exit 0)
      {"mu_init", "abc", "must be a finite number"},            // wrong type
      {"mu_init", "-1", "must be a number in (0, +inf)"},       // Ipopt's registered range
      {"mu_strategy", "fastest", "must be one of: monotone, adaptive"},
      {"print_level", "12", "is an Ipopt output option"},
  };
  for (const char* method : {"slp", "nlp"}) {
    for (const Bad& b : bad) {
      const auto r = run(small_s2(std::string("  ipopt:\n    ") + b.name + ": " + b.value + "\n"), {"--method", method});
      SCOPED_TRACE(std::string(method) + " " + b.name + "=" + b.value);
      EXPECT_EQ(r.exit_code, 2) << r.err;  // nlp exited 3 before (every start failed)
      EXPECT_EQ(r.out, "");                 // Ipopt's "Tried to set Option" went to stdout
      const auto ls = lines_of(r.err);
      ASSERT_EQ(ls.size(), 1u) << r.err;
      EXPECT_THAT(ls[0], StartsWith(std::string("error: worst_case.ipopt.") + b.name + " = " + b.value + ": "));
      EXPECT_THAT(ls[0], HasSubstr(b.rule));
      EXPECT_TRUE(files_under(dir_ / "out").empty()) << "something was written";
    }
  }
}

TEST_F(WorstCaseCli, IpoptPrintsNothingAndStatusesAreSentences) {
  for (const char* method : {"slp", "nlp"}) {
    SCOPED_TRACE(method);
    // structured: false: the statuses and the silence do not depend on the 416 structured members
    // (a screen that costs minutes under the sanitizers)
    const auto r = run(small_s2("  structured: false\n  ipopt:\n    mu_strategy: monotone\n    max_soc: 2\n"), {"--method", method});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_THAT(r.err, ::testing::Not(HasSubstr("Tried to set")));
    EXPECT_THAT(r.err, ::testing::Not(HasSubstr("This program contains Ipopt")));
    EXPECT_THAT(r.err, ::testing::Not(HasSubstr("EXIT:")));
    const auto j = result_json();
    EXPECT_TRUE(j["ipopt_status"].is_string());
    EXPECT_GT(j["ipopt_status_message"].get<std::string>().size(), 20u);
    for (const auto& s : j["starts"]) {
      EXPECT_TRUE(s["status"].is_string());
      EXPECT_THAT(s["status_message"].get<std::string>(), ::testing::EndsWith("."));
    }
    EXPECT_FALSE(j.contains("ipopt_beats_random_search"));
    EXPECT_THAT(std::vector<std::string>({"win", "tie", "loss"}), ::testing::Contains(j["ipopt_vs_random_search"].get<std::string>()));
    EXPECT_THAT(r.err, HasSubstr("winner's status " + j["ipopt_status"].get<std::string>() + ": " +
                                 j["ipopt_status_message"].get<std::string>()));
  }
}

TEST_F(WorstCaseCli, NoSucceededStartIsInconclusiveNotConfirmed) {
  // Ipopt stops on its CPU-time limit at once: every start keeps its start point. The dopri5
  // re-simulation agrees with that point's value — which used to be enough for "confirmed": true.
  for (const char* method : {"slp", "nlp"}) {
    SCOPED_TRACE(method);
    const auto r = run(small_s2("  structured: false\n  ipopt:\n    max_cpu_time: 1.0e-9\n"), {"--method", method});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "");
    const auto j = result_json();
    EXPECT_EQ(j["confirmed"], false);
    EXPECT_EQ(j["verdict"], "inconclusive");
    EXPECT_EQ(j["resimulation_agrees"], true);
    EXPECT_EQ(j["any_start_succeeded"], false);
    EXPECT_THAT(j["inconclusive_reason"].get<std::string>(), HasSubstr("no start succeeded"));
    EXPECT_THAT(j["ipopt_status_message"].get<std::string>(), HasSubstr("CPU-time limit"));
    for (const auto& s : j["starts"]) EXPECT_EQ(s["succeeded"], false);
    EXPECT_THAT(r.err, HasSubstr("verdict INCONCLUSIVE: no start succeeded"));
  }
  // the same search without the limit converges and is confirmed
  const auto ok = run(small_s2());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto j = result_json();
  EXPECT_EQ(j["verdict"], "confirmed");
  EXPECT_EQ(j["confirmed"], true);
  EXPECT_TRUE(j["inconclusive_reason"].is_null());
  EXPECT_THAT(ok.err, HasSubstr("verdict confirmed"));
  // where the worst case lives, and whether it is only a local optimum
  EXPECT_THAT(std::vector<std::string>({"local optimum", "two strategies agree"}),
              ::testing::Contains(j["optimality"].get<std::string>()));
  EXPECT_THAT(ok.err, HasSubstr("(" + j["optimality"].get<std::string>() + ")"));
  ASSERT_EQ(j["families"].size(), 9u);
  for (const auto& f : j["families"]) EXPECT_GT(f["members"].get<long>(), 0) << f["family"];
  EXPECT_THAT(ok.err, HasSubstr("per family: bang_bang"));
  EXPECT_THAT(ok.err, HasSubstr("the file's own disturbance"));
  EXPECT_TRUE(j["file_disturbance"]["D"].is_array());
}

TEST_F(WorstCaseCli, FailAboveAndTheThresholdKeyGateTheExitCode) {
  const std::string fast = "  structured: false\n";
  struct Case {
    std::string extra;
    std::vector<std::string> args;
    int exit_code;
  };
  // the worst peak error of this small problem is ~1e-4 rad: above 1e-9, below 1
  const std::vector<Case> cases = {
      {fast, {"--fail-above", "1e-9"}, 1},
      {fast, {"--fail-above", "1"}, 0},
      {fast + "  threshold: 1.0e-9\n", {}, 1},
      {fast + "  threshold: 1.0e-9\n", {"--fail-above", "1"}, 0},  // the flag overrides the key
      {fast, {}, 0},                                               // no gate
  };
  for (const Case& c : cases) {
    std::string trace = c.extra;
    for (const auto& a : c.args) trace += " " + a;
    SCOPED_TRACE(trace);
    const auto r = run(small_s2(c.extra), c.args);
    ASSERT_EQ(r.exit_code, c.exit_code) << r.err;
    const auto j = result_json();  // written in every case: a failed gate is a verdict, not an error
    EXPECT_EQ(j["threshold_exceeded"].get<bool>(), c.exit_code == 1);
    if (c.exit_code == 1) {
      EXPECT_THAT(r.err, HasSubstr("worst-case: FAIL: peak_error = "));
      EXPECT_GT(j["threshold_value"].get<double>(), j["threshold"].get<double>());
    } else {
      EXPECT_THAT(r.err, ::testing::Not(HasSubstr("FAIL")));
    }
  }
  const auto bad = run(small_s2(fast + "  threshold: abc\n"));
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_THAT(bad.err, HasSubstr("worst_case.threshold"));
}

// The class follows the file: with the class keys D, rate, steps, step_height left out of
// paper_s2.yaml, the class is Table 1's own over T = 8 s (sup |d|, sup |d'| after 6 s, its jumps at
// 2 s and 6 s as steps: Assumption 1 broken), printed on stderr and written with its sources; a key
// given (D) is used and named; a zero disturbance leaves nothing to derive: exit 2, naming the keys.
TEST_F(WorstCaseCli, TheClassFollowsTheFileUnlessAKeyIsGiven) {
  std::string y = small_s2("  structured: false\n");
  replace(y, "    D: [10, 10, 10]                   # rad/s²\n", "");
  replace(y, "    rate: [6.283185307179586, 6.283185307179586, 6.283185307179586]   # ϑ = 2π rad/s³\n", "");
  replace(y, "    steps: 0 ", "    #      ");
  replace(y, "    step_height: [0, 0, 0] ", "    #                      ");
  auto run_T8 = [&](const std::string& yaml) {
    write_file(dir_ / "c.yaml", yaml);
    return run_quadcert({"worst-case", (dir_ / "c.yaml").string(), "--horizon", "8", "--out", (dir_ / "out").string()}, dir_);
  };
  const auto r = run_T8(y);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = result_json();
  const auto& k = j["class"];
  EXPECT_EQ(k["D"], j["file_disturbance"]["D"]);
  EXPECT_EQ(k["rate"], j["file_disturbance"]["rate"]);
  // Table 1's d_q = 2 + 10 sin(0.2πt + ·) after 6 s: on [6, 8] its slope stays below the peak 10·0.2π
  EXPECT_GT(k["rate"][1].get<double>(), 1.0);
  EXPECT_LT(k["rate"][1].get<double>(), 2 * M_PI);
  EXPECT_EQ(k["steps"], 2);
  EXPECT_EQ(k["breaks_assumption1"], true);
  for (const char* f : {"D", "rate", "steps", "step_height", "step_times"}) EXPECT_EQ(k["source"][f], "derived from disturbance") << f;
  EXPECT_EQ(k["source"]["knots"], "worst_case.class.knots");
  EXPECT_THAT(r.err, HasSubstr("worst-case: class from: D derived from disturbance; rate derived from disturbance"));
  EXPECT_THAT(r.err, HasSubstr("2 steps (breaks Assumption 1)"));
  // one key given: that field is the key's, the others still follow the file
  std::string yd = y;
  replace(yd, "    knots: 8  ", "    D: [9, 9, 9]\n    knots: 8  ");
  const auto rd = run_T8(yd);
  ASSERT_EQ(rd.exit_code, 0) << rd.err;
  j = result_json();
  EXPECT_EQ(j["class"]["D"], nlohmann::json::array({9.0, 9.0, 9.0}));
  EXPECT_EQ(j["class"]["source"]["D"], "worst_case.class.D");
  EXPECT_EQ(j["class"]["source"]["rate"], "derived from disturbance");
  // nothing to derive from a zero disturbance
  std::string yz = y;
  replace(yz, "  kind: table1 ", "  kind: zero   ");
  replace(yz, "  table1_sign: -1 ", "  #             ");
  fs::remove_all(dir_ / "out");
  const auto rz = run_T8(yz);
  EXPECT_EQ(rz.exit_code, 2) << rz.err;
  EXPECT_THAT(rz.err, HasSubstr("worst_case.class.D = [0, 0, 0] (derived from disturbance)"));
  EXPECT_THAT(rz.err, HasSubstr("give worst_case.class.D explicitly"));
  EXPECT_THAT(rz.err, HasSubstr("worst_case.class.rate"));
  EXPECT_TRUE(files_under(dir_ / "out").empty()) << "something was written";
}

// The joint worst case over inertia: worst_case.inertia is user input (exit 2, the field
// and its rule, nothing written); with it the worst plant inertia is on stderr and in the JSON.
TEST_F(WorstCaseCli, InertiaKeyIsCheckedAndItsWorstCaseReported) {
  struct Bad {
    const char* yaml;
    const char* field;
    const char* rule;
  };
  const Bad bad[] = {
      {"  inertia: {rel: 1.5}\n", "worst_case.inertia.rel = 1.5", "must be in [0, 0.9]"},
      {"  inertia: {rel: -0.1}\n", "worst_case.inertia.rel = -0.1", "must be in [0, 0.9]"},
      {"  inertia: {rel: abc}\n", "worst_case.inertia.rel", "number"},
      {"  inertia: {rell: 0.1}\n", "worst_case.inertia.rell", ""},
      {"  initial_attitude: {box: 2}\n", "worst_case.initial_attitude.box = 2", "must be in [0, 1]"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.yaml);
    const auto r = run(small_s2(std::string("  structured: false\n") + b.yaml));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(b.field));
    EXPECT_THAT(r.err, HasSubstr(b.rule));
    EXPECT_TRUE(files_under(dir_ / "out").empty()) << "something was written";
  }
  const auto r = run(small_s2("  structured: false\n  inertia: {rel: 0.1}\n"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = result_json();
  ASSERT_TRUE(j["inertia"].is_object());
  EXPECT_EQ(j["inertia"]["rel"], 0.1);
  for (int a = 0; a < 3; ++a) {
    const double J = j["inertia"]["nominal"][a].get<double>(), Jp = j["inertia"]["worst"][a].get<double>();
    EXPECT_GE(Jp, J * 0.9 * (1 - 1e-12));
    EXPECT_LE(Jp, J * 1.1 * (1 + 1e-12));
  }
  EXPECT_THAT(r.err, HasSubstr("worst-case: worst plant inertia J_p = ("));
  EXPECT_THAT(r.err, HasSubstr("the controller and observer keep J"));
  EXPECT_TRUE(j["initial_attitude"].is_null());
  // the initial attitude too: its worst point in the box, on stderr and in the JSON
  const auto a = run(small_s2("  structured: false\n  initial_attitude: {box: 0.02}\n"));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto ja = result_json();
  ASSERT_TRUE(ja["initial_attitude"].is_object());
  for (int k = 0; k < 3; ++k)
    EXPECT_LE(std::abs(ja["initial_attitude"]["worst"][k].get<double>() - ja["initial_attitude"]["nominal"][k].get<double>()),
              0.02 * (1 + 1e-12));
  EXPECT_THAT(a.err, HasSubstr("worst-case: worst initial attitude x1(t0) = ("));
  // without the key: no inertia block
  const auto n = run(small_s2("  structured: false\n"));
  ASSERT_EQ(n.exit_code, 0) << n.err;
  EXPECT_TRUE(result_json()["inertia"].is_null());
}

TEST_F(WorstCaseCli, NoUsablePointExits3WithOneLine) {
  // |d| ≤ 1e5 rad/s², |ḋ| ≤ 1e6 rad/s³: every member of the class drives the attitude to a
  // non-finite state (u is saturated), so no start point exists.
  std::string y = small_s2();
  replace(y, "    D: [10, 10, 10]", "    D: [1.0e5, 1.0e5, 1.0e5]");
  replace(y, "    rate: [6.283185307179586, 6.283185307179586, 6.283185307179586]", "    rate: [1.0e6, 1.0e6, 1.0e6]");
  const auto r = run(y);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(r.out, "");
  int errors = 0;
  for (const auto& l : lines_of(r.err)) errors += l.rfind("error:", 0) == 0;
  EXPECT_EQ(errors, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("failed to simulate"));
  EXPECT_TRUE(files_under(dir_ / "out").empty()) << "something was written";
}

}  // namespace
}  // namespace quadcert

namespace quadcert {
namespace {

// Everything of worst_case.json except what measures time (wall_s, *_seconds, the cost block).
void drop_timing(nlohmann::json& j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();) {
      const std::string& k = it.key();
      if (k == "wall_s" || k == "ipopt_wall_s" || k == "random_wall_s" || k == "cost" || k.find("seconds") != std::string::npos)
        it = j.erase(it);
      else
        drop_timing(*it++);
    }
  } else if (j.is_array()) {
    for (auto& e : j) drop_timing(e);
  }
}

TEST_F(WorstCaseCli, IseWithStructuredScreenAndGateIsIdenticalForOneAndThreeJobs) {
  // The structured screen, families, optimality and threshold under the
  // process pool: --jobs 1 and --jobs 3 must give the same JSON (timings aside) and exit code.
  std::vector<nlohmann::json> js;
  std::vector<int> codes;
  for (const char* jobs : {"1", "3"}) {
    const auto r = run(small_s2(), {"--objective", "ise", "--jobs", jobs, "--fail-above", "1e-12"});
    codes.push_back(r.exit_code);
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
    js.push_back(result_json());
    drop_timing(js.back());
  }
  EXPECT_EQ(codes[0], 1);  // any non-zero ISE exceeds 1e-12
  EXPECT_EQ(codes[0], codes[1]);
  EXPECT_EQ(js[0]["families"].size(), 9u);
  EXPECT_EQ(js[0].dump(), js[1].dump());
}

TEST_F(WorstCaseCli, JointInertiaSearchIsIdenticalForOneAndTwoJobs) {
  // the plant's inertia free in J(1 ± 10 %): screen, starts and random search sample it in the
  // forked pool; --jobs 1 and --jobs 2 must give the same JSON (timings aside)
  std::vector<nlohmann::json> js;
  for (const char* jobs : {"1", "2"}) {
    const auto r = run(small_s2("  structured: false\n  inertia: {rel: 0.1}\n  initial_attitude: {box: 0.02}\n"), {"--jobs", jobs});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    js.push_back(result_json());
    drop_timing(js.back());
  }
  ASSERT_TRUE(js[0]["inertia"].is_object());
  ASSERT_TRUE(js[0]["initial_attitude"].is_object());
  EXPECT_EQ(js[0].dump(), js[1].dump());
}

}  // namespace
}  // namespace quadcert
