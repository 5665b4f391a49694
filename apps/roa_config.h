// The `roa:` section of a parameter file (issue 12; every key is optional):
//   roa:
//     controller: fdoacm          # the run analysed ("" : the first run)
//     samples: 4096               # N of the 6-D box design
//     slice_samples: 2048         # N of each slice's design
//     seed: 1
//     jobs: 2                     # worker threads (the result does not depend on it)
//     horizon: 6.0                # s, per run
//     dwell: 1.0                  # s in the settle band before a run counts as converged
//     divergence_bound: 1000      # max-norm of the state
//     rtol: 1.0e-6, atol: 1.0e-8, max_step: 0.01
//     box: {lo: [6 numbers], hi: [6 numbers]}   # e_phi e_theta e_psi (rad), p q r (rad/s)
//     slices:                     # default: roll, pitch, roll_pitch (below)
//       - {name: roll, x: e_phi, y: p, x_range: [-1.5, 1.5], y_range: [-20, 20]}
//     alpha: 0.01                 # alpha-shape α (squared radius); absent: 2 × CGAL's optimal α
//     cells: {nx: 200, ny: 200, tau: 0.1, gcm_samples: 0, gcm_amplitude: 0}
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/cell_map.h"
#include "analysis/roa_quadrotor.h"
#include "analysis/roa_sampling.h"
#include "configs/config.h"

namespace quadcert::config {

struct RoaSliceSpec {
  std::string name, x, y;  ///< x, y: sample coordinate names (analysis/roa_quadrotor.h)
  std::array<double, 2> x_range{-1, 1}, y_range{-1, 1};
};

struct RoaConfig {
  std::string controller;
  analysis::roa::SampledParams box_params;    ///< samples, seed, jobs, trajectory
  int slice_samples = 2048;
  analysis::roa::QuadrotorRoaParams system;   ///< settle band from metrics, t0 from simulation
  /// Default box: |e| <= 1.5 rad, |ω| <= 20 rad/s (at ±1 rad, ±10 rad/s every sample of
  /// paper_s2's FDOACM loop converged: the boundary lies further out).
  std::vector<double> lo = {-1.5, -1.5, -1.5, -20.0, -20.0, -20.0};
  std::vector<double> hi = {1.5, 1.5, 1.5, 20.0, 20.0, 20.0};
  std::vector<RoaSliceSpec> slices;
  std::optional<double> alpha;                ///< absent: the rule of analysis/roa_geometry.h
  analysis::roa::CellMapParams cells;
};

/// Reads and validates cfg.roa (absent: all defaults). Throws InputError with every problem:
/// an empty box or lo >= hi, a box of the wrong size, an unknown slice state, N <= 0, α <= 0, …
RoaConfig read_roa(const Config& cfg);

}  // namespace quadcert::config
