// Saturation profile of a run at full rate (ANALYSIS.md §E): per channel, from the
// integrator's own accepted steps (controllers::StepObserver), not from the output grid.
//
// With g_j(t) = |u_j(t)| − u_{j,max} (u the commanded torque (16), u_max of (9)), channel j is
// saturated where g_j > 0. Between two accepted steps (t_a, g_a), (t_b, g_b) of opposite status
// the crossing is placed by linear interpolation, t_c = t_a + (t_b − t_a) g_a / (g_a − g_b)
// (error O(h²) in t_c; in sampled-data mode u is held, steps meet at the sample instant and the
// crossing is exact). Time saturated, episodes and their lengths follow from these crossings.
#pragma once

#include <array>

#include "controllers/simulation.h"

namespace quadcert::analysis {

/// The saturation profile of one channel.
struct ChannelSaturation {
  double peak_u_ratio = 0.0;     ///< max |u|/u_max over the accepted steps, 1
  double time_saturated = 0.0;   ///< measure of {t : |u| > u_max}, s
  int episodes = 0;              ///< number of maximal saturated intervals
  double longest_episode = 0.0;  ///< length of the longest, s (an open one counts up to the end)
  double first_entry = 0.0;      ///< start of the first episode, s (NaN: never saturated)
  double time_to_leave = 0.0;    ///< end − start of the first episode, s (NaN: never saturated or never left)
  bool saturated_at_end = false; ///< the last episode is still open at the end of the run
  double peak_lambda1 = 0.0;     ///< max |λ1_j| over the accepted steps, rad
  double peak_lambda2 = 0.0;     ///< max |λ2_j|, rad/s
};

struct SaturationProfile {
  std::array<ChannelSaturation, 3> channel;
  long samples = 0;     ///< accepted steps seen (with t0 and the breakpoints)
  double t_end = 0.0;   ///< last time seen, s
};

/// Builds a SaturationProfile from the steps of one simulation (allocation-free per step).
class SaturationProfiler final : public controllers::StepObserver {
 public:
  explicit SaturationProfiler(const Vec3d& u_max);
  bool on_step(const controllers::StepSample& s) override;
  /// The profile so far (an open episode is closed at the last time seen).
  SaturationProfile profile() const;

 private:
  Vec3d u_max_;
  SaturationProfile acc_{};
  std::array<double, 3> g_prev_{};
  std::array<double, 3> episode_start_{};
  std::array<bool, 3> sat_prev_{};
  double t_prev_ = 0.0;
  bool first_ = true;
};

/// Simulates `p` with `s` and returns the profile of its steps and the simulation's status.
struct SaturationRun {
  SaturationProfile profile;
  bool ok = true;
  std::string message;
};
SaturationRun saturation_profile(const controllers::ClosedLoopParams& p, const controllers::SimulationParams& s);

}  // namespace quadcert::analysis
