// reports/html/figures.h: the columns it derives and a missing run.
#include "reports/html/figures.h"

#include <gtest/gtest.h>

#include "common/errors.h"
#include "tests/reports/html/report_fixture.h"

namespace quadcert::reports {
namespace {

TEST(ReportFigures, DerivedColumnsAreTheirKnownValues) {
  // err_<angle> = angle − angle_d; rate_<col> = the slope of each segment, held at its start, the
  // last sample repeating the last slope: d = 0, 2, 2, 5 at t = 0, 1, 2, 3 → slopes 2, 0, 3, 3.
  auto f = testing::synthetic_run();
  f["worst_case.json"] = R"({"objective": 1, "class": {}, "starts": []})";
  f["worst_disturbance.csv"] = "t,d_p,d_q,d_r\n0,0,0,0\n1,2,0,0\n2,2,0,0\n3,5,0,0\n";
  const RunInputs in = parse_run_inputs(f, "run");
  Figures F(in);
  const auto r = F.ref("w", "worst_disturbance.csv", "rate_d_p");
  EXPECT_EQ(r["ds"], "w");
  EXPECT_EQ(F.datasets()["w"]["columns"]["rate_d_p"], nlohmann::json::array({2.0, 0.0, 3.0, 3.0}));
  EXPECT_EQ(F.datasets()["w"]["t"], nlohmann::json::array({0.0, 1.0, 2.0, 3.0}));
  EXPECT_THROW(F.ref("x", "nothing.csv", "d_p"), InputError);
}

TEST(ReportFigures, MissingRunIsAnInputError) {
  auto f = testing::synthetic_run();
  auto s = nlohmann::json::parse(f["summary.json"]);
  s["runs"].erase(s["runs"].begin() + 4);  // no CCFNTSM
  f["summary.json"] = s.dump();
  const RunInputs in = parse_run_inputs(f, "run");
  Figures F(in);
  EXPECT_THROW(F.run("s2_ccfntsm"), InputError);
  EXPECT_NO_THROW(F.run("s2_fdoacm"));
}

}  // namespace
}  // namespace quadcert::reports
