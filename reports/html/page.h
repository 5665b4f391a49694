// The self-contained index.html of a run (ANALYSIS.md §F): one file, CSS/JS/fonts/data inlined,
// no network request of any kind. Made only from RunInputs (the run directory's JSON and CSV).
//
// One layout for the run directory of every command; the files present add their sections:
// reproduce's summary.json: the "paper says / we measured" claims, the paper's Figures 3–9 as
// interactive uPlot charts (drag to zoom, double-click to reset, hover for values, click a
// legend entry to hide it), metrics per controller, and (always, with "not run" when absent) the
// certificate and worst case, and the configuration (every parameter file byte for byte, with its
// SHA-256). Otherwise: simulate's run (run_section.h), the certificate table(s) with each
// condition typeset by KaTeX, its evidence and the certified gains, the worst case, the margins
// (margins_section.h), the region of attraction (roa_section.h), the sweep (sweep_section.h),
// and the provenance (run.json).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "reports/html/run_inputs.h"

namespace quadcert::reports {

/// Plotted series are rounded to this many significant digits in the page (the CSVs keep 10).
inline constexpr int kPlotDigits = 6;

/// The page. Deterministic: the same inputs give byte-identical output. Throws InputError when
/// the inputs lack what a section needs, std::runtime_error when this binary was built without
/// the front-end bundle (see reports/html/web_assets.h).
std::string render_report_html(const RunInputs& in);

/// A certificate check (one entry of certificate.json's "checks") whose verdict certifies nothing:
/// its `vacuous` field is true, or its note says VACUOUS (e.g. a time bound evaluated from a start
/// already inside the target set). The report marks such rows visibly.
bool check_is_vacuous(const nlohmann::json& check);

/// `s` with & < > " ' escaped for HTML text and attribute values.
std::string html_escape(const std::string& s);

}  // namespace quadcert::reports
