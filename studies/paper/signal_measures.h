// Measures of sampled signals used by the "paper says / we measured" claims (studies/paper/claims.h).
// Each works on samples (t_i, v_i) with t increasing; a window [t0, t1] selects the samples with
// t0 <= t_i <= t1. Definitions are exact and documented, so a verdict can be recomputed by hand.
#pragma once

#include <vector>

namespace quadcert::studies {

/// First time s in [t0, t1] such that |v(t_i)| <= band for every sample with s <= t_i <= t1.
/// +infinity when the last sample of the window is outside the band (it never settles: a failure,
/// not a missing value); NaN only when the window holds no sample.
double settle_time_within(const std::vector<double>& t, const std::vector<double>& v, double band, double t0,
                          double t1);

/// Last sample time with |v| > threshold; NaN when |v| <= threshold everywhere.
double last_time_above(const std::vector<double>& t, const std::vector<double>& v, double threshold);

/// max |v| over the window (0 for an empty window).
double max_abs(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1);

/// Total variation Σ |v_i − v_{i−1}| over consecutive samples both inside the window.
double total_variation(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1);

/// Excess total variation of an estimate over the signal it estimates, over the window:
///   (TV(v̂) − TV(v)) / TV(v).
/// 0 for an estimate that rises and falls exactly as the signal does; chattering (rapid back
/// and forth) adds variation that the signal does not have. NaN when TV(v) = 0.
double excess_variation(const std::vector<double>& t, const std::vector<double>& estimate,
                        const std::vector<double>& signal, double t0, double t1);

/// Number of reversals of the slope of v over the window: slopes s_i = Δv/Δt with
/// |s_i| <= dead_band are skipped, and a reversal is a change of sign between consecutive
/// remaining slopes. Counts oscillations faster than the sampling can smooth out.
int slope_reversals(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1,
                    double dead_band);

/// Overshoot of an estimate after a step of the signal at ts: with Δ = signal at the first sample
/// after ts minus signal at the last sample before ts (a sample at ts itself is skipped), the largest (v̂ − v)·sign(Δ)/|Δ| over (ts, ts + window], at least 0.
/// 0.1 means the estimate went 10 % of the step past the true value. NaN when |Δ| < 1e-9.
double step_overshoot(const std::vector<double>& t, const std::vector<double>& estimate,
                      const std::vector<double>& signal, double ts, double window);

}  // namespace quadcert::studies
