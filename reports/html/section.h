// A section of the HTML report made by its own file (margins_section.h, roa_section.h,
// run_section.h): its HTML and the plots it adds to the page's embedded data (#qc-data), which
// reports/web/src/report.js draws with uPlot. render_report_html (html_report.h) lays the
// sections out and merges their data; a section knows nothing of the others.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace quadcert::reports {

struct Section {
  std::string id;     ///< the <section>'s id (the page's table of contents links to it)
  std::string nav;    ///< its entry in the table of contents
  std::string html;   ///< <section id=...>...</section>
  nlohmann::json datasets = nlohmann::json::object();  ///< name → {"t": [...], "columns": {name: [...]}}
  nlohmann::json figures = nlohmann::json::array();    ///< {"id", "panels": [...]} as report.js reads them
};

/// A number for a table cell: 4 significant digits, scientific when tiny or huge, "—" when not a
/// finite number (null, a string, ...).
std::string cell_number(const nlohmann::json& v, int digits = 4);
/// j[key] as text ("—" or `fallback` when absent or null).
std::string cell_text(const nlohmann::json& j, const char* key, const std::string& fallback = "—");
/// A plotted value: rounded to kPlotDigits significant digits.
double plot_value(double v);
/// A plotted column: every value rounded to kPlotDigits significant digits, non-finite → null (a gap).
nlohmann::json plot_column(const std::vector<double>& v);
/// The <div class="figure"> with one plot <div> per panel of `fig` (its "id" and "panels"), with
/// an optional heading and caption.
std::string figure_html(const nlohmann::json& fig, const std::string& heading = "", const std::string& caption = "");
/// A series of a panel: column `col` of dataset `ds`.
nlohmann::json series(const std::string& ds, const std::string& col, const std::string& label, const std::string& colour);

}  // namespace quadcert::reports
