// Exact (Clopper–Pearson) confidence interval of a binomial proportion: the probability that a
// sweep's spec or certificate holds, from k successes in n Monte Carlo trials.
//
// With α = 1 − confidence, the interval [lo, hi] is the set of p that a two-sided test at level α
// (α/2 in each tail) does not reject (Clopper & Pearson 1934, Biometrika 26(4) 404–413):
// \f[ P(X \ge k \mid n, \mathrm{lo}) = \alpha/2, \qquad P(X \le k \mid n, \mathrm{hi}) = \alpha/2, \f]
// which by the binomial–beta relation are the beta quantiles
// \f[ \mathrm{lo} = B^{-1}(\alpha/2;\, k,\, n-k+1), \qquad \mathrm{hi} = B^{-1}(1-\alpha/2;\, k+1,\, n-k), \f]
// with lo = 0 at k = 0 (then hi = 1 − (α/2)^{1/n}) and hi = 1 at k = n (then lo = (α/2)^{1/n}).
// The coverage is at least `confidence` for every p (conservative), which is why it is the
// interval for a sign-off: it never claims more than the trials show. Evidence: `sampled`.
#pragma once

#include "common/errors.h"

namespace quadcert::analysis {

struct BinomialInterval {
  double p = 0;   ///< the point estimate k / n
  double lo = 0;  ///< lower end of the interval, in [0, p]
  double hi = 1;  ///< upper end of the interval, in [p, 1]
};

/// Every problem of (successes, trials, confidence): trials >= 1, 0 <= successes <= trials,
/// 0 < confidence < 1 (finite). Fields are named "successes", "trials", "confidence".
Problems validate_binomial(long successes, long trials, double confidence);

/// The exact Clopper–Pearson interval (Boost.Math's inverse regularised incomplete beta).
/// Throws InputError listing every problem of the arguments (validate_binomial).
BinomialInterval clopper_pearson(long successes, long trials, double confidence = 0.95);

}  // namespace quadcert::analysis
