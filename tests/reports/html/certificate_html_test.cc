// reports/html/certificate_html.h: one table row per check, vacuous rows marked, "not run" without a certificate.
#include "reports/html/certificate_html.h"

#include <gtest/gtest.h>

#include "common/errors.h"
#include "reports/formats/certificate_json.h"
#include "reports/html/page.h"
#include "tests/reports/html/report_fixture.h"

namespace quadcert::reports {
namespace {

TEST(CertificateSection, CertificateTableHasOneRowPerCheck) {
  auto f = testing::synthetic_run();
  std::string h = certificate_section(parse_run_inputs(f, "run"));
  EXPECT_NE(h.find("id=\"certificate-not-run\""), std::string::npos);
  f["certificate_paper_s2.json"] = testing::synthetic_certificate(4);
  h = certificate_section(parse_run_inputs(f, "run"));
  EXPECT_EQ(h.find("id=\"certificate-not-run\""), std::string::npos);
  const auto start = h.find("<table class=\"certificate\">");
  ASSERT_NE(start, std::string::npos);
  const auto end = h.find("</table>", start);
  const std::string table = h.substr(start, end - start);
  std::size_t rows = 0;
  for (std::size_t p = table.find("<tr class="); p != std::string::npos; p = table.find("<tr class=", p + 1)) ++rows;
  EXPECT_EQ(rows, 4u);
  EXPECT_EQ(table.find("vacuous"), std::string::npos);  // no check of the synthetic certificate is vacuous
  EXPECT_NE(table.find("data-tex=\"h_1 = \\min\\{2c_1"), std::string::npos);
  EXPECT_NE(h.find("a required condition fails"), std::string::npos);  // checks 1..3 fail and are required
  // how the required rows know it, from the rows themselves (the synthetic ones carry no
  // evidence: "computed", the default)
  EXPECT_NE(h.find("<b>Evidence:</b> required rows: "), std::string::npos);
  EXPECT_NE(h.find("computed (evaluated in floating point) of "), std::string::npos);
  EXPECT_NE(h.find("NOT all proved"), std::string::npos);
}

// certify prints each failing required row's hint; the report shows it too.
TEST(CertificateSection, AFailingRowShowsItsHint) {
  auto f = testing::synthetic_run();
  auto c = nlohmann::json::parse(testing::synthetic_certificate(3));
  c["checks"][1]["hint"] = {{"text", "raise plant.u_max[p] <by 0.1>"}, {"margin_unit", "N·m"}, {"terms", nlohmann::json::array()}};
  f["certificate_paper_s2.json"] = c.dump();
  const std::string h = certificate_section(parse_run_inputs(f, "run"));
  EXPECT_NE(h.find("<span class=\"hint\"><b>hint:</b> raise plant.u_max[p] &lt;by 0.1&gt;</span>"), std::string::npos) << h;
  std::size_t n = 0;
  for (std::size_t p = h.find("<b>hint:</b>"); p != std::string::npos; p = h.find("<b>hint:</b>", p + 1)) ++n;
  EXPECT_EQ(n, 1u);  // the rows without one show nothing
}

TEST(CertificateSection, VacuousChecksAreMarked) {
  auto f = testing::synthetic_run();
  const auto c = testing::vacuous_certificate();
  f["certificate_paper_s2.json"] = c.dump();
  const std::string h = certificate_section(parse_run_inputs(f, "run"));
  EXPECT_TRUE(check_is_vacuous(c["checks"][0]));
  EXPECT_TRUE(check_is_vacuous(c["checks"][1]));
  EXPECT_FALSE(check_is_vacuous(c["checks"][2]));
  std::size_t marked = 0;
  for (std::size_t p = h.find("<tr class=\"required vacuous\">"); p != std::string::npos;
       p = h.find("<tr class=\"required vacuous\">", p + 1))
    ++marked;
  EXPECT_EQ(marked, 2u);
}

nlohmann::json series_entry(const std::string& id, const std::string& ch, std::vector<double> bt,
                            std::vector<double> bv, std::vector<double> st, std::vector<double> sv) {
  proofs::BoundSeries s;
  s.check_id = id;
  s.channel = ch;
  s.title = "plot of " + id;
  s.y_label = "V";
  s.premise = "the premise <of the row>";
  s.evidence = proofs::CheckEvidence::kSampled;
  s.bound_t = std::move(bt);
  s.bound_v = std::move(bv);
  s.sim_t = std::move(st);
  s.sim_v = std::move(sv);
  return series_json({s})[0];
}

std::size_t count(const std::string& h, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = h.find(what); p != std::string::npos; p = h.find(what, p + 1)) ++n;
  return n;
}

// One <svg> per series of the certificate (the envelope as a staircase path, the simulation as a
// polyline, the row's ratio in the caption), none without series.
TEST(CertificateSection, OneSvgPlotPerSeries) {
  auto f = testing::synthetic_run();
  auto c = nlohmann::json::parse(testing::synthetic_certificate(3));
  c["checks"][1]["ratio_to_simulation"] = 4.942;
  f["certificate_paper_s2.json"] = c.dump();
  std::string h = certificate_section(parse_run_inputs(f, "run"));
  EXPECT_EQ(count(h, "<svg"), 0u);  // no "series": no plot
  EXPECT_EQ(h.find("bound-plots"), std::string::npos);
  c["series"] = nlohmann::json::array();
  f["certificate_paper_s2.json"] = c.dump();
  EXPECT_EQ(count(certificate_section(parse_run_inputs(f, "run")), "<svg"), 0u);  // empty: no plot
  c["series"].push_back(series_entry("T1.h1", "p", {0, 0.1, 0.2}, {10, 1, 0.1}, {0, 0.05, 0.1, 0.3}, {10, 2, 0.5, 1e-30}));
  c["series"].push_back(series_entry("T1.h2", "p", {}, {}, {0, 1}, {1, 0.5}));
  f["certificate_paper_s2.json"] = c.dump();
  h = certificate_section(parse_run_inputs(f, "run"));
  EXPECT_EQ(count(h, "<svg"), 2u);
  EXPECT_EQ(count(h, "<figure class=\"bound-series\""), 2u);
  EXPECT_EQ(count(h, "class=\"envelope\""), 1u);  // the second has no proved level: no staircase
  EXPECT_EQ(count(h, "class=\"simulated\""), 2u);
  EXPECT_NE(h.find("data-check=\"T1.h1\" data-channel=\"p\""), std::string::npos);
  // the staircase: start at (0, 10), a horizontal then a vertical segment per step
  const auto path = h.find("class=\"envelope\" d=\"M");
  ASSERT_NE(path, std::string::npos);
  const std::string d = h.substr(path, h.find('"', path + 25) - path);
  EXPECT_EQ(count(d, " H"), 3u) << d;
  EXPECT_EQ(count(d, " V"), 2u) << d;
  EXPECT_NE(h.find("ratio bound/simulated time 4.942"), std::string::npos);  // the row T1.h1[p]
  EXPECT_NE(h.find("sampled envelope (premise: the premise &lt;of the row&gt;)"), std::string::npos);
  EXPECT_NE(h.find("simulated V(t)"), std::string::npos);
  EXPECT_NE(h.find("drawn on the bottom edge"), std::string::npos);  // 1e-30 is below the 10 decades shown
}

// A malformed series is refused when the run directory is read, with the file named.
TEST(CertificateSection, MalformedSeriesIsAnInputErrorOnReading) {
  auto f = testing::synthetic_run();
  auto c = nlohmann::json::parse(testing::synthetic_certificate(1));
  c["series"] = nlohmann::json::array({series_entry("T1.h0", "p", {0}, {1}, {0}, {1})});
  c["series"][0]["bound"]["v"] = nlohmann::json::array();
  f["certificate_paper_s2.json"] = c.dump();
  try {
    (void)parse_run_inputs(f, "run");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("certificate_paper_s2.json.series[0].bound"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace quadcert::reports
