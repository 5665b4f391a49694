// Uses the installed headers and library: one short Scenario-2 FDOACM simulation.
#include <quadcert/controllers/simulation.h>  // the installed path …
#include "controllers/simulation.h"           // … and the include-root form both resolve

#include <cstdio>

int main() {
  quadcert::controllers::ClosedLoopParams p;
  p.disturbance.kind = quadcert::model::DisturbanceKind::kTable1;
  quadcert::controllers::SimulationParams s;
  s.horizon = 1.0;
  s.output_dt = 0.0;
  const auto res = quadcert::controllers::simulate(p, s);
  std::printf("ok=%d rhs_evals=%ld\n", res.ok ? 1 : 0, res.stats.rhs_evals);
  return res.ok ? 0 : 1;
}
