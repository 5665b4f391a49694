#include "analysis/binomial.h"

#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <string>

namespace quadcert::analysis {

Problems validate_binomial(long successes, long trials, double confidence) {
  Problems out;
  if (trials < 1) out.push_back({"trials", std::to_string(trials), "must be >= 1"});
  if (successes < 0) out.push_back({"successes", std::to_string(successes), "must be >= 0"});
  if (trials >= 1 && successes > trials)
    out.push_back({"successes", std::to_string(successes), "must be <= trials (" + std::to_string(trials) + ")"});
  if (!std::isfinite(confidence) || confidence <= 0 || confidence >= 1)
    out.push_back({"confidence", format_value(confidence), "must be in (0, 1)"});
  return out;
}

BinomialInterval clopper_pearson(long successes, long trials, double confidence) {
  throw_if_any(validate_binomial(successes, trials, confidence));
  const double k = static_cast<double>(successes), n = static_cast<double>(trials);
  const double half_alpha = 0.5 * (1 - confidence);
  BinomialInterval r;
  r.p = k / n;
  // lo = B^{-1}(α/2; k, n−k+1); at k = 0 the beta(0, ·) law is the point mass at 0.
  r.lo = successes == 0 ? 0.0
         : successes == trials ? std::pow(half_alpha, 1 / n)  // closed form of the k = n quantile
                               : boost::math::ibeta_inv(k, n - k + 1, half_alpha);
  // hi = B^{-1}(1 − α/2; k+1, n−k); at k = n the beta(·, 0) law is the point mass at 1.
  r.hi = successes == trials ? 1.0
         : successes == 0    ? 1 - std::pow(half_alpha, 1 / n)  // closed form of the k = 0 quantile
                             : boost::math::ibeta_inv(k + 1, n - k, 1 - half_alpha);
  return r;
}

}  // namespace quadcert::analysis
