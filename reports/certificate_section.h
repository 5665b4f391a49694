// The report's certificate section: one table per certificate*.json of the run directory — every
// row's condition (KaTeX), value, margin, verdict with its evidence, whether the policy requires
// it, vacuous rows marked — and the certified gains.
#pragma once

#include <string>

#include "reports/run_inputs.h"

namespace quadcert::reports {

/// The <section id="certificate"> ("not run" when the directory has no certificate).
std::string certificate_section(const RunInputs& in);

}  // namespace quadcert::reports
