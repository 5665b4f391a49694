// reports/html/tune_html.h: the tune section shows the numbers of the result (objective, gains,
// constraints, required certificate rows, ISE and peak |u|), marks what fails, escapes every
// text, and plots before and after on the same panels — or says that there is nothing to plot.
#include "reports/html/tune_html.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.h"
#include "tests/reports/html/tune_fixture.h"

namespace quadcert::reports {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TuneTrajectory decaying(double scale, std::size_t n = 50) {
  TuneTrajectory tr;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 0.01 * static_cast<double>(i);
    tr.t.push_back(t);
    for (int j = 0; j < 3; ++j) {
      tr.error[j].push_back(scale * std::exp(-t) * (j + 1));
      tr.u[j].push_back(0.1 * scale * std::cos(t));
    }
  }
  return tr;
}

TuneTrajectories both() {
  TuneTrajectories t;
  t.run = "FDOACM <first>";
  t.before = decaying(0.3);
  t.after = decaying(0.1);
  t.u_max = {0.5, 0.5, 0.5};
  return t;
}

/// The text of the <tr> that contains `needle` (empty when none does).
std::string row_with(const std::string& h, const std::string& needle) {
  const auto at = h.find(needle);
  if (at == std::string::npos) return "";
  const auto b = h.rfind("<tr", at), e = h.find("</tr>", at);
  return h.substr(b, e - b);
}

TEST(TuneSection, ShowsTheNumbersOfTheResult) {
  const Section S = tune_section(testing::filled_tune_result(), both());
  const std::string& h = S.html;
  EXPECT_EQ(S.id, "tune");
  EXPECT_THAT(h, HasSubstr("<section id=\"tune\">"));
  EXPECT_THAT(h, HasSubstr("badge holds\">tuned"));
  EXPECT_THAT(h, HasSubstr("margin: -0.25 → 0.0731"));
  EXPECT_THAT(h, HasSubstr("Ipopt (exact AD gradients, L-BFGS Hessian) multi-start + outer re-certification; random search on the same "
                           "budget: best 0.0412 in 94 evaluations"));
  EXPECT_THAT(h, HasSubstr("2 starts, 1 feasible, 94 evaluations; Stage 2: 2 trials"));
  EXPECT_THAT(h, HasSubstr("12.5 s"));
  // gains: path, bounds, before, after, change
  const std::string c1 = row_with(h, "<code>controller.C1</code>");
  EXPECT_THAT(c1, HasSubstr("[0.9375, 15]"));
  EXPECT_THAT(c1, HasSubstr(">3.75<"));
  EXPECT_THAT(c1, HasSubstr(">5.125<"));
  EXPECT_THAT(c1, HasSubstr("+36.7 %"));  // (5.125 − 3.75)/3.75
  EXPECT_THAT(row_with(h, "<code>observer.k[2]</code>"), HasSubstr(">87.5<"));
  // ISE and peak |u| before and after with the ratio
  EXPECT_THAT(row_with(h, "ISE (rad²·s)"), HasSubstr("0.0123"));
  EXPECT_THAT(row_with(h, "ISE (rad²·s)"), HasSubstr("0.0189 (× 1.54)"));
  EXPECT_THAT(row_with(h, "peak |u|/u<sub>max</sub>"), HasSubstr("0.83 (× 1.36)"));
  // Stage-2 trial reasons and the starts
  EXPECT_THAT(h, HasSubstr("S.authority: peak |u| 1.04 u_max"));
  EXPECT_THAT(h, HasSubstr("Infeasible_Problem_Detected"));
}

TEST(TuneSection, MarksFailingConstraintsAndRows) {
  const std::string h = tune_section(testing::filled_tune_result(), both()).html;
  EXPECT_THAT(h, HasSubstr("2 of 4 do not hold after tuning"));  // S.authority < 0, T2s.Pi not computable
  // a verdict without a numeric margin that holds is shown as holding, not as "not computable"
  const std::string sd = row_with(h, "<code>S.sampled_data</code>");
  EXPECT_THAT(sd, Not(HasSubstr("class=\"failing\"")));
  EXPECT_THAT(sd, HasSubstr("<span class=\"badge holds\">holds</span>"));
  EXPECT_THAT(sd, Not(HasSubstr("not computable")));
  const std::string auth = row_with(h, "<code>S.authority</code>");
  EXPECT_THAT(auth, HasSubstr("class=\"failing\""));
  EXPECT_THAT(auth, HasSubstr("-0.0417 <span class=\"badge fails\">fails</span>"));
  EXPECT_THAT(auth, HasSubstr("simulated"));
  const std::string pi = row_with(h, "<code>T2s.Pi</code>");
  EXPECT_THAT(pi, HasSubstr("not computable"));
  const std::string h1 = row_with(h, "<td><code>T1s.h1</code></td><td>p</td><td>e1</td>");
  EXPECT_THAT(h1, Not(HasSubstr("class=\"failing\"")));  // holds after tuning
  EXPECT_THAT(h1, HasSubstr("-0.25 <span class=\"badge fails\">fails</span>"));  // but failed before
  // certificate: the required rows only (T2.Pi is not required), before failing, after holding
  EXPECT_THAT(h, HasSubstr("on the file's gains: <span class=\"badge fails\">not certified</span>"));
  EXPECT_THAT(h, HasSubstr("on the tuned gains: <span class=\"badge holds\">certified</span>"));
  const auto cert = h.find("tune-certificate");
  ASSERT_NE(cert, std::string::npos);
  const std::string table = h.substr(cert, h.find("</table>", cert) - cert);
  EXPECT_THAT(table, HasSubstr("<code>T1s.h1</code>"));
  EXPECT_THAT(table, HasSubstr("<code>T2s.P</code>"));
  EXPECT_THAT(table, Not(HasSubstr("<code>T2.Pi</code>")));
}

