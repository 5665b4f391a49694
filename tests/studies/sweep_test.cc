// studies/sweep.h: the CSV of a small grid equals a loop over simulate of the same files (the
// known answer: every metric cell is the simulation's value, bit for bit); the per-point statuses
// (invalid, timeout) are rows with their message; the Monte-Carlo probability and its
// Clopper–Pearson interval are those of the rows; bad options are all listed before any point.
#include "studies/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "analysis/binomial.h"
#include "analysis/metrics.h"
#include "studies/certify.h"
#include "configs/param_path.h"
#include "proofs_numeric/certify_conditions.h"
#include "reports/formats/csv_number.h"
#include "tests/apps/test_process.h"

namespace quadcert::studies {
namespace {

using ::testing::HasSubstr;

config::Config short_s2(const std::string& horizon = "3.0") {  // >= worst_case.after = 2 s
  std::string text = testing::read_file(std::filesystem::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml");
  text.replace(text.find("horizon: 10.0"), 13, "horizon: " + horizon);
  return config::parse_config(text, "s2.yaml");
}

std::vector<std::vector<std::string>> rows_of(const std::string& csv) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cur;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) cells.push_back(cur), cur.clear();
      else cur += c;
    }
    cells.push_back(cur);
    out.push_back(cells);
  }
  return out;
}

TEST(Sweep, GridCsvEqualsALoopOverSimulate) {
  const config::Config cfg = short_s2();
  SweepOptions o;
  o.params = {"controller.C1[0]=3:5:3", "plant.J[2]=0.006,0.007"};
  o.run = "fdoacm";
  o.runner.jobs = 2;
  const SweepResult r = run_sweep(cfg, o);
  const auto rows = rows_of(r.csv);
  ASSERT_EQ(rows.size(), 7u);  // header + 3 × 2 points
  EXPECT_EQ(rows[0][1], "controller.C1[0]");
  EXPECT_EQ(rows[0][5], "settling_time_p");
  const YAML::Node root = YAML::Load(cfg.text);
  Problems ps;
  const std::vector<config::ParamPath> paths = {config::parse_param_path("controller.C1[0]", "", ps),
                                                config::parse_param_path("plant.J[2]", "", ps)};
  const double c1[] = {3, 4, 5}, jz[] = {0.006, 0.007};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 2; ++b) {
      const auto& row = rows[static_cast<std::size_t>(1 + a * 2 + b)];
      EXPECT_EQ(row[0], std::to_string(a * 2 + b));
      EXPECT_EQ(row[1], reports::csv_number(c1[a]));
      EXPECT_EQ(row[2], reports::csv_number(jz[b]));
      EXPECT_EQ(row[3], "ok");
      const config::Config pc = config::parse_config(config::with_values(root, paths, {c1[a], jz[b]}), "p");
      EXPECT_EQ(pc.loop.gains.C1[0], c1[a]);
      const auto& spec = pc.run("fdoacm");
      const auto mr = analysis::simulate_with_metrics(pc.loop_for(spec), pc.simulation_for(spec), pc.metrics);
      const auto& m = mr.metrics.channel[0];
      EXPECT_EQ(row[5], std::isfinite(m.settling_time) ? reports::csv_number(m.settling_time) : "");
      EXPECT_EQ(row[8], reports::csv_number(m.ise));
      EXPECT_EQ(row[9], reports::csv_number(m.peak_u_ratio));
      EXPECT_EQ(row[8 + 6 * 2], reports::csv_number(mr.metrics.channel[2].ise));
    }
  EXPECT_EQ(r.json["counts"]["ok"], 6);
  EXPECT_EQ(r.json["design"]["kind"], "grid");
  EXPECT_EQ(r.json["design"]["points"], 6);
  EXPECT_EQ(r.json["worst"].size(), 18u);  // one per quantity
}

TEST(Sweep, APointThatBreaksARuleIsAnInvalidRow) {
  const config::Config cfg = short_s2();
  SweepOptions o;
  o.params = {"controller.m=97,98,99"};  // both end points are odd (α = m/n < 1); 98 is not: only the point can tell
  const SweepResult r = run_sweep(cfg, o);
  const auto rows = rows_of(r.csv);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[2][2], "invalid");
  EXPECT_THAT(rows[2][3], HasSubstr("controller.m = 98"));
  EXPECT_EQ(rows[2][4], "");  // no numbers for it
  EXPECT_EQ(rows[1][2], "ok");
  EXPECT_EQ(rows[3][2], "ok");
  EXPECT_EQ(r.json["counts"]["invalid"], 1);
  EXPECT_EQ(r.json["counts"]["ok"], 2);
}

