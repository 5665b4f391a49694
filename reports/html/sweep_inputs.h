// Reading a sweep's two files back for the report: sweep.json (the design, the
// quantity columns, counts per status, Clopper–Pearson probabilities, worst points) and
// sweep.csv (`index,<param paths>,status,message,<quantities>`, one row per point in index
// order, an empty cell for a value a point does not have, message CSV-quoted).
#pragma once

#include <string>
#include <vector>

#include "reports/html/run_inputs.h"

namespace quadcert::reports {

/// The statuses a sweep point can have, in the order the report lists them.
inline const std::vector<std::string>& sweep_statuses() {
  static const std::vector<std::string> s = {"ok", "failed", "timeout", "invalid"};
  return s;
}

/// Parses sweep.json and sweep.csv (`dir` names the directory in messages) and checks that they
/// agree: sweep.json has a design (with kind and params[].path) and columns[].name; sweep.csv has
/// index, status, message, every swept path and every listed column; design.points rows (when
/// given) with strictly increasing indices; every status one of ok|failed|timeout|invalid; and
/// the counts per status equal those of sweep.json's counts (when given). Throws InputError
/// naming the file and what is wrong with it.
SweepInputs parse_sweep_inputs(const std::string& json_text, const std::string& csv_text, const std::string& dir);

/// The swept parameter paths of sweep.json (design.params[].path), in order.
std::vector<std::string> sweep_param_paths(const nlohmann::json& sweep);
/// The quantity columns of sweep.json (columns[].name), in order.
std::vector<std::string> sweep_quantity_names(const nlohmann::json& sweep);

}  // namespace quadcert::reports
