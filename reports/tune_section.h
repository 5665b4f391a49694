// The report's gain-tuning section (`quadcert tune`): what was tuned and how, the gains
// before and after, every constraint of the tune problem before and after with its evidence (the
// failing ones marked), the certificate's required rows before and after, the ISE and peak |u|
// of the file's first run, and that run's trajectories before and after on the same axes. It
// reads the result (tune.json, reports/tune_json.h) and the simulated trajectories only; it
// recomputes nothing.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "analysis/tune.h"
#include "reports/report_section.h"

namespace quadcert::reports {

/// One simulated run: the samples of the file's first run with one set of gains.
struct TuneTrajectory {
  std::vector<double> t;                     ///< s
  std::array<std::vector<double>, 3> error;  ///< attitude error x1 − x1d per channel (φ, θ, ψ), rad
  std::array<std::vector<double>, 3> u;      ///< commanded torque u per channel (p, q, r), N·m (the u peak_u measures)
};

/// The file's first run with the file's gains (before) and the tuned gains (after); either may be
/// empty (t empty: not simulated), then the section says so.
struct TuneTrajectories {
  std::string run;                   ///< the run's label, e.g. "FDOACM"
  TuneTrajectory before, after;
  std::array<double, 3> u_max{};     ///< N·m per channel (0: no ±u_max lines)
};

/// The <section id="tune">. Throws InputError when a trajectory's columns differ in length from
/// its t.
Section tune_section(const analysis::TuneResult& r, const TuneTrajectories& t);

}  // namespace quadcert::reports
