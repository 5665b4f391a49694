// The parameters a run actually used, after every default was applied, as JSON: written into
// every output (summary.json, certificate.json, worst_case.json, margins.json) beside the config's
// SHA-256, the tool version and the build's git revision, so that an output states exactly what
// it describes even when the parameter file left a numerical setting to its default.
#pragma once

#include <nlohmann/json.hpp>

#include "configs/config.h"

namespace quadcert::reports {

/// {"plant", "reference", "disturbance", "controller" (FACM gains, command filter), "observer",
///  "ccfntsm", "initial", "sampled", "perturbation", "simulation", "runs", "metrics", "certify"}:
/// every field of the Scenario's Params structs with its value (units as in the headers; NaN/inf
/// become null). Vectors (p, q, r) are arrays of 3.
nlohmann::json resolved_parameters_json(const config::Config& cfg);

/// The provenance block of every output: {"config", "config_sha256", "name", "title", "version",
/// "git_revision", "resolved_parameters", "defaults_applied": [...], "warnings": [...]}.
nlohmann::json provenance_json(const config::Config& cfg);

}  // namespace quadcert::reports
