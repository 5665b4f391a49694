#include "controllers/simulation.h"

#include <algorithm>
#include <cmath>

#include "model/integrator.h"
#include "common/interruption.h"
#include "common/validate.h"

namespace quadcert::controllers {
namespace {

Vec3d get3(const State& x, int at) {
  return {x[static_cast<std::size_t>(at)], x[static_cast<std::size_t>(at + 1)], x[static_cast<std::size_t>(at + 2)]};
}

// Steps per delay τ at least (simulation.h, "Input delay").
constexpr double kDelayStepsPerTau = 4.0;

// Thrown by check() when the StepObserver asks to stop; caught by simulate().
struct ObserverStop {
  double t;
};

// One accepted step of the input-delay history: state and its derivative (the right-sided one
// at a breakpoint, where begin_segment() adds a second entry).
struct HistoryPoint {
  double t;
  State x, f;
};

// The closed loop as an Odeint system, with the sample-and-hold of sampled-data control and the
// input-delay history (simulation.h, "Input delay").
class ClosedLoopSystem {
 public:
  static constexpr int kDim = kStateDim;
  using State = controllers::State;

  ClosedLoopSystem(const ClosedLoopParams& p, const model::Disturbance& d, std::vector<double> samples, double t0,
                   StepObserver* observer, std::size_t history_capacity)
      : p_(p), dist_(d), samples_(std::move(samples)), t0_(t0), delay_(p.perturbation.input_delay),
        observer_(observer), hint_(t0) {
    if (delay_ > 0) history_.reserve(history_capacity);
  }

  void operator()(const State& x, State& dx, double t) const { rhs(x, dx, t, nullptr); }

  void begin_segment(double a, double b) {
    hint_ = 0.5 * (a + b);
    // the right-sided derivative at the breakpoint a (d may switch there)
    if (delay_ > 0 && !history_.empty() && history_.back().t == a) {
      HistoryPoint h{a, history_.back().x, {}};
      rhs(h.x, h.f, a, nullptr);
      history_.push_back(h);
    }
  }

  // Sample instant: read x(t_k), compute the law, hold u, advance the controller's own states by
  // one explicit-Euler step of the sample period (docs/DESIGN.md, "sampled-data mode").
  void at_breakpoint(double t, State& x) {
    if (!p_.sampled.enabled) return;
    const double tol = 1e-9 / p_.sampled.rate_hz;
    while (next_sample_ < samples_.size() && samples_[next_sample_] < t - tol) ++next_sample_;
    if (next_sample_ >= samples_.size() || std::abs(samples_[next_sample_] - t) > tol) return;
    ++next_sample_;
    const double ts = 1.0 / p_.sampled.rate_hz;
    const Vec3d d = dist_.value(t, t + 1e-9 * ts);
    State cdot{};
    control_law(p_, model::evaluate(p_.reference, t), x.data(), d, held_, cdot.data());
    for (int i = slot::kLambda1; i < kStateDim; ++i) x[static_cast<std::size_t>(i)] += ts * cdot[static_cast<std::size_t>(i)];
  }

  // After every accepted step (and at t0 and the breakpoints): the Euler check, the delay history
  // and the step observer.
  void check(double t, const State& x) {
    interruption_point();  // common/interruption.h: a scope's owner (Python) may stop the run here
    model::check_euler_singularity(p_.plant, get3(x, slot::kX1), t);
    if (delay_ <= 0 && observer_ == nullptr) return;
    Signals<double> sig{};
    State f{};
    if (p_.sampled.enabled)
      sig = held_;
    else
      rhs(x, f, t, &sig);
    if (delay_ > 0 && (history_.empty() || t > history_.back().t)) history_.push_back({t, x, f});
    if (observer_ != nullptr) {
      const StepSample s{t, &x, &sig, model::evaluate(p_.reference, t).x1d};
      if (!observer_->on_step(s)) throw ObserverStop{t};
    }
  }
  std::string_view state_name(int i) const { return controllers::state_name(i); }

