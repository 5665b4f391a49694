// tune.json: the result of `quadcert tune` (analysis::TuneResult, analysis/tune.h), written by
// the command and read back by the report (reports/html/tune_html.h). Non-finite numbers are null
// (as in certificate.json) and read back as NaN.
//   {"status": "tuned" | "not_certifiable", "message", "objective": "margin" | "residual" | "ise",
//    "objective_before", "objective_after",
//    "variables": [{"path", "lo", "hi", "file_value", "before", "after"}],
//    "constraints": [{"id", "channel", "entry", "before", "after", "smooth", "evidence"}],
//    "closest", "starts": [{"index", "status", "iterations", "evaluations", "objective", "feasible"}],
//    "trials": [{"candidate", "t", "accepted", "reason"}],
//    "random_search": {"best", "evaluations"}, "wall_seconds",
//    "ise": {"before", "after"}, "peak_u": {"before", "after"},
//    "certificate_before": {"certified", "checks": [...]}, "certificate_after": {...}
//      (the rows as certificate.json writes them: reports/formats/certificate_json.h checks_json),
//    "tuned_yaml", "source_file"}
#pragma once

#include <nlohmann/json.hpp>

#include "analysis/tune.h"

namespace quadcert::reports {

/// The result as tune.json.
nlohmann::json tune_json(const analysis::TuneResult& r);

/// tune.json read back (read_tune_json(tune_json(r)) == r, NaN for NaN). Throws InputError
/// naming the key ("tune.variables[2].after") when one is missing or has the wrong type.
analysis::TuneResult read_tune_json(const nlohmann::json& j);

}  // namespace quadcert::reports
