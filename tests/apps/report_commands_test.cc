// `quadcert report RUN_DIR` on the output of every command (every run has its report):
// each command is run small, then `report`; the page must hold that command's sections with the
// numbers of its JSON, a user's own parameter file gives its own title, and a corrupt or missing
// file of the run gives exit 2 naming it, with index.html not written. The margins section comes
// from margins.json whoever wrote it: a reproduce directory holding one shows it too.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "tests/apps/test_process.h"
#include "tests/reports/html/report_fixture.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::read_file;
using testing::run_quadcert;
using testing::write_file;

const fs::path kConfigs = fs::path(QUADCERT_SOURCE_DIR) / "configs";

/// What the report prints for a table number (reports/html/section.h cell_number, the same rule
/// for the certificate and worst-case tables): %.{digits}g in [1e-3, 1e5), else %.3e.
std::string cell(double v, int digits) {
  char b[64];
  if (v != 0 && (std::abs(v) < 1e-3 || std::abs(v) >= 1e5)) std::snprintf(b, sizeof b, "%.3e", v);
  else std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

/// `page` contains `what` (the failure message shows `what`, not the megabyte page).
::testing::AssertionResult contains(const std::string& page, const std::string& what) {
  if (page.find(what) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "the page lacks: " << what;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

/// paper_s2.yaml as a user's own file: its own name and title, a 4 s horizon (the tests stay
/// short; the disturbance's first step at 2 s is inside it), plus `extra` sections.
std::string own_airframe(const std::string& extra = "") {
  // without the shipped margins: section (the margins tests append their own, smaller one)
  std::string s = testing::without_section(read_file(kConfigs / "paper_s2.yaml"), "margins");
  s = std::regex_replace(s, std::regex("\n  horizon: 10.0 "), "\n  horizon: 4.0 ");
  s = std::regex_replace(s, std::regex("\nname: paper_s2\n"), "\nname: my_airframe\n");
  s = std::regex_replace(s, std::regex("\ntitle: [^\n]*\n"), "\ntitle: \"My 1.2 kg hexa-less quad\"\n");
  if (!s.empty() && s.back() != '\n') s += '\n';
  return s + extra;
}

class ReportCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(testing::quadcert_binary())) << "build the quadcert target first";
    dir_ = testing::scratch_dir(std::string("rep_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// Writes `yaml`, runs `command CONFIG --out DIR args...` (must exit 0) and `report DIR` (must exit 0); the page.
  std::string run_and_report(const std::string& command, const std::string& yaml, const std::vector<std::string>& args = {},
                             int* exit_code = nullptr) {
    write_file(dir_ / "c.yaml", yaml);
    std::vector<std::string> a{command, (dir_ / "c.yaml").string(), "--out", out().string()};
    a.insert(a.end(), args.begin(), args.end());
    const auto r = run_quadcert(a, dir_);
    if (exit_code) *exit_code = r.exit_code;  // the caller checks it (certify: 1 = not certified)
    else EXPECT_EQ(r.exit_code, 0) << command << ": " << r.err;
    const auto rep = run_quadcert({"report", out().string()}, dir_);
    EXPECT_EQ(rep.exit_code, 0) << rep.err;
    return read_file(out() / "index.html");
  }
  json out_json(const std::string& f) { return json::parse(read_file(out() / f)); }
  fs::path out() const { return dir_ / "out"; }
  /// `report` must refuse: exit 2, one error line naming `file`, index.html not written.
  void expect_refused(const std::string& file, const std::string& what) {
    fs::remove(out() / "index.html");
    const auto r = run_quadcert({"report", out().string()}, dir_);
    EXPECT_EQ(r.exit_code, 2) << what << " was accepted: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr(file)) << what;
    EXPECT_FALSE(fs::exists(out() / "index.html")) << what << ": index.html was written";
  }
  fs::path dir_;
};

TEST_F(ReportCommands, SimulateRunHasItsTitleTrajectoriesAndMetrics) {
  const std::string h = run_and_report("simulate", own_airframe());
  const json s = out_json("summary.json");
  EXPECT_TRUE(contains(h, "<h1>My 1.2 kg hexa-less quad</h1>"));  // the user's file names the page
  EXPECT_TRUE(contains(h, "<section id=\"run\">"));
  EXPECT_TRUE(contains(h, "id=\"fig-sim\""));
  EXPECT_TRUE(contains(h, "data-panel=\"sim_u_p\""));
  // the metrics table shows summary.json's numbers
  for (const char* ch : {"p", "q", "r"})
    for (const char* k : {"iae", "peak_u_ratio"})
      EXPECT_TRUE(contains(h, "<td class=\"num\">" + cell(s["metrics"][ch][k].get<double>(), 4) + "</td>")) << ch << " " << k;
  // not a reproduce page: no paper figures, claims or "not run" notes of other commands
  EXPECT_FALSE(contains(h, "id=\"claims\""));
  EXPECT_FALSE(contains(h, "certificate-not-run"));
  EXPECT_TRUE(contains(h, "<section id=\"configuration\">"));
  EXPECT_TRUE(contains(h, s["config_sha256"].get<std::string>().substr(0, 12)));

  write_file(out() / "trajectory.csv", "t,phi\n0,");  // truncated
  expect_refused("trajectory.csv", "a truncated trajectory.csv");
  fs::remove(out() / "trajectory.csv");
  expect_refused("trajectory.csv", "a missing trajectory.csv");  // run.json lists it
}

TEST_F(ReportCommands, CertifyRunShowsVerdictEvidenceAndTheCertifiedGains) {
  int code = -1;
  const std::string h = run_and_report("certify", own_airframe("certify:\n  direct: {samples: 100, starts: 1, max_iter: 5}\n"), {}, &code);
  const json c = out_json("certificate.json");
  EXPECT_EQ(code, c["certified"].get<bool>() ? 0 : 1);
  EXPECT_TRUE(contains(h, "<h1>My 1.2 kg hexa-less quad</h1>"));
  EXPECT_EQ(count(h, "<tr class=\"required") + count(h, "<tr class=\"advisory"), c["checks"].size());
  EXPECT_TRUE(contains(h, c["certified"].get<bool>() ? "every required condition holds" : "a required condition fails"));
  std::set<std::string> evidence;
  for (const auto& k : c["checks"]) evidence.insert(k["evidence"].get<std::string>());
  for (const auto& e : evidence) EXPECT_TRUE(contains(h, "evidence: " + e));
  // the certified gains, from the parameters embedded in certificate.json
  EXPECT_TRUE(contains(h, "class=\"gains certified\""));
  const json& K1 = c["resolved_parameters"]["controller"]["K1"];
  EXPECT_TRUE(contains(h, "<td class=\"mono\">K1</td><td class=\"mono\">[" + cell(K1[0].get<double>(), 6) + ", " +
                           cell(K1[1].get<double>(), 6) + ", " + cell(K1[2].get<double>(), 6) + "]</td>"));
  EXPECT_FALSE(contains(h, "worst-case-not-run"));

  write_file(out() / "certificate.json", "{\"checks\": [1, ");
  expect_refused("certificate.json", "a corrupt certificate.json");
}

TEST_F(ReportCommands, WorstCaseRunShowsTheWorstCaseSection) {
  const std::string h = run_and_report("worst-case", read_file(kConfigs / "paper_s2.yaml"),
                                       {"--horizon", "3", "--knots", "4", "--starts", "1", "--screen", "0", "--max-iter", "1"});
  const json w = out_json("worst_case.json");
  EXPECT_TRUE(contains(h, "<section id=\"worst-case\">"));
  EXPECT_TRUE(contains(h, "<b>" + cell(w["objective"].get<double>(), 6) + " "));
  EXPECT_TRUE(contains(h, "data-panel=\"worst_d\""));
  EXPECT_FALSE(contains(h, "id=\"certificate\""));  // certify did not run here: no empty section

  write_file(out() / "worst_disturbance.csv", "t,d_p,d_q,d_r\n0,1,2\n");
  expect_refused("worst_disturbance.csv", "a ragged worst_disturbance.csv");
}

TEST_F(ReportCommands, MarginsRunShowsTableScansAttainableSetAndTorqueDistance) {
  const std::string h = run_and_report(
      "margins", own_airframe("margins:\n  margins: [torque_limit, input_delay]\n  scan_points: 4\n  jobs: 2\n"
                              "  resolution: {input_delay: 0.002}\n" +  // a coarse first-failure grid
                              read_file(kConfigs / "airframes/crazyflie21.yaml")));
  const json m = out_json("margins.json");
  EXPECT_TRUE(contains(h, "<h1>My 1.2 kg hexa-less quad</h1>"));
  ASSERT_EQ(m["margins"].size(), 2u);
  for (const auto& r : m["margins"]) {
    const std::string name = r["margin"].get<std::string>();
    const std::string row = h.substr(h.find("<tr data-margin=\"" + name + "\">"));
    const std::string tr = row.substr(0, row.find("</tr>"));
    EXPECT_TRUE(contains(tr, ">" + cell(r["value"].get<double>(), 6)));                                  // value
    EXPECT_TRUE(contains(tr, "[" + cell(r["bracket"][0].get<double>(), 6) + ", " + cell(r["bracket"][1].get<double>(), 6) + "]"));
    EXPECT_TRUE(contains(tr, "<td class=\"num\">" + std::to_string(r["simulations"].get<int>()) + "</td>"));
    EXPECT_TRUE(contains(tr, "<td>simulated</td>"));                                                     // evidence
    EXPECT_TRUE(contains(h, "data-panel=\"scan-" + name + "\""));                                        // its scan plot
  }
  // every scan point is plotted, the spec line at metric = 1 and the edge are drawn
  const std::string marker = "<script type=\"application/json\" id=\"qc-data\">";
  const auto data_at = h.find(marker);
  ASSERT_NE(data_at, std::string::npos);
  const auto data_end = h.find("</script>", data_at);
  const json data = json::parse(h.substr(data_at + marker.size(), data_end - data_at - marker.size()));
  const std::string scan = read_file(out() / "scans/torque_limit.csv");
  EXPECT_EQ(data["datasets"]["scan_torque_limit"]["t"].size(), static_cast<std::size_t>(std::count(scan.begin(), scan.end(), '\n') - 1));
  bool edge = false;
  for (const auto& f : data["figures"])
    for (const auto& p : f["panels"])
      if (p["id"] == "scan-torque_limit") {
        EXPECT_EQ(p["hlines"][0]["y"], 1.0);
        edge = p["vlines"][0]["x"] == m["margins"][0]["value"];
      }
  EXPECT_TRUE(edge) << "the found edge is marked";
  // motor level: 3 projections at full scale + 3 zoomed, each with A's outline, the u_max box and u1
  EXPECT_EQ(count(h, "<polygon class=\"attainable\""), 6u);
  EXPECT_EQ(count(h, "<rect class=\"umax-box\""), 6u);
  EXPECT_EQ(count(h, "<polyline class=\"torque\""), 6u);
  EXPECT_TRUE(contains(h, "s = <b>" + cell(m["motors"]["box_scale"].get<double>(), 4) + "</b>"));
  EXPECT_TRUE(contains(h, "not producible by these rotors"));  // Crazyflie rotors vs the paper's 0.5 N·m box
  EXPECT_TRUE(data["datasets"].contains("torque_distance"));

  const std::string good = read_file(out() / "margins.json");
  write_file(out() / "margins.json", good.substr(0, good.size() / 2));
  expect_refused("margins.json", "a truncated margins.json");
  write_file(out() / "margins.json", good);
  write_file(out() / "scans/input_delay.csv", "value,metric,pass,phase\n1,abc,1,scan\n");
  expect_refused("scans/input_delay.csv", "a corrupt scan");
  fs::remove(out() / "scans/input_delay.csv");
  expect_refused("scans/input_delay.csv", "a missing scan");
}

TEST_F(ReportCommands, RoaRunShowsCountsAndTheSlicePlot) {
  const std::string h = run_and_report("roa", own_airframe("roa:\n  samples: 64\n  slice_samples: 32\n  horizon: 4.0\n  slices:\n"
                                                           "    - {name: roll, x: e_phi, y: p, x_range: [-1, 1], y_range: [-10, 10]}\n"
                                                           "  cells: {nx: 12, ny: 10, tau: 0.1}\n"));
  const json r = out_json("roa.json");
  EXPECT_TRUE(contains(h, "<h1>My 1.2 kg hexa-less quad</h1>"));
  EXPECT_TRUE(contains(h, "<section id=\"roa\">"));
  const json& c = r["box"]["counts"];
  // a singular count says how many of its runs start outside the Euler chart
  const long sing = c["singular"].get<long>();
  const std::string apart =
      sing > 0 ? " (" + std::to_string(r["box"]["singular_at_start"].get<long>()) + " of them start outside the Euler chart)" : "";
  EXPECT_TRUE(contains(h, std::to_string(c["converged"].get<int>()) + " converged, " + std::to_string(c["diverged"].get<int>()) +
                           " diverged, " + std::to_string(sing) + " singular" + apart + ", " +
                           std::to_string(c["undecided"].get<int>()) + " undecided"))
      << h.substr(h.find("converged,") - 10, 200);
  EXPECT_TRUE(contains(h, ">sampled</span>"));  // the evidence
  EXPECT_TRUE(contains(h, "<figure class=\"roa-slice\" data-slice=\"roll\">"));
  EXPECT_EQ(count(h, "<circle class=\"sample "), 32u);  // every slice sample drawn
  const auto s = h.find("<figure class=\"roa-slice\"");
  EXPECT_EQ(count(h.substr(s, h.find("</figure>", s) - s), "<rect x="), 12u * 10u);  // every cell

  write_file(out() / "roa_cells_roll.csv", "ix,iy,x,y,target,scm_basin\n0,0,1,1,0,0\n");  // not 12 x 10
  expect_refused("roa_cells_roll.csv", "a cell map of the wrong size");
}

TEST_F(ReportCommands, AReproduceDirectoryWithMarginsShowsBothSections) {
  // margins' files, as reproduce writes them beside its own (same layout as `margins --out`)
  run_and_report("margins", own_airframe("margins:\n  margins: [input_delay]\n  scan_points: 4\n  resolution: {input_delay: 0.002}\n"));
  const fs::path rep = dir_ / "reproduce";
  fs::create_directories(rep / "scans");
  fs::create_directories(rep / "edges");
  auto files = reports::testing::synthetic_run();
  for (const auto& [f, text] : files) write_file(rep / f, text);
  for (const char* f : {"margins.json", "scans/input_delay.csv", "edges/input_delay.csv"}) fs::copy_file(out() / f, rep / f);
  const auto r = run_quadcert({"report", rep.string()}, dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string h = read_file(rep / "index.html");
  EXPECT_TRUE(contains(h, "id=\"claims\""));
  EXPECT_TRUE(contains(h, "<section id=\"margins\">"));
  EXPECT_TRUE(contains(h, "<tr data-margin=\"input_delay\">"));
  EXPECT_FALSE(contains(h, "class=\"attainable\""));  // no motors: section, no projections
}

}  // namespace
}  // namespace quadcert
