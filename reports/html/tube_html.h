// The report's reachable-tube section (from reach.json and its CSVs, `quadcert reach`): the
// verdict and its evidence, the rows (proved bound, best attack in the same class, their ratio:
// the bracket that holds the true worst case), the observer's bound, and per channel a plot of the
// proved band of x1 − x1d (a staircase over the recorded steps) with the attack's trajectory and
// the file's own run drawn inside it, and the spec band after settle_by.
#pragma once

#include "reports/html/section.h"
#include "reports/html/run_inputs.h"

namespace quadcert::reports {

/// The section.
Section tube_section(const ReachInputs& in);

}  // namespace quadcert::reports