  double hint() const { return hint_; }
  const Signals<double>& held() const { return held_; }

 private:
  void rhs(const State& x, State& dx, double t, Signals<double>* sig) const {
    const Vec3d d = dist_.value(t, hint_);
    if (!p_.sampled.enabled) {
      const auto ref = model::evaluate(p_.reference, t);
      if (delay_ <= 0) {
        closed_loop_rhs(p_, ref, x.data(), d, dx.data(), sig);
        return;
      }
      Signals<double> s{};
      control_law(p_, ref, x.data(), d, s, dx.data());
      plant_part(p_, x.data(), s.x1_dot, delayed_u1(t - delay_), d, dx.data());
      if (sig) *sig = s;
      return;
    }
    dx.fill(0.0);
    const Vec3d x1 = get3(x, slot::kX1), x2 = get3(x, slot::kX2);
    const Vec3d x1_dot = model::A(x1) * x2;
    plant_part(p_, x.data(), x1_dot, held_.u1, d, dx.data());
  }

  // u1 at ts = t − τ: 0 before t0 (decided by the segment, so that every stage of a segment sees
  // the same side of the jump at the breakpoint t0 + τ), else the law at the Hermite-interpolated
  // state of the accepted history.
  Vec3d delayed_u1(double ts) const {
    if (hint_ - delay_ < t0_ || history_.empty()) return Vec3d::Zero();
    // last entry with t <= ts (the right-sided one at a breakpoint)
    auto it = std::upper_bound(history_.begin(), history_.end(), ts,
                               [](double v, const HistoryPoint& h) { return v < h.t; });
    State xs;
    const std::size_t n = history_.size();
    const std::size_t k1 = static_cast<std::size_t>(it - history_.begin());  // first entry with t > ts
    if (k1 == n) {
      xs = history_.back().x;  // ts == t_last up to round-off (steps are capped at τ)
    } else if (k1 == 0) {
      xs = history_.front().x;
    } else if (k1 >= 2 && history_[k1 - 2].t < history_[k1 - 1].t) {
      // three accepted steps of one smooth piece (a breakpoint shows as two entries at one time)
      hermite3(history_[k1 - 2], history_[k1 - 1], history_[k1], ts, xs);
    } else if (k1 + 1 < n && history_[k1].t < history_[k1 + 1].t) {
      hermite3(history_[k1 - 1], history_[k1], history_[k1 + 1], ts, xs);  // first step of a piece
    } else {
      hermite2(history_[k1 - 1], history_[k1], ts, xs);
    }
    Signals<double> s{};
    State scratch{};
    control_law(p_, model::evaluate(p_.reference, ts), xs.data(), dist_.value(ts), s, scratch.data());
    return s.u1;
  }

  // Cubic Hermite through (a, b) with derivatives: error O(h⁴) (only at the first step of a piece).
  static void hermite2(const HistoryPoint& a, const HistoryPoint& b, double ts, State& xs) {
    const double h = b.t - a.t;
    const double th = h > 0 ? (ts - a.t) / h : 0.0, th2 = th * th, th3 = th2 * th;
    const double h00 = 2 * th3 - 3 * th2 + 1, h10 = th3 - 2 * th2 + th;
    const double h01 = -2 * th3 + 3 * th2, h11 = th3 - th2;
    for (std::size_t j = 0; j < xs.size(); ++j) xs[j] = h00 * a.x[j] + h10 * h * a.f[j] + h01 * b.x[j] + h11 * h * b.f[j];
  }

