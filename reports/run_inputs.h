// What the HTML report is made from: the files of a run directory (summary.json, the CSVs it
// names, and certificate*.json / worst_case.json / worst_disturbance.csv when present). The
// report reads only these, never re-runs anything, so `quadcert report RUN_DIR` rebuilds exactly
// the index.html that `quadcert reproduce` wrote.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "reports/csv_table.h"

namespace quadcert::reports {

struct NamedJson {
  std::string file;  ///< file name inside the run directory
  nlohmann::json json;
};

struct RunInputs {
  nlohmann::json summary;                      ///< summary.json
  std::map<std::string, CsvTable> tables;      ///< every CSV the summary names, by file name
  std::vector<NamedJson> certificates;         ///< certificate*.json, sorted by name
  std::optional<NamedJson> worst_case;         ///< worst_case.json
  std::optional<CsvTable> worst_disturbance;   ///< worst_disturbance.csv (t,d_p,d_q,d_r)
  std::optional<CsvTable> worst_trajectory;    ///< trajectory.csv next to worst_case.json
};

/// The texts of a run directory's files, by file name (what reproduce has in memory).
using FileTexts = std::map<std::string, std::string>;

/// Parses and checks `files` (must hold summary.json and every CSV it names). `dir` only names
/// the directory in messages. Throws InputError naming the file and what is wrong with it.
RunInputs parse_run_inputs(const FileTexts& files, const std::string& dir);

/// Reads the report's files from `dir` and parses them (parse_run_inputs).
RunInputs load_run_dir(const std::filesystem::path& dir);

/// The CSV file names summary.json refers to (runs[].csv and fig3.csv).
std::vector<std::string> csv_files_of(const nlohmann::json& summary, const std::string& source);

}  // namespace quadcert::reports
