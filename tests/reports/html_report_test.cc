#include "reports/html_report.h"

#include <gtest/gtest.h>

#include <regex>

#include "model/errors.h"
#include "reports/web_assets.h"
#include "report_fixture.h"

namespace quadcert::reports {
namespace {

std::string page(const FileTexts& f) { return render_report_html(parse_run_inputs(f, "run")); }

/// The page with every <script ...>body</script> body removed (tags kept). Done by hand: a
/// std::regex such as <script[^>]*>[\s\S]*?</script> recurses once per character matched in
/// libstdc++ and overflows the stack on the ~700 KB inlined bundle (the former SEGFAULT here).
std::string without_script_bodies(const std::string& h) {
  std::string out;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t open = h.find("<script", pos);
    if (open == std::string::npos) break;
    const std::size_t gt = h.find('>', open);
    if (gt == std::string::npos) break;
    out.append(h, pos, gt + 1 - pos);
    const std::size_t close = h.find("</script>", gt);
    if (close == std::string::npos) {  // unterminated: drop the rest, the check below sees no body
      pos = h.size();
      break;
    }
    pos = close;
  }
  out.append(h, pos, std::string::npos);
  return out;
}

TEST(HtmlReport, BuiltWithTheFrontEndBundle) {
  ASSERT_TRUE(web::available()) << "reports/web/node_modules was missing when cmake ran: (cd reports/web && npm ci)";
  EXPECT_NE(web::script().find("uPlot"), std::string_view::npos);
  EXPECT_NE(web::script().find("katex"), std::string_view::npos);
  EXPECT_NE(web::stylesheet().find("data:font/woff2;base64,"), std::string_view::npos);
}

TEST(HtmlReport, NoNetworkResourceReference) {
  const std::string h = page(testing::synthetic_run());
  // Attributes that make a browser fetch, pointing anywhere but data: or an in-page #anchor.
  const std::regex attr(R"re(\b(src|href|action|poster|srcset|background)\s*=\s*["']?\s*(?!data:|#)[a-zA-Z/])re",
                        std::regex::icase);
  std::smatch m;
  // The bundle builds elements in JS; look at the page's own markup (everything but scripts)
  // for attributes, and at everything for url(...) and @import.
  std::string markup = without_script_bodies(h);
  EXPECT_FALSE(std::regex_search(markup, m, attr)) << "resource reference: " << m.str();
  EXPECT_EQ(markup.find("<link"), std::string::npos);
  EXPECT_EQ(markup.find("<script src"), std::string::npos);
  // In the whole page (CSS and JS included): every url( is a data: URI, no @import.
  const std::regex url(R"re(url\(\s*["']?\s*(?!data:)[a-zA-Z/])re");
  EXPECT_FALSE(std::regex_search(h, m, url)) << "url() reference: " << m.str();
  EXPECT_EQ(h.find("@import"), std::string::npos);
  // And no http(s):// inside any src=/href=/url( anywhere, scripts included.
  const std::regex remote(R"re((src|href)\s*=\s*\\?["']?\s*https?://|url\(\s*["']?\s*https?://)re", std::regex::icase);
  EXPECT_FALSE(std::regex_search(h, m, remote)) << m.str();
  // The policy that makes the browser refuse any fetch.
  EXPECT_NE(h.find("Content-Security-Policy\" content=\"default-src 'none'"), std::string::npos);
}

TEST(HtmlReport, TheRegexesWouldCatchAReference) {
  // The checks above are only worth something if they fire on a real reference.
  const std::regex attr(R"re(\b(src|href|action|poster|srcset|background)\s*=\s*["']?\s*(?!data:|#)[a-zA-Z/])re",
                        std::regex::icase);
  EXPECT_TRUE(std::regex_search(std::string("<img src=\"https://x/y.png\">"), attr));
  EXPECT_TRUE(std::regex_search(std::string("<a href='//cdn/x'>"), attr));
  EXPECT_FALSE(std::regex_search(std::string("<a href=\"#claims\">"), attr));
  const std::regex url(R"re(url\(\s*["']?\s*(?!data:)[a-zA-Z/])re");
  EXPECT_TRUE(std::regex_search(std::string("src:url(fonts/KaTeX_Main.woff2)"), url));
  EXPECT_FALSE(std::regex_search(std::string("src:url(data:font/woff2;base64,AAAA)"), url));
}

TEST(HtmlReport, DeterministicAndSelfContained) {
  const auto f = testing::synthetic_run();
  const std::string a = page(f), b = page(f);
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("<script type=\"application/json\" id=\"qc-data\">"), std::string::npos);
  EXPECT_NE(a.find("<style>"), std::string::npos);
  // One plot container per panel of Figures 3–9 (+ the Scenario 2 torques).
  std::size_t plots = 0;
  for (std::size_t p = a.find("class=\"plot\""); p != std::string::npos; p = a.find("class=\"plot\"", p + 1)) ++plots;
  EXPECT_EQ(plots, 2u + 3 + 6 + 2 + 6 + 2 + 3 + 3);
}

TEST(HtmlReport, EscapesTextAndKeepsScriptDataInert) {
  const std::string h = page(testing::synthetic_run("<script>alert(1)</script>"));
  EXPECT_EQ(h.find("<script>alert(1)"), std::string::npos);
  EXPECT_NE(h.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  // Inside the JSON data block the label is there with '<' as \u003c.
  EXPECT_NE(h.find("\\u003cscript>alert(1)\\u003c/script>"), std::string::npos);
  EXPECT_NE(h.find("a: &lt;1&gt;"), std::string::npos);  // the config text, escaped
}

TEST(HtmlReport, CertificateTableHasOneRowPerCheck) {
  auto f = testing::synthetic_run();
  std::string h = page(f);
  EXPECT_NE(h.find("id=\"certificate-not-run\""), std::string::npos);
  EXPECT_NE(h.find("id=\"worst-case-not-run\""), std::string::npos);
  f["certificate_paper_s2.json"] = testing::synthetic_certificate(4);
  h = page(f);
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

TEST(HtmlReport, VacuousChecksAreMarked) {
  auto f = testing::synthetic_run();
  auto c = nlohmann::json::parse(testing::synthetic_certificate(3));
  c["checks"][0]["holds"] = true;
  c["checks"][0]["note"] = "bound 0 s; VACUOUS: the initial state is already inside the residual set";
  c["checks"][1]["vacuous"] = true;
  f["certificate_paper_s2.json"] = c.dump();
  const std::string h = page(f);
  EXPECT_TRUE(check_is_vacuous(c["checks"][0]));
  EXPECT_TRUE(check_is_vacuous(c["checks"][1]));
  EXPECT_FALSE(check_is_vacuous(c["checks"][2]));
  std::size_t marked = 0;
  for (std::size_t p = h.find("<tr class=\"required vacuous\">"); p != std::string::npos;
       p = h.find("<tr class=\"required vacuous\">", p + 1))
    ++marked;
  EXPECT_EQ(marked, 2u);
  EXPECT_NE(h.find("2 required condition(s) hold only vacuously"), std::string::npos);  // in the page header
}

TEST(HtmlReport, WorstCaseSectionWhenPresent) {
  auto f = testing::synthetic_run();
  f["worst_case.json"] = R"({"objective": 0.12, "objective_true": 0.1201, "confirmed": true, "objective_name": "peak_error",
    "objective_unit": "rad", "sense": "maximise", "ipopt_status": "SUCCESS", "iterations": 17, "simulations": 40,
    "random_search_best": 0.1, "random_search_simulations": 40, "winner": 0,
    "class": {"knots": 3, "D": [10, 10, 10], "rate": [6.28, 6.28, 6.28], "steps": 0, "breaks_assumption1": false},
    "starts": [{"index": 0, "kind": "bang_bang", "sample": 2, "start_objective": 0.09, "objective": 0.12,
                "status": "SUCCESS", "iterations": 17, "progress": [0.09, 0.11, 0.12]}]})";
  f["worst_disturbance.csv"] = "t,d_p,d_q,d_r\n0,1,2,3\n1,2,3,4\n2,0,0,0\n";
  std::string h = page(f);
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
  h = page(f);
  EXPECT_NE(h.find("random search beats Ipopt by 20 %"), std::string::npos);
  EXPECT_NE(h.find("BREAKS Assumption 1"), std::string::npos);
  w["objective"] = 0.1005;  // within 1 % of the random search: a tie, not a win
  f["worst_case.json"] = w.dump();
  h = page(f);
  EXPECT_NE(h.find("a tie with random search (Ipopt +0.5 %)"), std::string::npos);
  w["objective"] = 0.1 * 1.00007;  // +0.007 %: the JSON's ipopt_vs_random_search says "tie" by the same rule
  f["worst_case.json"] = w.dump();
  h = page(f);
  EXPECT_NE(h.find("a tie with random search (Ipopt +0.007 %)"), std::string::npos);
  EXPECT_EQ(h.find("Ipopt beats random search"), std::string::npos);
}

// A search in which no start succeeded: the section says "inconclusive" and why, not "confirmed".
TEST(HtmlReport, WorstCaseInconclusiveVerdictAndReason) {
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
  const std::string h = page(f);
  EXPECT_NE(h.find("id=\"worst-case-inconclusive\">verdict: INCONCLUSIVE</span> (no start succeeded (Maximum_CpuTime_Exceeded))"),
            std::string::npos);
  EXPECT_EQ(h.find("<span class=\"badge holds\">confirmed</span>"), std::string::npos);
  EXPECT_NE(h.find("Maximum_CpuTime_Exceeded — Ipopt reached its CPU-time limit (max_cpu_time)"), std::string::npos);
}

TEST(HtmlReport, MissingRunIsAnInputError) {
  auto f = testing::synthetic_run();
  auto s = nlohmann::json::parse(f["summary.json"]);
  s["runs"].erase(s["runs"].begin() + 4);  // no CCFNTSM
  f["summary.json"] = s.dump();
  EXPECT_THROW(page(f), InputError);
}

}  // namespace
}  // namespace quadcert::reports
