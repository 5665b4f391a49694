// The report's sections for any run directory that is not a reproduce one (there is a report
// for every run): the one run of `quadcert simulate` (trajectories and metrics from summary.json
// and trajectory.csv), the parameters a result was computed with (every JSON output embeds its
// resolved parameters: the certified gains are shown beside the certificate), and the run's
// provenance (run.json: command, parameter file, SHA-256, version, files).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "reports/formats/csv_table.h"
#include "reports/html/section.h"
#include "reports/html/run_inputs.h"

namespace quadcert::reports {

/// The page's title: the parameter file's title (summary, certificate, worst case, margins or
/// ROA JSON, in that order), else its name, else run.json's config file name.
std::string page_title(const RunInputs& in);

/// The run of `quadcert simulate`: attitude and errors, torques against ±u_max, λ, disturbance and
/// estimate, and the metrics table. Throws InputError when trajectory.csv lacks a column.
Section simulate_section(const nlohmann::json& summary, const CsvTable& trajectory);

/// The gains and limits a result was computed with (resolved_parameters' controller, observer,
/// plant, disturbance, initial sections) as a table; "" when `resolved` is not an object.
std::string parameters_table(const nlohmann::json& resolved, const std::string& css_class = "gains");

/// One line of the gains that define a loop: the controller's K1..K4, C1..C4, the observer's k,
/// A1, A2 and the plant's u_max, as "K1 = [5, 5, 5], ...", those present.
std::string gains_summary(const nlohmann::json& resolved);

/// Provenance of a run directory with run.json: command, parameter file and SHA-256, version and
/// git revision, the files, the defaults applied and warnings, all resolved parameters.
Section provenance_section(const RunInputs& in);

}  // namespace quadcert::reports
