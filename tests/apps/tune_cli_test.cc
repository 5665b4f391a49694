// `quadcert tune` end to end: bad `tune:` input lists every problem with exit 2 and
// writes nothing; acceptance that no gains can meet exits 1 naming the closest constraint, with
// tune.json and no tuned.yaml; a tuned file certifies (`quadcert certify` exits 0 on it), is the
// same byte for byte with --jobs 1 and 2, and `quadcert report` renders its section.
// (TuneCli.TunedFileCertifiesAndDoesNotDependOnJobs runs four certificates: scripts/sanitize.sh
// leaves it to the Release suite; the rest of run_tune runs under the sanitizers in the other two.)
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "tests/apps/test_process.h"

namespace quadcert::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const fs::path kS2 = fs::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml";

/// paper_s2 on a shorter horizon with a `tune:` section appended.
fs::path s2_with_tune(const fs::path& dir, const std::string& tune, const char* horizon = "horizon: 4.0") {
  std::string text = read_file(kS2);
  text.replace(text.find("horizon: 10.0"), 13, horizon);
  write_file(dir / "s2.yaml", text + "\ntune:\n" + tune);
  return dir / "s2.yaml";
}

TEST(TuneCli, BadTuneInputListsEveryProblemAndWritesNothing) {
  const fs::path dir = scratch_dir("tune_bad");
  const fs::path cfg = s2_with_tune(dir,
                                    "  free: [controller.m, {path: controller.C1, lo: 5, hi: 2}, observer.A9]\n"
                                    "  starts: 0\n  margin: 1.5\n  objectiv: ise\n");
  const auto r = run_quadcert({"tune", cfg.string(), "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const char* what : {"tune.free[0]", "tune.free[1]", "tune.free[2]", "tune.starts", "tune.margin", "objectiv"})
    EXPECT_THAT(r.err, HasSubstr(what)) << what;
  EXPECT_FALSE(fs::exists(dir / "out"));

  const auto flag = run_quadcert({"tune", kS2.string(), "--objective", "fastest", "--out", (dir / "out2").string()}, dir);
  EXPECT_EQ(flag.exit_code, 2) << flag.err;
  EXPECT_THAT(flag.err, HasSubstr("tune.objective"));
  EXPECT_FALSE(fs::exists(dir / "out2"));
}

// peak |u| <= 0.01·u_max cannot hold on Scenario 2 (the file's own peak is 0.38·u_max, and the
// reference's first second needs torque): every trial fails it, so tune exits 1 and says which
// constraint came closest.
TEST(TuneCli, UnreachableAcceptanceExits1WithTheClosestConstraint) {
  const fs::path dir = scratch_dir("tune_infeasible");
  const fs::path cfg = s2_with_tune(dir, "  free: [controller.C1, controller.C3]\n  u_margin: 0.99\n  starts: 2\n"
                                         "  candidates: 1\n  backtracks: 1\n");
  const auto r = run_quadcert({"tune", cfg.string(), "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("NOT CERTIFIABLE"));
  EXPECT_THAT(r.err, HasSubstr("closest: peak |u|/u_max"));
  EXPECT_FALSE(fs::exists(dir / "out/tuned.yaml"));
  const auto j = nlohmann::json::parse(read_file(dir / "out/tune.json"));
  EXPECT_EQ(j["status"], "not_certifiable");
  EXPECT_THAT(j["closest"].get<std::string>(), HasSubstr("peak |u|/u_max"));
  EXPECT_EQ(j["trials"].size(), 3u);  // t = 1, 1/2, then the file's gains
}

// Bounds in which the stated margin cannot hold: with only C1 free in [3, 4] (the others fixed),
// T1s.h1's first entry 2c1 − k1²ω1 − … stays below μ = 0.9 of its scale for every constant. Stage
// 1 finds no feasible point and the file's own gains (which certify) fail the margin, so tune
// exits 1 and names that entry.
TEST(TuneCli, InfeasibleBoundsExit1NamingTheClosestConstraint) {
  const fs::path dir = scratch_dir("tune_bounds");
  // one candidate and one backtrack per step: no point of the box is feasible, so the search's
  // length changes nothing that is checked here (the default search took 5 min under the sanitizers)
  const fs::path cfg = s2_with_tune(dir, "  free: [{path: controller.C1, lo: 3, hi: 4}]\n  margin: 0.9\n  starts: 2\n"
                                         "  candidates: 1\n  backtracks: 1\n");
  const auto r = run_quadcert({"tune", cfg.string(), "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("closest: T1s.h1[p].e1 relative margin"));
  EXPECT_THAT(r.err, HasSubstr("< μ = 0.9"));
  // no random point is feasible either: said in words, not printed as nan
  EXPECT_THAT(r.err, HasSubstr("evaluations: none feasible;"));
  EXPECT_THAT(r.err, Not(HasSubstr("nan")));
  // "NOT CERTIFIABLE … the file's own gains certify" alone would read as a contradiction, so the
  // message says which rows that certificate has (here the file's gains fail μ, named above)
  EXPECT_THAT(r.err, HasSubstr("the file's own gains certify (the theorems' rows; quadcert certify adds the G, M and R rows)"));
  EXPECT_FALSE(fs::exists(dir / "out/tuned.yaml"));
  const auto j = nlohmann::json::parse(read_file(dir / "out/tune.json"));
  EXPECT_EQ(j["status"], "not_certifiable");
  // every Stage-1 start (tune_starts: `starts: 2` of them, the file's point first) ended
  // infeasible; the derivative-free search's own entry is not a Stage-1 start
  ASSERT_TRUE(j["starts"].is_array());
  ASSERT_FALSE(j["starts"].empty());
  int stage1_starts = 0;
  for (const auto& s : j["starts"]) {
    if (s["status"] != "nelder_mead_feasibility") {
      ++stage1_starts;
      EXPECT_FALSE(s["feasible"].get<bool>()) << s.dump();
    }
  }
  EXPECT_EQ(stage1_starts, 2);
}

TEST(TuneCli, TunedFileCertifiesAndDoesNotDependOnJobs) {
  const fs::path dir = scratch_dir("tune_ok");
  const fs::path cfg = s2_with_tune(dir, "  free: [controller.C1, controller.C3, observer.A2]\n  starts: 3\n"
                                         "  candidates: 1\n  backtracks: 3\n  refine: 1\n",
                                    "horizon: 10.0");
  const auto a = run_quadcert({"tune", cfg.string(), "--jobs", "1", "--out", (dir / "j1").string()}, dir);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = run_quadcert({"tune", cfg.string(), "--jobs", "2", "--out", (dir / "j2").string()}, dir);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::string tuned = read_file(dir / "j1/tuned.yaml");
  EXPECT_EQ(tuned, read_file(dir / "j2/tuned.yaml"));
  EXPECT_THAT(tuned, HasSubstr("# Tuned by `quadcert tune`"));
  EXPECT_THAT(tuned, HasSubstr("controller.C1: 3.75 -> "));

  const auto j = nlohmann::json::parse(read_file(dir / "j1/tune.json"));
  EXPECT_EQ(j["status"], "tuned");
  EXPECT_GE(j["objective_after"].get<double>(), j["objective_before"].get<double>());  // margin: maximised
  EXPECT_LE(j["ise"]["after"].get<double>(), 2.0 * j["ise"]["before"].get<double>());
  EXPECT_LE(j["peak_u"]["after"].get<double>(), 1.0);

  // the same code path as `quadcert certify`, on the file as written
  const auto c = run_quadcert({"certify", (dir / "j1/tuned.yaml").string(), "--out", (dir / "cert").string()}, dir);
  EXPECT_EQ(c.exit_code, 0) << c.err;

  const auto rep = run_quadcert({"report", (dir / "j1").string()}, dir);
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  const std::string html = read_file(dir / "j1/index.html");
  EXPECT_THAT(html, HasSubstr("id=\"tune\""));
  EXPECT_THAT(html, HasSubstr("controller.C3"));
}

// docs/tune.md's reason why S1 has no gains with peak |u| <= u_max in tune's default box: at t = 0
// the yaw command is u_r(0) = −J_z(c3 e2 + c4 e2^α), e2 = c1 e1 + c2 e1^α, e1 = 0.3 rad (x2 = 0,
// λ = 0, ψ̇d = 0, B_r = 0 since Jx = Jy), increasing in every c, so smallest at C/4. The simulated
// command at that corner must equal the closed form (to the CSV's round-trip digits: 1e-12).
TEST(TuneCli, ScenarioOnesYawCommandAtTheBoxCornerIsTheClosedForm) {
  const fs::path dir = scratch_dir("tune_s1_corner");
  std::string text = read_file(fs::path(QUADCERT_SOURCE_DIR) / "configs/paper_s1.yaml");
  for (const char* k : {"C1", "C3"}) {
    const std::string from = std::string(k) + ": [" + (k[1] == '1' ? "3.75, 3.75, 3.75" : "15, 15, 15") + "]";
    const std::string to = std::string(k) + ": [" + (k[1] == '1' ? "0.9375, 0.9375, 0.9375" : "3.75, 3.75, 3.75") + "]";
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
  }
  for (const char* k : {"C2: [1, 1, 1]", "C4: [1, 1, 1]"}) {
    ASSERT_NE(text.find(k), std::string::npos) << k;
    text.replace(text.find(k), std::string(k).size(), std::string(k).substr(0, 4) + "[0.25, 0.25, 0.25]");
  }
  text.replace(text.find("horizon: 10.0"), 13, "horizon: 0.01");
  write_file(dir / "corner.yaml", text);
  const auto r = run_quadcert({"simulate", (dir / "corner.yaml").string(), "--controller", "facm", "--out",
                               (dir / "out").string()},
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(read_file(dir / "out/trajectory.csv"));
  std::string header, row0;
  std::getline(csv, header);
  std::getline(csv, row0);
  auto column = [&](const std::string& name) {
    std::istringstream h(header), v(row0);
    std::string hn, vn;
    while (std::getline(h, hn, ',') && std::getline(v, vn, ','))
      if (hn == name) return std::stod(vn);
    ADD_FAILURE() << name << " not in trajectory.csv";
    return 0.0;
  };
  const double alpha = 99.0 / 103.0, e1 = 0.3, Jz = 0.006564;
  const double e2 = 0.9375 * e1 + 0.25 * std::pow(e1, alpha);
  const double u_r0 = -Jz * (3.75 * e2 + 0.25 * std::pow(e2, alpha));
  // trajectory.csv prints round-trip digits, so only the round-off of evaluating the same closed
  // form in another order separates the two (|u_r0| ~ 1e-2)
  constexpr double kClosedFormTol = 1e-12;
  EXPECT_NEAR(column("u_r"), u_r0, kClosedFormTol);
  EXPECT_GT(std::abs(u_r0), 1.89 * 0.005);  // the docs' 1.89 × u_max,r
}

}  // namespace
}  // namespace quadcert::testing
