// The design of a parameter sweep or Monte-Carlo study (`quadcert sweep --param PATH=SPEC`).
//
// SPEC, per parameter:
//   lo:hi:n        n values evenly spaced from lo to hi (n = 1: lo)              grid
//   lo:hi:n:log    n values evenly spaced in log from lo to hi (0 < lo)         log_grid
//   a,b,c          the listed values                                            list
//   uniform(lo,hi) U(lo, hi)                                                    uniform
//   normal(mu,sigma)  N(mu, sigma²)                                             normal
//   rel(±x%)       U(v(1 − x/100), v(1 + x/100)) around the file's value v      rel     ("rel(10%)" too)
// The points: the Cartesian product of the grid parameters (the first parameter varies slowest),
// and, when any parameter is a distribution, `samples` draws of the distribution parameters at
// every grid point — the same draws at every grid point (common random numbers, so two gain sets
// are compared on the same disturbances/inertias). Point i has grid index ⌊i / S⌋ and draw i mod S
// (S = samples, or 1 without distributions). The draws are a scrambled Sobol design
// (analysis/roa_sampling.h's sobol_design, random digital shift) or std::mt19937_64 uniforms,
// seeded; normal draws are the N(μ, σ²) quantile of the uniform (Boost.Math), so every point is a
// function of (design, i) only — what makes the CSV identical for any split over ranks.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/errors.h"
#include "analysis/sweep_design_params.h"

namespace quadcert::analysis::sweep {

class Design {
 public:
  /// Throws InputError listing every problem of `p` (p.validate()).
  explicit Design(DesignParams p);
  long size() const { return grid_points_ * draws_; }
  long grid_points() const { return grid_points_; }
  long draws() const { return draws_; }
  /// "grid", "monte_carlo" or "grid_monte_carlo".
  std::string kind() const;
  const DesignParams& params() const { return p_; }
  /// The value of every parameter (in params() order) at point i, 0 <= i < size().
  std::vector<double> point(long i) const;

 private:
  DesignParams p_;
  long grid_points_ = 1, draws_ = 1;
  std::vector<std::size_t> grid_index_, dist_index_;  ///< params() positions of each kind
  std::vector<double> u_;                             ///< draws_ × dist params uniforms, row-major
};

}  // namespace quadcert::analysis::sweep