  // Quintic Hermite through three accepted steps a < b < c with values and derivatives (Newton
  // form on the doubled nodes a, a, b, b, c, c): error O(h⁶), one order above the method's local
  // error, so the delayed state is as accurate as the integration itself.
  static void hermite3(const HistoryPoint& a, const HistoryPoint& b, const HistoryPoint& c, double ts, State& xs) {
    const double z[6] = {a.t, a.t, b.t, b.t, c.t, c.t};
    const HistoryPoint* pt[6] = {&a, &a, &b, &b, &c, &c};
    double w[6];  // Π_{j<i} (ts − z_j)
    w[0] = 1.0;
    for (int i = 1; i < 6; ++i) w[i] = w[i - 1] * (ts - z[i - 1]);
    for (std::size_t j = 0; j < xs.size(); ++j) {
      double q[6];
      for (int i = 0; i < 6; ++i) q[i] = pt[i]->x[j];
      double v = q[0];
      for (int order = 1; order < 6; ++order) {
        for (int i = 5; i >= order; --i) {
          const double dz = z[i] - z[i - order];
          q[i] = dz == 0.0 ? pt[i]->f[j] : (q[i] - q[i - 1]) / dz;  // repeated node: the derivative
        }
        v += q[order] * w[order];
      }
      xs[j] = v;
    }
  }

