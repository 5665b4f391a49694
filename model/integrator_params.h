// The integrator's settings and cost (model/integrator.h has the integration itself).
// A separate header so that types which carry IntegratorParams (SimulationParams, the observer's
// settings, every config section) do not pull Boost.Odeint into every translation unit.
#pragma once

#include <string>
#include <string_view>

#include "common/errors.h"

namespace quadcert::model {

enum class IntegratorKind { kDopri5, kRk4 };
IntegratorKind parse_integrator_kind(std::string_view s, std::string_view field);
std::string_view to_string(IntegratorKind k);

struct IntegratorParams {
  /// The method.
  IntegratorKind kind = IntegratorKind::kDopri5;
  /// Relative tolerance of the step-size control (kDopri5), 1.
  double rtol = 1e-8;
  /// Absolute tolerance of the step-size control (kDopri5), state units.
  double atol = 1e-10;
  /// kRk4: the fixed step; kDopri5: the first trial step, s.
  double dt = 1e-4;
  /// kDopri5: the largest step allowed, s (0: no limit).
  double max_step = 0.0;
  /// Upper bound on accepted steps over the whole run (a guard against stiffness/chattering).
  long max_steps = 20'000'000;
  /// kDopri5: norm of the scaled error estimate: true = RMS over the state (Hairer's and SciPy's
  /// convention), false = max norm (Odeint's default, stricter by up to sqrt(dim)).
  bool rms_norm = true;

  Problems validate(std::string_view prefix = "simulation.integrator") const;
};

/// What the integration cost.
struct IntegrationStats {
  long rhs_evals = 0;  ///< right-hand-side evaluations
  long steps = 0;      ///< accepted steps
  long segments = 0;   ///< breakpoint-to-breakpoint segments
};

}  // namespace quadcert::model
