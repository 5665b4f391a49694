// The report's gain-tuning section (`quadcert tune`): what was tuned and how, the gains
// before and after, every constraint of the tune problem before and after with its evidence (the
// failing ones marked), the certificate's required rows before and after, the ISE and peak |u|
// of the file's first run, and that run's trajectories before and after on the same axes. It
// reads the result (tune.json, reports/formats/tune_json.h) and the simulated trajectories only; it
// recomputes nothing.
#pragma once

#include <string>

#include "analysis/tune.h"
#include "reports/formats/tune_outputs.h"
#include "reports/html/section.h"

namespace quadcert::reports {

/// The <section id="tune">. Throws InputError when a trajectory's columns differ in length from
/// its t.
Section tune_section(const analysis::TuneResult& r, const TuneTrajectories& t);

}  // namespace quadcert::reports
