// reports/html/sweep_html.h and reports/html/sweep_inputs.h from hand-written sweep directories
// (sweep_fixture.h): the summary, the probability table (the file's interval beside the one
// recomputed here), one heat-map cell per grid point with the failed point marked, the line
// plots of a one-parameter grid with the timed-out point marked, the Monte Carlo histograms
// (every point with a value in one bin, the others counted), every string escaped. Also the CSV
// reading sweep.csv needs (quoted fields, empty cells, true/false). The refusals of
// reports/html/sweep_inputs.h are in sweep_inputs_test.cc.
#include "reports/html/sweep_html.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/errors.h"
#include "reports/html/page.h"
#include "reports/html/sweep_inputs.h"
#include "reports/html/web_assets.h"
#include "tests/reports/html/sweep_fixture.h"

namespace quadcert::reports {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

SweepInputs parse(const FileTexts& f) { return parse_sweep_inputs(f.at("sweep.json"), f.at("sweep.csv"), "run"); }

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

/// The text from the first `open` to the next `close` after it ("" when absent).
std::string between(const std::string& s, const std::string& open, const std::string& close, std::size_t from = 0) {
  const auto a = s.find(open, from);
  if (a == std::string::npos) return "";
  const auto b = s.find(close, a);
  return s.substr(a, b == std::string::npos ? std::string::npos : b + close.size() - a);
}

TEST(SweepCsv, QuotedFieldsEmptyCellsAndBooleans) {
  const std::string text =
      "index,status,message,a,b\n"
      "0,ok,,1.5,true\n"
      "1,failed,\"x, \"\"y\"\"\nsecond line\",,false\n";
  const auto t = CsvTable::parse(text, "t.csv", {.text_columns = {"status", "message"}, .empty_is_nan = true, .booleans = true, .quoted = true});
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.text_column("message")[0], "");
  EXPECT_EQ(t.text_column("message")[1], "x, \"y\"\nsecond line");
  EXPECT_EQ(t.column("a")[0], 1.5);
  EXPECT_TRUE(std::isnan(t.column("a")[1]));
  EXPECT_EQ(t.column("b")[0], 1.0);
  EXPECT_EQ(t.column("b")[1], 0.0);
  // without the options the same file is refused (the other readers stay strict)
  EXPECT_THROW(CsvTable::parse(text, "t.csv", {.text_columns = {"status", "message"}}), InputError);
  // an unterminated quote is a truncated file
  EXPECT_THROW(CsvTable::parse("a,m\n1,\"open\n", "t.csv", {.text_columns = {"m"}, .quoted = true}), InputError);
  EXPECT_THROW(CsvTable::parse("a,m\n1,\"x\"y\n", "t.csv", {.text_columns = {"m"}, .quoted = true}), InputError);
}

TEST(SweepSection, TwoParameterGridHasOneHeatMapCellPerPointAndMarksTheFailedOne) {
  const auto in = parse(testing::sweep_grid_2d());
  const Section s = sweep_section(in);
  const std::string& h = s.html;
  EXPECT_EQ(s.id, "sweep");
  EXPECT_THAT(h, HasSubstr("<section id=\"sweep\">"));
  EXPECT_THAT(h, HasSubstr("<table class=\"sweep-summary\">"));
  EXPECT_THAT(h, HasSubstr("<span class=\"status ok\">5 ok</span>, <span class=\"status failed\">1 failed</span>, "
                           "<span class=\"status timeout\">0 timeout</span>, <span class=\"status invalid\">0 invalid</span>"));
  EXPECT_THAT(h, HasSubstr("<td>1 × 2</td>"));  // ranks × jobs
  EXPECT_THAT(h, HasSubstr("<table class=\"sweep-params\">"));
  EXPECT_THAT(h, HasSubstr("<td>2, 5, 8</td>"));
  EXPECT_THAT(h, HasSubstr("<table class=\"sweep-worst\">"));
  // three quantities → three heat maps of 3 × 2 cells; the failed point (C1 = 5, J = 0.02) in each
  EXPECT_EQ(count(h, "<figure class=\"heatmap\""), 3u);
  for (const char* q : {"settling_time_p", "ise_p", "spec_pass"}) {
    const std::string fig = between(h, std::string("<figure class=\"heatmap\" data-quantity=\"") + q + "\"", "</figure>");
    ASSERT_FALSE(fig.empty()) << q;
    EXPECT_EQ(count(fig, "<td class=\"cell "), 6u) << q;
    EXPECT_EQ(count(fig, "<td class=\"cell ok\""), 5u) << q;
    EXPECT_EQ(count(fig, "<td class=\"cell failed\""), 1u) << q;
    // the top row is the larger J: its cells are x = 2, 5 (failed), 8
    const std::string top = between(fig, "<tr>", "</tr>");
    EXPECT_EQ(count(top, "<td class=\"cell "), 3u);
    const auto failed_at = top.find("cell failed");
    ASSERT_NE(failed_at, std::string::npos) << "the failed point is not in the top row";
    EXPECT_EQ(count(top.substr(0, failed_at), "<td class=\"cell "), 1u) << "the failed point is not the middle column";
    EXPECT_THAT(top, HasSubstr("title=\"controller.C1[0] = 2, plant.J[2] = 0.02"));
  }
  // settling_time_p at point 0 (C1 = 2, J = 0.01) is 0.1·2 + 100·0.01 = 1.2, the scale's minimum (lightest)
  const std::string st = between(h, "<figure class=\"heatmap\" data-quantity=\"settling_time_p\"", "</figure>");
  EXPECT_THAT(st, HasSubstr("style=\"background:#ffffd9;color:#000\" title=\"controller.C1[0] = 2, plant.J[2] = 0.01: 1.2\">1.2</td>"));
  EXPECT_THAT(st, HasSubstr("colour from 1.2 (light) to 2.8 (dark)"));
  // the failed point is listed with its message, escaped everywhere
  EXPECT_THAT(h, HasSubstr("<h3>Points without a result (1)</h3>"));
  EXPECT_THAT(h, HasSubstr(html_escape(testing::kFailedMessage)));
  EXPECT_EQ(h.find("<b>x</b>"), std::string::npos);
  EXPECT_THAT(h, HasSubstr("<p class=\"note\">No probabilities"));
  EXPECT_EQ(h.find("<figure class=\"histogram"), std::string::npos);  // a grid: no histograms
}

