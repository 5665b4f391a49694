// The settings of the run metrics (analysis/metrics.h): the `metrics:` section of a parameter file.
// Data only, so that the config layer can carry them.
#pragma once

#include <string_view>

#include "common/errors.h"

namespace quadcert::analysis {

struct MetricsParams {
  /// Settling band on the tracking error |x1 − x1d|, rad.
  double settle_band = 0.01;
  /// Observer errors are measured for t >= this time (after the initial transient), s.
  double observer_after = 1.0;
  /// The steady window starts here (t − t0 >= steady_after): steady_peak_error, s.
  double steady_after = 1.0;
  Problems validate(std::string_view prefix = "metrics") const;
};

}  // namespace quadcert::analysis