TEST(TuneSection, NotCertifiableSaysHowClose) {
  analysis::TuneResult r = testing::filled_tune_result();
  r.status = analysis::TuneResult::Status::kNotCertifiable;
  r.closest = "T1s.h1 [p] misses by 0.02";
  r.random_search_best = std::nan("");
  const std::string h = tune_section(r, both()).html;
  EXPECT_THAT(h, HasSubstr("badge fails\">not certifiable within the bounds"));
  EXPECT_THAT(h, HasSubstr("T1s.h1 [p] misses by 0.02"));
  EXPECT_THAT(h, HasSubstr("best none feasible in 94 evaluations"));
}

TEST(TuneSection, BeforeAndAfterShareTheirPanels) {
  const Section S = tune_section(testing::filled_tune_result(), both());
  ASSERT_TRUE(S.datasets.contains("tune_before"));
  ASSERT_TRUE(S.datasets.contains("tune_after"));
  EXPECT_EQ(S.datasets["tune_after"]["t"].size(), 50u);
  EXPECT_DOUBLE_EQ(S.datasets["tune_before"]["columns"]["err_theta"][0].get<double>(), 0.6);  // 0.3 · e⁰ · 2
  ASSERT_EQ(S.figures.size(), 1u);
  const auto& panels = S.figures[0]["panels"];
  ASSERT_EQ(panels.size(), 6u);  // error and torque per channel
  for (const auto& p : panels) {
    ASSERT_EQ(p["series"].size(), 2u) << p.dump();
    EXPECT_EQ(p["series"][0]["ds"], "tune_before");
    EXPECT_EQ(p["series"][1]["ds"], "tune_after");
    EXPECT_EQ(p["series"][0]["col"], p["series"][1]["col"]);  // the same quantity on the same axes
  }
  EXPECT_EQ(panels[3]["hlines"][0]["y"], 0.5);  // +u_max on the torque panels
  EXPECT_THAT(S.html, HasSubstr("data-panel=\"tune_u_p\""));
}

TEST(TuneSection, EmptyTrajectoriesAreSaid) {
  TuneTrajectories none;
  const Section S = tune_section(testing::filled_tune_result(), none);
  EXPECT_THAT(S.html, HasSubstr("id=\"tune-no-trajectories\""));
  EXPECT_TRUE(S.figures.empty());
  EXPECT_TRUE(S.datasets.empty());
  TuneTrajectories after_only = both();
  after_only.before = {};
  const Section A = tune_section(testing::filled_tune_result(), after_only);
  EXPECT_THAT(A.html, HasSubstr("id=\"tune-no-before\""));
  ASSERT_EQ(A.figures.size(), 1u);
  EXPECT_EQ(A.figures[0]["panels"][0]["series"].size(), 1u);
  TuneTrajectories bad = both();
  bad.after.u[1].pop_back();
  EXPECT_THROW((void)tune_section(testing::filled_tune_result(), bad), InputError);
}

TEST(TuneSection, EscapesEveryText) {
  analysis::TuneResult r = testing::filled_tune_result();
  r.variables[0].path = "controller.<C1>";
  r.trials[0].reason = "a & b";
  r.constraints[0].id = "<script>";  // (evidence is an enum: it carries no text to escape)
  r.certificate_before[0].id = "\"q\"";
  const std::string h = tune_section(r, both()).html;
  EXPECT_THAT(h, Not(HasSubstr("<with>")));
  EXPECT_THAT(h, HasSubstr("&lt;with&gt; margin 0.05 &amp; more"));
  EXPECT_THAT(h, HasSubstr("configs/&lt;paper_s2&gt;.yaml"));
  EXPECT_THAT(h, HasSubstr("controller.&lt;C1&gt;"));
  EXPECT_THAT(h, Not(HasSubstr("<script>")));
  EXPECT_THAT(h, HasSubstr("a &amp; b"));
  EXPECT_THAT(h, HasSubstr("&quot;q&quot;"));
  EXPECT_THAT(h, HasSubstr("FDOACM &lt;first&gt;"));
  EXPECT_THAT(h, Not(HasSubstr("<first>")));
}

}  // namespace
}  // namespace quadcert::reports
