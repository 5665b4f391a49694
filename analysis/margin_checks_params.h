// The thresholds of the margin rows M.<margin> (analysis/margin_checks.h): the
// `margins.thresholds:` map of a parameter file. Data only, so that the config layer can carry them.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "analysis/margins_params.h"
#include "common/errors.h"

namespace quadcert::analysis {

/// Thresholds τ of the margin rows (a `margins.thresholds:` map, indexed by MarginKind; absent:
/// no row). Units those of the margin (margin_unit: "1" for scales, "s" for delay and period).
struct MarginThresholds {
  std::array<std::optional<double>, kMarginKinds> value{};
  bool any() const;
  /// The kinds that have a threshold, in MarginKind order.
  std::vector<MarginKind> kinds() const;
  /// Every threshold finite and inside the range its scan explores ([limit, start] or
  /// [start, limit] of default_scan(k), or of the override in `mp.scan`): a threshold outside it
  /// cannot be decided by the scan.
  Problems validate(const MarginsParams& mp, std::string_view prefix = "margins.thresholds") const;
};

/// True for the margins whose value is the smallest factor that still meets the spec
/// (torque_limit, effectiveness_lo, inertia_*_lo): there τ is an upper bound on v^*.
bool smaller_is_better(MarginKind k);

}  // namespace quadcert::analysis
