// The settings of the direct check (proofs_numeric/direct_check.h): samples, Ipopt starts, seed,
// tolerance. Data only, so that the config layer (the `certify.direct` keys) can carry them.
#pragma once

#include <string>

#include "common/errors.h"

namespace quadcert::proofs {

struct DirectCheckParams {
  int samples = 20000;       ///< random samples, 1
  int starts = 6;            ///< Ipopt starts from the worst samples, 1
  int max_iter = 150;        ///< Ipopt iterations per start (150: most starts converge; see docs/proofs)
  unsigned seed = 1;         ///< RNG seed (results are reproducible)
  /// A point violates when f > tolerance. f is a sum of terms of size ~scale; round-off in their
  /// evaluation is ~1e-15·scale per term, so 1e-9 (absolute, plus 1e-9·|terms| via the caller's
  /// normalisation) separates round-off from a real violation by six orders of magnitude.
  double tolerance = 1e-9;
  /// Honest maximum: after the starts, Ipopt is restarted from the best point found
  /// while the best run did not converge or the last two best values disagree, at most this
  /// many times, 1. The result says whether two runs agreed and how many did not converge.
  int restarts = 4;
  Problems validate(const std::string& prefix) const;
};

}  // namespace quadcert::proofs
