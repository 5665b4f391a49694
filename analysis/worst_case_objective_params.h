// The settings of the worst-case objectives (analysis/worst_case_objective.h): which objective, its
// names, and how a peak is smoothed. Data only, so that the config layer can carry them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "common/errors.h"

namespace quadcert::analysis {

enum class ObjectiveKind { kPeakError, kIse, kPeakObserverError, kTimeSaturated, kMinSaturationMargin };
ObjectiveKind parse_objective_kind(std::string_view s, std::string_view field);
std::string_view to_string(ObjectiveKind k);
/// The names parse_objective_kind() accepts.
const std::vector<std::string>& objective_names();
/// +1: the worst case maximises the objective; −1: it minimises it (min_saturation_margin).
double objective_sense(ObjectiveKind k);
/// Unit of the reported value.
std::string_view objective_unit(ObjectiveKind k);

/// What Ipopt maximises for a peak objective (peak_error, peak_observer_error):
///  - kTarget: the signal at the start point's peak, Σ = s* · r_{k*, j*} with (k*, j*, s*) the grid
///    index, channel and sign where |r| is largest at the start. Smooth, and for a loop that
///    responds nearly linearly to d (the FDO cancels most of d) nearly linear in z, so its
///    maximiser is a vertex of the class (bang-bang at the rate limit) that an interior-point
///    method reaches in a few iterations. E (the true peak over the window) is >= Σ everywhere.
///  - kSoftmax: the log-sum-exp of |r| over the whole window (an upper bound of E); its maximiser
///    favours broad peaks and it has a local maximum at nearly every vertex.
/// Default kTarget (docs/PERFORMANCE.md, "Worst case", compares both with random search).
enum class PeakMethod { kTarget, kSoftmax };
PeakMethod parse_peak_method(std::string_view s, std::string_view field);
std::string_view to_string(PeakMethod m);

struct ObjectiveParams {
  /// Which objective.
  ObjectiveKind kind = ObjectiveKind::kPeakError;
  /// How a peak objective is smoothed for Ipopt (see PeakMethod).
  PeakMethod peak_method = PeakMethod::kTarget;
  /// The target of kTarget, set per Ipopt start (target_index < 0: none, the softmax is used).
  long target_index = -1;
  int target_channel = 0;
  double target_sign = 1.0;
  /// Only t ≥ after counts (the "settling time" of peak_error), s.
  double after = 2.0;
  /// κ: relative sharpness of the log-sum-exp. Each Ipopt start uses β = κ / scale, scale = E at
  /// its start point (peaks) or max |u_j|/ū_j there (margins), so that Σ exceeds E by at most
  /// E·log(#points near the peak)/κ whatever the units, 1.
  double sharpness = 100.0;
  /// β of the log-sum-exp, absolute, in 1/(unit of r) (peaks) or 1 (margins); 0: from κ as above.
  double beta = 0.0;
  /// δ: width of the logistic in time_saturated, relative to ū_j, 1.
  double saturation_width = 0.02;

  /// β for a given scale: `beta` when set, else κ / scale.
  double beta_for(double scale) const;
  /// The scale of E that β is relative to (E for peaks, 1 − E = max |u|/ū for margins).
  double scale_of(double exact) const;
  Problems validate(std::string_view prefix = "worst_case") const;
};

}  // namespace quadcert::analysis
