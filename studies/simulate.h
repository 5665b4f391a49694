// What `quadcert simulate` computes and writes, as a library call (the app only maps flags):
// one run of a parameter file, its full-rate metrics (analysis::MetricsAccumulator, independent
// of the output step) and the texts of trajectory.csv and summary.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "analysis/control_status.h"
#include "analysis/metrics.h"
#include "configs/config.h"

namespace quadcert::studies {

struct SimulateResult {
  controllers::SimulationResult result;
  analysis::RunMetrics metrics;
  analysis::ControlStatus control;  ///< kept control of the attitude? (summary.json "control")
  nlohmann::json summary;      ///< summary.json
  std::string trajectory_csv;  ///< trajectory.csv (at sim.output_dt)
};

/// Simulates `run` of `cfg` with the settings `sim`. summary.json holds the provenance
/// (provenance_json: config, SHA-256, version, git revision, resolved parameters, defaults
/// applied, warnings), the run's settings, the integration status and the metrics. Throws
/// NumericalError when the run fails (the message names the time and the variable).
SimulateResult run_simulate(const config::Config& cfg, const config::RunSpec& run,
                                     const controllers::SimulationParams& sim);

}  // namespace quadcert::studies
