// reports/html/tube_html.h: the section shows the verdict, each row's proved bound beside the best
// attack, and plots the proved band as a staircase over the recorded steps with the attack and
// the file's own run (reach.json and CSVs as `quadcert reach` writes them, here by hand).
#include "reports/html/tube_html.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "common/errors.h"

namespace quadcert::reports {
namespace {

using nlohmann::json;

ReachInputs inputs(bool with_attack) {
  ReachInputs in;
  in.json = {{"run", "FDOACM"},
             {"status", "proved"},
             {"message", ""},
             {"settings", {{"band", {0.05, 0.05, 0.05}}}},
             {"attack", {{"message", "worst-case search in the class: peak error 4e-4"}}},
             {"trajectories", {{"run_disturbance", "table1"}, {"run_disturbance_in_class", false}}},
             {"rows", json::array({{{"id", "R.peak_error[0]"}, {"claim", "sup |x1 − x1d| <roll>"}, {"evidence", "proved"},
                                    {"holds", true}, {"value", 0.002}, {"limit", 0.05}, {"attack", 0.0004}, {"ratio_to_attack", 5.0}},
                                   {{"id", "R.settle[0]"}, {"claim", "settles"}, {"evidence", "undecided"}, {"holds", false},
                                    {"value", nullptr}, {"limit", 2.0}, {"attack", nullptr}, {"ratio_to_attack", nullptr}}})}};
  std::string csv = "t_lo,t_hi,attitude_error_roll_lo,attitude_error_roll_hi,attitude_error_pitch_lo,attitude_error_pitch_hi,"
                    "attitude_error_yaw_lo,attitude_error_yaw_hi\n";
  for (int k = 0; k < 5; ++k)
    csv += fmt::format("{},{},{},{},-0.1,0.1,-0.2,0.2\n", 0.1 * k, 0.1 * (k + 1), -0.5 / (k + 1), 0.5 / (k + 1));
  in.tube = CsvTable::parse(csv, "reach.csv");
  const std::string traj = "t,err_roll,err_pitch,err_yaw\n0,0.4,0.05,0.1\n0.25,0.1,0.01,0.02\n0.5,0.05,0,0\n";
  if (with_attack) in.attack = CsvTable::parse(traj, "reach_attack.csv");
  in.run = CsvTable::parse(traj, "reach_run.csv");
  return in;
}

TEST(TubeSection, TheVerdictTheRowsAndTheBracketAreShownEscaped) {
  const Section s = tube_section(inputs(true));
  EXPECT_EQ(s.id, "reach");
  EXPECT_NE(s.html.find("id=\"reach-status\">PROVED"), std::string::npos);
  EXPECT_NE(s.html.find("<code>R.peak_error[0]</code>"), std::string::npos);
  EXPECT_NE(s.html.find("&lt;roll&gt;"), std::string::npos);  // the claim is escaped
  EXPECT_NE(s.html.find(cell_number(json(0.0004))), std::string::npos);  // the attack beside the bound
  EXPECT_NE(s.html.find("worst-case search in the class"), std::string::npos);
  EXPECT_NE(s.html.find("need not be in the class"), std::string::npos);  // the file's run is labelled
}

// The own-run check (reach.json trajectories) and the class's declared steps are said in words.
TEST(TubeSection, TheOwnRunsCheckAndTheDeclaredStepsAreStated) {
  ReachInputs in = inputs(true);
  // not a member: not checked, and why
  in.json["trajectories"]["run_disturbance_note"] = "Table 1 jumps at t = 2 s, which the class does not declare";
  Section s = tube_section(in);
  EXPECT_NE(s.html.find("id=\"reach-own-run\">The file&#39;s own run is not checked"), std::string::npos) << s.html;
  EXPECT_NE(s.html.find("which the class does not declare"), std::string::npos);
  EXPECT_EQ(s.html.find("id=\"reach-steps\""), std::string::npos);  // no steps declared
  // a member inside the band, with Table 1's steps declared
  in.json["trajectories"] = {{"run_disturbance", "table1"}, {"run_disturbance_in_class", true},
                             {"run_checked_inside", true}, {"run_outside_records", 0}, {"run_allowance", 3.1e-6}};
  in.json["settings"]["class"] = {{"steps", {{"times", {2.0, 6.0}}, {"height", {12.1, 9.9, 14.4}}}}};
  in.json["observer_segments"] = json::array({json::object(), json::object(), json::object()});
  s = tube_section(in);
  EXPECT_NE(s.html.find("lies inside the proved band at every recorded time"), std::string::npos) << s.html;
  EXPECT_NE(s.html.find("at t = 2, 6 s"), std::string::npos) << s.html;
  EXPECT_NE(s.html.find("12.1, 9.9, 14.4"), std::string::npos) << s.html;
  EXPECT_NE(s.html.find("3 segments"), std::string::npos) << s.html;
  // a member outside: the contradiction is stated with its time
  in.json["trajectories"]["run_outside_records"] = 4;
  in.json["trajectories"]["run_first_outside"] = 2.125;
  s = tube_section(in);
  EXPECT_NE(s.html.find("CONTRADICTION (a bug)"), std::string::npos) << s.html;
  EXPECT_NE(s.html.find("t = 2.125 s (4 recorded times)"), std::string::npos) << s.html;
}

TEST(TubeSection, TheBandIsAStaircaseOverTheStepsWithTheRunsInside) {
  const Section s = tube_section(inputs(true));
  const json& tube = s.datasets.at("reach_tube");
  ASSERT_EQ(tube["t"].size(), 10u);  // each step's two ends
  EXPECT_EQ(tube["t"][0], 0.0);
  EXPECT_DOUBLE_EQ(tube["t"][1].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(tube["columns"]["hi_roll"][0].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(tube["columns"]["hi_roll"][1].get<double>(), 0.5);  // flat over the step
  EXPECT_DOUBLE_EQ(tube["columns"]["lo_roll"][2].get<double>(), -0.25);
  ASSERT_TRUE(s.datasets.contains("reach_attack"));
  ASSERT_TRUE(s.datasets.contains("reach_run"));
  ASSERT_EQ(s.figures.size(), 1u);
  const json& panels = s.figures[0]["panels"];
  ASSERT_EQ(panels.size(), 3u);
  EXPECT_EQ(panels[0]["series"].size(), 4u);  // upper, lower, attack, own run
  EXPECT_EQ(panels[0]["hlines"].size(), 2u);  // ±band
  // Without an attack the panel has no attack series.
  const Section t = tube_section(inputs(false));
  EXPECT_FALSE(t.datasets.contains("reach_attack"));
  EXPECT_EQ(t.figures[0]["panels"][0]["series"].size(), 3u);
}

// reach.json is read back: a status or a row's evidence that names no verdict is refused, the field named.
TEST(TubeSection, AnUnknownVerdictIsRefusedWithItsField) {
  ReachInputs in = inputs(true);
  in.json["status"] = "maybe";
  try {
    tube_section(in);
    FAIL() << "an unknown status was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].field, "reach.json.status");
  }
  in = inputs(true);
  in.json["rows"][1]["evidence"] = "sampled";
  try {
    tube_section(in);
    FAIL() << "an unknown row evidence was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].field, "reach.json.rows[1].evidence");
  }
}

}  // namespace
}  // namespace quadcert::reports
