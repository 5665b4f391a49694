// The settings of the proved cells of a slice (analysis/roa_proved.h): the tube and its budget
// (`roa.proved`). Data only, so that the config layer can carry them.
#pragma once

#include <string_view>

#include "analysis/reach_study_params.h"
#include "common/errors.h"

namespace quadcert::analysis::roa {

struct ProvedCellsParams {
  /// The tube's class, step and observer settings (its start box, t0, horizon, band, settle_by
  /// and attack are set per cell from the slice and the study).
  ReachStudyParams reach;
  int max_tubes = 48;        ///< tubes per slice, 1
  double min_width = 1.0 / 32;  ///< smallest cell side, as a fraction of the slice's side, 1
  double time_limit = 100.0;  ///< wall time per slice, s
  int jobs = 1;  ///< threads over the cells' tubes (common/thread_map.h; the partition does not depend on it)
  Problems validate(std::string_view prefix = "roa.proved") const;
};

}  // namespace quadcert::analysis::roa
