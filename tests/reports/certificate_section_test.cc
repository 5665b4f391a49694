// reports/certificate_section.h: one table row per check, vacuous rows marked, "not run" without a certificate.
#include "reports/certificate_section.h"

#include <gtest/gtest.h>

#include "model/errors.h"
#include "reports/html_report.h"
#include "report_fixture.h"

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

}  // namespace
}  // namespace quadcert::reports
