// Derivative-free minimisation (Nelder–Mead simplex) for the small, non-smooth searches over the
// free proof constants (Theorem 1's Young weights and d31, d32; Theorem 2's P11 and r0). The
// objectives contain min/max, so Ipopt's smoothness assumptions do not hold there.
#pragma once

#include <functional>
#include <vector>

namespace quadcert {

struct NelderMeadParams {
  int max_evals = 4000;      ///< objective evaluations, 1
  double initial_step = 0.5; ///< simplex edge in the search coordinates
  double ftol = 1e-12;       ///< stop when the simplex's f-spread is below ftol·(1 + |f|)
  int restarts = 2;          ///< restarts from the best point (escapes early collapse)
};

struct NelderMeadResult {
  std::vector<double> x;
  double f = 0.0;
  int evals = 0;
};

NelderMeadResult nelder_mead(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
                             const NelderMeadParams& p = {});

}  // namespace quadcert
