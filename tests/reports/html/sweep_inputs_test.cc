// reports/html/sweep_inputs.h: the files `quadcert sweep` writes are read back as they are (the engine's
// own output, studies/sweep.h), and files that disagree with each other are refused naming the file.
#include "reports/html/sweep_inputs.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "common/errors.h"
#include "studies/sweep.h"
#include "reports/html/sweep_html.h"
#include "tests/reports/html/sweep_fixture.h"
#include "tests/apps/test_process.h"

namespace quadcert::reports {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

TEST(SweepInputs, TheEnginesOwnFilesAreReadBack) {
  std::string text = quadcert::testing::read_file(std::filesystem::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml");
  text.replace(text.find("horizon: 10.0"), 13, "horizon: 3.0");
  const config::Config cfg = config::parse_config(text, "s2.yaml");
  studies::SweepOptions o;
  o.params = {"controller.m=97,98,99", "plant.J[2]=0.006,0.007"};  // m = 98 is an invalid row
  const studies::SweepResult r = studies::run_sweep(cfg, o);
  const SweepInputs in = parse_sweep_inputs(r.json.dump(2) + "\n", r.csv, "run");
  EXPECT_EQ(in.points.rows(), 6u);
  EXPECT_EQ(in.points.text_column("status")[2], "invalid");
  const Section s = sweep_section(in);
  EXPECT_THAT(s.html, HasSubstr("controller.m = 98"));  // the invalid point is listed with its message
}

TEST(SweepInputs, FilesThatDisagreeAreRefusedNamingTheFile) {
  const auto f = testing::sweep_grid_2d();
  auto refused = [&](const std::string& js, const std::string& csv, const std::string& what) {
    try {
      parse_sweep_inputs(js, csv, "run");
      ADD_FAILURE() << what << " was accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("sweep.")) << what;
    }
  };
  json j = json::parse(f.at("sweep.json"));
  json c = j;
  c["counts"]["failed"] = 0;
  refused(c.dump(), f.at("sweep.csv"), "counts that disagree with the CSV");
  c = j;
  c["design"]["points"] = 7;
  refused(c.dump(), f.at("sweep.csv"), "a CSV with fewer rows than points");
  c = j;
  c["columns"].push_back({{"name", "certified"}});
  refused(c.dump(), f.at("sweep.csv"), "a column missing from the CSV");
  refused(j.dump(), std::regex_replace(f.at("sweep.csv"), std::regex(",failed,"), ",crashed,"), "an unknown status");
  refused(j.dump(), std::regex_replace(f.at("sweep.csv"), std::regex("\n5,"), "\n3,"), "indices out of order");
  refused(j.dump(), f.at("sweep.csv").substr(0, f.at("sweep.csv").size() - 3), "a truncated CSV");
  refused(j.dump(), std::regex_replace(f.at("sweep.csv"), std::regex("\n5,"), "\n1e300,"), "an index that is not an integer of a point");
  refused(j.dump(), std::regex_replace(f.at("sweep.csv"), std::regex("\n5,"), "\n4.5,"), "a fractional index");
  refused("{\"design\": {}}", f.at("sweep.csv"), "a sweep.json without a design");
  // a point that is not on the grid sweep.json describes
  c = j;
  c["design"]["params"][0]["values"] = {2, 5, 9};
  EXPECT_THROW(sweep_section(parse_sweep_inputs(c.dump(), f.at("sweep.csv"), "run")), InputError);
}

}  // namespace
}  // namespace quadcert::reports
