// The settings of the region-of-attraction study (analysis/roa_study.h): the `roa:` section of a
// parameter file (configs/roa_section.h reads it). Data only, so that the config layer can carry
// them.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "analysis/cell_map_params.h"
#include "analysis/roa_proved_params.h"
#include "analysis/roa_quadrotor_certified_params.h"
#include "analysis/roa_quadrotor_params.h"
#include "analysis/roa_sampling_params.h"

namespace quadcert::analysis::roa {

/// A named 2-D slice by sample-coordinate names (e_phi, e_theta, e_psi, p, q, r) and ranges.
struct SliceSpec {
  std::string name, x, y;
  std::array<double, 2> x_range{-1, 1}, y_range{-1, 1};
};

struct QuadrotorRoaStudyParams {
  SampledParams box_params;   ///< samples, seed, jobs, trajectory of the 6-D box design
  int slice_samples = 2048;   ///< N of each slice's design
  QuadrotorRoaParams system;  ///< settle band, divergence bound, t0, horizon
  /// The 6-D box: e_phi, e_theta, e_psi (rad), p, q, r (rad/s).
  std::vector<double> lo = {-1.5, -1.5, -1.5, -20.0, -20.0, -20.0};
  std::vector<double> hi = {1.5, 1.5, 1.5, 20.0, 20.0, 20.0};
  std::vector<SliceSpec> slices;
  std::optional<double> alpha;  ///< alpha-shape α (squared radius); absent: analysis/roa_geometry.h's rule
  CellMapParams cells;
  /// roa.disturbance: true = "zero" (d ≡ 0 for every estimate), false = "file" (the file's d(t)).
  bool zero_disturbance = false;
  QuadCertifiedParams certified;  ///< the certified estimate's search and confirmation
  int certified_grid = 48;        ///< cells per axis of the {V <= c} mask drawn per slice
  /// Proved cells per slice from the reachable tube (analysis/roa_proved.h; absent: none).
  std::optional<ProvedCellsParams> proved;
};

}  // namespace quadcert::analysis::roa
