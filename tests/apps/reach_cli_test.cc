// `quadcert reach` end to end: Scenario 2's FACM run with d̂ = d over a short horizon is proved,
// a band it cannot meet exits 1 with the row named, bad input exits 2 and writes nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>

#include "tests/apps/test_process.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::read_file;
using testing::run_quadcert;
using testing::scratch_dir;
using testing::write_file;

/// paper_s2.yaml with its own reach: section replaced by the given one (appended at the end).
std::string s2_with(const std::string& reach) {
  std::string s = read_file(fs::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml");
  const std::size_t at = s.find("\nreach:");
  if (at != std::string::npos) {
    const std::size_t end = s.find("\n\n", at + 1);  // the section ends at the next blank line
    s.erase(at + 1, end == std::string::npos ? std::string::npos : end + 1 - at);
  }
  if (!s.empty() && s.back() != '\n') s += '\n';
  return s + reach;
}

const char* kShort =
    "reach:\n  run: facm\n  horizon: 1.0\n  step: 0.002\n  settle_by: 0.8\n  band: [0.6, 0.6, 0.6]\n"
    "  class: {D: [3, 3, 2], L: [1, 1, 1]}\n";

TEST(ReachCli, ProvesABandTheNoObserverLoopMeetsAndWritesTheTube) {
  const fs::path dir = scratch_dir("reach_ok");
  write_file(dir / "s2.yaml", s2_with(kShort));
  const auto r = run_quadcert({"reach", (dir / "s2.yaml").string(), "--out", (dir / "out").string()}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("PROVED"));
  const auto j = nlohmann::json::parse(read_file(dir / "out/reach.json"));
  EXPECT_EQ(j["status"], "proved");
  EXPECT_EQ(j["tube"]["status"], "complete");
  bool saw = false;
  for (const auto& row : j["rows"])
    if (row["id"] == "R.peak_error[0]") {
      saw = true;
      EXPECT_EQ(row["evidence"], "proved");
      EXPECT_LT(row["value"].get<double>(), 0.6);
    }
  EXPECT_TRUE(saw);
  const std::string csv = read_file(dir / "out/reach.csv");
  EXPECT_THAT(csv, HasSubstr("t_lo,t_hi,e1_p_lo"));
  EXPECT_EQ(j["steps"]["t_hi"].size(), static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n') - 1));
}

// The run the study checks against its tube is the one --run names, with that run's own
// simulation settings: here FACM's RK4 override, which is not compared with a tube (reach.run,
// FDOACM, integrates with DoPri5 and would be). On 1 s the class read off the file has no step,
// so Table 1's disturbance is a member and only the integrator keeps the run from the check.
TEST(ReachCli, TheOwnRunIsTheOneRunNamesWithItsOwnIntegrator) {
  const fs::path dir = scratch_dir("reach_own_run");
  std::string text = s2_with("reach:\n  run: fdoacm\n  horizon: 1.0\n  step: 0.002\n  settle_by: 0.8\n"
                             "  band: [0.6, 0.6, 0.6]\n  attack: false\n");
  const std::string facm = R"y(- {controller: facm, dhat: zero, label: "FACM (no observer)"})y";
  ASSERT_NE(text.find(facm), std::string::npos);
  text.replace(text.find(facm), facm.size(),
               R"y(- {controller: facm, dhat: zero, label: "FACM (no observer)", integrator: {kind: rk4, dt: 1.0e-4}})y");
  write_file(dir / "s2.yaml", text);
  const auto r = run_quadcert({"reach", (dir / "s2.yaml").string(), "--run", "facm", "--out", (dir / "out").string()}, dir);
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.out << r.err;
  const auto j = nlohmann::json::parse(read_file(dir / "out/reach.json"));
  EXPECT_EQ(j["run"], "FACM (no observer)");
  const auto& tr = j["trajectories"];
  EXPECT_TRUE(tr["run_disturbance_in_class"].get<bool>()) << tr["run_disturbance_note"];
  EXPECT_FALSE(tr["run_checked_inside"].get<bool>());
  EXPECT_THAT(tr["run_not_checked"].get<std::string>(), HasSubstr("rk4"));
  EXPECT_TRUE(fs::exists(dir / "out/reach_run.csv"));
}

TEST(ReachCli, ABandItCannotMeetIsUndecidedOrRefutedExitOne) {
  // The no-observer loop's roll error is ~0.3 rad: a 0.01-rad band is not proved; without the
  // attack that is all (undecided), with it (the default) a confirmed member of the class breaks
  // the band: refuted, the counterexample in reach_attack.csv.
  const fs::path dir = scratch_dir("reach_band");
  std::string cfg = s2_with(kShort);
  cfg.replace(cfg.find("band: [0.6, 0.6, 0.6]"), 21, "band: [0.01, 0.6, 0.6]");
  write_file(dir / "s2.yaml", cfg);
  const auto r = run_quadcert({"reach", (dir / "s2.yaml").string(), "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("REFUTED: refuted by a confirmed attack in the class (reach_attack.csv): R.peak_error[0]"));
  EXPECT_TRUE(fs::exists(dir / "out/reach_attack.csv"));
  const auto j = nlohmann::json::parse(read_file(dir / "out/reach.json"));
  EXPECT_EQ(j["status"], "refuted");
  std::string off = cfg;
  off.replace(off.find("band: [0.01, 0.6, 0.6]"), 22, "band: [0.01, 0.6, 0.6]\n  attack: false");
  write_file(dir / "off.yaml", off);
  const auto u = run_quadcert({"reach", (dir / "off.yaml").string(), "--out", (dir / "off").string()}, dir);
  EXPECT_EQ(u.exit_code, 1) << u.err;
  EXPECT_THAT(u.out, HasSubstr("UNDECIDED: R.peak_error[0]"));
  EXPECT_TRUE(fs::exists(dir / "out/reach.json"));
}

TEST(ReachCli, BadInputExitsTwoNamingTheFieldAndWritesNothing) {
  const fs::path dir = scratch_dir("reach_bad");
  // Declared steps out of order, and a steps map without its heights.
  write_file(dir / "jumps.yaml", s2_with("reach:\n  run: facm\n  class: {D: [8, 8, 8.4], L: [1, 1, 1], steps: {times: [6, 2], "
                                         "height: [1, 1, 1]}}\n"));
  auto r = run_quadcert({"reach", (dir / "jumps.yaml").string(), "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("reach.class.steps.times[1]"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  write_file(dir / "half.yaml", s2_with("reach:\n  run: facm\n  class: {D: [8, 8, 8.4], L: [1, 1, 1], steps: {times: [2]}}\n"));
  r = run_quadcert({"reach", (dir / "half.yaml").string(), "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("reach.class.steps.height"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  write_file(dir / "bad.yaml", s2_with("reach:\n  step: -1\n  theta_max: 3\n  class: {D: [1, 1, 1], L: [1, 1]}\n"));
  r = run_quadcert({"reach", (dir / "bad.yaml").string(), "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("reach.step"));
  EXPECT_THAT(r.err, HasSubstr("reach.theta_max"));
  EXPECT_THAT(r.err, HasSubstr("reach.class.L"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  // ccfntsm is not supported by the tube.
  write_file(dir / "ccf.yaml", s2_with(kShort));
  r = run_quadcert({"reach", (dir / "ccf.yaml").string(), "--run", "ccfntsm", "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("controller.kind"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(ReachCli, TheShippedScenario2FileIsProvedWithTheObserver) {
  // configs/paper_s2.yaml as shipped: FDOACM with its FDO, every disturbance of Table 1's bounds.
  const fs::path dir = scratch_dir("reach_s2");
  const auto r = run_quadcert({"reach", (fs::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml").string(), "--out",
                               (dir / "out").string()},
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(read_file(dir / "out/reach.json"));
  EXPECT_EQ(j["status"], "proved");
  EXPECT_EQ(j["controller"], "fdoacm");
  ASSERT_TRUE(j.contains("observer_cells"));
  // The worst-case search in the same class lies inside the tube; the proved peak error is
  // within a factor 10 of that attack, the tube's accuracy target (the bracket [attack, proved] holds the truth).
  EXPECT_FALSE(j["attack"]["contradiction"].get<bool>()) << j["attack"]["message"];
  double worst_proved = 0.0;
  for (const auto& row : j["rows"])
    if (row["id"].get<std::string>().rfind("R.peak_error", 0) == 0) {
      EXPECT_EQ(row["evidence"], "proved");
      EXPECT_LT(row["value"].get<double>(), 0.05) << row["id"];
      EXPECT_GE(row["ratio_to_attack"].get<double>(), 1.0) << row["id"];
      worst_proved = std::max(worst_proved, row["value"].get<double>());
    }
  EXPECT_LE(worst_proved, 10.0 * j["attack"]["peak_error"].get<double>());
  // The trajectories drawn against the tube, and the report's section.
  EXPECT_TRUE(fs::exists(dir / "out/reach_attack.csv"));
  EXPECT_TRUE(fs::exists(dir / "out/reach_run.csv"));
  const auto rep = run_quadcert({"report", (dir / "out").string()}, dir);
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  const std::string html = read_file(dir / "out/index.html");
  EXPECT_THAT(html, HasSubstr("id=\"reach-status\">PROVED"));
  EXPECT_THAT(html, HasSubstr("reach_err_pitch"));
}

TEST(ReachCli, CertifyCarriesTheTubesRowsAndFailsOnABandTheTubeCannotMeet) {
  // The reach: section's rows join the certificate (required: error, settling, domain). A band
  // the no-observer loop cannot meet makes certify NOT CERTIFIED naming R.peak_error; with
  // `certify: false` the rows are absent.
  const fs::path dir = scratch_dir("reach_certify");
  // the theorems' falsifier on a small budget (as certify_cli_test's fast configs): this test is
  // about the R rows, and two full certificates exceed the sanitizer build's test timeout
  std::string cfg = s2_with(kShort) + "certify:\n  direct: {samples: 400, starts: 1, max_iter: 15}\n";
  cfg.replace(cfg.find("band: [0.6, 0.6, 0.6]"), 21, "band: [0.01, 0.6, 0.6]");
  write_file(dir / "s2.yaml", cfg);
  auto r = run_quadcert({"certify", (dir / "s2.yaml").string(), "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  auto j = nlohmann::json::parse(read_file(dir / "out/certificate.json"));
  int rows = 0;
  for (const auto& c : j["checks"])
    if (c["id"].get<std::string>().rfind("R.", 0) == 0) {
      ++rows;
      // the band [0.01] on roll is broken by the attack: the roll error and settling rows are
      // refuted, the others proved
      const bool roll_error = (c["id"] == "R.peak_error" || c["id"] == "R.settle") && c["channel"] == "p";
      EXPECT_EQ(c["evidence"], roll_error ? "refuted" : "proved") << c["id"] << c["channel"];
      if (roll_error) {
        EXPECT_FALSE(c["holds"].get<bool>());
        EXPECT_TRUE(c["required"].get<bool>());
      }
      if (c["id"] == "R.torque") {
        EXPECT_FALSE(c["required"].get<bool>());
      }
    }
  EXPECT_EQ(rows, 13);
  EXPECT_THAT(r.out + r.err, HasSubstr("R.peak_error[p]"));
  // the guarantee in attitude terms carries the tube's proved bound on every channel
  const auto& g = j["guarantee"];
  ASSERT_EQ(g["tube_attitude_error"].size(), 3u) << g.dump();
  for (const auto& v : g["tube_attitude_error"]) EXPECT_TRUE(v.is_number()) << g.dump();
  EXPECT_THAT(g["text"].get<std::string>(), HasSubstr("for every start and disturbance of the class (reachable tube, proved)"));
  std::string table = r.out;
  std::replace(table.begin(), table.end(), '\n', ' ');  // wrapped at spaces
  EXPECT_THAT(table, HasSubstr("guaranteed attitude error: "));
  // G.attitude_band decides with the tube: proved, its value the largest proved bound,
  // failing because roll's bound exceeds its 0.01 band
  auto band_row = [](const nlohmann::json& cert) -> nlohmann::json {
    for (const auto& c : cert["checks"])
      if (c["id"] == "G.attitude_band") return c;
    return nullptr;
  };
  const nlohmann::json gb = band_row(j);
  ASSERT_FALSE(gb.is_null());
  EXPECT_EQ(gb["evidence"], "proved") << gb["note"];
  EXPECT_EQ(gb["required"], true);
  EXPECT_EQ(gb["holds"], false) << gb["note"];
  double tube_max = 0;
  for (const auto& v : g["tube_attitude_error"]) tube_max = std::max(tube_max, v.get<double>());
  EXPECT_DOUBLE_EQ(gb["value"].get<double>(), tube_max);
  cfg.replace(cfg.find("reach:\n"), 7, "reach:\n  certify: false\n");
  write_file(dir / "off.yaml", cfg);
  r = run_quadcert({"certify", (dir / "off.yaml").string(), "--out", (dir / "off").string()}, dir);
  j = nlohmann::json::parse(read_file(dir / "off/certificate.json"));
  for (const auto& c : j["checks"]) EXPECT_NE(c["id"].get<std::string>().rfind("R.", 0), 0u) << c["id"];
  // without the tube the guarantee is Theorem 1's, never graded above T1s.residual's evidence
  const nlohmann::json gt = band_row(j);
  ASSERT_FALSE(gt.is_null());
  EXPECT_NE(gt["evidence"], "proved") << gt["note"];
  EXPECT_THAT(gt["note"].get<std::string>(), HasSubstr("Theorem 1 (sound form)"));
}

TEST(ReachCli, Scenario2WithTable1sJumpsDeclaredAsStepsCoversItsOwnRun) {
  // configs/paper_s2.yaml with Table 1's two jumps declared in the class (reach.md §11): the
  // file's own disturbance is then a member, the tube restarts at 2 s and 6 s (the observer's
  // bound too), reaches the horizon, and the file's own run lies inside the proved band at every
  // recorded time. The proved peak error after 2 s is not within the 0.05-rad band (a finding,
  // docs/proofs/reach.md §11), so the verdict is undecided (exit 1), not proved.
  const fs::path dir = scratch_dir("reach_s2_steps");
  std::string text = read_file(fs::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml");
  const std::string smooth = "class: {D: [8.0, 8.0, 8.4], L: [0.63, 6.3, 1.9]}";
  const std::size_t at = text.find(smooth);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, smooth.size(),
               "class: {D: [8.0, 8.0, 8.4], L: [0.63, 6.3, 1.9], steps: {times: [2, 6], height: [12.1, 9.9, 14.4]}}\n  attack: false");
  write_file(dir / "s2.yaml", text);
  const auto r = run_quadcert({"reach", (dir / "s2.yaml").string(), "--out", (dir / "out").string()}, dir);
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
  const auto j = nlohmann::json::parse(read_file(dir / "out/reach.json"));
  EXPECT_EQ(j["tube"]["status"], "complete");
  EXPECT_EQ(j["settings"]["class"]["steps"]["times"], nlohmann::json::array({2.0, 6.0}));
  ASSERT_TRUE(j.contains("observer_segments"));
  ASSERT_EQ(j["observer_segments"].size(), 3u);
  EXPECT_EQ(j["observer_segments"][2]["from"], 6.0);
  const auto& tr = j["trajectories"];
  EXPECT_TRUE(tr["run_disturbance_in_class"].get<bool>()) << tr["run_disturbance_note"];
  EXPECT_TRUE(tr["run_checked_inside"].get<bool>()) << tr["run_not_checked"];
  EXPECT_EQ(tr["run_not_checked"], "");
  EXPECT_EQ(tr["run_outside_records"], 0);
  EXPECT_GE(tr["run_allowance"].get<double>(), 1e-6);
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("WARNING")));
  for (const auto& row : j["rows"]) {
    if (row["id"].get<std::string>().rfind("R.peak_error", 0) == 0) {
      EXPECT_EQ(row["evidence"], "proved") << row["id"];
    }
  }
}

}  // namespace
}  // namespace quadcert
