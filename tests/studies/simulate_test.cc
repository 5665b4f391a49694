// studies/simulate.h (what `quadcert simulate` writes, as a library call): summary.json
// states its provenance and run, its metrics are the full-rate ones (the same for two output
// steps), trajectory.csv has one row per output step, and a failed run is a NumericalError.
#include "studies/simulate.h"
#include "tests/shipped_configs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace quadcert::studies {
namespace {

config::Config s2() { return quadcert::testing::shipped_config("paper_s2"); }

TEST(SimulateResult, SummaryStatesTheRunAndMetricsDoNotDependOnTheOutputStep) {
  const config::Config cfg = s2();
  const config::RunSpec& run = cfg.runs.front();
  controllers::SimulationParams sim = cfg.simulation_for(run);
  sim.horizon = 2.0;
  sim.output_dt = 0.01;
  const SimulateResult fine = run_simulate(cfg, run, sim);
  sim.output_dt = 0.5;
  const SimulateResult coarse = run_simulate(cfg, run, sim);
  EXPECT_EQ(fine.summary["command"], "simulate");
  EXPECT_EQ(fine.summary["config_sha256"], cfg.sha256);
  EXPECT_EQ(fine.summary["label"], run.label);
  EXPECT_EQ(fine.summary["horizon"].get<double>(), 2.0);
  EXPECT_TRUE(fine.summary.contains("resolved_parameters"));
  // full-rate metrics: every accepted step, whatever is recorded
  EXPECT_EQ(fine.summary["metrics"].dump(), coarse.summary["metrics"].dump());
  EXPECT_EQ(fine.metrics.channel[0].iae, coarse.metrics.channel[0].iae);
  // one CSV row per output step (t = 0, 0.01, ..., 2.0) plus the header
  const auto rows = [](const std::string& s) { return std::count(s.begin(), s.end(), '\n'); };
  EXPECT_EQ(rows(fine.trajectory_csv), 1 + 201);
  EXPECT_EQ(rows(coarse.trajectory_csv), 1 + 5);
  EXPECT_EQ(fine.result.records.size(), 201u);
}

TEST(SimulateResult, AFailedRunIsANumericalError) {
  config::Config cfg = s2();
  const config::RunSpec& run = cfg.runs.front();
  controllers::SimulationParams sim = cfg.simulation_for(run);
  sim.horizon = 2.0;
  sim.integrator.max_steps = 10;  // the integrator gives up long before t = 2 s
  EXPECT_THROW(run_simulate(cfg, run, sim), NumericalError);
}

}  // namespace
}  // namespace quadcert::studies
