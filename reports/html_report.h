// The self-contained index.html of a run (ANALYSIS.md §F): one file, CSS/JS/fonts/data inlined,
// no network request of any kind. Made only from RunInputs (the run directory's JSON and CSV).
//
// Sections: summary and the "paper says / we measured" claims, the paper's Figures 3–9 as
// interactive uPlot charts (drag to zoom, double-click to reset, hover for values, click a
// legend entry to hide it), metrics per controller, the certificate table(s) with each
// condition typeset by KaTeX, the worst case (or "not run"), and the configuration (every
// parameter file byte for byte, with its SHA-256).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "reports/run_inputs.h"

namespace quadcert::reports {

/// Plotted series are rounded to this many significant digits in the page (the CSVs keep 10).
inline constexpr int kPlotDigits = 6;

/// The page. Deterministic: the same inputs give byte-identical output. Throws InputError when
/// the inputs lack what a section needs, std::runtime_error when this binary was built without
/// the front-end bundle (see reports/web_assets.h).
std::string render_report_html(const RunInputs& in);

/// A certificate check (one entry of certificate.json's "checks") whose verdict certifies nothing:
/// its `vacuous` field is true, or its note says VACUOUS (e.g. a time bound evaluated from a start
/// already inside the target set). The report marks such rows visibly.
bool check_is_vacuous(const nlohmann::json& check);

/// `s` with & < > " ' escaped for HTML text and attribute values.
std::string html_escape(const std::string& s);

}  // namespace quadcert::reports
