#include "reports/html/page.h"

#include <gtest/gtest.h>

#include <regex>

#include "common/errors.h"
#include "reports/html/web_assets.h"
#include "tests/reports/html/report_fixture.h"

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

TEST(HtmlReport, PageHeaderCountsVacuousRequiredRows) {
  auto f = testing::synthetic_run();
  const auto c = testing::vacuous_certificate();
  f["certificate_paper_s2.json"] = c.dump();
  EXPECT_NE(page(f).find("2 required condition(s) hold trivially (start inside the target)"), std::string::npos);
}

}  // namespace
}  // namespace quadcert::reports
