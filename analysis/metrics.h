// Run metrics of a simulated trajectory (what `simulate` writes to summary.json).
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "controllers/simulation.h"

namespace quadcert::analysis {

struct MetricsParams {
  /// Settling band on the tracking error |x1 − x1d|, rad.
  double settle_band = 0.01;
  /// Observer errors are measured for t >= this time (after the initial transient), s.
  double observer_after = 1.0;
  Problems validate(std::string_view prefix = "metrics") const;
};

/// Metrics of one channel j (tracking error ε_j = x1_j − x1d_j).
struct ChannelMetrics {
  double settling_time;     ///< first t after which |ε| <= band until the end, s (NaN: never)
  double first_entry_time;  ///< first t with |ε| <= band, s (NaN: never)
  double overshoot;         ///< largest excursion of ε past zero, opposite to its initial sign, rad
  double peak_error_after_settling;  ///< max |ε| after settling_time, rad (NaN: never settled)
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

RunMetrics compute_metrics(const std::vector<controllers::Record>& records, const controllers::ClosedLoopParams& p,
                           const MetricsParams& m);

}  // namespace quadcert::analysis
