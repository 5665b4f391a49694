// Closed loops shared by the controller tests: the paper's Section 4 defaults.
#pragma once

#include "controllers/closed_loop.h"
#include "controllers/simulation.h"

namespace quadcert::controllers::testing {

/// Scenario 2 (Table 1 disturbance, u_max = 0.5 N·m) with the given controller.
inline ClosedLoopParams scenario2(ControllerKind k, DisturbanceEstimate e) {
  ClosedLoopParams p;
  p.controller = k;
  p.dhat = e;
  p.disturbance.kind = model::DisturbanceKind::kTable1;
  return p;
}

/// Scenario 1 (d = 0, u_max = (0.03, 0.03, 0.005) N·m).
inline ClosedLoopParams scenario1(ControllerKind k) {
  ClosedLoopParams p;
  p.controller = k;
  p.dhat = DisturbanceEstimate::kKnown;
  p.plant.u_max = Vec3d(0.03, 0.03, 0.005);
  return p;
}

inline Vec3d get3(const State& x, int at) {
  return {x[static_cast<std::size_t>(at)], x[static_cast<std::size_t>(at + 1)], x[static_cast<std::size_t>(at + 2)]};
}

}  // namespace quadcert::controllers::testing
