// What the HTML report is made from: the files of a run directory, written by any command
// (there is a report for every run). The directory's run.json (reports/formats/run_manifest.h) says
// which command wrote it and lists its files; every listed file must be there and parse. Each
// kind of file adds its sections, whichever command wrote it:
//   summary.json   reproduce (runs[] + the CSVs they name) or simulate (one run, trajectory.csv)
//   certificate*.json                      certify (and reproduce); its "series" are checked on reading
//   worst_case.json, worst_disturbance.csv, trajectory.csv   worst-case
//   margins.json, scans/*.csv, edges/*.csv, torque_distance.csv   margins (or reproduce's S2 margins)
//   roa.json, roa_cells_<slice>.csv        roa
//   sweep.json, sweep.csv                  sweep
//   log.json, flight_signals.csv           log
//   reach.json, reach.csv, reach_attack.csv, reach_run.csv   reach
// Without run.json the directory is read as one of `quadcert reproduce` from before run.json:
// summary.json is required. The report reads only these files, never re-runs anything.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "analysis/tune.h"
#include "reports/html/tune_html.h"
#include <string>
#include <vector>

#include "reports/formats/csv_table.h"

namespace quadcert::reports {

struct NamedJson {
  std::string file;  ///< file name inside the run directory
  nlohmann::json json;
};

/// margins.json and the files it names (written by `quadcert margins` or reproduce).
struct MarginsInputs {
  nlohmann::json json;                         ///< margins.json
  std::map<std::string, CsvTable> scans;       ///< scans/<margin>.csv (value, metric, pass, phase), by file name
  std::map<std::string, CsvTable> edges;       ///< edges/<margin>.csv (trajectory at the passing end)
  std::optional<CsvTable> torque_distance;     ///< torque_distance.csv (t, distance[, u1_p, u1_q, u1_r]) with motors
};

/// roa.json and the cell maps it names.
struct RoaInputs {
  nlohmann::json json;                         ///< roa.json
  std::map<std::string, CsvTable> cells;       ///< roa_cells_<slice>.csv, by slice name
  std::map<std::string, CsvTable> samples;     ///< roa_slice_<slice>.csv (x, y, outcome, t_converge), when written
};

/// sweep.json and sweep.csv (written by `quadcert sweep`).
struct SweepInputs {
  nlohmann::json json;                         ///< sweep.json (design, columns, counts, probabilities, worst points)
  CsvTable points;                             ///< sweep.csv: index, the swept values, status, message (text), the quantities
};

/// reach.json and its CSVs (written by `quadcert reach`).
struct ReachInputs {
  nlohmann::json json;                         ///< reach.json (status, rows, attack, steps)
  CsvTable tube;                               ///< reach.csv: per recorded step the bounds (t_lo, t_hi, *_lo, *_hi)
  std::optional<CsvTable> attack;              ///< reach_attack.csv (t, err_*, u_ratio_*, obs_err_*)
  std::optional<CsvTable> run;                 ///< reach_run.csv (the file's own run, same columns)
};

/// log.json and flight_signals.csv (written by `quadcert log`).
struct FlightLogInputs {
  nlohmann::json json;                         ///< log.json
  std::optional<CsvTable> signals;             ///< flight_signals.csv, when the flight was identified
};

/// tune.json and the trajectories it names (written by `quadcert tune`).
struct TuneInputs {
  analysis::TuneResult result;
  TuneTrajectories trajectories;
};

struct RunInputs {
  std::optional<nlohmann::json> manifest;      ///< run.json (absent: a reproduce directory from before it)
  std::string command;                         ///< the command that wrote the directory ("reproduce" without run.json)
  nlohmann::json summary;                      ///< summary.json (null when the run has none)
  std::map<std::string, CsvTable> tables;      ///< every CSV the summary names, by file name
  std::vector<NamedJson> certificates;         ///< certificate*.json, sorted by name
  std::optional<NamedJson> worst_case;         ///< worst_case.json
  std::optional<CsvTable> worst_disturbance;   ///< worst_disturbance.csv (t,d_p,d_q,d_r)
  std::optional<CsvTable> worst_trajectory;    ///< trajectory.csv next to worst_case.json
  std::optional<MarginsInputs> margins;        ///< margins.json (+ scans, edges, torque distance)
  std::optional<RoaInputs> roa;                ///< roa.json (+ cell maps)
  std::optional<SweepInputs> sweep;            ///< sweep.json + sweep.csv
  std::optional<TuneInputs> tune;              ///< tune.json + tune_before.csv / tune_after.csv
  std::optional<FlightLogInputs> flight_log;   ///< log.json (+ flight_signals.csv)
  std::optional<ReachInputs> reach;            ///< reach.json (+ reach.csv, reach_attack.csv, reach_run.csv)

  /// summary.json of `quadcert reproduce` (runs[] with roles) is present.
  bool has_reproduce_summary() const { return summary.is_object() && summary.contains("runs"); }
  /// summary.json of `quadcert simulate` (one run; its trajectory is tables["trajectory.csv"]).
  bool has_simulate_summary() const { return summary.is_object() && !summary.contains("runs") && summary.contains("metrics"); }
};

/// The texts of a run directory's files, by file name (what reproduce has in memory).
using FileTexts = std::map<std::string, std::string>;

/// Parses and checks `files`: with run.json, every file it lists; without, summary.json (required)
/// and every CSV it names; in both cases certificate*.json, worst_case.json, margins.json, roa.json
/// and the files they name. `dir` only names the directory in messages. Throws InputError naming
/// the file and what is wrong with it.
RunInputs parse_run_inputs(const FileTexts& files, const std::string& dir);

/// Reads the report's files from `dir` and parses them (parse_run_inputs).
RunInputs load_run_dir(const std::filesystem::path& dir);

/// The files `margins` (margins.json) refers to: every margin's scan_csv and edge_trajectory_csv,
/// and torque_distance.csv when it has a motors section.
std::vector<std::string> files_of_margins(const nlohmann::json& margins, const std::string& source);

/// The CSV file names summary.json refers to (runs[].csv and fig3.csv).
std::vector<std::string> csv_files_of(const nlohmann::json& summary, const std::string& source);

}  // namespace quadcert::reports
