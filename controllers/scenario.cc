#include "controllers/scenario.h"

namespace quadcert::controllers {

ClosedLoopParams Scenario::loop_for(const RunSpec& r) const {
  ClosedLoopParams p = loop;
  p.controller = r.controller;
  p.dhat = r.dhat;
  return p;
}

SimulationParams Scenario::simulation_for(const RunSpec& r) const {
  SimulationParams s = simulation;
  if (r.integrator) s.integrator = *r.integrator;
  return s;
}

const RunSpec& Scenario::run(const std::string& name) const {
  if (runs.empty()) throw InputError("runs", "[]", "must list at least one run");
  if (name.empty()) return runs.front();
  std::string names;
  for (const RunSpec& r : runs) {
    if (to_string(r.controller) == name) return r;
    names += (names.empty() ? "" : ", ") + std::string(to_string(r.controller));
  }
  throw InputError("--controller", name, "is not a run of this parameter file (runs: " + names + ")");
}

}  // namespace quadcert::controllers
