// The validated tube engine (analysis/reach_engine.h) on systems whose reachable sets are known
// exactly: a scalar ẋ = −x + w (closed form), linear systems with a box input (the interval hull
// from support functions), a rotation (the rotated box), ẋ = x² (finite escape). Soundness is
// checked against simulated trajectories that touch the boundary of the true set (bang-bang
// inputs, corner starts); deliberately wrong systems must be caught by the same check.
#include "analysis/reach_engine.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <numbers>
#include <random>

#include "common/interruption.h"

namespace quadcert::analysis {
namespace {

// First order in h: halving h halves the excess; ±0.1 about 0.5 tolerates the O(h²) part.
constexpr double kFirstOrderRatioTol = 0.1;

/// ẋ = −x + s·w (s = −1: the deliberate sign error of the soundness tests).
struct Scalar {
  double s = 1.0;
  template <class S>
  void rhs(const S& /*t*/, std::span<const S> x, std::span<const S> w, std::span<S> dx) const {
    dx[0] = -x[0] + S(s) * w[0];
  }
};

/// ẋ = A x + w, w ∈ W.
struct Linear {
  Eigen::Matrix2d A;
  template <class S>
  void rhs(const S& /*t*/, std::span<const S> x, std::span<const S> w, std::span<S> dx) const {
    for (int i = 0; i < 2; ++i) dx[i] = S(A(i, 0)) * x[0] + S(A(i, 1)) * x[1] + w[i];
  }
};

/// ẋ1 = −x2, ẋ2 = x1 (rotation at 1 rad/s); `frame`: the same motion in co-rotating coordinates,
/// ż = 0 (the coordinates are the system's choice, reach_engine.h).
struct Rotation {
  template <class S>
  void rhs(const S& /*t*/, std::span<const S> x, std::span<const S> /*w*/, std::span<S> dx) const {
    dx[0] = -x[1];
    dx[1] = x[0];
  }
};
struct RotationFrame {
  template <class S>
  void rhs(const S& /*t*/, std::span<const S> /*x*/, std::span<const S> /*w*/, std::span<S> dx) const {
    dx[0] = S(0.0);
    dx[1] = S(0.0);
  }
};

/// ẋ = x² (escapes to +∞ at t = 1/x0).
struct Escape {
  template <class S>
  void rhs(const S& /*t*/, std::span<const S> x, std::span<const S> /*w*/, std::span<S> dx) const {
    dx[0] = x[0] * x[0];
  }
};

/// ẋ = −x + d, ḋ = w ∈ [−L, L], |d| <= D (the invariant box): the disturbance-class pattern.
struct FilteredDisturbance {
  template <class S>
  void rhs(const S& /*t*/, std::span<const S> x, std::span<const S> w, std::span<S> dx) const {
    dx[0] = -x[0] + x[1];
    dx[1] = w[0];
  }
};

template <class Sys>
ReachSystem system_of(const Sys& s, int dim, IBox W, IBox invariant = {}) {
  ReachSystem r;
  r.dim = dim;
  r.f = interval_field(s);
  r.W = std::move(W);
  r.invariant = std::move(invariant);
  return r;
}

/// RK4 of a system's double instantiation with the input w(t) held piecewise constant.
template <class Sys, class Input>
std::vector<std::vector<double>> simulate(const Sys& sys, std::vector<double> x, double t0, double T, double dt,
                                          Input&& w_of, std::vector<double>* times) {
  const std::size_t n = x.size();
  std::vector<std::vector<double>> out{x};
  times->assign(1, t0);
  std::vector<double> k1(n), k2(n), k3(n), k4(n), y(n);
  const int steps = static_cast<int>(std::lround((T - t0) / dt));
  for (int s = 0; s < steps; ++s) {
    const double t = t0 + s * dt;
    const std::vector<double> w = w_of(t);  // held over the step
    auto f = [&](double tt, const std::vector<double>& xx, std::vector<double>& dx) {
      sys.template rhs<double>(tt, xx, w, dx);
    };
    f(t, x, k1);
    for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + 0.5 * dt * k1[i];
    f(t + 0.5 * dt, y, k2);
    for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + 0.5 * dt * k2[i];
    f(t + 0.5 * dt, y, k3);
    for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + dt * k3[i];
    f(t + dt, y, k4);
    for (std::size_t i = 0; i < n; ++i) x[i] += dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    out.push_back(x);
    times->push_back(t + dt);
  }
  return out;
}

/// The first (time, component) of a trajectory outside the tube, or (−1, −1).
std::pair<double, int> first_exit(const ReachResult& tube, const std::vector<std::vector<double>>& xs,
                                  const std::vector<double>& ts) {
  for (std::size_t k = 0; k < xs.size(); ++k) {
    if (ts[k] > tube.t_reached) break;
    int c = -1;
    if (!tube.contains(ts[k], xs[k], &c)) return {ts[k], c};
  }
  return {-1.0, -1};
}

// ---------------------------------------------------------------------------------------------
// ẋ = −x + w: the reachable interval at t is [e^{−t} a + (1 − e^{−t}) w_lo, e^{−t} b + (1 − e^{−t}) w_hi]
// for x(0) ∈ [a, b] (each end is the solution with the extreme start and input: the system is
// monotone in both).
double scalar_exact(double x0, double w, double t) { return std::exp(-t) * x0 + (1 - std::exp(-t)) * w; }

double scalar_excess(double h) {
  Scalar sys;
  ReachParams p;
  p.T = 3.0;
  p.h = h;
  const ReachResult r = reach(system_of(sys, 1, {Interval(-0.2, 0.3)}), {Interval(0.5, 1.0)}, p);
  EXPECT_EQ(r.status, ReachStatus::kComplete) << r.message;
  double excess = 0.0;
  for (const ReachStep& s : r.steps) {
    const double lo = scalar_exact(0.5, -0.2, s.t_hi), hi = scalar_exact(1.0, 0.3, s.t_hi);
    EXPECT_LE(s.end[0].lo, lo) << "t = " << s.t_hi;
    EXPECT_GE(s.end[0].hi, hi) << "t = " << s.t_hi;
    // Over the step: the exact set at five times inside it.
    for (double f : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const double t = s.t_lo + f * (s.t_hi - s.t_lo);
      EXPECT_LE(s.over[0].lo, scalar_exact(0.5, -0.2, t));
      EXPECT_GE(s.over[0].hi, scalar_exact(1.0, 0.3, t));
    }
    excess = std::max({excess, lo - s.end[0].lo, s.end[0].hi - hi});
  }
  return excess;
}

TEST(ReachEngine, ScalarContractionEnclosesTheExactIntervalAndConvergesAtFirstOrder) {
  const double e1 = scalar_excess(1e-2), e2 = scalar_excess(5e-3), e3 = scalar_excess(2.5e-3);
  // First order: halving h halves the excess (the O(h) sweep of the face, reach.md §2); the
  // window [0.4, 0.6] tolerates the O(h²) part at these steps.
  EXPECT_GT(e1, 0.0);
  EXPECT_NEAR(e2 / e1, 0.5, kFirstOrderRatioTol) << e1 << " " << e2;
  EXPECT_NEAR(e3 / e2, 0.5, kFirstOrderRatioTol) << e2 << " " << e3;
  // And it is small in absolute terms: below h·max|ẋ| (1.2) at h = 1e-2.
  EXPECT_LT(e1, 1e-2 * 1.2);
}

// ---------------------------------------------------------------------------------------------
// Linear systems with a box input: the interval hull of the reachable set at t has, per
// direction ℓ = ±e_i, the support function
//   ρ(ℓ, t) = max_{x0 ∈ X0} ℓᵀ e^{At} x0 + ∫_0^t max_{w ∈ W} ℓᵀ e^{A s} w ds
// (Le Guernic & Girard 2010, eq. (3)); the integral by composite Simpson with 2000 panels.
double support(const Eigen::Matrix2d& A, const IBox& X0, const IBox& W, const Eigen::Vector2d& l, double t) {
  auto box_support = [](const IBox& box, const Eigen::Vector2d& v) {
    double s = 0.0;
    for (int i = 0; i < 2; ++i) s += v[i] >= 0 ? v[i] * box[i].hi : v[i] * box[i].lo;
    return s;
  };
  const Eigen::Vector2d v0 = (A.transpose() * t).exp() * l;
  double integral = 0.0;
  const int panels = 2000;
  const double ds = t / panels;
  for (int k = 0; k <= panels; ++k) {
    const double wgt = (k == 0 || k == panels) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    integral += wgt * box_support(W, (A.transpose() * (k * ds)).exp() * l);
  }
  return box_support(X0, v0) + integral * ds / 3.0;
}

/// Checks tube ⊇ exact hull at every recorded end; returns the largest excess.
double linear_check(const Eigen::Matrix2d& A, const IBox& X0, const IBox& W, double T, double h, int every) {
  Linear sys{A};
  ReachParams p;
  p.T = T;
  p.h = h;
  p.record_every = every;
  const ReachResult r = reach(system_of(sys, 2, W), X0, p);
  EXPECT_EQ(r.status, ReachStatus::kComplete) << r.message;
  // Simpson's error on these smooth integrands is below 1e-10; the tolerance keeps it out.
  const double kQuadratureTol = 1e-9;
  double excess = 0.0;
  for (const ReachStep& s : r.steps) {
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d e = Eigen::Vector2d::Unit(i);
      const double hi = support(A, X0, W, e, s.t_hi), lo = -support(A, X0, W, -e, s.t_hi);
      EXPECT_LE(s.end[i].lo, lo + kQuadratureTol) << "x" << i << " t = " << s.t_hi;
      EXPECT_GE(s.end[i].hi, hi - kQuadratureTol) << "x" << i << " t = " << s.t_hi;
      excess = std::max({excess, lo - s.end[i].lo, s.end[i].hi - hi});
    }
  }
  return excess;
}

TEST(ReachEngine, MetzlerLinearSystemWithBoxInputMatchesTheSupportFunctionHull) {
  // Off-diagonals >= 0: the system is monotone, its box embedding exact, so the tube converges
  // to the exact hull: the excess is first order in h.
  Eigen::Matrix2d A;
  A << -1.0, 0.5, 0.3, -2.0;
  const IBox X0{Interval(0.2, 0.6), Interval(-0.4, 0.1)}, W{Interval(-0.1, 0.1), Interval(0.0, 0.2)};
  const double e1 = linear_check(A, X0, W, 2.0, 1e-2, 10), e2 = linear_check(A, X0, W, 2.0, 5e-3, 20);
  EXPECT_LT(e1, 5e-3);  // measured 1.8e-3 at h = 1e-2
  EXPECT_NEAR(e2 / e1, 0.5, kFirstOrderRatioTol);
}

TEST(ReachEngine, NonMonotoneLinearSystemIsEnclosedWithABoundedWrappingExcess) {
  // ẋ1 = −3x1 − x2: the box embedding pairs x1's lower face with x2's upper one, so the tube is
  // wider than the hull, but it contracts (μ∞ = −1 < 0) and stays a bounded factor away.
  Eigen::Matrix2d A;
  A << -3.0, -1.0, 1.0, -2.0;
  const IBox X0{Interval(0.2, 0.6), Interval(-0.4, 0.1)}, W{Interval(-0.1, 0.1), Interval(-0.05, 0.05)};
  const double e = linear_check(A, X0, W, 3.0, 5e-3, 20);
  EXPECT_LT(e, 0.1);  // measured 0.036 against hull widths of 0.1–0.5: wrapping, not blow-up
}

TEST(ReachEngine, RandomAndBangBangTrajectoriesOfALinearSystemStayInTheTube) {
  Eigen::Matrix2d A;
  A << -3.0, -1.0, 1.0, -2.0;
  Linear sys{A};
  const IBox X0{Interval(0.2, 0.6), Interval(-0.4, 0.1)}, W{Interval(-0.1, 0.1), Interval(-0.05, 0.05)};
  ReachParams p;
  p.T = 2.0;
  p.h = 1e-2;
  const ReachResult r = reach(system_of(sys, 2, W), X0, p);
  ASSERT_EQ(r.status, ReachStatus::kComplete);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int run = 0; run < 300; ++run) {
    // Starts at corners (bang-bang: on the true set's boundary) or inside; inputs switching
    // between the box's corners at random times, or uniform.
    const bool corner = run % 2 == 0;
    auto pick = [&](const Interval& b) { return corner ? (u(rng) < 0.5 ? b.lo : b.hi) : b.lo + u(rng) * b.width(); };
    std::vector<double> x0{pick(X0[0]), pick(X0[1])};
    std::vector<double> w{pick(W[0]), pick(W[1])};
    double next_switch = u(rng) * 0.5;
    std::vector<double> ts;
    const auto xs = simulate(sys, x0, 0.0, 2.0, 1e-3, [&](double t) {
      if (t >= next_switch) {
        w = {pick(W[0]), pick(W[1])};
        next_switch = t + u(rng) * 0.5;
      }
      return w;
    }, &ts);
    const auto [t_out, c] = first_exit(r, xs, ts);
    ASSERT_LT(c, 0) << "run " << run << " leaves the tube at t = " << t_out << " in x" << c;
  }
}

