// What `quadcert tune` writes and `quadcert report` reads back: tune.json (reports/
// tune_json.h, plus a "trajectories" object naming the CSVs), tune_before.csv / tune_after.csv
// (t, e_p, e_q, e_r, u_p, u_q, u_r: the file's first run with the file's and the tuned gains)
// and tuned.yaml when tuned.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

#include "analysis/tune.h"
#include "reports/output_dir.h"
#include "reports/tune_section.h"

namespace quadcert::reports {

/// Stages tuned.yaml (kTuned only), tune.json and the trajectory CSVs in `dir`; the caller
/// commits (reports/output_dir.h: all or nothing).
void stage_tune_outputs(OutputDir& dir, const analysis::TuneResult& result, const TuneTrajectories& trajectories);

/// The trajectories tune.json's "trajectories" names ({"run", "u_max", "before", "after"}),
/// read through `text_of` (a file name → its text). Throws InputError naming the key.
TuneTrajectories read_tune_trajectories(const nlohmann::json& tune,
                                        const std::function<std::string(const std::string&)>& text_of);

}  // namespace quadcert::reports
