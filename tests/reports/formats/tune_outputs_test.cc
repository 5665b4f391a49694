// reports/formats/tune_outputs.cc: what `quadcert tune` writes (tune.json with its "trajectories" object,
// tune_before.csv / tune_after.csv, tuned.yaml only when tuned) and reads back for the report.
#include "reports/formats/tune_outputs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/formats/output_dir.h"
#include "studies/tune.h"
#include "tests/reports/html/tune_fixture.h"

namespace quadcert::reports {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TuneTrajectory ramp(double scale, int n) {
  TuneTrajectory t;
  for (int i = 0; i < n; ++i) {
    t.t.push_back(0.001 * i);
    for (int j = 0; j < 3; ++j) {
      t.error[static_cast<std::size_t>(j)].push_back(scale * (j + 1) / (1.0 + i));
      t.u[static_cast<std::size_t>(j)].push_back(-scale * 0.1 * (j + 1) * i / 3.0);  // not short decimals
    }
  }
  return t;
}

studies::TuneResult filled_run() {
  studies::TuneResult r;
  r.result = testing::filled_tune_result();
  r.trajectories.run = "FDOACM";
  r.trajectories.before = ramp(0.3, 7);
  r.trajectories.after = ramp(0.1, 5);
  r.trajectories.u_max = {0.5, 0.5, 0.25};
  return r;
}

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(QUADCERT_BINARY_DIR) / "test_scratch" / name;
  fs::remove_all(d);
  return d;
}

TEST(TuneOutputs, WrittenTrajectoriesReadBackExactly) {
  const fs::path d = fresh("tune_outputs_tuned");
  const studies::TuneResult run = filled_run();
  {
    OutputDir dir(d);
    stage_tune_outputs(dir, run.result, run.trajectories);
    dir.commit();
  }
  for (const char* f : {"tune.json", "tune_before.csv", "tune_after.csv", "tuned.yaml"}) EXPECT_TRUE(fs::exists(d / f)) << f;
  EXPECT_EQ(read(d / "tuned.yaml"), run.result.tuned_yaml);
  const auto j = nlohmann::json::parse(read(d / "tune.json"));
  const TuneTrajectories back = read_tune_trajectories(j, [&](const std::string& f) { return read(d / f); });
  EXPECT_EQ(back.run, "FDOACM");
  EXPECT_EQ(back.u_max, run.trajectories.u_max);
  const std::pair<const TuneTrajectory*, const TuneTrajectory*> pairs[] = {
      {&run.trajectories.before, &back.before}, {&run.trajectories.after, &back.after}};
  for (const auto& [pa, pb] : pairs) {
    const TuneTrajectory &a = *pa, &b = *pb;
    EXPECT_EQ(b.t, a.t);  // CSV numbers round-trip exactly (csv_number)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(b.error[static_cast<std::size_t>(k)], a.error[static_cast<std::size_t>(k)]) << k;
      EXPECT_EQ(b.u[static_cast<std::size_t>(k)], a.u[static_cast<std::size_t>(k)]) << k;
    }
  }
}

TEST(TuneOutputs, NotTunedWritesNoTunedFileAndNoAfterTrajectory) {
  const fs::path d = fresh("tune_outputs_not_tuned");
  studies::TuneResult run = filled_run();
  run.result.status = analysis::TuneResult::Status::kNotCertifiable;
  run.trajectories.after = {};
  {
    OutputDir dir(d);
    stage_tune_outputs(dir, run.result, run.trajectories);
    dir.commit();
  }
  EXPECT_FALSE(fs::exists(d / "tuned.yaml"));
  EXPECT_FALSE(fs::exists(d / "tune_after.csv"));
  const auto j = nlohmann::json::parse(read(d / "tune.json"));
  EXPECT_TRUE(j["trajectories"]["after"].is_null());
  const TuneTrajectories back = read_tune_trajectories(j, [&](const std::string& f) { return read(d / f); });
  EXPECT_TRUE(back.after.t.empty());
  EXPECT_EQ(back.before.t.size(), 7u);
}

TEST(TuneOutputs, AMalformedTrajectoriesObjectIsNamed) {
  auto text = [](const std::string&) { return std::string("t,e_p\n0,1\n"); };
  nlohmann::json none = nlohmann::json::object();
  try {
    (void)read_tune_trajectories(none, text);
    FAIL() << "a missing trajectories object was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tune.json.trajectories"), std::string::npos) << e.what();
  }
  nlohmann::json bad = {{"trajectories", {{"run", "x"}, {"u_max", {1, 2, 3}}, {"before", 5}}}};
  try {
    (void)read_tune_trajectories(bad, text);
    FAIL() << "a non-string file name was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tune.json.trajectories.before"), std::string::npos) << e.what();
  }
  nlohmann::json short_csv = {{"trajectories", {{"run", "x"}, {"u_max", {1, 2, 3}}, {"before", "b.csv"}}}};
  EXPECT_THROW((void)read_tune_trajectories(short_csv, text), InputError);  // no e_q, u_p, ... columns
}

}  // namespace
}  // namespace quadcert::reports