// ---------------------------------------------------------------------------------------------
/// For ẋ1 = −x2, ẋ2 = x1 from the box X0: checks that every recorded end box contains the exact
/// set R(t)·X0 (its hull is spanned by the images of the corners) and returns the largest ratio
/// of the tube's width to the hull's.
double rotation_hull_ratio(const ReachResult& r, const IBox& X0) {
  double worst_ratio = 0.0;
  for (const ReachStep& s : r.steps) {
    double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
    for (double a : {X0[0].lo, X0[0].hi})
      for (double b : {X0[1].lo, X0[1].hi}) {
        const double c = std::cos(s.t_hi), sn = std::sin(s.t_hi);
        const double y[2] = {c * a - sn * b, sn * a + c * b};
        for (int i = 0; i < 2; ++i) lo[i] = std::min(lo[i], y[i]), hi[i] = std::max(hi[i], y[i]);
      }
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(s.end[i].lo, lo[i]);
      EXPECT_GE(s.end[i].hi, hi[i]);
      worst_ratio = std::max(worst_ratio, s.end[i].width() / (hi[i] - lo[i]));
    }
  }
  return worst_ratio;
}

TEST(ReachEngine, RotationIsEnclosedAndItsOwnFrameRemovesTheWrapping) {
  const IBox X0{Interval(0.9, 1.1), Interval(-0.1, 0.1)};
  ReachParams p;
  p.T = std::numbers::pi / 2;
  p.h = 1e-3;
  p.record_every = 10;
  Rotation rot;
  const ReachResult r = reach(system_of(rot, 2, {}), X0, p);
  ASSERT_EQ(r.status, ReachStatus::kComplete);
  const double worst_ratio = rotation_hull_ratio(r, X0);
  // The box embedding of a rotation grows the widths like cosh t + sinh t = e^t (reach.md §3):
  // the tube is sound but wraps, up to ~e^{π/2} ≈ 4.8 × the exact hull here.
  EXPECT_GT(worst_ratio, 2.0);
  EXPECT_LT(worst_ratio, 1.05 * std::exp(std::numbers::pi / 2));  // measured 4.823 vs e^{π/2} = 4.810
  // In co-rotating coordinates the same motion is ż = 0 and the tube is X0 itself.
  RotationFrame frame;
  const ReachResult z = reach(system_of(frame, 2, {}), X0, p);
  ASSERT_EQ(z.status, ReachStatus::kComplete);
  constexpr double kInflationUlpsTol = 1e-9;  // the a-priori inflation's ulps over 1571 steps of 1e-3 s
  for (int i = 0; i < 2; ++i) {
    EXPECT_LE(z.steps.back().end[i].lo, X0[i].lo);
    EXPECT_NEAR(z.steps.back().end[i].width(), X0[i].width(), kInflationUlpsTol);
  }
}

