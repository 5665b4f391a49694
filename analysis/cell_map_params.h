// The settings of the cell map (analysis/cell_map.h): cells, mapping time, GCM samples, workers
// (`roa.cells`). Data only, so that the config layer can carry them.
#pragma once

#include <cstdint>
#include <string_view>

#include "analysis/roa_trajectory_params.h"
#include "common/errors.h"

namespace quadcert::analysis::roa {

struct CellMapParams {
  /// Cells along the slice's first and second axis.
  int nx = 200, ny = 200;
  /// Mapping time τ, s.
  double tau = 0.5;
  /// GCM sample points per cell (0: simple cell mapping only).
  int gcm_samples = 0;
  /// GCM: amplitude a of the random parameter w (uniform in [−a, a] per component), w's units.
  double gcm_amplitude = 0.0;
  /// Seed of the GCM points and parameters (cell i uses its own stream: deterministic for any jobs).
  std::uint64_t seed = 1;
  /// Forked worker processes (common/process_for.h; the result does not depend on it).
  int jobs = 1;
  /// Integration tolerances and steps (horizon and dwell are not used).
  TrajectoryParams trajectory;
  Problems validate(std::string_view prefix = "roa.cells") const;
};

}  // namespace quadcert::analysis::roa
