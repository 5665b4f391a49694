// The report's worst-case section (worst_case.json and the CSVs it names): the class searched and
// whether it breaks Assumption 1, the objective with its dopri5 confirmation and the verdict
// against random search, the families' best values, every start, and the figure of the worst
// disturbance, its rate, the error it causes and the search's progress.
#pragma once

#include <string>

#include "reports/html/figures.h"
#include "reports/html/run_inputs.h"

namespace quadcert::reports {

/// The <section id="worst-case"> ("not run" when there is no worst_case.json); adds its figure to F.
std::string worst_case_section(const RunInputs& in, Figures& F);

}  // namespace quadcert::reports
