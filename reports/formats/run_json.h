// JSON views of run results (summary.json of `simulate`, and the report's data).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "analysis/metrics.h"
#include "controllers/simulation.h"

namespace quadcert::reports {

/// The version string written into every output.
std::string version();

/// {"p": {...}, "q": {...}, "r": {...}} of the metrics; NaN becomes null.
nlohmann::json metrics_json(const analysis::RunMetrics& m);

/// Integration cost and status of a simulation.
nlohmann::json simulation_status_json(const controllers::SimulationResult& r);

}  // namespace quadcert::reports