TEST(ReachEngine, SplittingTheStartBoxReducesTheWrappingAndStaysSound) {
  const IBox X0{Interval(0.9, 1.1), Interval(-0.1, 0.1)};
  ReachParams p;
  p.T = std::numbers::pi / 2;
  p.h = 1e-3;
  p.record_every = 50;
  Rotation rot;
  const ReachSystem sys = system_of(rot, 2, {});
  const ReachResult whole = reach(sys, X0, p);
  const std::vector<int> parts{4, 4};
  const ReachResult split = reach_split(sys, X0, parts, p);
  ASSERT_EQ(split.status, ReachStatus::kComplete);
  ASSERT_EQ(split.steps.size(), whole.steps.size());
  const IBox& a = whole.steps.back().end;
  const IBox& b = split.steps.back().end;
  // Each piece wraps around its own, 4× smaller box; the union is the exact hull plus a quarter of
  // the excess — and still contains the corner images (x = −b, y = a at a quarter turn).
  EXPECT_LT(b[0].width(), 0.6 * a[0].width());
  EXPECT_LE(b[0].lo, -0.1);
  EXPECT_GE(b[0].hi, 0.1);
  EXPECT_LE(b[1].lo, 0.9);
  EXPECT_GE(b[1].hi, 1.1);
}

