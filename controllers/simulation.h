// Simulation of a closed loop (ANALYSIS.md §A): continuous or sampled-data control, Dormand–Prince
// 5(4) or RK4, exact stops at the disturbance's switch times and at sample instants.
#pragma once

#include <string>
#include <vector>

#include "controllers/closed_loop.h"
#include "model/integrator_params.h"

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
  Vec3d u, u1;          ///< commanded torque, sat(u), N·m (a PlantPerturbation applies k∘u1(t − τ))
  Vec3d d;              ///< true disturbance, rad/s²
  Vec3d dhat;           ///< d̂ the law used, rad/s²
  Vec3d xhat2, dhat_obs;///< observer states (0 without observer)
};

struct SimulationResult {
  bool ok = true;          ///< false: the run stopped early (see message)
  std::string message;     ///< why it stopped (empty when ok)
  std::string variable;    ///< the variable that failed, if any
  bool stopped_by_observer = false;  ///< the StepObserver asked to stop (ok is false then)
  double t_end = 0.0;      ///< time reached, s
  std::vector<Record> records;  ///< at output_dt (up to the failure when !ok)
  State final_state{};
  model::IntegrationStats stats;
};

/// What a step observer sees after every accepted integrator step (and at t0 and at every
/// breakpoint, after the jump of sampled-data control): the full-rate signals, not the output grid.
struct StepSample {
  double t;                     ///< s
  const State* x;               ///< the accepted state
  const Signals<double>* sig;   ///< the law's signals at (t, x) (sampled mode: the held ones)
  Vec3d x1d;                    ///< reference at t, rad
};

/// A per-step callback of simulate() (a virtual call per accepted step; simulate allocates nothing
/// for it). Returning false stops the run: the result has ok = false, stopped_by_observer = true.
class StepObserver {
 public:
  virtual bool on_step(const StepSample& s) = 0;

 protected:
  ~StepObserver() = default;
};

/// Runs the closed loop `p`. Never throws for numerical trouble: a non-finite state, the Euler
/// singularity or a step-size underflow end the run with ok = false and a message naming the time
/// and the variable. Throws InputError when `p` or `s` is invalid. `observer` (optional) is called
/// after every accepted step; it costs one law evaluation per step in continuous mode.
///
/// Input delay τ = p.perturbation.input_delay > 0: the plant receives
/// u1(t − τ) = sat(u(x(t − τ), t − τ)), u1 = 0 before t0. The state history is kept at every
/// accepted step as (t_k, x_k, f(t_k, x_k)); x(t − τ) is the quintic Hermite interpolant through
/// three consecutive accepted steps of one smooth piece around t − τ (error O(h⁶), above the
/// method's local order 5; cubic only when a piece has fewer than three steps) and the law is
/// re-evaluated there, so the delayed torque keeps its saturation kinks where the state puts them.
/// Interaction with the adaptive step: every step is capped at τ/4 (max_step := min(max_step,
/// τ/4); rk4: dt := min(dt, τ/4)), so every stage time s of a trial step has s − τ <= t_k − 3τ/4,
/// t_k the last accepted step: the delayed value never depends on the step being tried (the method
/// stays explicit and its error estimate valid), and the history around t − τ holds at least three
/// steps, which the quintic needs. (The integrator's error control does not see the interpolation
/// error; the cap bounds it. A delay equation solved in one step per τ was off by 1e-6 rad in
/// tests/controllers/perturbation_test.cc; with the cap and the quintic it matches to 2e-11.)
/// t0 + τ, where u1(t − τ) jumps from 0, and t0 + kτ (k <= 5), where that jump reaches the k-th
/// derivative, are breakpoints. Costs one extra right-hand side per step.
SimulationResult simulate(const ClosedLoopParams& p, const SimulationParams& s, StepObserver* observer = nullptr);

/// The signals of `p` at (t, x) for continuous control, as a Record.
Record record_at(const ClosedLoopParams& p, const model::Disturbance& dist, double t, double piece_hint,
                 const State& x);

}  // namespace quadcert::controllers
