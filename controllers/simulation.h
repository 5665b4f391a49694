// Simulation of a closed loop (ANALYSIS.md §A): continuous or sampled-data control, Dormand–Prince
// 5(4) or RK4, exact stops at the disturbance's switch times and at sample instants.
#pragma once

#include <string>
#include <vector>

#include "controllers/closed_loop.h"
#include "model/integrator.h"

namespace quadcert::controllers {

struct SimulationParams {
  double t0 = 0.0;         ///< start time, s
  double horizon = 10.0;   ///< duration, s (the paper's figures span 10 s)
  double output_dt = 1e-3; ///< recording step, s (0: record nothing)
  model::IntegratorParams integrator;
  /// Largest number of recorded rows (a memory cap: horizon / output_dt must stay below it).
  long max_rows = 5'000'000;
  Problems validate(std::string_view prefix = "simulation") const;
};

/// One recorded instant: everything ANALYSIS.md §A asks a run to record.
struct Record {
  double t;
  Vec3d x1, x2;         ///< plant state, rad and rad/s
  Vec3d x1d;            ///< reference, rad
  Vec3d e1, e2;         ///< errors (10)–(11) (ccfntsm: e, ė)
  Vec3d lambda1, lambda2;
  Vec3d x2d;            ///< virtual control used, rad/s
  Vec3d u, u1;          ///< commanded, applied torque, N·m
  Vec3d d;              ///< true disturbance, rad/s²
  Vec3d dhat;           ///< d̂ the law used, rad/s²
  Vec3d xhat2, dhat_obs;///< observer states (0 without observer)
};

struct SimulationResult {
  bool ok = true;          ///< false: the run stopped early (see message)
  std::string message;     ///< why it stopped (empty when ok)
  std::string variable;    ///< the variable that failed, if any
  double t_end = 0.0;      ///< time reached, s
  std::vector<Record> records;  ///< at output_dt (up to the failure when !ok)
  State final_state{};
  model::IntegrationStats stats;
};

/// One accepted integrator step [ta, tb] of a simulation, with the integrator's own dense output
/// on it (DoPri5's continuous extension, RK4's cubic Hermite). A StepObserver sees every step, so
/// peaks, integrals and threshold crossings are computed at full rate, not on the output grid.
class StepView {
 public:
  double ta = 0.0, tb = 0.0;  ///< the step, s (ta == tb for the initial point)
  /// Every signal at t ∈ [ta, tb] (in sampled-data mode: with the torque held since the last sample).
  virtual Record record(double t) const = 0;
  /// The state at t ∈ [ta, tb].
  virtual const State& state(double t) const = 0;

 protected:
  ~StepView() = default;
};

/// Receives every step of a simulation (first the initial point, with ta == tb == t0). Called on
/// the simulating thread; it must not throw.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void on_step(const StepView& step) = 0;
};

/// Runs the closed loop `p`. Never throws for numerical trouble: a non-finite state, the Euler
/// singularity or a step-size underflow end the run with ok = false and a message naming the time
/// and the variable. Throws InputError when `p` or `s` is invalid. `observer` (optional) sees every
/// integrator step.
SimulationResult simulate(const ClosedLoopParams& p, const SimulationParams& s, StepObserver* observer = nullptr);

/// The signals of `p` at (t, x) for continuous control, as a Record.
Record record_at(const ClosedLoopParams& p, const model::Disturbance& dist, double t, double piece_hint,
                 const State& x);

}  // namespace quadcert::controllers