TEST(SweepSection, AnInfiniteValueIsMarkedAndLeftOffTheColourScale) {
  auto f = testing::sweep_grid_2d();
  const std::string csv = std::regex_replace(f.at("sweep.csv"), std::regex(",ok,,2.8,"), ",ok,,inf,");  // point 5
  ASSERT_NE(csv, f.at("sweep.csv"));
  const Section s = sweep_section(parse_sweep_inputs(f.at("sweep.json"), csv, "run"));
  const std::string st = between(s.html, "<figure class=\"heatmap\" data-quantity=\"settling_time_p\"", "</figure>");
  EXPECT_EQ(count(st, "<td class=\"cell ok infinite\""), 1u);
  EXPECT_THAT(st, HasSubstr("colour from 1.2 (light) to 2.2 (dark)"));  // the largest finite value
}

TEST(SweepSection, AWideGridKeepsTheValuesInTheTitlesOnly) {
  // 20 × 2 grid (more than 16 columns): every cell is drawn, its number only in its title
  json j = json::parse(testing::sweep_grid_2d().at("sweep.json"));
  json xs = json::array();
  std::string csv = "index,controller.C1[0],plant.J[2],status,message,settling_time_p,ise_p,spec_pass\n";
  for (int i = 0; i < 40; ++i) {
    if (i < 20) xs.push_back(1 + i);
    csv += fmt::format("{},{},{},ok,,{},{},1\n", i, 1 + i % 20, i < 20 ? 0.01 : 0.02, 0.5 + i, 1e-3 * i);
  }
  j["design"]["params"][0]["values"] = xs;
  j["design"]["points"] = 40;
  j["counts"] = {{"ok", 40}, {"failed", 0}, {"timeout", 0}, {"invalid", 0}};
  const Section s = sweep_section(parse_sweep_inputs(j.dump(), csv, "run"));
  const std::string st = between(s.html, "<figure class=\"heatmap\" data-quantity=\"settling_time_p\"", "</figure>");
  EXPECT_EQ(count(st, "<td class=\"cell ok\""), 40u);
  EXPECT_EQ(count(st, "\"></td>"), 40u);
  EXPECT_THAT(st, HasSubstr("title=\"controller.C1[0] = 20, plant.J[2] = 0.02: 39.5\"></td>"));
}

TEST(SweepSection, OneParameterGridPlotsEachQuantityAndMarksTheTimeout) {
  const Section s = sweep_section(parse(testing::sweep_grid_1d()));
  ASSERT_EQ(s.figures.size(), 1u);
  const json& fig = s.figures[0];
  ASSERT_EQ(fig["panels"].size(), 3u);
  for (const auto& p : fig["panels"]) {
    ASSERT_EQ(p["vlines"].size(), 1u);
    EXPECT_EQ(p["vlines"][0]["x"], 5.0);  // point 2: C1 = 2 + 1.5·2
    EXPECT_EQ(p["vlines"][0]["label"], "timeout");
  }
  const json& ds = s.datasets["sweep_1d"];
  EXPECT_EQ(ds["t"], json({2, 3.5, 5, 6.5, 8}));
  EXPECT_TRUE(ds["columns"]["settling_time_p"][2].is_null());  // the timeout: a gap, not a value
  EXPECT_EQ(ds["columns"]["settling_time_p"][0], 1.5);         // 3 / 2
  EXPECT_THAT(s.html, HasSubstr("data-panel=\"sweep-1d-ise_p\""));
  EXPECT_THAT(s.html, HasSubstr("per-point time limit 10 s"));
}

