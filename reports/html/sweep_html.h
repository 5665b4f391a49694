// The report's sweep section, from sweep.json and sweep.csv (reports/html/sweep_inputs.h):
//  - a summary (design kind, sampler and seed, points, counts per status, ranks/jobs/chunks,
//    wall time, evidence) and the swept parameters;
//  - the probability table: successes / trials, p and the Clopper–Pearson 95 % interval of the
//    file, beside the interval recomputed here (analysis/binomial.h) — a disagreement is marked;
//  - the worst points, and every point without a result (failed, timeout, invalid) with its message;
//  - plots: exactly two grid parameters → a heat map per quantity (an HTML table of coloured
//    cells, one per grid point, the points without a result in their own colour with a mark);
//    one grid parameter → each quantity against it (uPlot, a red line at each point without a
//    result); Monte Carlo → a histogram per quantity (inline SVG; the points without a value are
//    counted in its caption). Self-contained: no network.
#pragma once

#include "reports/html/section.h"
#include "reports/html/run_inputs.h"

namespace quadcert::reports {

/// The section. Throws InputError when a grid point of sweep.csv is not a point of the grid
/// sweep.json describes, or one grid point has two rows.
Section sweep_section(const SweepInputs& in);

}  // namespace quadcert::reports
