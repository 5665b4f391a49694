#include "common/nelder_mead.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace quadcert {

NelderMeadResult nelder_mead(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
                             const NelderMeadParams& p) {
  const std::size_t n = x0.size();
  NelderMeadResult best{x0, f(x0), 1};
  auto safe = [&](const std::vector<double>& x) {
    const double v = f(x);
    ++best.evals;
    return std::isfinite(v) ? v : INFINITY;
  };
  for (int restart = 0; restart <= p.restarts && best.evals < p.max_evals; ++restart) {
    std::vector<std::vector<double>> s(n + 1, best.x);
    std::vector<double> fs(n + 1, best.f);
    for (std::size_t i = 0; i < n; ++i) {
      s[i + 1][i] += p.initial_step;
      fs[i + 1] = safe(s[i + 1]);
    }
    std::vector<std::size_t> idx(n + 1);
    while (best.evals < p.max_evals) {
      std::iota(idx.begin(), idx.end(), 0);
      std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return fs[a] < fs[b]; });
      const std::size_t lo = idx[0], hi = idx[n], nh = idx[n - 1];
      if (std::abs(fs[hi] - fs[lo]) <= p.ftol * (1.0 + std::abs(fs[lo]))) break;
      std::vector<double> c(n, 0.0);
      for (std::size_t k = 0; k <= n; ++k)
        if (k != hi)
          for (std::size_t i = 0; i < n; ++i) c[i] += s[k][i] / static_cast<double>(n);
      auto along = [&](double t) {
        std::vector<double> x(n);
        for (std::size_t i = 0; i < n; ++i) x[i] = c[i] + t * (s[hi][i] - c[i]);
        return x;
      };
      std::vector<double> xr = along(-1.0);
      const double fr = safe(xr);
      if (fr < fs[lo]) {
        std::vector<double> xe = along(-2.0);
        const double fe = safe(xe);
        if (fe < fr) {
          s[hi] = xe;
          fs[hi] = fe;
        } else {
          s[hi] = xr;
          fs[hi] = fr;
        }
      } else if (fr < fs[nh]) {
        s[hi] = xr;
        fs[hi] = fr;
      } else {
        std::vector<double> xc = along(fr < fs[hi] ? -0.5 : 0.5);
        const double fc = safe(xc);
        if (fc < std::min(fr, fs[hi])) {
          s[hi] = xc;
          fs[hi] = fc;
        } else {
          for (std::size_t k = 0; k <= n; ++k) {
            if (k == lo) continue;
            for (std::size_t i = 0; i < n; ++i) s[k][i] = s[lo][i] + 0.5 * (s[k][i] - s[lo][i]);
            fs[k] = safe(s[k]);
          }
        }
      }
    }
    const auto it = std::min_element(fs.begin(), fs.end());
    const std::size_t k = static_cast<std::size_t>(it - fs.begin());
    if (fs[k] <= best.f) {
      best.f = fs[k];
      best.x = s[k];
    }
  }
  return best;
}

}  // namespace quadcert
