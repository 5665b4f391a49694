#include "analysis/roa_trajectory.h"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <limits>

#include "common/validate.h"

namespace quadcert::analysis::roa {

std::string_view to_string(Outcome o) {
  switch (o) {
    case Outcome::kConverged: return "converged";
    case Outcome::kDiverged: return "diverged";
    case Outcome::kSingular: return "singular";
    case Outcome::kUndecided: return "undecided";
  }
  return "?";
}

Problems TrajectoryParams::validate(std::string_view prefix) const {
  Problems out;
  check_positive(out, join_field(prefix, "horizon"), horizon);
  check_nonnegative(out, join_field(prefix, "dwell"), dwell);
  check_positive(out, join_field(prefix, "rtol"), rtol);
  check_positive(out, join_field(prefix, "atol"), atol);
  check_positive(out, join_field(prefix, "initial_step"), initial_step);
  check_positive(out, join_field(prefix, "max_step"), max_step);
  check_positive(out, join_field(prefix, "min_step"), min_step);
  if (max_steps <= 0)
    out.push_back({join_field(prefix, "max_steps"), std::to_string(max_steps), "must be > 0"});
  if (std::isfinite(dwell) && std::isfinite(horizon) && horizon > 0 && dwell >= horizon)
    out.push_back({join_field(prefix, "dwell"), format_value(dwell), "must be < horizon"});
  return out;
}

namespace {
namespace odeint = boost::numeric::odeint;
using Vec = std::vector<double>;
using Stepper = odeint::runge_kutta_dopri5<Vec>;
using Controlled = odeint::controlled_runge_kutta<Stepper>;
}  // namespace

struct Workspace::Impl {
  const OdeSystem* sys;
  int n;
  Vec x, dxdt;
  Controlled stepper;
  double atol_ = -1.0, rtol_ = -1.0;  // tolerances `stepper` was built with
  explicit Impl(const OdeSystem& s)
      : sys(&s), n(s.dim()), x(static_cast<std::size_t>(n)), dxdt(static_cast<std::size_t>(n)) {}

  bool bad(const Vec& v) const {
    for (double e : v)
      if (!std::isfinite(e)) return true;
    return sys->norm(v.data()) > sys->divergence_bound();
  }

  // classify = false: cell mapping's flow (only divergence and singularity stop it).
  TrajectoryResult integrate(double t0, double t1, const double* w, const TrajectoryParams& p, bool classify) {
    TrajectoryResult r;
    r.t_converge = std::numeric_limits<double>::quiet_NaN();
    if (p.atol != atol_ || p.rtol != rtol_) {  // a new stepper re-allocates its buffers: only on a change
      stepper = Controlled(
          odeint::default_error_checker<double, odeint::range_algebra, odeint::default_operations>(p.atol, p.rtol));
      atol_ = p.atol;
      rtol_ = p.rtol;
    }
    long evals = 0;
    double seg_mid = t0;  // midpoint of the current breakpoint-to-breakpoint segment
    auto rhs = [&](const Vec& xs, Vec& dx, double t) {
      ++evals;
      sys->rhs_on(t, seg_mid, xs.data(), w, dx.data());
    };
    double t = t0;
    bool inside = false;
    double t_enter = t0;
    auto verdict = [&]() -> bool {  // true: stop
      if (bad(x)) { r.outcome = Outcome::kDiverged; return true; }
      if (sys->singular(t, x.data())) { r.outcome = Outcome::kSingular; return true; }
      if (!classify) return false;
      if (sys->converged(t, x.data())) {
        if (!inside) { inside = true; t_enter = t; }
        if (t - t_enter >= p.dwell) {
          r.outcome = Outcome::kConverged;
          r.t_converge = t_enter;
          return true;
        }
      } else {
        inside = false;
      }
      return false;
    };
    auto finish = [&]() {
      r.t_end = t;
      r.rhs_evals = evals;
      return r;
    };
    if (verdict()) return finish();
    double tb = std::min(t1, sys->next_breakpoint(t));
    seg_mid = 0.5 * (t + tb);
    rhs(x, dxdt, t);
    double dt = p.initial_step;
    const double tiny = 1e-13 * std::max(1.0, std::abs(t1));
    while (t1 - t > tiny) {
      const double proposed = std::min(dt, p.max_step);
      double h = std::min(proposed, tb - t);
      const bool clamped = h < proposed;
      const auto res = stepper.try_step(rhs, x, dxdt, t, h);
      if (res == odeint::fail) {
        dt = h;
        if (dt < p.min_step) { r.step_failure = true; return finish(); }
        continue;
      }
      ++r.steps;
      dt = clamped ? std::max(h, proposed) : h;
      if (tb - t <= tiny) {
        t = tb;
        if (t1 - t > tiny) {  // next segment: f may jump here, restart the FSAL derivative on its side
          tb = std::min(t1, sys->next_breakpoint(t));
          seg_mid = 0.5 * (t + tb);
          rhs(x, dxdt, t);
        }
      }
      if (verdict()) return finish();
      if (r.steps >= p.max_steps) { r.step_failure = true; return finish(); }
    }
    t = t1;
    return finish();
  }
};

Workspace::Workspace(const OdeSystem& sys) : impl_(std::make_unique<Impl>(sys)) {}
Workspace::~Workspace() = default;
Workspace::Workspace(Workspace&&) noexcept = default;
const std::vector<double>& Workspace::state() const { return impl_->x; }

TrajectoryResult Workspace::run(const double* s, const double* w, const TrajectoryParams& p) {
  const double t0 = impl_->sys->t0();
  impl_->sys->initial_state(s, impl_->x.data());
  return impl_->integrate(t0, t0 + p.horizon, w, p, true);
}

TrajectoryResult Workspace::flow(const double* x0, double t0, double duration, const double* w,
                                 const TrajectoryParams& p) {
  std::copy(x0, x0 + impl_->n, impl_->x.begin());
  return impl_->integrate(t0, t0 + duration, w, p, false);
}

}  // namespace quadcert::analysis::roa
