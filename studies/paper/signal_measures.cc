#include "studies/paper/signal_measures.h"
#include "common/check.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quadcert::studies {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
bool in(double x, double t0, double t1) { return x >= t0 && x <= t1; }
}  // namespace

double settle_time_within(const std::vector<double>& t, const std::vector<double>& v, double band, double t0,
                          double t1) {
  QUADCERT_DEMAND(t.size() == v.size(), "one value per time");
  double settle = kNaN;  // stays NaN only when no sample lies in the window
  // Walk backwards from the window's end while the samples stay inside the band.
  for (std::size_t k = t.size(); k-- > 0;) {
    if (t[k] > t1) continue;
    if (t[k] < t0) break;
    if (!(std::abs(v[k]) <= band))  // the window's last sample is outside: it never settles
      return std::isnan(settle) ? std::numeric_limits<double>::infinity() : settle;
    settle = t[k];
  }
  return settle;
}

double last_time_above(const std::vector<double>& t, const std::vector<double>& v, double threshold) {
  for (std::size_t k = t.size(); k-- > 0;)
    if (std::abs(v[k]) > threshold) return t[k];
  return kNaN;
}

double max_abs(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1) {
  double m = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (in(t[k], t0, t1)) m = std::max(m, std::abs(v[k]));
  return m;
}

double total_variation(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1) {
  double tv = 0;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (in(t[k - 1], t0, t1) && in(t[k], t0, t1)) tv += std::abs(v[k] - v[k - 1]);
  return tv;
}

double excess_variation(const std::vector<double>& t, const std::vector<double>& estimate,
                        const std::vector<double>& signal, double t0, double t1) {
  const double ref = total_variation(t, signal, t0, t1);
  if (!(ref > 0)) return kNaN;
  return (total_variation(t, estimate, t0, t1) - ref) / ref;
}

int slope_reversals(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1,
                    double dead_band) {
  int count = 0, prev = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (!in(t[k - 1], t0, t1) || !in(t[k], t0, t1) || !(t[k] > t[k - 1])) continue;
    const double s = (v[k] - v[k - 1]) / (t[k] - t[k - 1]);
    if (!(std::abs(s) > dead_band)) continue;
    const int sg = s > 0 ? 1 : -1;
    if (prev != 0 && sg != prev) ++count;
    prev = sg;
  }
  return count;
}

double step_overshoot(const std::vector<double>& t, const std::vector<double>& estimate,
                      const std::vector<double>& signal, double ts, double window) {
  // The samples strictly before and strictly after ts: a sample exactly at ts may show either
  // side of the jump (the simulation records the segment's own side), so it is not used for Δ.
  constexpr double kEps = 1e-9;
  std::size_t before = t.size(), after = t.size();
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < ts - kEps) before = k;
    if (t[k] > ts + kEps) { after = k; break; }
  }
  if (before == t.size() || after == t.size()) return kNaN;
  const double delta = signal[after] - signal[before];
  if (std::abs(delta) < 1e-9) return kNaN;
  const double dir = delta > 0 ? 1.0 : -1.0;
  double worst = 0;
  for (std::size_t k = after; k < t.size() && t[k] <= ts + window; ++k)
    worst = std::max(worst, (estimate[k] - signal[k]) * dir / std::abs(delta));
  return worst;
}

}  // namespace quadcert::studies
