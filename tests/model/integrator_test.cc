// Accuracy of the integrators is shown, not assumed (ANALYSIS.md §A).
#include "model/integrator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::model {
namespace {

// Harmonic oscillator x'' = −x, exact solution x = cos t, v = −sin t.
struct Oscillator {
  static constexpr int kDim = 2;
  using State = std::array<double, kDim>;
  void operator()(const State& x, State& dx, double) const { dx = {x[1], -x[0]}; }
  void begin_segment(double, double) {}
  void at_breakpoint(double, State&) {}
  void check(double, const State&) const {}
  std::string_view state_name(int i) const { return i == 0 ? "x" : "v"; }
};

double final_error(IntegratorParams p, double t1 = 10.0) {
  Oscillator s;
  Oscillator::State x{1.0, 0.0};
  integrate(s, x, 0.0, t1, {}, {}, p, [](double, const Oscillator::State&) {});
  return std::hypot(x[0] - std::cos(t1), x[1] + std::sin(t1));
}

TEST(Integrator, Rk4IsFourthOrder) {
  IntegratorParams p;
  p.kind = IntegratorKind::kRk4;
  p.dt = 0.02;
  const double e1 = final_error(p);
  p.dt = 0.01;
  const double e2 = final_error(p);
  // halving h divides the global error by 2^4 = 16 asymptotically; ±15% covers the O(h^5) term
  EXPECT_NEAR(e1 / e2, 16.0, 16.0 * 0.15);
}

TEST(Integrator, Dopri5ErrorFollowsTolerance) {
  IntegratorParams p;
  p.rtol = 1e-6;
  p.atol = 1e-8;
  const double e6 = final_error(p);
  p.rtol = 1e-9;
  p.atol = 1e-11;
  const double e9 = final_error(p);
  // tolerance proportionality of a 5(4) pair with local extrapolation: the global error scales like
  // tol^(5/4)·const ≈ 1000^(1.25) ≈ 5600x for 1000x smaller tolerances; accept a factor 300..30000.
  EXPECT_LT(e9, 1e-7);
  EXPECT_GT(e6 / e9, 300.0);
  EXPECT_LT(e6 / e9, 30000.0);
}

TEST(Integrator, DenseOutputIsAccurateBetweenSteps) {
  Oscillator s;
  Oscillator::State x{1.0, 0.0};
  IntegratorParams p;
  p.rtol = 1e-10;
  p.atol = 1e-12;
  std::vector<double> out;
  for (int k = 0; k <= 1000; ++k) out.push_back(0.00737 * k);
  double worst = 0;
  int n = 0;
  integrate(s, x, 0.0, out.back(), {}, out, p, [&](double t, const Oscillator::State& xs) {
    worst = std::max(worst, std::abs(xs[0] - std::cos(t)));
    ++n;
  });
  EXPECT_EQ(n, 1001);
  // DoPri5's 4th-order continuous extension: interpolation error ~ tol at these settings
  EXPECT_LT(worst, 1e-8);
}

// ẋ = +1 before t = 1, −1 after (the switch selected by the segment): x(2) = 0 exactly.
struct Switched {
  static constexpr int kDim = 1;
  using State = std::array<double, kDim>;
  double hint = 0;
  int jumps = 0;
  void operator()(const State&, State& dx, double) const { dx[0] = hint < 1.0 ? 1.0 : -1.0; }
  void begin_segment(double a, double b) { hint = 0.5 * (a + b); }
  void at_breakpoint(double t, State& x) {
    if (t == 1.5) { x[0] += 10.0; ++jumps; }
  }
  void check(double, const State&) const {}
  std::string_view state_name(int) const { return "x"; }
};

TEST(Integrator, StepsExactlyOntoBreakpointsAndAppliesJumps) {
  // ẋ is constant on each segment, so both methods are exact up to round-off of the step sums
  constexpr double kRoundoffTol = 1e-12;
  for (IntegratorKind k : {IntegratorKind::kDopri5, IntegratorKind::kRk4}) {
    Switched s;
    Switched::State x{0.0};
    IntegratorParams p;
    p.kind = k;
    p.dt = 0.3;  // does not divide 1.0: the segment logic must still land on the switch
    std::vector<double> seen;
    integrate(s, x, 0.0, 2.0, {1.0, 1.5}, {0.0, 1.0, 1.5, 2.0}, p,
              [&](double, const Switched::State& xs) { seen.push_back(xs[0]); });
    EXPECT_NEAR(x[0], 10.0, kRoundoffTol) << to_string(k);  // 1 − 1 + 10
    EXPECT_EQ(s.jumps, 1);
    ASSERT_EQ(seen.size(), 4u);
    EXPECT_NEAR(seen[1], 1.0, kRoundoffTol);
    EXPECT_NEAR(seen[2], 10.5, kRoundoffTol);  // emitted after the jump at t = 1.5
  }
}

struct Blowup {
  static constexpr int kDim = 1;
  using State = std::array<double, kDim>;
  void operator()(const State& x, State& dx, double) const { dx[0] = x[0] * x[0]; }  // x = 1/(1−t)
  void begin_segment(double, double) {}
  void at_breakpoint(double, State&) {}
  void check(double, const State&) const {}
  std::string_view state_name(int) const { return "x"; }
};

TEST(Integrator, FiniteTimeBlowupIsReportedNotReturned) {
  for (IntegratorKind k : {IntegratorKind::kDopri5, IntegratorKind::kRk4}) {
    Blowup s;
    Blowup::State x{1.0};
    IntegratorParams p;
    p.kind = k;
    p.dt = 1e-3;
    p.max_steps = 200000;
    EXPECT_THROW(integrate(s, x, 0.0, 2.0, {}, {}, p, [](double, const Blowup::State&) {}), NumericalError)
        << to_string(k);
  }
}

TEST(Integrator, ValidateNamesFields) {
  IntegratorParams p;
  p.rtol = 0;
  p.dt = -1;
  const auto ps = p.validate("simulation.integrator");
  ASSERT_EQ(ps.size(), 2u);
  EXPECT_EQ(ps[0].field, "simulation.integrator.rtol");
  EXPECT_EQ(ps[1].field, "simulation.integrator.dt");
}

}  // namespace
}  // namespace quadcert::model