// ---------------------------------------------------------------------------------------------
TEST(ReachEngine, ADisturbanceWithBoundedRateStaysInItsInvariantBoxAndDrivesTheTube) {
  const double D = 0.5, L = 2.0;
  FilteredDisturbance sys;
  const ReachSystem rs = system_of(sys, 2, {Interval(-L, L)}, {Interval::entire(), Interval(-D, D)});
  ReachParams p;
  p.T = 4.0;
  p.h = 2e-3;
  const ReachResult r = reach(rs, {Interval(-0.1, 0.1), Interval(-D, D)}, p);
  ASSERT_EQ(r.status, ReachStatus::kComplete) << r.message;
  for (const ReachStep& s : r.steps) {
    EXPECT_GE(s.over[1].lo, -D);
    EXPECT_LE(s.over[1].hi, D);
  }
  // |x| -> the ball of radius D (the gain of 1/(s+1) is 1): at t = 4 within D + e^{-4}·0.1 + O(h).
  // Exactly: D(1 − e^{−4}) + 0.1 e^{−4} = 0.49268 (x's face sees d at its own extreme).
  EXPECT_LT(r.steps.back().end[0].hi, D * (1 - std::exp(-4.0)) + 0.1 * std::exp(-4.0) + 1e-3);
  // Trajectories of the class: d(t) = D sin(ωt + φ) with Dω <= L (and ω = 0: d held anywhere in
  // [−D, D]); x by RK4 with the exact d(t).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int run = 0; run < 100; ++run) {
    const double omega = run % 10 == 0 ? 0.0 : u(rng) * L / D, phase = u(rng) * 6.283;
    auto d = [&](double t) { return D * std::sin(omega * t + phase); };
    double x = -0.1 + 0.2 * u(rng);
    const double dt = 1e-3;
    for (int k = 0; k < 4000; ++k) {
      const double t = k * dt;
      int c = -1;
      const double state[2] = {x, d(t)};
      ASSERT_TRUE(r.contains(t, state, &c)) << "run " << run << " leaves at t = " << t << " in x" << c;
      auto f = [&](double tt, double xx) { return -xx + d(tt); };
      const double k1 = f(t, x), k2 = f(t + dt / 2, x + dt / 2 * k1), k3 = f(t + dt / 2, x + dt / 2 * k2),
                   k4 = f(t + dt, x + dt * k3);
      x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The soundness check of every tube test must be able to fail: a tube of the wrong system, or of
// a too-small input box, is left by a true trajectory.
TEST(ReachEngine, ASignErrorOrATooSmallInputBoxIsCaughtByTrueTrajectories) {
  ReachParams p;
  p.T = 3.0;
  p.h = 1e-2;
  Scalar truth, wrong{-1.0};
  const IBox X0{Interval(0.5, 1.0)};
  const ReachResult bad_sign = reach(system_of(wrong, 1, {Interval(0.1, 0.3)}), X0, p);
  const ReachResult small_w = reach(system_of(truth, 1, {Interval(0.1, 0.2)}), X0, p);
  std::vector<double> ts;
  const auto xs = simulate(truth, {1.0}, 0.0, 3.0, 1e-3, [](double) { return std::vector<double>{0.3}; }, &ts);
  EXPECT_GE(first_exit(bad_sign, xs, ts).second, 0);
  EXPECT_GE(first_exit(small_w, xs, ts).second, 0);
  // …and the right tube holds the same trajectory.
  const ReachResult right = reach(system_of(truth, 1, {Interval(0.1, 0.3)}), X0, p);
  EXPECT_LT(first_exit(right, xs, ts).second, 0);
}

// ---------------------------------------------------------------------------------------------
TEST(ReachEngine, FiniteEscapeIsUndecidedBeforeTheEscapeTimeAndTheTubeUpToThereHolds) {
  Escape sys;
  ReachParams p;
  p.T = 2.0;
  p.h = 1e-3;
  p.max_width = {1e3};
  const ReachResult r = reach(system_of(sys, 1, {}), {Interval(0.9, 1.0)}, p);
  ASSERT_EQ(r.status, ReachStatus::kUndecided);
  EXPECT_EQ(r.failed_component, 0);
  EXPECT_LT(r.t_reached, 1.0);  // x0 = 1 escapes at t = 1
  EXPECT_NE(r.message.find("x0"), std::string::npos) << r.message;
  // x(t) = x0 / (1 − x0 t) for both extreme starts, while the tube lasts.
  for (const ReachStep& s : r.steps) {
    EXPECT_LE(s.end[0].lo, 0.9 / (1 - 0.9 * s.t_hi));
    EXPECT_GE(s.end[0].hi, 1.0 / (1 - 1.0 * s.t_hi));
  }
}

TEST(ReachEngine, TimeLimitAndInterruptionStopTheTube) {
  Scalar sys;
  ReachParams p;
  p.T = 1e3;
  p.h = 1e-4;
  p.time_limit_s = 0.05;
  const ReachResult r = reach(system_of(sys, 1, {Interval(0.0, 0.1)}), {Interval(0.0, 1.0)}, p);
  EXPECT_EQ(r.status, ReachStatus::kUndecided);
  EXPECT_NE(r.message.find("time limit"), std::string::npos) << r.message;
  EXPECT_GT(r.t_reached, 0.0);
  EXPECT_LT(r.t_reached, p.T);
  InterruptionScope scope([] { return true; });
  EXPECT_THROW(reach(system_of(sys, 1, {Interval(0.0, 0.1)}), {Interval(0.0, 1.0)}, p), Interrupted);
}

TEST(ReachEngine, BadInputNamesTheFieldAndTheRule) {
  Scalar sys;
  const ReachSystem rs = system_of(sys, 1, {Interval(0.0, 0.1)}, {Interval(-1.0, 1.0)});
  ReachParams p;
  auto message = [&](const IBox& X0, const ReachParams& q) {
    try {
      reach(rs, X0, q);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  IBox inverted{Interval()};
  inverted[0].lo = 0.5;
  inverted[0].hi = 0.2;  // bypasses the constructor's assert, as a parsed file could
  EXPECT_NE(message(inverted, p).find("reach.X0[0]"), std::string::npos);
  EXPECT_NE(message({Interval(0.5, 2.0)}, p).find("invariant"), std::string::npos);
  ReachParams q = p;
  q.T = 0.0;
  EXPECT_NE(message({Interval(0.0, 0.5)}, q).find("reach.T"), std::string::npos);
  q = p;
  q.h = -1.0;
  EXPECT_NE(message({Interval(0.0, 0.5)}, q).find("reach.h"), std::string::npos);
  q = p;
  q.max_width = {1.0, 2.0};
  EXPECT_NE(message({Interval(0.0, 0.5)}, q).find("reach.max_width"), std::string::npos);
  EXPECT_NE(message({Interval(0.0, 0.5), Interval(0.0, 0.5)}, p).find("must have 1 entries"), std::string::npos);
}

}  // namespace
}  // namespace quadcert::analysis

namespace quadcert::analysis {
namespace {

// ---------------------------------------------------------------------------------------------
// The affine (Lohner) method: constant Jacobians for the linear systems.
IntervalJacobian constant_jacobian(const Eigen::Matrix2d& A) {
  return [A](const Interval&, std::span<const Interval>, std::span<const Interval>, std::span<Interval> J) {
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) J[static_cast<std::size_t>(2 * i + j)] = Interval(A(i, j));
  };
}

/// The largest ratio of the tube's width to the exact hull's for the rotation, over three turns.
double rotation_ratio(double h) {
  const IBox X0{Interval(0.9, 1.1), Interval(-0.1, 0.1)};
  ReachParams p;
  p.T = 3 * 2 * std::numbers::pi;  // three turns: the box method would wrap by e^{6π} ≈ 1.5e8
  p.h = h;
  p.record_every = 100;
  Rotation rot;
  Eigen::Matrix2d A;
  A << 0.0, -1.0, 1.0, 0.0;
  const ReachResult r = reach_affine(system_of(rot, 2, {}), constant_jacobian(A), X0, p);
  EXPECT_EQ(r.status, ReachStatus::kComplete) << r.message;
  const double worst_ratio = rotation_hull_ratio(r, X0);
  return worst_ratio;
}

TEST(ReachEngine, AffineMethodFollowsARotationWithoutWrapping) {
  // The frame turns with the flow; what remains is first order: the centre's box step and the
  // O(h²) spread of Φ per step, accumulated over 19 s (measured 1.17 at h = 1e-3).
  const double r1 = rotation_ratio(1e-3), r2 = rotation_ratio(5e-4);
  EXPECT_LT(r1, 1.25);
  EXPECT_NEAR((r2 - 1) / (r1 - 1), 0.5, kFirstOrderRatioTol) << r1 << " " << r2;
}

TEST(ReachEngine, AffineMethodProvesAWeaklyDampedSpiralWhereTheBoxMethodBlowsUp) {
  // ẋ = Ax + w, eigenvalues −0.2 ± 5i: μ∞ = 4.8 > 0 for the box embedding in any scaling (a
  // box norm cannot contract a rotation faster than its damping), so reach() blows up; the
  // affine frame follows the rotation and the tube contracts at the damping rate.
  Eigen::Matrix2d A;
  A << -0.2, -5.0, 5.0, -0.2;
  Linear sys{A};
  const IBox X0{Interval(0.2, 0.6), Interval(-0.4, 0.1)}, W{Interval(-0.1, 0.1), Interval(-0.05, 0.05)};
  ReachParams p;
  p.T = 6.0;
  p.h = 1e-3;
  p.record_every = 50;
  p.max_width = {10.0, 10.0};
  const ReachSystem rs = system_of(sys, 2, W);
  const ReachResult box = reach(rs, X0, p);
  EXPECT_EQ(box.status, ReachStatus::kUndecided);
  const ReachResult r = reach_affine(rs, constant_jacobian(A), X0, p);
  ASSERT_EQ(r.status, ReachStatus::kComplete) << r.message;
  double worst_ratio = 0.0;
  for (const ReachStep& s : r.steps) {
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d e = Eigen::Vector2d::Unit(i);
      const double hi = support(A, X0, W, e, s.t_hi), lo = -support(A, X0, W, -e, s.t_hi);
      EXPECT_LE(s.end[i].lo, lo + 1e-6) << "x" << i << " t = " << s.t_hi;
      EXPECT_GE(s.end[i].hi, hi - 1e-6) << "x" << i << " t = " << s.t_hi;
      worst_ratio = std::max(worst_ratio, s.end[i].width() / (hi - lo));
    }
  }
  // The input's box is added in the frame of each step, so the input part wraps once per step
  // into a box — a bounded factor on the exact hull (measured below 1.5), not a growth.
  EXPECT_LT(worst_ratio, 2.0) << worst_ratio;
  RecordProperty("worst_ratio", std::to_string(worst_ratio));
  // And every bang-bang or random trajectory stays inside.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int run = 0; run < 100; ++run) {
    auto pick = [&](const Interval& b) { return run % 2 ? (u(rng) < 0.5 ? b.lo : b.hi) : b.lo + u(rng) * b.width(); };
    std::vector<double> w{pick(W[0]), pick(W[1])};
    double next_switch = u(rng) * 0.6;
    std::vector<double> ts;
    const auto xs = simulate(sys, {pick(X0[0]), pick(X0[1])}, 0.0, 6.0, 1e-3, [&](double t) {
      if (t >= next_switch) {
        w = {pick(W[0]), pick(W[1])};
        next_switch = t + u(rng) * 0.6;
      }
      return w;
    }, &ts);
    const auto [t_out, c] = first_exit(r, xs, ts);
    ASSERT_LT(c, 0) << "run " << run << " leaves at t = " << t_out;
  }
}

TEST(ReachEngine, AffineMethodNeedsAJacobian) {
  Rotation rot;
  EXPECT_THROW(reach_affine(system_of(rot, 2, {}), nullptr, {Interval(0.0), Interval(0.0)}, ReachParams{}), InputError);
}

}  // namespace
}  // namespace quadcert::analysis
