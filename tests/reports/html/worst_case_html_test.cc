// reports/html/worst_case_html.h: the verdict against random search (win, loss, tie within 1 %), a class
// that breaks Assumption 1, an inconclusive search, and the figure's panels.
#include "reports/html/worst_case_html.h"

#include <gtest/gtest.h>

#include "common/errors.h"
#include "tests/reports/html/report_fixture.h"
#include "reports/html/section.h"

namespace quadcert::reports {
namespace {

/// The section's HTML and the figure it adds.
std::string section(const FileTexts& f) {
  const RunInputs in = parse_run_inputs(f, "run");
  Figures F(in);
  std::string h = worst_case_section(in, F);
  for (const auto& fig : F.figures()) h += figure_html(fig);
  return h;
}

TEST(WorstCaseSection, NotRunWithoutWorstCaseJson) {
  EXPECT_NE(section(testing::synthetic_run()).find("id=\"worst-case-not-run\""), std::string::npos);
}

TEST(WorstCaseSection, WorstCaseSectionWhenPresent) {
  auto f = testing::synthetic_run();
  f["worst_case.json"] = R"({"objective": 0.12, "objective_true": 0.1201, "confirmed": true, "objective_name": "peak_error",
    "objective_unit": "rad", "sense": "maximise", "ipopt_status": "SUCCESS", "iterations": 17, "simulations": 40,
    "random_search_best": 0.1, "random_search_simulations": 40, "winner": 0,
    "class": {"knots": 3, "D": [10, 10, 10], "rate": [6.28, 6.28, 6.28], "steps": 0, "breaks_assumption1": false},
    "starts": [{"index": 0, "kind": "bang_bang", "sample": 2, "start_objective": 0.09, "objective": 0.12,
                "status": "SUCCESS", "iterations": 17, "progress": [0.09, 0.11, 0.12]}]})";
  f["worst_disturbance.csv"] = "t,d_p,d_q,d_r\n0,1,2,3\n1,2,3,4\n2,0,0,0\n";
  std::string h = section(f);
  EXPECT_EQ(h.find("id=\"worst-case-not-run\""), std::string::npos);
  EXPECT_NE(h.find("SUCCESS"), std::string::npos);
  EXPECT_NE(h.find("data-panel=\"worst_d\""), std::string::npos);
  EXPECT_NE(h.find("data-panel=\"worst_rate\""), std::string::npos);
  EXPECT_NE(h.find("data-panel=\"worst_progress\""), std::string::npos);
  EXPECT_NE(h.find("Ipopt beats random search by 20 %"), std::string::npos);  // (0.12 − 0.1)/0.1
  EXPECT_NE(h.find("of Assumption 1"), std::string::npos);
  // A worse Ipopt result is said as plainly, and a class with steps is flagged.
  auto w = nlohmann::json::parse(f["worst_case.json"]);
  w["objective"] = 0.08;
  w["class"]["steps"] = 2;
  w["class"]["step_height"] = {1, 1, 1};
  w["class"]["breaks_assumption1"] = true;
  f["worst_case.json"] = w.dump();
  h = section(f);
  EXPECT_NE(h.find("random search beats Ipopt by 20 %"), std::string::npos);
  EXPECT_NE(h.find("BREAKS Assumption 1"), std::string::npos);
  w["objective"] = 0.1005;  // within 1 % of the random search: a tie, not a win
  f["worst_case.json"] = w.dump();
  h = section(f);
  EXPECT_NE(h.find("a tie with random search (Ipopt +0.5 %)"), std::string::npos);
  w["objective"] = 0.1 * 1.00007;  // +0.007 %: the JSON's ipopt_vs_random_search says "tie" by the same rule
  f["worst_case.json"] = w.dump();
  h = section(f);
  EXPECT_NE(h.find("a tie with random search (Ipopt +0.007 %)"), std::string::npos);
  EXPECT_EQ(h.find("Ipopt beats random search"), std::string::npos);
}

// A search in which no start succeeded: the section says "inconclusive" and why, not "confirmed".
TEST(WorstCaseSection, WorstCaseInconclusiveVerdictAndReason) {
  auto f = testing::synthetic_run();
  f["worst_case.json"] = R"JSON({"objective": 0.09, "objective_true": 0.09, "confirmed": false, "verdict": "inconclusive",
    "inconclusive_reason": "no start succeeded (Maximum_CpuTime_Exceeded)", "objective_name": "peak_error",
    "objective_unit": "rad", "sense": "maximise", "ipopt_status": "Maximum_CpuTime_Exceeded",
    "ipopt_status_message": "Ipopt reached its CPU-time limit (max_cpu_time) before converging; the point is not an optimum.",
    "iterations": 0, "simulations": 4, "random_search_best": 0.1, "random_search_simulations": 4, "winner": 0,
    "class": {"knots": 3, "D": [10, 10, 10], "rate": [6.28, 6.28, 6.28], "steps": 0, "breaks_assumption1": false},
    "starts": [{"index": 0, "kind": "bang_bang", "sample": 2, "start_objective": 0.09, "objective": 0.09,
                "status": "Maximum_CpuTime_Exceeded", "status_message": "Ipopt reached its CPU-time limit.",
                "iterations": 0, "progress": [0.09]}]})JSON";
  f["worst_disturbance.csv"] = "t,d_p,d_q,d_r\n0,1,2,3\n1,2,3,4\n2,0,0,0\n";
  const std::string h = section(f);
  EXPECT_NE(h.find("id=\"worst-case-inconclusive\">verdict: INCONCLUSIVE</span> (no start succeeded (Maximum_CpuTime_Exceeded))"),
            std::string::npos);
  EXPECT_EQ(h.find("<span class=\"badge holds\">confirmed</span>"), std::string::npos);
  EXPECT_NE(h.find("Maximum_CpuTime_Exceeded — Ipopt reached its CPU-time limit (max_cpu_time)"), std::string::npos);
}

}  // namespace
}  // namespace quadcert::reports
