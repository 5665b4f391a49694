// Region of attraction of the configured quadrotor loop: the closed loop of
// controllers/closed_loop.h as an roa::OdeSystem.
//
// Sample coordinates (6): s = (e_φ, e_θ, e_ψ, p, q, r) — the initial attitude error
// x1(t0) − x1d(t0), rad, and the body rates x2(t0), rad/s. Everything else starts at the file's
// values (λ1, λ2, d̂; x̂2(0) = x2(0) unless the file sets it; the command filter, when enabled, at
// the analytic x2d(t0) as controllers::initial_state does).
// Classification (analysis/roa_trajectory.h):
//   converged — max_j |x1_j − x1d_j(t)| < settle_band (metrics.settle_band), held for the dwell;
//   diverged  — max |x_i| > divergence_bound or a non-finite entry;
//   singular  — cos θ < plant.cos_theta_min (signed, as model::check_euler_singularity: a step
//               across the thin band is a crossing all the same).
// The disturbance is the file's d(t) (its switch times are the integrator's breakpoints) plus the
// per-run parameter w ∈ ℝ³, a constant added to d (rad/s²; w = 0 unless a generalised cell map
// draws it). Only continuous control (simulation.sampled.enabled = false) is supported.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "analysis/roa_system.h"
#include "analysis/roa_quadrotor_params.h"
#include "controllers/closed_loop.h"
#include "model/disturbance.h"

namespace quadcert::analysis::roa {

class QuadrotorSystem final : public OdeSystem {
 public:
  /// Copies the loop; throws InputError when it is invalid or uses sampled-data control.
  QuadrotorSystem(const controllers::ClosedLoopParams& loop, bool sampled_data, const QuadrotorRoaParams& p);

  int dim() const override { return controllers::kStateDim; }
  int sample_dim() const override { return 6; }
  int param_dim() const override { return 3; }
  double t0() const override { return p_.t0; }
  void initial_state(const double* s, double* x) const override;
  void sample_of(double t, const double* x, double* s) const override;
  void rhs(double t, const double* x, const double* w, double* dx) const override { rhs_on(t, t, x, w, dx); }
  void rhs_on(double t, double hint, const double* x, const double* w, double* dx) const override;
  bool converged(double t, const double* x) const override;
  double divergence_bound() const override { return p_.divergence_bound; }
  bool singular(double t, const double* x) const override;
  double next_breakpoint(double t) const override;

  /// The sample of the file's own initial state (the base point of the slices).
  std::vector<double> file_sample() const;
  const controllers::ClosedLoopParams& loop() const { return loop_; }

 private:
  controllers::ClosedLoopParams loop_;
  QuadrotorRoaParams p_;
  model::Disturbance dist_;
  std::vector<double> breaks_;
  controllers::State base_{};
};

}  // namespace quadcert::analysis::roa