TEST(SweepSection, MonteCarloHasAHistogramPerQuantityAndTheProbabilities) {
  const auto files = testing::sweep_monte_carlo();
  const Section s = sweep_section(parse(files));
  const std::string& h = s.html;
  EXPECT_EQ(count(h, "<figure class=\"histogram\""), 3u);
  std::regex bin("<title>\\[[^\\]]*\\]: ([0-9]+)</title>");
  for (const auto& [q, drawn] : std::vector<std::pair<std::string, int>>{{"settling_time_p", 18}, {"ise_p", 17}, {"spec_pass", 18}}) {
    const std::string fig = between(h, "<figure class=\"histogram\" data-quantity=\"" + q + "\"", "</figure>");
    ASSERT_FALSE(fig.empty()) << q;
    EXPECT_THAT(fig, HasSubstr("data-drawn=\"" + std::to_string(drawn) + "\" data-no-result=\"2\"")) << q;
    int sum = 0;
    for (std::sregex_iterator it(fig.begin(), fig.end(), bin), end; it != end; ++it) sum += std::stoi((*it)[1]);
    EXPECT_EQ(sum, drawn) << q << ": every value drawn is in exactly one bin";
    EXPECT_THAT(fig, HasSubstr(std::to_string(drawn) + " of 20 points drawn; 2 without a result (failed, timeout, invalid), " +
                               std::to_string(18 - drawn) + " with no finite value")) << q;
  }
  // √18 → 5 bins for settling_time_p (0.5 + 0.05 i over 18 points)
  EXPECT_EQ(count(between(h, "data-quantity=\"settling_time_p\"", "</figure>"), "<rect class=\"bin\""), 5u);
  // the probability: 14 of 18, the file's interval and the same recomputed (no mismatch)
  const auto ci = analysis::clopper_pearson(14, 18);
  const std::string row = between(h, "<tr data-event=\"spec_pass\"", "</tr>");
  ASSERT_FALSE(row.empty());
  EXPECT_THAT(row, HasSubstr("<td class=\"num\">14 / 18</td>"));
  EXPECT_THAT(row, HasSubstr(fmt::format("[{}, {}]", cell_number(ci.lo), cell_number(ci.hi))));
  EXPECT_EQ(count(row, fmt::format("[{}, {}]", cell_number(ci.lo), cell_number(ci.hi))), 2u);  // file's, recomputed
  EXPECT_EQ(row.find("mismatch"), std::string::npos);
  EXPECT_THAT(h, HasSubstr("fewer trials than the 20 points"));
  EXPECT_THAT(h, HasSubstr("plant.J[2] = -1, must be &gt; 0"));  // the invalid point's quoted message
  EXPECT_EQ(h.find("<figure class=\"heatmap\""), std::string::npos);

  // an interval in the file that is not Clopper–Pearson's is marked
  json j = json::parse(files.at("sweep.json"));
  j["probabilities"][0]["ci95"] = {0.5, 0.9};
  const Section bad = sweep_section(parse_sweep_inputs(j.dump(), files.at("sweep.csv"), "run"));
  EXPECT_THAT(between(bad.html, "<tr data-event=\"spec_pass\"", "</tr>"), HasSubstr("class=\"mismatch\""));
  EXPECT_THAT(bad.html, HasSubstr("differs from the file's"));
}

TEST(SweepSection, TheReportPageOfASweepDirectory) {
  ASSERT_TRUE(web::available()) << "reports/web/node_modules was missing when cmake ran";
  FileTexts files = testing::sweep_grid_2d();
  files["run.json"] = testing::sweep_manifest();
  const RunInputs in = parse_run_inputs(files, "run");
  ASSERT_TRUE(in.sweep.has_value());
  EXPECT_EQ(in.command, "sweep");
  const std::string page = render_report_html(in);
  EXPECT_THAT(page, HasSubstr("<a href=\"#sweep\">Sweep</a>"));
  EXPECT_THAT(page, HasSubstr("<section id=\"sweep\">"));
  EXPECT_EQ(count(page, "<td class=\"cell failed\""), 3u);
  files.erase("sweep.csv");  // run.json lists it
  EXPECT_THROW(parse_run_inputs(files, "run"), InputError);
}

TEST(SweepSection, TheBrowserTestsFixtureIsTheOneParameterGrid) {
  // tests/data/sweep_1d (opened in Chromium by reports.browser_sweep) holds sweep_grid_1d's texts
  FileTexts f = testing::sweep_grid_1d();
  f["run.json"] = testing::sweep_manifest();
  for (const auto& [name, text] : f) {
    std::ifstream in(std::filesystem::path(QUADCERT_SOURCE_DIR) / "tests/data/sweep_1d" / name, std::ios::binary);
    ASSERT_TRUE(in) << name;
    std::ostringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(ss.str(), text) << name << " differs from sweep_fixture.h: regenerate it";
  }
}

}  // namespace
}  // namespace quadcert::reports
