#include "analysis/metrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "model/plant.h"
#include "model/reference.h"

#include "model/saturation.h"
#include "common/validate.h"

namespace quadcert::analysis {

Problems MetricsParams::validate(std::string_view prefix) const {
  Problems out;
  check_positive(out, join_field(prefix, "settle_band"), settle_band);
  check_nonnegative(out, join_field(prefix, "observer_after"), observer_after);
  check_nonnegative(out, join_field(prefix, "steady_after"), steady_after);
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
    }
    for (const auto& r : rec)
      if (r.t - rec.front().t >= m.steady_after)
        c.steady_peak_error = std::isnan(c.steady_peak_error) ? std::abs(r.x1[j] - r.x1d[j])
                                                              : std::max(c.steady_peak_error, std::abs(r.x1[j] - r.x1d[j]));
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

namespace {

// ε(s) on one step as a cubic in s ∈ [0, 1] (see MetricsAccumulator in metrics.h).
struct Cubic {
  double c0, c1, c2, c3;
  double operator()(double s) const { return c0 + s * (c1 + s * (c2 + s * c3)); }
  // ∫_0^s ε(σ) dσ
  double integral(double s) const { return s * (c0 + s * (c1 / 2 + s * (c2 / 3 + s * c3 / 4))); }
};

// The root of f(s) − level on [a, b], where f is monotone there and f(a) − level, f(b) − level
// have opposite signs (or one is zero): bisection to the last bit of s.
double locate(const Cubic& f, double level, double a, double b) {
  double fa = f(a) - level;
  for (int it = 0; it < 60 && b - a > 0; ++it) {
    const double m = 0.5 * (a + b);
    if (m <= a || m >= b) break;
    const double fm = f(m) - level;
    if ((fm <= 0) == (fa <= 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

// Critical points of f in (0, 1), sorted, with 0 and 1 around them.
std::vector<double> monotone_pieces(const Cubic& f) {
  std::vector<double> s{0.0};
  const double A = 3 * f.c3, B = 2 * f.c2, C = f.c1;
  std::array<double, 2> r{};
  int n = 0;
  const double scale = std::abs(A) + std::abs(B) + std::abs(C);
  if (std::abs(A) > 1e-14 * scale) {
    const double disc = B * B - 4 * A * C;
    if (disc >= 0) {
      const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
      if (q != 0) r[static_cast<std::size_t>(n++)] = q / A, r[static_cast<std::size_t>(n++)] = C / q;
      else r[static_cast<std::size_t>(n++)] = 0.0;
    }
  } else if (std::abs(B) > 0) {
    r[static_cast<std::size_t>(n++)] = -C / B;
  }
  std::sort(r.begin(), r.begin() + n);
  for (int i = 0; i < n; ++i)
    if (r[static_cast<std::size_t>(i)] > 0 && r[static_cast<std::size_t>(i)] < 1 && r[static_cast<std::size_t>(i)] > s.back())
      s.push_back(r[static_cast<std::size_t>(i)]);
  s.push_back(1.0);
  return s;
}

}  // namespace

MetricsAccumulator::MetricsAccumulator(const controllers::ClosedLoopParams& p, const MetricsParams& m)
    : p_(p), mp_(m), dist_(p.disturbance), has_obs_(p.dhat == controllers::DisturbanceEstimate::kObserver) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (auto& c : ch_) c.m = ChannelMetrics{kNaN, kNaN, 0, kNaN, 0, 0, 0, 0, 0, kNaN, 0, 0, kNaN, kNaN};
}

void MetricsAccumulator::interval(Channel& c, double ta, double h, double ea, double eda, double eb,
                                  double edb) const {
  const Cubic f{ea, h * eda, 3 * (eb - ea) - h * (2 * eda + edb), 2 * (ea - eb) + h * (eda + edb)};
  const double band = mp_.settle_band;
  const std::vector<double> s = monotone_pieces(f);
  // ISE: 4-point Gauss–Legendre on [0, 1] (exact for ε², degree 6)
  static constexpr std::array<double, 4> kX{0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
                                            0.9305681557970263};
  static constexpr std::array<double, 4> kW{0.1739274225687269, 0.3260725774312731, 0.3260725774312731,
                                            0.1739274225687269};
  double ise = 0;
  for (std::size_t k = 0; k < 4; ++k) ise += kW[k] * f(kX[k]) * f(kX[k]);
  c.m.ise += h * ise;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double a = s[i], b = s[i + 1];
    const double fa = f(a), fb = f(b);
    // IAE: split at the zero of the monotone piece
    if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) {
      const double z = locate(f, 0.0, a, b);
      c.m.iae += h * (std::abs(f.integral(z) - f.integral(a)) + std::abs(f.integral(b) - f.integral(z)));
    } else {
      c.m.iae += h * std::abs(f.integral(b) - f.integral(a));
    }
    // overshoot: the piece's ends (critical points included)
    c.m.overshoot = std::max(c.m.overshoot, c.s0 == 0 ? std::abs(fb) : std::max(0.0, -c.s0 * fb));
    // band events on the piece, in time order
    const bool in_a = std::abs(fa) <= band, in_b = std::abs(fb) <= band;
    if (!in_a) {
      const bool crosses = in_b || (fa > 0) != (fb > 0);  // enters the band inside the piece
      if (crosses) {
        const double te = ta + h * locate(f, std::copysign(band, fa), a, b);
        if (!c.any_entry) c.first_entry = te;
        c.any_entry = true;
        c.last_entry = te;
      }
    }
    // steady window: the piece clipped to t >= t0 + steady_after; monotone, so its ends are its peaks
    const double s_start = (t0_ + mp_.steady_after - ta) / h;
    if (b >= s_start) {
      const double lo = std::max(a, s_start);
      c.steady_peak = std::max({c.steady_peak, std::abs(f(lo)), std::abs(fb)});
    }
    c.in_band = in_b;
  }
}

bool MetricsAccumulator::on_step(const controllers::StepSample& s) {
  const double t = s.t;
  const controllers::State& x = *s.x;
  const Vec3d x1(x[controllers::slot::kX1], x[controllers::slot::kX1 + 1], x[controllers::slot::kX1 + 2]);
  const Vec3d x2(x[controllers::slot::kX2], x[controllers::slot::kX2 + 1], x[controllers::slot::kX2 + 2]);
  const Vec3d x1_dot = model::A(x1) * x2;  // (7), from the state (the law's signals are held when sampled)
  const model::ReferenceSample ref = model::evaluate(p_.reference, t);
  // the disturbance's piece: that of the step just taken; at a repeated time (after a jump), the next one
  const double hint = (!first_ && t > t_prev_) ? 0.5 * (t_prev_ + t) : t + 1e-9 * std::max(1.0, std::abs(t));
  const Vec3d d = has_obs_ ? dist_.value(t, hint) : Vec3d::Zero();
  for (int j = 0; j < 3; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    Channel& c = ch_[jj];
    const double e = x1[j] - s.x1d[j];
    const double edot = x1_dot[j] - ref.x1d_d[j];
    const double au = std::abs(s.sig->u[j]);
    const double g = au - p_.plant.u_max[j];
    const bool sat = g > 0;
    const double z = has_obs_ ? d[j] - x[static_cast<std::size_t>(controllers::slot::kDhat + j)] : 0.0;
    c.m.peak_u = std::max(c.m.peak_u, au);
    c.m.peak_lambda1 = std::max(c.m.peak_lambda1, std::abs(x[static_cast<std::size_t>(controllers::slot::kLambda1 + j)]));
    c.m.peak_lambda2 = std::max(c.m.peak_lambda2, std::abs(x[static_cast<std::size_t>(controllers::slot::kLambda2 + j)]));
    if (first_) {
      c.s0 = e > 0 ? 1.0 : (e < 0 ? -1.0 : 0.0);
      c.m.overshoot = c.s0 == 0 ? std::abs(e) : 0.0;
      c.in_band = c.started_in_band = std::abs(e) <= mp_.settle_band;
      if (mp_.steady_after <= 0) c.steady_peak = std::abs(e);
      if (sat) c.m.last_saturated = t;
    } else if (t > t_prev_) {
      const double h = t - t_prev_;
      interval(c, t_prev_, h, c.e, c.edot, e, edot);
      // saturation: crossings of |u| = u_max located linearly (as SaturationProfiler)
      const double tc = c.g != g ? t_prev_ + h * c.g / (c.g - g) : t;
      if (c.sat && sat) c.m.time_saturated += h;
      else if (!c.sat && sat) c.m.time_saturated += t - tc;
      else if (c.sat && !sat) c.m.time_saturated += tc - t_prev_, c.m.last_saturated = tc;
      if (sat) c.m.last_saturated = t;
      // observer error: trapezoid on [max(t_a, after), t_b], z linear inside the step
      if (has_obs_ && t > mp_.observer_after) {
        const double ta = std::max(t_prev_, mp_.observer_after);
        const double za = c.z + (z - c.z) * (ta - t_prev_) / h;
        c.obs_sq += 0.5 * (t - ta) * (za * za + z * z);
        c.obs_t += t - ta;
      }
    } else if (sat) {
      c.m.last_saturated = t;
    }
    if (has_obs_ && t >= mp_.observer_after) {
      c.any_obs = true;
      c.obs_peak = std::max(c.obs_peak, std::abs(z));
    }
    c.e = e;
    c.edot = edot;
    c.g = g;
    c.sat = sat;
    c.z = z;
  }
  if (first_) t0_ = t;
  t_prev_ = t;
  first_ = false;
  return true;
}

RunMetrics MetricsAccumulator::metrics() const {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  RunMetrics out{};
  for (std::size_t j = 0; j < 3; ++j) {
    const Channel& c = ch_[j];
    ChannelMetrics m = c.m;
    if (first_) {
      out.channel[j] = ChannelMetrics{kNaN, kNaN, 0, kNaN, 0, 0, 0, 0, 0, kNaN, 0, 0, kNaN, kNaN};
      continue;
    }
    m.first_entry_time = c.started_in_band ? 0.0 : (c.any_entry ? c.first_entry - t0_ : kNaN);
    m.settling_time = c.in_band ? (c.any_entry ? c.last_entry - t0_ : 0.0) : kNaN;
    m.steady_peak_error = c.steady_peak >= 0 ? c.steady_peak : kNaN;
    m.peak_u_ratio = m.peak_u / p_.plant.u_max[static_cast<int>(j)];
    m.observer_peak_after = c.any_obs ? c.obs_peak : kNaN;
    m.observer_rms_after = c.any_obs ? (c.obs_t > 0 ? std::sqrt(c.obs_sq / c.obs_t) : 0.0) : kNaN;
    out.channel[j] = m;
  }
  return out;
}

MetricsRun simulate_with_metrics(const controllers::ClosedLoopParams& p, const controllers::SimulationParams& s,
                                 const MetricsParams& m) {
  MetricsAccumulator acc(p, m);
  MetricsRun out;
  out.result = controllers::simulate(p, s, &acc);
  out.metrics = acc.metrics();
  return out;
}

}  // namespace quadcert::analysis
