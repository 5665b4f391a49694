#include "analysis/metrics.h"

#include <cmath>
#include <limits>

#include "model/saturation.h"
#include "model/validate.h"

namespace quadcert::analysis {

Problems MetricsParams::validate(std::string_view prefix) const {
  Problems out;
  check_positive(out, join_field(prefix, "settle_band"), settle_band);
  check_nonnegative(out, join_field(prefix, "observer_after"), observer_after);
  return out;
}

RunMetrics compute_metrics(const std::vector<controllers::Record>& rec, const controllers::ClosedLoopParams& p,
                           const MetricsParams& m) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  RunMetrics out{};
  const bool has_obs = p.dhat == controllers::DisturbanceEstimate::kObserver;
  for (int j = 0; j < 3; ++j) {
    ChannelMetrics c{kNaN, kNaN, 0, kNaN, 0, 0, 0, 0, 0, kNaN, 0, 0, kNaN, kNaN};
    if (rec.empty()) {
      out.channel[static_cast<std::size_t>(j)] = c;
      continue;
    }
    const double e0 = rec.front().x1[j] - rec.front().x1d[j];
    const double s0 = e0 > 0 ? 1.0 : (e0 < 0 ? -1.0 : 0.0);
    // settling: the last sample outside the band
    long last_out = -1;
    for (std::size_t i = 0; i < rec.size(); ++i)
      if (std::abs(rec[i].x1[j] - rec[i].x1d[j]) > m.settle_band) last_out = static_cast<long>(i);
    if (last_out + 1 < static_cast<long>(rec.size())) {
      c.settling_time = rec[static_cast<std::size_t>(last_out + 1)].t - rec.front().t;
      c.peak_error_after_settling = 0;
      for (std::size_t i = static_cast<std::size_t>(last_out + 1); i < rec.size(); ++i)
        c.peak_error_after_settling = std::max(c.peak_error_after_settling, std::abs(rec[i].x1[j] - rec[i].x1d[j]));
    }
    for (const auto& r : rec)
      if (std::abs(r.x1[j] - r.x1d[j]) <= m.settle_band) {
        c.first_entry_time = r.t - rec.front().t;
        break;
      }
    double obs_sq = 0, obs_t = 0;
    bool any_obs = false;
    double obs_peak = 0;
    for (std::size_t i = 0; i < rec.size(); ++i) {
      const auto& r = rec[i];
      const double e = r.x1[j] - r.x1d[j];
      c.overshoot = std::max(c.overshoot, s0 == 0 ? std::abs(e) : std::max(0.0, -s0 * e));
      c.peak_u = std::max(c.peak_u, std::abs(r.u[j]));
      c.peak_lambda1 = std::max(c.peak_lambda1, std::abs(r.lambda1[j]));
      c.peak_lambda2 = std::max(c.peak_lambda2, std::abs(r.lambda2[j]));
      const bool sat = model::is_saturated(r.u[j], p.plant.u_max[j]);
      if (sat) c.last_saturated = r.t;
      if (i + 1 < rec.size()) {
        const double dt = rec[i + 1].t - r.t;
        const double e1 = rec[i + 1].x1[j] - rec[i + 1].x1d[j];
        c.iae += 0.5 * dt * (std::abs(e) + std::abs(e1));
        c.ise += 0.5 * dt * (e * e + e1 * e1);
        if (sat) c.time_saturated += dt;
        if (has_obs && r.t >= m.observer_after) {
          const double z = r.d[j] - r.dhat_obs[j], z1 = rec[i + 1].d[j] - rec[i + 1].dhat_obs[j];
          obs_sq += 0.5 * dt * (z * z + z1 * z1);
          obs_t += dt;
        }
      }
      if (has_obs && r.t >= m.observer_after) {
        any_obs = true;
        obs_peak = std::max(obs_peak, std::abs(r.d[j] - r.dhat_obs[j]));
      }
    }
    c.peak_u_ratio = c.peak_u / p.plant.u_max[j];
    if (any_obs) {
      c.observer_peak_after = obs_peak;
      c.observer_rms_after = obs_t > 0 ? std::sqrt(obs_sq / obs_t) : 0.0;
    }
    out.channel[static_cast<std::size_t>(j)] = c;
  }
  return out;
}

}  // namespace quadcert::analysis