// C1[0]=-1:5:4 must not refuse the whole sweep (exit 2): README says invalid points become rows.
// A range that crosses a rule runs; the points past it are invalid rows, and a note
// in sweep.json names the rule once.
TEST(Sweep, ARangeCrossingARuleRunsAndItsPointsPastTheRuleAreInvalidRows) {
  const config::Config cfg = short_s2();
  SweepOptions o;
  o.params = {"controller.C1[0]=-1:5:4"};  // -1 (C1 must be > 0), 1, 3, 5
  const SweepResult r = run_sweep(cfg, o);
  const auto rows = rows_of(r.csv);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[1][2], "invalid");
  EXPECT_THAT(rows[1][3], HasSubstr("controller.C1[0] = -1"));
  for (int i = 2; i <= 4; ++i) EXPECT_EQ(rows[static_cast<std::size_t>(i)][2], "ok") << i;
  EXPECT_EQ(r.json["counts"]["invalid"], 1);
  ASSERT_EQ(r.json["notes"].size(), 1u);
  EXPECT_THAT(r.json["notes"][0].get<std::string>(), HasSubstr("controller.C1[0] crosses a rule of the file"));
}

TEST(Sweep, ATimeLimitMakesATimeoutRow) {
  const config::Config cfg = short_s2();
  SweepOptions o;
  o.params = {"controller.C1[0]=4"};
  o.what = {"margins"};  // all 15 margins: hundreds of simulations, seconds of CPU
  o.time_limit = 0.2;
  const SweepResult r = run_sweep(cfg, o);
  const auto rows = rows_of(r.csv);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][2], "timeout");
  EXPECT_THAT(rows[1][3], HasSubstr("time limit of 0.2 s"));
  EXPECT_EQ(r.json["counts"]["timeout"], 1);
}

TEST(Sweep, MonteCarloProbabilityIsThatOfTheRows) {
  const config::Config cfg = short_s2("3.0");
  SweepOptions o;
  o.params = {"plant.u_max[0]=uniform(0.02,0.2)"};
  o.samples = 24;
  o.what = {"spec"};
  const SweepResult r = run_sweep(cfg, o);
  const auto rows = rows_of(r.csv);
  ASSERT_EQ(rows.size(), 25u);
  long pass = 0, trials = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i][2] == "invalid") continue;
    ++trials;
    pass += rows[i][2] == "ok" && rows[i][4] == "1";
  }
  ASSERT_EQ(r.json["probabilities"].size(), 1u);
  const auto& p = r.json["probabilities"][0];
  EXPECT_EQ(p["name"], "spec_pass");
  EXPECT_EQ(p["successes"].get<long>(), pass);
  EXPECT_EQ(p["trials"].get<long>(), trials);
  const auto ci = analysis::clopper_pearson(pass, trials);
  EXPECT_EQ(p["ci95"][0].get<double>(), ci.lo);
  EXPECT_EQ(p["ci95"][1].get<double>(), ci.hi);
  EXPECT_EQ(r.json["design"]["kind"], "monte_carlo");
}

