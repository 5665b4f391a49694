// What `quadcert reach` computes and writes, as a library call: the tube study of one run of a
// parameter file (analysis/reach_study.h) and the texts of reach.json and reach.csv.
//
// reach.json: provenance (config, SHA-256, version, git revision, resolved parameters, defaults,
// warnings), the run, the settings, status (proved | undecided) with its message, the rows
// (id, claim, evidence, holds, value, limit, note), the tube's own status (complete | undecided,
// t_reached, failed state), and per recorded step the bounds of every tube state and of the
// derived quantities x1 − x1d, u/u_max, d − d̂ and θ. reach.csv: the same per step, one row each.
// Numbers round-trip (reports/formats/csv_number.h); a bound the tube could not give is null / "nan".
// reach_attack.csv and reach_run.csv: the attack's and the file's own trajectories
// (t,err_roll,err_pitch,err_yaw,u_ratio_roll,…,obs_err_roll,…) drawn against the tube.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "analysis/reach_study.h"
#include "configs/config.h"
#include "configs/reach_section.h"

namespace quadcert::studies {

struct ReachResult {
  std::string run;  ///< the run's label
  analysis::ReachStudyResult study;
  nlohmann::json json;    ///< reach.json
  std::string csv;        ///< reach.csv
  /// reach_attack.csv (the worst-case attack in the class; "" without one) and reach_run.csv
  /// (the file's own run): t, x1 − x1d, u/u_max and d − d̂ per axis, for the report's plots.
  std::string attack_csv, run_csv;
  /// Soundness findings for stderr (e.g. a member's own run outside the proved band: a bug).
  std::vector<std::string> warnings;
};

/// Runs the study of run `rc.run` of `cfg` ("" = the first). Throws InputError (unknown run, a
/// loop the tube does not support, invalid settings).
ReachResult run_reach(const config::Config& cfg, const config::ReachConfig& rc);

}  // namespace quadcert::studies