  const ClosedLoopParams& p_;
  const model::Disturbance& dist_;
  std::vector<double> samples_;
  std::size_t next_sample_ = 0;
  double t0_;
  double delay_;
  StepObserver* observer_;
  double hint_;
  Signals<double> held_{};
  std::vector<HistoryPoint> history_;
};

void fill_state_fields(Record& r, const State& x) {
  r.x1 = get3(x, slot::kX1);
  r.x2 = get3(x, slot::kX2);
  r.lambda1 = get3(x, slot::kLambda1);
  r.lambda2 = get3(x, slot::kLambda2);
  r.xhat2 = get3(x, slot::kXhat2);
  r.dhat_obs = get3(x, slot::kDhat);
}

void fill_signal_fields(Record& r, const Signals<double>& s) {
  r.e1 = s.e1;
  r.e2 = s.e2;
  r.x2d = s.x2d;
  r.u = s.u;
  r.u1 = s.u1;
  r.dhat = s.dhat_used;
}

}  // namespace

Problems SimulationParams::validate(std::string_view prefix) const {
  Problems out;
  check_range(out, join_field(prefix, "t0"), t0, 0.0, 1e6);
  check_range(out, join_field(prefix, "horizon"), horizon, 1e-6, 1e5);
  check_range(out, join_field(prefix, "output_dt"), output_dt, 0.0, 1e3);
  const auto more = integrator.validate(join_field(prefix, "integrator"));
  out.insert(out.end(), more.begin(), more.end());
  if (output_dt > 0 && std::isfinite(horizon) && horizon > 0 && horizon / output_dt > static_cast<double>(max_rows))
    out.push_back({join_field(prefix, "output_dt"), format_value(output_dt),
                   "horizon / output_dt = " + format_value(std::floor(horizon / output_dt)) + " rows exceeds the cap of " +
                       std::to_string(max_rows)});
  return out;
}

Record record_at(const ClosedLoopParams& p, const model::Disturbance& dist, double t, double hint, const State& x) {
  Record r{};
  r.t = t;
  const auto ref = model::evaluate(p.reference, t);
  r.d = dist.value(t, hint);
  r.x1d = ref.x1d;
  State dx{};
  Signals<double> s{};
  closed_loop_rhs(p, ref, x.data(), r.d, dx.data(), &s);
  fill_state_fields(r, x);
  fill_signal_fields(r, s);
  return r;
}

SimulationResult simulate(const ClosedLoopParams& p, const SimulationParams& s, StepObserver* observer) {
  Problems problems = p.validate();
  const Problems more = s.validate();
  problems.insert(problems.end(), more.begin(), more.end());
  throw_if_any(problems);

  const model::Disturbance dist(p.disturbance);
  const double t1 = s.t0 + s.horizon;
  std::vector<double> samples;
  std::vector<double> breaks = dist.breakpoints(s.t0, t1);
  if (p.sampled.enabled) {
    const double ts = 1.0 / p.sampled.rate_hz;
    const long n = static_cast<long>(std::floor(s.horizon / ts + 1e-9));
    samples.reserve(static_cast<std::size_t>(n) + 1);
    for (long k = 0; k <= n; ++k) samples.push_back(s.t0 + static_cast<double>(k) * ts);
    std::vector<double> merged;
    merged.reserve(breaks.size() + samples.size());
    std::merge(breaks.begin(), breaks.end(), samples.begin(), samples.end(), std::back_inserter(merged));
    // drop near-duplicates (a sample instant on a disturbance switch)
    breaks.clear();
    for (double b : merged)
      if (b > s.t0 && b < t1 && (breaks.empty() || b - breaks.back() > 1e-12 * std::max(1.0, b))) breaks.push_back(b);
  }
  model::IntegratorParams ip = s.integrator;
  const double tau = p.perturbation.input_delay;
  if (tau > 0) {
    // steps capped at τ/4 (simulation.h, "Input delay"); u1(t − τ) jumps at t0 + τ
    const double cap = tau / kDelayStepsPerTau;
    ip.max_step = ip.max_step > 0 ? std::min(ip.max_step, cap) : cap;
    if (ip.kind == model::IntegratorKind::kRk4) ip.dt = std::min(ip.dt, cap);
    // and its k-th derivative at t0 + kτ (discontinuity propagation of delay equations, Bellen &
    // Zennaro, "Numerical Methods for Delay Differential Equations", §4.1): stop on the first five
    for (int k = 1; k <= 5; ++k) {
      const double tj = s.t0 + k * tau;
      if (tj < t1 && std::find(breaks.begin(), breaks.end(), tj) == breaks.end())
        breaks.insert(std::upper_bound(breaks.begin(), breaks.end(), tj), tj);
    }
  }
  std::vector<double> outputs;
  if (s.output_dt > 0) {
    const long n = static_cast<long>(std::floor(s.horizon / s.output_dt + 1e-9));
    outputs.reserve(static_cast<std::size_t>(n) + 1);
    for (long k = 0; k <= n; ++k) outputs.push_back(s.t0 + static_cast<double>(k) * s.output_dt);
  }

  SimulationResult res;
  res.records.reserve(outputs.size());
  // the delay history's capacity: one entry per step of length min(τ, max_step) plus breakpoints
  const double hstep = ip.max_step > 0 ? ip.max_step : 1e-3;
  const std::size_t cap = tau > 0 ? static_cast<std::size_t>(s.horizon / hstep) + breaks.size() * 2 + 16 : 0;
  ClosedLoopSystem sys(p, dist, std::move(samples), s.t0, observer, cap);
  State x = initial_state(p, s.t0);
  res.t_end = s.t0;
  try {
    res.stats = model::integrate(sys, x, s.t0, t1, breaks, outputs, ip, [&](double t, const State& xs) {
      if (p.sampled.enabled) {
        Record r{};
        r.t = t;
        r.x1d = model::evaluate(p.reference, t).x1d;
        r.d = dist.value(t, sys.hint());
        fill_state_fields(r, xs);
        fill_signal_fields(r, sys.held());
        res.records.push_back(r);
      } else {
        res.records.push_back(record_at(p, dist, t, sys.hint(), xs));
      }
      res.t_end = t;
    });
    res.t_end = t1;
    res.final_state = x;
  } catch (const ObserverStop& stop) {
    res.ok = false;
    res.stopped_by_observer = true;
    res.message = "stopped by the step observer at t = " + format_value(stop.t) + " s";
    res.t_end = stop.t;
    res.final_state = x;
  } catch (const NumericalError& e) {
    res.ok = false;
    res.message = e.what();
    res.variable = e.variable();
    res.t_end = e.time();
    res.final_state = x;
  }
  return res;
}

}  // namespace quadcert::controllers
