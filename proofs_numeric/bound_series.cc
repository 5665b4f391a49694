#include "proofs_numeric/bound_series.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/check.h"
#include "proofs_numeric/settling_row.h"

namespace quadcert::proofs {

Samples decimate_max(const std::vector<double>& t, const std::vector<double>& v, std::size_t max_points) {
  QUADCERT_DEMAND(t.size() == v.size(), "one value per time");
  Samples out;
  const std::size_t n = t.size();
  if (n == 0 || max_points == 0) return out;
  if (n <= max_points) return {t, v};
  // bucket b holds the samples [b·n/max_points, (b+1)·n/max_points): counts differ by at most one
  out.t.reserve(max_points);
  out.v.reserve(max_points);
  for (std::size_t b = 0; b < max_points; ++b) {
    const std::size_t lo = b * n / max_points, hi = (b + 1) * n / max_points;
    std::size_t best = lo;
    for (std::size_t i = lo + 1; i < hi; ++i)
      if (v[i] > v[best] || std::isnan(v[i])) best = i;  // a NaN sample is kept, never hidden
    out.t.push_back(t[best]);
    out.v.push_back(v[best]);
  }
  return out;
}

double envelope_at(const BoundSeries& s, double t) {
  double e = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < s.bound_t.size(); ++k)
    if (s.bound_t[k] <= t) e = std::min(e, s.bound_v[k]);
  return e;
}

double series_window(const std::vector<double>& bound_t, const std::vector<double>& bound_v,
                     const std::vector<double>& sim_t, const std::vector<double>& sim_v, double t_start) {
  if (sim_t.empty()) return bound_t.empty() ? t_start : bound_t.back();
  double span = bound_t.empty() ? 0.0 : 2 * (bound_t.back() - t_start);
  if (!bound_v.empty()) {
    double last_above = -INFINITY;
    for (std::size_t i = 0; i < sim_t.size(); ++i)
      if (!(sim_v[i] <= bound_v.back())) last_above = std::max(last_above, sim_t[i]);
    if (std::isfinite(last_above)) span = std::max(span, 1.25 * (last_above - t_start));
  }
  if (!(span > 0)) return sim_t.back();
  return std::min(sim_t.back(), t_start + span);
}

void set_series_curves(BoundSeries& s, const std::vector<std::pair<double, double>>& env, double t_start,
                       const std::vector<double>& sim_t, const std::vector<double>& sim_v) {
  s.bound_t.clear();
  s.bound_v.clear();
  for (const auto& [t, c] : env) {
    s.bound_t.push_back(t_start + t);
    s.bound_v.push_back(c);
  }
  const double end = series_window(s.bound_t, s.bound_v, sim_t, sim_v, t_start);
  std::vector<double> wt, wv;
  for (std::size_t i = 0; i < sim_t.size(); ++i)
    if (sim_t[i] >= t_start && sim_t[i] <= end) {
      wt.push_back(sim_t[i]);
      wv.push_back(sim_v[i]);
    }
  Samples d = decimate_max(wt, wv, kSeriesMaxPoints);
  s.sim_t = std::move(d.t);
  s.sim_v = std::move(d.v);
}

std::vector<double> geometric_levels(double hi, double lo, int n) {
  QUADCERT_DEMAND(n >= 2 && lo > 0 && hi > lo, "at least two positive, increasing levels");
  std::vector<double> out;
  const double L = std::log(lo / hi);
  for (int i = 0; i < n; ++i) out.push_back(i == 0 ? hi : i + 1 == n ? lo : hi * std::exp(L * i / (n - 1)));
  return out;
}

BoundSeries comparison_series(const ComparisonOde& ode, double V0, double target, double t_start,
                              const std::vector<double>& sim_t, const std::vector<double>& sim_v, int n_levels,
                              const ComparisonParams& params) {
  BoundSeries s;
  std::vector<std::pair<double, double>> env;
  if (V0 > target && target > 0) {
    // comparison_envelope leaves out the levels it cannot reach; the others are in order (the
    // comparison solution is monotone, so t_c is nondecreasing as c decreases)
    for (const EnvelopePoint& p : comparison_envelope(ode, V0, geometric_levels(V0, target, n_levels), params))
      env.emplace_back(p.t, p.level);
  }
  set_series_curves(s, env, t_start, sim_t, sim_v);
  return s;
}

BoundSeries comparison_series(const ComparisonOde& ode, double target, const std::vector<controllers::Record>& records,
                              int n_levels, const ComparisonParams& params) {
  if (records.empty()) return {};
  std::vector<double> t, v;
  t.reserve(records.size());
  v.reserve(records.size());
  for (const controllers::Record& r : records) {
    t.push_back(r.t);
    v.push_back(v1_of(r, -1));
  }
  return comparison_series(ode, v.front(), target, t.front(), t, v, n_levels, params);
}

BoundSeries t2_level_series(const T2LevelResult& r, double V0, double t_start, const std::vector<double>& sim_t,
                            const std::vector<double>& sim_v) {
  BoundSeries s;
  std::vector<std::pair<double, double>> env;
  for (const T2EnvelopePoint& p : t2_level_envelope(r, V0)) env.emplace_back(p.t, p.level);
  set_series_curves(s, env, t_start, sim_t, sim_v);
  return s;
}

}  // namespace quadcert::proofs
