#include "controllers/simulation.h"

#include <cmath>

#include "model/validate.h"

namespace quadcert::controllers {
namespace {

Vec3d get3(const State& x, int at) {
  return {x[static_cast<std::size_t>(at)], x[static_cast<std::size_t>(at + 1)], x[static_cast<std::size_t>(at + 2)]};
}

// The closed loop as an Odeint system, with the sample-and-hold of sampled-data control.
class ClosedLoopSystem {
 public:
  static constexpr int kDim = kStateDim;
  using State = controllers::State;

  ClosedLoopSystem(const ClosedLoopParams& p, const model::Disturbance& d, std::vector<double> samples)
      : p_(p), dist_(d), samples_(std::move(samples)) {}

  void operator()(const State& x, State& dx, double t) const {
    const Vec3d d = dist_.value(t, hint_);
    if (!p_.sampled.enabled) {
      closed_loop_rhs(p_, model::evaluate(p_.reference, t), x.data(), d, dx.data());
      return;
    }
    dx.fill(0.0);
    const Vec3d x1 = get3(x, slot::kX1), x2 = get3(x, slot::kX2);
    Vec3d x1d, x2d;
    model::plant_rhs(p_.plant, x1, x2, held_.u1, d, x1d, x2d);
    for (int j = 0; j < 3; ++j) {
      dx[static_cast<std::size_t>(slot::kX1 + j)] = x1d[j];
      dx[static_cast<std::size_t>(slot::kX2 + j)] = x2d[j];
    }
  }

  void begin_segment(double a, double b) { hint_ = 0.5 * (a + b); }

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

  void check(double t, const State& x) const { model::check_euler_singularity(p_.plant, get3(x, slot::kX1), t); }
  std::string_view state_name(int i) const { return controllers::state_name(i); }

  double hint() const { return hint_; }
  const Signals<double>& held() const { return held_; }

 private:
  const ClosedLoopParams& p_;
  const model::Disturbance& dist_;
  std::vector<double> samples_;
  std::size_t next_sample_ = 0;
  double hint_ = 0.0;
  Signals<double> held_{};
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

namespace {

// The dense output of one step, seen through StepView.
template <class StateAt>
class DenseStep final : public StepView {
 public:
  DenseStep(const ClosedLoopParams& p, const model::Disturbance& dist, const ClosedLoopSystem& sys, StateAt& at)
      : p_(p), dist_(dist), sys_(sys), at_(at) {}
  const State& state(double t) const override { return at_(t); }
  Record record(double t) const override {
    const State& xs = at_(t);
    if (!p_.sampled.enabled) return record_at(p_, dist_, t, sys_.hint(), xs);
    Record r{};
    r.t = t;
    r.x1d = model::evaluate(p_.reference, t).x1d;
    r.d = dist_.value(t, sys_.hint());
    fill_state_fields(r, xs);
    fill_signal_fields(r, sys_.held());
    return r;
  }

 private:
  const ClosedLoopParams& p_;
  const model::Disturbance& dist_;
  const ClosedLoopSystem& sys_;
  StateAt& at_;
};

}  // namespace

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
  std::vector<double> outputs;
  if (s.output_dt > 0) {
    const long n = static_cast<long>(std::floor(s.horizon / s.output_dt + 1e-9));
    outputs.reserve(static_cast<std::size_t>(n) + 1);
    for (long k = 0; k <= n; ++k) outputs.push_back(s.t0 + static_cast<double>(k) * s.output_dt);
  }

  SimulationResult res;
  res.records.reserve(outputs.size());
  ClosedLoopSystem sys(p, dist, std::move(samples));
  State x = initial_state(p, s.t0);
  res.t_end = s.t0;
  try {
    auto on_step = [&](double ta, double tb, auto&& state_at) {
      if (!observer) return;
      DenseStep<std::remove_reference_t<decltype(state_at)>> view(p, dist, sys, state_at);
      view.ta = ta;
      view.tb = tb;
      observer->on_step(view);
    };
    res.stats = model::integrate(sys, x, s.t0, t1, breaks, outputs, s.integrator, [&](double t, const State& xs) {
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
    }, on_step);
    res.t_end = t1;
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