TEST(Sweep, CheapCertificateColumnsAreEachPointsConditionsOnTheGains) {
  // --what certificate: proofs::certify_conditions of each point's file, column by column; a
  // weak observer gain a1 = 3 (vs 100) makes the sound Π_s fail on channel p only.
  const config::Config cfg = short_s2();
  SweepOptions o;
  o.params = {"observer.A1[0]=3,100"};
  o.what = {"certificate"};
  const SweepResult r = run_sweep(cfg, o);
  const auto rows = rows_of(r.csv);
  ASSERT_EQ(rows.size(), 3u);
  const auto& head = rows[0];
  EXPECT_EQ(head[4], "conditions_hold");
  EXPECT_EQ(head[5], "conditions_failing");
  const YAML::Node root = YAML::Load(cfg.text);
  Problems ps;
  const std::vector<config::ParamPath> paths = {config::parse_param_path("observer.A1[0]", "", ps)};
  for (int i = 0; i < 2; ++i) {
    const auto& row = rows[static_cast<std::size_t>(1 + i)];
    ASSERT_EQ(row[2], "ok") << row[3];
    const config::Config pc = config::parse_config(config::with_values(root, paths, {i == 0 ? 3.0 : 100.0}), "p");
    const proofs::ConditionsResult c = proofs::certify_conditions(pc, pc.certify);
    EXPECT_EQ(row[4], c.hold ? "1" : "0");
    ASSERT_EQ(head.size(), 6 + 2 * c.checks.size());
    for (std::size_t k = 0; k < c.checks.size(); ++k) {
      const auto& ck = c.checks[k];
      EXPECT_EQ(head[6 + 2 * k], ck.id + "[" + ck.channel + "].holds");
      EXPECT_EQ(row[6 + 2 * k], ck.holds ? "1" : "0") << ck.id;
      EXPECT_EQ(row[7 + 2 * k], std::isfinite(ck.margin) ? reports::csv_number(ck.margin) : "") << ck.id;
    }
  }
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  EXPECT_EQ(rows[1][col("T2s.Pi[p].holds")], "0");
  EXPECT_EQ(rows[2][col("T2s.Pi[p].holds")], "1");
  EXPECT_EQ(rows[1][col("T2s.Pi[q].holds")], "1");
  EXPECT_EQ(rows[1][4], "0");
  EXPECT_EQ(rows[2][4], "1");
  // honest about what it is: the description names the rows a full certificate would add
  const auto& cols = r.json["columns"];
  const auto it = std::find_if(cols.begin(), cols.end(), [](const nlohmann::json& c) { return c["name"] == "conditions_hold"; });
  ASSERT_NE(it, cols.end());
  EXPECT_THAT((*it)["description"].get<std::string>(), HasSubstr("NOT a certificate"));
  EXPECT_THAT((*it)["description"].get<std::string>(), HasSubstr("T1s.direct"));
}

TEST(Sweep, FullCertificateColumnsAreThoseOfQuadcertCertify) {
  // --what certificate_all runs studies::run_certify (every row, seconds per point): one point,
  // a small falsifier budget (the verdict of S2 does not depend on it, see certify_cli_test.cc).
  std::string text = testing::read_file(std::filesystem::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml");
  text += "\ncertify:\n  direct: {samples: 300, starts: 1, max_iter: 10}\n";
  const config::Config cfg = config::parse_config(text, "s2_fast.yaml");
  SweepOptions o;
  o.params = {"observer.A1[0]=100"};
  o.what = {"certificate_all"};
  const auto rows = rows_of(run_sweep(cfg, o).csv);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0][4], "certified");
  EXPECT_EQ(rows[0][5], "required_failing");
  ASSERT_EQ(rows[1][2], "ok") << rows[1][3];
  const proofs::CertifyResult full = run_certify(cfg).result;
  int failing = 0;
  for (const auto& c : full.checks) failing += c.required && (!c.holds || c.vacuous);
  EXPECT_EQ(rows[1][4], full.certified ? "1" : "0");
  EXPECT_EQ(rows[1][5], std::to_string(failing));
  EXPECT_TRUE(full.certified);  // S2 certifies under the default policy (README, certify_cli_test)
}

TEST(Sweep, BadOptionsAreAllListedBeforeAnyPoint) {
  const config::Config cfg = short_s2();
  SweepOptions o;
  o.params = {"controller.C9=1:2:3", "plant.J[0]=uniform(2,1)", "controller.C1[0]=-4:-1:3"};
  o.what = {"metrics", "speed"};
  o.time_limit = -1;
  try {
    run_sweep(cfg, o);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    std::string all;
    for (const auto& p : e.problems()) all += p.str() + "\n";
    EXPECT_THAT(all, HasSubstr("controller.C9"));
    EXPECT_THAT(all, HasSubstr("lo < hi"));
    EXPECT_THAT(all, HasSubstr("speed"));
    EXPECT_THAT(all, HasSubstr("--time-limit"));
    // both of the grid's end points break the file's rule: the whole range is outside it
    EXPECT_THAT(all, HasSubstr("at controller.C1[0] = -4"));
    EXPECT_THAT(all, HasSubstr("at controller.C1[0] = -1"));
    EXPECT_THAT(all, HasSubstr("sweep.samples"));
  }
}

}  // namespace
}  // namespace quadcert::studies
