#include "reports/html/run_inputs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "tests/reports/html/report_fixture.h"

namespace quadcert::reports {
namespace {

std::string message_of(const FileTexts& f) {
  try {
    parse_run_inputs(f, "RUN");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTable, ParsesColumnsByName) {
  const auto t = CsvTable::parse("t,a,b\n0,1,2\n0.5,-1e-3,nan\n", "x.csv");
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_DOUBLE_EQ(t.column("a")[1], -1e-3);
  EXPECT_TRUE(std::isnan(t.column("b")[1]));
  EXPECT_THROW(t.column("c"), InputError);
}

TEST(CsvTable, RejectsRaggedNonNumericAndEmpty) {
  EXPECT_THROW(CsvTable::parse("t,a\n0,1\n0.5\n", "x.csv"), InputError);
  EXPECT_THROW(CsvTable::parse("t,a\n0,abc\n", "x.csv"), InputError);
  EXPECT_THROW(CsvTable::parse("", "x.csv"), InputError);
  EXPECT_THROW(CsvTable::parse("t,a\n", "x.csv"), InputError);
  try {
    CsvTable::parse("t,a\n0,1\n0.5,1x\n", "dir/x.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dir/x.csv"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos);
  }
}

TEST(CsvTable, InfinityAndTextOnlyWhereAllowed) {
  const std::string scan = "value,metric,pass,phase\n1,0.5,1,scan\n0.1,inf,0,bisection\n";
  EXPECT_THROW(CsvTable::parse(scan, "s.csv"), InputError);  // "scan" is not a number
  EXPECT_THROW(CsvTable::parse(scan, "s.csv", {.allow_infinite = false, .text_columns = {"phase"}}), InputError);  // inf
  const auto t = CsvTable::parse(scan, "s.csv", {.allow_infinite = true, .text_columns = {"phase"}});
  EXPECT_TRUE(std::isinf(t.column("metric")[1]));
  EXPECT_EQ(t.text_column("phase")[1], "bisection");
  EXPECT_THROW(t.column("phase"), InputError);       // a text column is not numeric
  EXPECT_THROW(t.text_column("value"), InputError);  // nor the reverse
}

/// A run directory of `command` whose run.json lists `files` (their texts given).
FileTexts with_manifest(const std::string& command, FileTexts files) {
  nlohmann::json m = {{"command", command}, {"files", nlohmann::json::array({"run.json"})}};
  for (const auto& [f, text] : files) m["files"].push_back(f);
  files["run.json"] = m.dump();
  return files;
}

TEST(RunInputs, RunJsonSaysWhichCommandAndEveryFileItListsMustBeThere) {
  const FileTexts cert = {{"certificate.json", testing::synthetic_certificate(2)}};
  const auto in = parse_run_inputs(with_manifest("certify", cert), "RUN");
  EXPECT_EQ(in.command, "certify");
  EXPECT_EQ(in.certificates.size(), 1u);
  EXPECT_FALSE(in.has_reproduce_summary());  // no summary.json needed with run.json
  auto f = with_manifest("certify", cert);
  f.erase("certificate.json");
  EXPECT_NE(message_of(f).find("RUN/certificate.json"), std::string::npos);
  f = with_manifest("certify", cert);
  f["run.json"] = "{\"command\": \"certify\", \"files\": [\"../x\"]}";
  EXPECT_NE(message_of(f).find("inside the run directory"), std::string::npos);
}

TEST(RunInputs, MarginsJsonNamesItsScansAndEdges) {
  nlohmann::json m = {{"margins", {{{"margin", "input_delay"}, {"scan_csv", "scans/input_delay.csv"},
                                    {"edge_trajectory_csv", "edges/input_delay.csv"}, {"value", 0.02}}}}};
  FileTexts f = {{"margins.json", m.dump()},
                 {"scans/input_delay.csv", "value,metric,pass,phase\n0,0.5,1,scan\n0.1,inf,0,scan\n"},
                 {"edges/input_delay.csv", testing::synthetic_csv(0, 5)}};
  const auto in = parse_run_inputs(with_manifest("margins", f), "RUN");
  ASSERT_TRUE(in.margins.has_value());
  EXPECT_EQ(in.margins->scans.at("scans/input_delay.csv").rows(), 2u);
  EXPECT_FALSE(in.margins->torque_distance.has_value());
  auto g = f;
  g.erase("edges/input_delay.csv");
  // run.json does not list it, margins.json names it
  EXPECT_NE(message_of(with_manifest("margins", g)).find("RUN/edges/input_delay.csv: missing (margins.json refers to it)"),
            std::string::npos)
      << message_of(with_manifest("margins", g));
  m["margins"][0]["scan_csv"] = "/etc/passwd";
  g = f;
  g["margins.json"] = m.dump();
  EXPECT_NE(message_of(with_manifest("margins", g)).find("inside the run directory"), std::string::npos);
}

TEST(RunInputs, ParsesAWholeRun) {
  auto f = testing::synthetic_run();
  f["certificate_b.json"] = testing::synthetic_certificate(2);
  f["certificate_a.json"] = testing::synthetic_certificate(3);
  const auto in = parse_run_inputs(f, "RUN");
  EXPECT_EQ(in.tables.size(), 6u);
  ASSERT_EQ(in.certificates.size(), 2u);
  EXPECT_EQ(in.certificates[0].file, "certificate_a.json");  // sorted
  EXPECT_FALSE(in.worst_case.has_value());
}

TEST(RunInputs, NamesTheFileThatIsMissingOrCorrupt) {
  auto f = testing::synthetic_run();
  f.erase("s2_ccfntsm.csv");
  EXPECT_NE(message_of(f).find("s2_ccfntsm.csv"), std::string::npos);

  f = testing::synthetic_run();
  f["summary.json"].resize(f["summary.json"].size() / 2);  // truncated
  EXPECT_NE(message_of(f).find("summary.json"), std::string::npos);

  f = testing::synthetic_run();
  f["s1_ndi.csv"] += "1,2,3\n";  // a ragged last row
  EXPECT_NE(message_of(f).find("s1_ndi.csv"), std::string::npos);

  f = testing::synthetic_run();
  f["certificate.json"] = R"({"config": "x"})";
  EXPECT_NE(message_of(f).find("certificate.json"), std::string::npos);

  f = testing::synthetic_run();
  f.erase("summary.json");
  EXPECT_NE(message_of(f).find("summary.json"), std::string::npos);
}

TEST(RunInputs, RefusesPathsOutsideTheRunDirectory) {
  auto f = testing::synthetic_run();
  auto s = nlohmann::json::parse(f["summary.json"]);
  s["runs"][0]["csv"] = "../../etc/passwd";
  f["summary.json"] = s.dump();
  EXPECT_NE(message_of(f).find("inside the run directory"), std::string::npos);
}

TEST(RunInputs, LoadRunDirReadsWhatIsThere) {
  const auto dir = std::filesystem::temp_directory_path() / ("qc_run_inputs_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const auto& [name, text] : testing::synthetic_run()) std::ofstream(dir / name) << text;
  std::ofstream(dir / "certificate_x.json") << testing::synthetic_certificate(1);
  std::ofstream(dir / ".certificate_y.json.tmp.1") << "garbage";  // a staged temporary is ignored
  const auto in = load_run_dir(dir);
  EXPECT_EQ(in.certificates.size(), 1u);
  EXPECT_THROW(load_run_dir(dir / "nope"), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace quadcert::reports
