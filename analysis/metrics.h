// Run metrics of a simulated trajectory (what `simulate` writes to summary.json).
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "controllers/simulation.h"
#include "model/disturbance.h"
#include "analysis/metrics_params.h"

namespace quadcert::analysis {

/// Metrics of one channel j (tracking error ε_j = x1_j − x1d_j).
struct ChannelMetrics {
  double settling_time;     ///< first t after which |ε| <= band until the end, s (NaN: never)
  double first_entry_time;  ///< first t with |ε| <= band, s (NaN: never)
  double overshoot;         ///< largest excursion of ε past zero, opposite to its initial sign, rad
  /// max |ε| over the steady window t − t0 >= metrics.steady_after, rad (NaN: the run ends
  /// before it). It replaces "the peak after settling", which is the band itself whenever the
  /// band is entered from outside (the crossing is its own maximum).
  double steady_peak_error;
  double iae;               ///< ∫|ε| dt, rad·s
  double ise;               ///< ∫ε² dt, rad²·s
  double peak_u;            ///< max |u| (commanded), N·m
  double peak_u_ratio;      ///< max |u| / u_max, 1
  double time_saturated;    ///< time with |u| > u_max, s
  double last_saturated;    ///< last time with |u| > u_max, s (NaN: never saturated)
  double peak_lambda1;      ///< max |λ1|, rad
  double peak_lambda2;      ///< max |λ2|, rad/s
  double observer_peak_after;  ///< max |d − d̂_obs| for t >= observer_after (NaN: no observer)
  double observer_rms_after;   ///< RMS of d − d̂_obs over the same window
};

struct RunMetrics {
  std::array<ChannelMetrics, 3> channel;
};

/// The metrics of recorded samples (the output grid): peaks and crossings only at the records,
/// integrals by the trapezoid rule over them, so they change with the output step. Prefer
/// MetricsAccumulator / simulate_with_metrics (full rate); kept for saved trajectories.
RunMetrics compute_metrics(const std::vector<controllers::Record>& records, const controllers::ClosedLoopParams& p,
                           const MetricsParams& m);

/// The metrics of a run at full rate, from the integrator's own accepted steps (a StepObserver
/// given to controllers::simulate), so they do not depend on the output grid (`--dt-out`).
///
/// Between two accepted steps (t_a, t_b), h = t_b − t_a, the tracking error of each channel is the
/// cubic Hermite interpolant of ε and \dot ε = A(x_1)x_2 − \dot x_{1d} (paper eq. (7)) at both
/// ends (error O(h⁴), below DoPri5's local error O(h⁵) per unit time only by one order, so the
/// metrics agree with the exact ones to about the integrator's tolerance):
///   ε(s) = c_0 + c_1 s + c_2 s² + c_3 s³,  s = (t − t_a)/h ∈ [0, 1],
///   c_0 = ε_a, c_1 = h\dot ε_a, c_2 = 3(ε_b − ε_a) − h(2\dot ε_a + \dot ε_b), c_3 = 2(ε_a − ε_b) + h(\dot ε_a + \dot ε_b).
/// Its critical points split [0, 1] into monotone pieces; on each piece
///  * peaks (overshoot, max |ε|) are at the piece's ends,
///  * band crossings |ε| = band (settling, first entry) are located by bisection (event location),
///  * IAE = Σ |∫ ε| over the pieces between zeros of ε (exact for the cubic), ISE = ∫ ε² by 4-point
///    Gauss–Legendre (exact for the degree-6 polynomial).
/// Torque and auxiliary-state peaks are the maxima over the accepted steps; the time saturated
/// locates each crossing of |u| = u_max linearly between steps (as SaturationProfiler); the
/// observer error d − d̂ is measured at every step (peak) and integrated by the trapezoid rule (RMS).
/// settling_time is the time of the last entry into the band (0 when ε never leaves it);
/// steady_peak_error is max |ε| over t − t0 >= steady_after (the cubic's pieces clipped there).
class MetricsAccumulator final : public controllers::StepObserver {
 public:
  MetricsAccumulator(const controllers::ClosedLoopParams& p, const MetricsParams& m);
  bool on_step(const controllers::StepSample& s) override;
  /// The metrics of the steps seen so far.
  RunMetrics metrics() const;

 private:
  struct Channel {
    double e = 0, edot = 0, g = 0, z = 0;  // previous sample: error, its rate, |u|−u_max, d − d̂
    bool sat = false;
    double s0 = 0;                     // sign of the initial error
    double first_entry = 0, last_entry = 0;
    bool any_entry = false, in_band = false, started_in_band = false;
    double steady_peak = -1;  // < 0: no instant of the steady window seen yet
    ChannelMetrics m{};
    double obs_sq = 0, obs_t = 0, obs_peak = 0;
    bool any_obs = false;
  };
  void interval(Channel& c, double ta, double h, double ea, double eda, double eb, double edb) const;
  controllers::ClosedLoopParams p_;
  MetricsParams mp_;
  model::Disturbance dist_;
  bool has_obs_;
  bool first_ = true;
  double t0_ = 0, t_prev_ = 0;
  std::array<Channel, 3> ch_{};
};

/// Simulates `p` with a MetricsAccumulator attached: the result (records at s.output_dt) and the
/// full-rate metrics.
struct MetricsRun {
  controllers::SimulationResult result;
  RunMetrics metrics;
};
MetricsRun simulate_with_metrics(const controllers::ClosedLoopParams& p, const controllers::SimulationParams& s,
                                 const MetricsParams& m);

}  // namespace quadcert::analysis
