// Time integration with exact stops at known discontinuities (ANALYSIS.md §A).
//
// Two methods, both from Boost.Odeint (a well-kept library, docs/DESIGN.md "Integrators"):
//  - kDopri5: Dormand–Prince 5(4) with step-size control and its 4th-order dense output.
//  - kRk4: classical fixed-step Runge–Kutta 4, with cubic Hermite output between steps.
// quadcert adds only the orchestration Odeint lacks: the interval is cut into segments at the
// system's breakpoints (disturbance switches, sample instants); no step crosses a breakpoint
// (the last step of a segment is clamped onto it); at each breakpoint the system may change its
// state (the sample-and-hold of sampled-data control). After every accepted step the state is
// checked: a non-finite entry or a failed system check stops the run with a NumericalError
// naming the time and the variable.
#pragma once

#include <algorithm>
#include <array>
// Only the steppers and algebra used below: the umbrella <boost/numeric/odeint.hpp> also pulls in
// uBLAS, Boost.MultiArray and every other stepper (~90 k more preprocessed lines per file).
#include <boost/numeric/odeint/algebra/array_algebra.hpp>
#include <boost/numeric/odeint/algebra/default_operations.hpp>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/dense_output_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/errors.h"
#include "model/integrator_params.h"

namespace quadcert::model {

/// Integrates `sys` from (t0, x) to t1. `System` provides
///   static constexpr int kDim;  using State = std::array<double, kDim>;
///   void operator()(const State& x, State& dxdt, double t);          // the vector field
///   void begin_segment(double ta, double tb);   // before each segment (selects pieces)
///   void at_breakpoint(double t, State& x);     // at t0 and at each breakpoint (may jump x)
///   void check(double t, const State& x);       // after each step; throws NumericalError
///   std::string_view state_name(int i) const;
/// `breakpoints` are sorted times in (t0, t1). `output_times` are sorted times in [t0, t1];
/// `emit(t, x)` is called once for each, in order; at a breakpoint, after the jump.
/// On return x holds the state at t1.
template <class System, class Emit>
IntegrationStats integrate(System& sys, typename System::State& x, double t0, double t1,
                           const std::vector<double>& breakpoints,
                           const std::vector<double>& output_times, const IntegratorParams& p,
                           Emit&& emit);
/// The same, and `on_step(ta, tb, state_at)` after every accepted step [ta, tb], where
/// `state_at(t)` (t in [ta, tb]) is the integrator's own dense output on that step (first called
/// once with ta == tb == t0 for the initial point, after at_breakpoint(t0)) — DoPri5's
/// continuous extension (4th order), RK4's cubic Hermite (O(h^4)) — so that peaks, integrals
/// and threshold crossings can be computed at full rate, independent of `output_times`.
template <class System, class Emit, class OnStep>
IntegrationStats integrate(System& sys, typename System::State& x, double t0, double t1,
                           const std::vector<double>& breakpoints,
                           const std::vector<double>& output_times, const IntegratorParams& p,
                           Emit&& emit, OnStep&& on_step);

// ---------------------------------------------------------------------------------------------
namespace detail {

template <class System>
struct CountingRhs {
  System* sys;
  long* count;
  void operator()(const typename System::State& x, typename System::State& dxdt, double t) const {
    ++*count;
    (*sys)(x, dxdt, t);
  }
};

template <class System>
void check_state(System& sys, double t, const typename System::State& x) {
  for (int i = 0; i < System::kDim; ++i) {
    if (!std::isfinite(x[static_cast<std::size_t>(i)])) {
      const std::string name(sys.state_name(i));
      throw NumericalError("non-finite state: " + name + " = " + format_value(x[static_cast<std::size_t>(i)]) +
                               " at t = " + format_value(t) + " s",
                           t, name);
    }
  }
  sys.check(t, x);
}

/// Odeint error checker with the RMS norm of Hairer, Nørsett & Wanner (II.4.11):
///   err = sqrt( (1/n) Σ_i ( e_i / (atol + rtol·|x_i|) )² ),
/// or the max norm of Odeint's default_error_checker when `rms` is false.
template <class State>
class ScaledNormChecker {
 public:
  using value_type = double;
  using algebra_type = boost::numeric::odeint::array_algebra;
  using operations_type = boost::numeric::odeint::default_operations;
  ScaledNormChecker(double atol = 1e-6, double rtol = 1e-6, bool rms = true) : atol_(atol), rtol_(rtol), rms_(rms) {}
  template <class S, class D, class E, class T>
  double error(const S& x_old, const D&, E& x_err, T) const {
    double acc = 0.0;
    for (std::size_t i = 0; i < x_err.size(); ++i) {
      const double r = std::abs(x_err[i]) / (atol_ + rtol_ * std::abs(x_old[i]));
      acc = rms_ ? acc + r * r : std::max(acc, r);
    }
    return rms_ ? std::sqrt(acc / static_cast<double>(x_err.size())) : acc;
  }
  template <class A, class S, class D, class E, class T>
  double error(A&, const S& x_old, const D& dxdt, E& x_err, T dt) const {
    return error(x_old, dxdt, x_err, dt);
  }

