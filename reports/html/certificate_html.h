// The report's certificate section: one table per certificate*.json of the run directory — every
// row's condition (KaTeX), value, margin, verdict with its evidence, whether the policy requires
// it, vacuous rows marked — and the certified gains.
#pragma once

#include <string>

#include "proofs_numeric/bound_series.h"
#include "reports/html/run_inputs.h"

namespace quadcert::reports {

/// The <section id="certificate"> ("not run" when the directory has no certificate). After each
/// certificate's table, one bound_series_figure per entry of its "series" (none without).
std::string certificate_section(const RunInputs& in);

/// One series (certificate_json.h series_from_json) as an inline SVG <figure class="bound-series">:
/// the guaranteed envelope as a staircase (V <= c_k from t_k on, drawn to the plot's right edge at
/// the last level) and the simulated V(t) as a line, on a log10 y axis spanning at most
/// kBoundPlotDecades decades below the largest value (smaller values, and V <= 0, are drawn on the
/// bottom edge; the caption says so); an HTML legend names the envelope's evidence and premise, the
/// caption the row's ratio_to_simulation (`row`: the matching check, null when none).
std::string bound_series_figure(const proofs::BoundSeries& s, const nlohmann::json& row, const std::string& id);
inline constexpr int kBoundPlotDecades = 10;

}  // namespace quadcert::reports
