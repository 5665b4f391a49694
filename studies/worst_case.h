// What `quadcert worst-case` computes and writes, as a library call (the app only maps
// flags; also used by `quadcert reproduce`): the search of analysis/worst_case.h on one run of a
// parameter file and the texts of its output files.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "analysis/worst_case.h"
#include "configs/worst_case_section.h"

namespace quadcert::studies {

/// What `quadcert worst-case` writes: worst_case.json, worst_disturbance.csv (t, d_p, d_q, d_r at
/// every knot; two rows at a step, its left and right limits) and trajectory.csv (the dopri5
/// confirmation run, the columns of `simulate`) and worst_progress.csv (iteration, then per start
/// what it maximised, Σ, at that iteration; empty cells after a start stopped).
struct WorstCaseResult {
  nlohmann::json json;
  std::string disturbance_csv, trajectory_csv, progress_csv;
  analysis::WorstCaseResult result;
};

/// Runs the search of `wc` on cfg's run `wc.controller` (also used by `quadcert reproduce`).
/// Throws NumericalError when no start produced a result.
WorstCaseResult run_worst_case(const config::Config& cfg, const config::WorstCaseConfig& wc,
                              const analysis::ProgressFn& progress);

}  // namespace quadcert::studies
