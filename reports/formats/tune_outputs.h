// What `quadcert tune` writes and `quadcert report` reads back: tune.json (reports/
// tune_json.h, plus a "trajectories" object naming the CSVs), tune_before.csv / tune_after.csv
// (t, e_p, e_q, e_r, u_p, u_q, u_r: the file's first run with the file's and the tuned gains)
// and tuned.yaml when tuned.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "analysis/tune.h"
#include "reports/formats/output_dir.h"

namespace quadcert::reports {

/// One simulated run: the samples of the file's first run with one set of gains.
struct TuneTrajectory {
  std::vector<double> t;                     ///< s
  std::array<std::vector<double>, 3> error;  ///< attitude error x1 − x1d per channel (φ, θ, ψ), rad
  std::array<std::vector<double>, 3> u;      ///< commanded torque u per channel (p, q, r), N·m (the u peak_u measures)
};

/// The file's first run with the file's gains (before) and the tuned gains (after); either may be
/// empty (t empty: not simulated), then the section says so.
struct TuneTrajectories {
  std::string run;                   ///< the run's label, e.g. "FDOACM"
  TuneTrajectory before, after;
  std::array<double, 3> u_max{};     ///< N·m per channel (0: no ±u_max lines)
};

/// Stages tuned.yaml (kTuned only), tune.json and the trajectory CSVs in `dir`; the caller
/// commits (reports/formats/output_dir.h: all or nothing).
void stage_tune_outputs(OutputDir& dir, const analysis::TuneResult& result, const TuneTrajectories& trajectories);

/// The trajectories tune.json's "trajectories" names ({"run", "u_max", "before", "after"}),
/// read through `text_of` (a file name → its text). Throws InputError naming the key.
TuneTrajectories read_tune_trajectories(const nlohmann::json& tune,
                                        const std::function<std::string(const std::string&)>& text_of);

}  // namespace quadcert::reports
