// Region of attraction, sampled estimate (ANALYSIS.md §D): a scrambled low-discrepancy
// design over a box of the sample coordinates or over a named 2-D slice, every point classified
// by analysis/roa_trajectory.h in parallel (deterministic by sample index).
//
// Design: Sobol points (Boost.Random's sobol, Joe–Kuo direction numbers) with a random digital
// shift (Owen 1995, "digital shift" scrambling): coordinate j of point i is
//   u_ij = (s_ij XOR r_j + 1/2) / 2^64,
// s_ij the 64-bit Sobol integer, r_j a 64-bit word drawn from std::mt19937_64(seed). The shift
// keeps the (t, m, s)-net structure and makes every point uniform on [0, 1)^d, so the estimate
// of the converged fraction is unbiased; different seeds give independent replicates.
//
// Estimate of the basin measure:  |B ∩ box| ≈ |box| · n_converged / n.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/roa_system.h"
#include "analysis/roa_trajectory.h"
#include "analysis/roa_sampling_params.h"

namespace quadcert::analysis::roa {

/// n × dim design in [0, 1)^dim, row-major (point i at [i·dim, (i+1)·dim)). dim <= 1111 (Boost's
/// table). The same (n, dim, seed) always gives the same points; a larger n extends the design.
std::vector<double> sobol_design(int n, int dim, std::uint64_t seed);

/// A named 2-D slice: sample coordinates `base` with coordinates axis[0], axis[1] varied over
/// [lo[k], hi[k]].
struct Slice {
  std::string name;
  std::array<int, 2> axis{0, 1};
  std::array<double, 2> lo{-1, -1}, hi{1, 1};
  std::vector<double> base;  ///< sample_dim() entries (the fixed values of the other coordinates)
  Problems validate(int sample_dim, std::string_view prefix) const;
};

struct SampledResult {
  int dim = 0;                      ///< coordinates per point (the box's, or 2 for a slice)
  std::vector<double> points;       ///< n × dim, row-major: the design mapped into the box/slice
  std::vector<Outcome> outcome;     ///< per point
  std::vector<double> t_converge;   ///< per point, s (NaN unless converged)
  std::array<long, kOutcomeCount> counts{};  ///< per Outcome
  long step_failures = 0;           ///< undecided runs that ended on a step-control failure
  /// Singular runs whose start is singular already (singular(t0, x(t0))): for the quadrotor, a
  /// start outside the Euler chart (|θ0| past the cos θ limit), not a run that became singular.
  long singular_at_start = 0;
  double box_measure = 0.0;         ///< |box| (area for a slice)
  double converged_measure = 0.0;   ///< |box| · n_converged / n
  /// |box| · sqrt(f (1 − f) / n), the standard error were the points independent (a conservative
  /// yardstick; randomised QMC is usually more accurate for a set with a smooth boundary).
  double iid_standard_error = 0.0;
  long rhs_evals = 0;               ///< total over all runs
  double wall_seconds = 0.0;
};

/// Samples the box [lo, hi] of the sample coordinates (sample_dim() entries each).
SampledResult sample_box(const OdeSystem& sys, const std::vector<double>& lo, const std::vector<double>& hi,
                         const SampledParams& p);
/// Samples a slice; points are stored in the slice's 2-D coordinates.
SampledResult sample_slice(const OdeSystem& sys, const Slice& slice, const SampledParams& p);
/// Classifies given full sample points (n × sample_dim()), in parallel. Used by the two above and
/// by the certified estimate's confirmation.
SampledResult classify_points(const OdeSystem& sys, std::vector<double> samples, const SampledParams& p);

}  // namespace quadcert::analysis::roa