 private:
  double atol_, rtol_;
  bool rms_;
};

inline std::string step_failure(double t, std::string_view why) {
  return "integrator step-size underflow at t = " + format_value(t) + " s (" + std::string(why) + ")";
}

}  // namespace detail

template <class System, class Emit>
IntegrationStats integrate(System& sys, typename System::State& x, double t0, double t1,
                           const std::vector<double>& breakpoints,
                           const std::vector<double>& output_times, const IntegratorParams& p,
                           Emit&& emit) {
  return integrate(sys, x, t0, t1, breakpoints, output_times, p, std::forward<Emit>(emit),
                   [](double, double, auto&&) {});
}

template <class System, class Emit, class OnStep>
IntegrationStats integrate(System& sys, typename System::State& x, double t0, double t1,
                           const std::vector<double>& breakpoints,
                           const std::vector<double>& output_times, const IntegratorParams& p,
                           Emit&& emit, OnStep&& on_step) {
  namespace odeint = boost::numeric::odeint;
  using State = typename System::State;
  IntegrationStats stats;
  detail::CountingRhs<System> rhs{&sys, &stats.rhs_evals};

  std::vector<double> edges;
  edges.reserve(breakpoints.size() + 2);
  edges.push_back(t0);
  for (double b : breakpoints)
    if (b > t0 && b < t1) edges.push_back(b);
  edges.push_back(t1);

  std::size_t k_out = 0;
  auto emit_upto = [&](double t_hi, bool inclusive, auto&& state_at) {
    while (k_out < output_times.size() &&
           (output_times[k_out] < t_hi || (inclusive && output_times[k_out] <= t_hi))) {
      emit(output_times[k_out], state_at(output_times[k_out]));
      ++k_out;
    }
  };

  sys.at_breakpoint(t0, x);
  detail::check_state(sys, t0, x);
  on_step(t0, t0, [&](double) -> const State& { return x; });  // the initial point
  const double tiny = 1e-14 * std::max(1.0, std::abs(t1));

  if (p.kind == IntegratorKind::kDopri5) {
    using Stepper = odeint::runge_kutta_dopri5<State>;
    using Checker = detail::ScaledNormChecker<State>;
    using Adjuster = odeint::default_step_adjuster<double, double>;
    using Controlled = odeint::controlled_runge_kutta<Stepper, Checker, Adjuster, odeint::initially_resizer,
                                                      odeint::explicit_error_stepper_fsal_tag>;
    odeint::dense_output_runge_kutta<Controlled, odeint::explicit_controlled_stepper_fsal_tag> dense(
        Controlled(Checker(p.atol, p.rtol, p.rms_norm), Adjuster(p.max_step), Stepper()));
    double dt_next = p.dt;
    State xi;
    for (std::size_t s = 0; s + 1 < edges.size(); ++s) {
      const double a = edges[s], b = edges[s + 1];
      ++stats.segments;
      sys.begin_segment(a, b);
      emit_upto(a, true, [&](double) -> const State& { return x; });
      dense.initialize(x, a, std::min(dt_next, b - a));
      while (dense.current_time() < b) {
        const double remaining = b - dense.current_time();
        if (dense.current_time_step() > remaining)
          dense.initialize(dense.current_state(), dense.current_time(), remaining);
        try {
          dense.do_step(rhs);
        } catch (const std::overflow_error& e) {  // odeint's failed_step_checker
          throw NumericalError(detail::step_failure(dense.current_time(), e.what()), dense.current_time());
        }
        ++stats.steps;
        const double tc = dense.current_time();
        detail::check_state(sys, tc, dense.current_state());
        on_step(dense.previous_time(), tc, [&](double t) -> const State& { dense.calc_state(t, xi); return xi; });
        if (stats.steps > p.max_steps)
          throw NumericalError("integrator exceeded max_steps = " + std::to_string(p.max_steps) +
                                   " at t = " + format_value(tc) + " s (stiff or chattering dynamics?)",
                               tc);
        if (dense.current_time_step() < tiny && b - tc > tiny)
          throw NumericalError(detail::step_failure(tc, "step below 1e-14 s"), tc);
        if (b - tc <= tiny) {
          // landed on the segment end (up to round-off): emit what lies strictly before b
          emit_upto(b, false, [&](double t) -> const State& { dense.calc_state(t, xi); return xi; });
          break;
        }
        emit_upto(tc, true, [&](double t) -> const State& { dense.calc_state(t, xi); return xi; });
      }
      dt_next = std::max(dense.current_time_step(), tiny * 10);
      x = dense.current_state();
      if (s + 2 < edges.size()) {
        sys.at_breakpoint(b, x);
        detail::check_state(sys, b, x);
      }
    }
  } else {
    odeint::runge_kutta4<State> stepper;
    State f0, f1, xn;
    for (std::size_t s = 0; s + 1 < edges.size(); ++s) {
      const double a = edges[s], b = edges[s + 1];
      ++stats.segments;
      sys.begin_segment(a, b);
      emit_upto(a, true, [&](double) -> const State& { return x; });
      const long n = std::max(1L, static_cast<long>(std::ceil((b - a) / p.dt - 1e-9)));
      const double h = (b - a) / static_cast<double>(n);
      rhs(x, f0, a);
      State xh;
      for (long i = 0; i < n; ++i) {
        const double ta = a + static_cast<double>(i) * h;
        const double tb = i + 1 == n ? b : a + static_cast<double>(i + 1) * h;
        stepper.do_step(rhs, x, f0, ta, xn, h);
        ++stats.steps;
        detail::check_state(sys, tb, xn);
        if (stats.steps > p.max_steps)
          throw NumericalError("integrator exceeded max_steps = " + std::to_string(p.max_steps), tb);
        rhs(xn, f1, tb);
        // cubic Hermite between (ta, x, f0) and (tb, xn, f1): O(h^4), matching RK4
        auto hermite = [&](double t) -> const State& {
          const double th = (t - ta) / h, th2 = th * th, th3 = th2 * th;
          const double h00 = 2 * th3 - 3 * th2 + 1, h10 = th3 - 2 * th2 + th;
          const double h01 = -2 * th3 + 3 * th2, h11 = th3 - th2;
          for (std::size_t j = 0; j < xh.size(); ++j)
            xh[j] = h00 * x[j] + h10 * h * f0[j] + h01 * xn[j] + h11 * h * f1[j];
          return xh;
        };
        on_step(ta, tb, hermite);
        emit_upto(tb, i + 1 < n, hermite);
        x = xn;
        f0 = f1;
      }
      if (s + 2 < edges.size()) {
        sys.at_breakpoint(b, x);
        detail::check_state(sys, b, x);
      }
    }
  }
  emit_upto(t1, true, [&](double) -> const typename System::State& { return x; });
  return stats;
}

}  // namespace quadcert::model
