// A parameter sweep / uncertainty Monte Carlo of one parameter file (`quadcert sweep`):
// the design of analysis/sweep_design.h over parameters named by path (configs/param_path.h),
// every point a complete parameter file — the original with the point's values set — parsed and
// validated by the same loader, then evaluated; the points run on analysis/sweep_runner.h (local
// cores or MPI ranks, checkpointed). Returns the texts of sweep.csv and sweep.json.
//
// Quantities per point (`what`):
//   metrics      per channel c ∈ {p, q, r} of the run (analysis/metrics.h, full rate):
//                settling_time_c [s], overshoot_c [rad], iae_c [rad·s], ise_c [rad²·s],
//                peak_u_ratio_c [1], time_saturated_c [s]
//   spec         spec_pass [0/1], spec_metric: the file's margins.spec (analysis::evaluate_spec)
//   certificate  the cheap certificate: proofs::certify_conditions, the rows that are functions of
//                the gains alone (ms per point): conditions_hold [0/1], conditions_failing [count],
//                and per row <id>[<channel>].holds [0/1], .margin — NOT a certificate (the
//                sampled/simulated/proved rows are not evaluated; the column's description says which)
//   certificate_all  certified [0/1], required_failing [count]: studies::run_certify, every row
//                (seconds per point)
//   margins      M.<margin> for each margin of the file's margins: section (analysis::compute_margins)
//   worst_case   worst_objective: analysis::worst_case with the file's worst_case: section
// A point's status: ok; invalid (the values break a rule of the file — the loader's message);
// failed (a simulation or analysis could not produce a result — its message); timeout (over the
// per-point time limit: stopped at an interruption point, common/interruption.h). Every point is a
// row; nothing is dropped. Evidence: simulated (the certificate's own rows carry theirs).
//
// Probabilities (Monte Carlo designs): for each 0/1 quantity, successes among the points that are
// not invalid — a failed or timed-out point counts as "does not hold" — with the exact
// Clopper–Pearson 95 % interval (analysis/binomial.h). Worst points: per quantity, the point with
// the worst value (largest, for margins the smallest).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/sweep_design.h"
#include "analysis/sweep_runner.h"
#include "configs/config.h"
#include "configs/sweep_section.h"

namespace quadcert::studies {

/// The settings (configs/sweep_section.h: the `sweep:` section with the flags over it).
using SweepOptions = config::SweepSettings;

struct SweepResult {
  std::string csv;        ///< sweep.csv
  nlohmann::json json;    ///< sweep.json
  analysis::sweep::RunnerResult run;
  bool root = true;       ///< this process holds the results (false on MPI ranks other than 0)
};

/// The resolved design (every path checked against the file, rel() resolved, each grid end point
/// parsed as a complete file) — or InputError listing every problem, before any point runs.
analysis::sweep::Design sweep_design(const config::Config& cfg, const SweepOptions& o);

/// Runs the sweep. Throws InputError for bad options (all of them listed).
SweepResult run_sweep(const config::Config& cfg, const SweepOptions& o);

}  // namespace quadcert::studies
