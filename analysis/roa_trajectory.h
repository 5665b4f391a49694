// Region of attraction: one trajectory of an OdeSystem, integrated until a verdict.
//
// Dormand–Prince 5(4) with step-size control (Boost.Odeint's controlled runge_kutta_dopri5, the
// library the simulator uses) stepping onto the system's breakpoints, with early termination:
// after every accepted step the state is classified (analysis/roa_system.h):
//   diverged  — a non-finite entry or norm(x) > divergence_bound(),
//   singular  — singular(t, x),
//   converged — converged(t, x) has held at every accepted step for `dwell` seconds; the time
//               to converge is the first instant of that stay,
//   undecided — t reached t0 + horizon, or the step control failed (step below min_step or more
//               than max_steps accepted steps; `step_failure` says which).
// A Workspace is allocated once per worker; a run allocates nothing.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "analysis/roa_system.h"
#include "common/errors.h"
#include "analysis/roa_trajectory_params.h"

namespace quadcert::analysis::roa {

struct TrajectoryResult {
  Outcome outcome = Outcome::kUndecided;
  /// Converged: the first time of the final stay in the target set, s (NaN otherwise).
  double t_converge = 0.0;
  /// Time at which the run stopped, s.
  double t_end = 0.0;
  long steps = 0;       ///< accepted steps
  long rhs_evals = 0;   ///< evaluations of f
  bool step_failure = false;  ///< undecided because the step control failed, not the horizon
};

/// Scratch for runs of one system (one per worker process).
class Workspace {
 public:
  explicit Workspace(const OdeSystem& sys);
  ~Workspace();
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
  Workspace(Workspace&&) noexcept;

  /// Runs from sample s (sample_dim() entries) with parameter w (param_dim() entries or nullptr).
  /// On return state() holds the final state.
  TrajectoryResult run(const double* s, const double* w, const TrajectoryParams& p);
  /// Integrates from the full state x0 at t0 over [t0, t0 + duration] without classification
  /// except divergence/singularity (cell mapping); returns kUndecided when it ran to the end.
  TrajectoryResult flow(const double* x0, double t0, double duration, const double* w, const TrajectoryParams& p);
  const std::vector<double>& state() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace quadcert::analysis::roa
