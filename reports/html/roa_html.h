// The report's region-of-attraction section, from roa.json and the files it names:
// the classification rule, the 6-D box's counts and converged measure (evidence `sampled`: a
// finite design, no counterexample search), the 3-D attitude hulls, the certified estimate's
// status, and per slice a table (sampled counts and areas, CGAL hull and alpha-shape areas with the
// non-converged samples inside them, the cell map's basin, the sampled-vs-cell-map disagreement)
// and a plot: the cell map (roa_cells_<slice>.csv: basin, target) as an image with the slice's
// samples (roa_slice_<slice>.csv, when written) coloured by class on top, the convex hull
// (dashed) and alpha-shape boundary of the converged samples, and the certified level set
// {V <= c} (the outline of roa.json's certified_mask) when there is one.
#pragma once

#include "reports/html/section.h"
#include "reports/html/run_inputs.h"

namespace quadcert::reports {

/// The section. Throws InputError when a cell map is not the grid roa.json says.
Section roa_section(const RoaInputs& in);

}  // namespace quadcert::reports
