// A scenario: the closed loop's constants, the simulation settings and the loops (runs) to
// compare — everything a parameter file says about *what runs*, without the file itself
// (configs/config.h adds the provenance and the analysis sections). Certification and every
// analysis take a Scenario, so a C++ or Python user can build one without a file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "controllers/simulation.h"

namespace quadcert::controllers {

/// One closed loop the scenario runs: a controller and what it uses as d̂.
struct RunSpec {
  ControllerKind controller = ControllerKind::kFdoacm;
  DisturbanceEstimate dhat = DisturbanceEstimate::kObserver;
  std::string label;  ///< shown in reports, e.g. "FACM (no observer)"
  /// This run's integrator when it differs from simulation.integrator (the CCFNTSM observer's
  /// sign() chatters, which an error-controlled method resolves only with vanishing steps).
  std::optional<model::IntegratorParams> integrator;
};

struct Scenario {
  ClosedLoopParams loop;       ///< every constant (controller/dhat: those of runs[0])
  SimulationParams simulation;
  std::vector<RunSpec> runs;   ///< at least one

  /// The closed loop of one run.
  ClosedLoopParams loop_for(const RunSpec& r) const;
  /// The simulation settings of one run (its integrator override applied).
  SimulationParams simulation_for(const RunSpec& r) const;
  /// The run whose controller is `name` ("" : the first). Throws InputError naming the choices.
  const RunSpec& run(const std::string& name) const;
};

}  // namespace quadcert::controllers
