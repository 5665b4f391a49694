// The discrete adjoint of RK4 against central finite differences of the same discrete map.
//
// Tolerance: the gradient of Σ is compared with (Σ(z + ε e_i) − Σ(z − ε e_i)) / 2ε, ε = 1e-4 rad/s²
// on knots bounded by D = 10. The central difference has truncation error ε²/6·|∂³Σ| and
// round-off ~1e-16·|Σ|/ε; both are far below 1e-6 of the gradient's scale on smooth pieces.
// The loop is only piecewise smooth (sat, sign(e), |·|^α): a kink of the trajectory that falls
// inside ±ε of a perturbation makes the central difference differ from the one-sided AD
// derivative. We therefore require (a) the whole gradient to agree to 5e-5 relative in norm (observed: 1e-10 … 9e-6) and
// (b) at least 95 % of the components to agree to 1e-4 relative to the gradient's largest entry,
// at several random points of the class. Each case also checks that the gradient is not trivially
// zero (|g| > 1e-8), so that the saturation objectives see saturation.
// The central-difference cases run with the default products (VjpMethod::kAuto: hand-derived for
// fdoacm/facm, analysis/closed_loop_vjp.h).
// ReverseVsForward then compares the reverse-mode gradient with the forward-mode (Eigen
// AutoDiffScalar) one for every controller, objective and the command filter: both differentiate
// the same code exactly, so they may differ only by the round-off of summing the same products in
// another order — required to 1e-10 relative in norm (observed ≤ 1e-14). The same bound holds for
// the hand-derived products (VjpMethod::kHand, analysis/closed_loop_vjp.h; every law but ccfntsm)
// against both, and the default kAuto must give exactly kHand's (resp. for ccfntsm the tape's)
// gradient. The central-difference cases run with the default (kAuto).
#include "analysis/adjoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace quadcert::analysis {
namespace {

controllers::ClosedLoopParams scenario2(controllers::ControllerKind kind) {
  controllers::ClosedLoopParams p;
  p.controller = kind;
  p.dhat = kind == controllers::ControllerKind::kFacm ? controllers::DisturbanceEstimate::kZero
                                                      : controllers::DisturbanceEstimate::kObserver;
  return p;
}

struct FdCheck {
  double rel_norm;       // |g_ad − g_fd| / |g_fd|
  double frac_ok;        // fraction of components within 1e-4·max|g|
  double gnorm;
};

FdCheck compare(Rk4Adjoint& adj, const Eigen::VectorXd& z, double eps) {
  const auto ev = adj.evaluate(z, true);
  EXPECT_TRUE(ev.ok) << ev.message;
  Eigen::VectorXd fd(z.size());
  for (int i = 0; i < z.size(); ++i) {
    Eigen::VectorXd zp = z, zm = z;
    zp[i] += eps;
    zm[i] -= eps;
    const auto ep = adj.evaluate(zp, false), em = adj.evaluate(zm, false);
    EXPECT_TRUE(ep.ok && em.ok);
    fd[i] = (ep.smooth - em.smooth) / (2 * eps);
  }
  FdCheck c;
  c.gnorm = fd.norm();
  c.rel_norm = (ev.gradient - fd).norm() / std::max(fd.norm(), 1e-300);
  const double scale = fd.cwiseAbs().maxCoeff();
  int ok = 0;
  for (int i = 0; i < z.size(); ++i)
    if (std::abs(ev.gradient[i] - fd[i]) <= 1e-4 * scale) ++ok;
  c.frac_ok = static_cast<double>(ok) / static_cast<double>(z.size());
  return c;
}

struct Case {
  controllers::ControllerKind controller;
  ObjectiveKind objective;
  int steps;      // optional steps in the class
  double u_max;   // torque limit, N·m (small: the saturation objectives need saturation to see)
  bool target = false;  // peak objectives: PeakMethod::kTarget aimed at each point's own peak
};

class AdjointVsFd : public ::testing::TestWithParam<Case> {};

TEST_P(AdjointVsFd, MatchesCentralDifferencesAtRandomPoints) {
  const Case c = GetParam();
  DisturbanceClassParams cp;
  cp.knots = 6;
  cp.bound = Vec3d(10, 10, 10);
  cp.rate = Vec3d(40, 40, 40);
  cp.steps = c.steps;
  cp.step_height = Vec3d(3, 3, 3);
  const double T = 1.0, h = 2e-3;
  DisturbanceClass cls(cp, 0.0, T, h);
  ObjectiveParams op;
  op.kind = c.objective;
  op.after = 0.3;
  op.beta = c.objective == ObjectiveKind::kPeakError ? 200.0 : (c.objective == ObjectiveKind::kPeakObserverError ? 50.0 : 200.0);
  op.peak_method = c.target ? PeakMethod::kTarget : PeakMethod::kSoftmax;
  auto loop = scenario2(c.controller);
  loop.plant.u_max = Vec3d::Constant(c.u_max);
  Rk4Adjoint adj(loop, cls, op);
  std::mt19937_64 rng(12345);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd z = trial % 2 ? cls.bang_bang(rng) : cls.random_walk(rng);
    if (c.target) {  // aim at this point's peak, as run_ipopt_start does
      adj.set_target(-1, 0, 1.0);
      const auto ev = adj.evaluate(z, false);
      ASSERT_TRUE(ev.ok && ev.argmax >= 0);
      const Vec3d& r = adj.signals()[static_cast<std::size_t>(ev.argmax)];
      int j = 0;
      for (int k = 1; k < 3; ++k)
        if (std::abs(r[k]) > std::abs(r[j])) j = k;
      adj.set_target(ev.argmax, j, r[j] >= 0 ? 1.0 : -1.0);
      // Σ is the signed signal at the target, so it equals the true peak E there.
      constexpr double kSameValueRelTol = 1e-15;  // the same double by two code paths: a few ulps
      EXPECT_NEAR(adj.evaluate(z, false).smooth, ev.exact, kSameValueRelTol * std::max(1.0, ev.exact));
    }
    const FdCheck r = compare(adj, z, 1e-4);
    std::printf("  trial %d: rel %.2e  frac %.3f  |g| %.3e\n", trial, r.rel_norm, r.frac_ok, r.gnorm);
    EXPECT_LT(r.rel_norm, 5e-5) << "trial " << trial << " |g| = " << r.gnorm;
    EXPECT_GE(r.frac_ok, 0.95) << "trial " << trial;
    EXPECT_GT(r.gnorm, 1e-8) << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Objectives, AdjointVsFd,
    ::testing::Values(Case{controllers::ControllerKind::kFdoacm, ObjectiveKind::kPeakError, 0, 0.5},
                      Case{controllers::ControllerKind::kFdoacm, ObjectiveKind::kIse, 0, 0.5},
                      Case{controllers::ControllerKind::kFdoacm, ObjectiveKind::kPeakObserverError, 0, 0.5},
                      Case{controllers::ControllerKind::kFdoacm, ObjectiveKind::kTimeSaturated, 0, 0.05},
                      Case{controllers::ControllerKind::kFdoacm, ObjectiveKind::kMinSaturationMargin, 0, 0.05},
                      Case{controllers::ControllerKind::kFacm, ObjectiveKind::kIse, 0, 0.5},
                      Case{controllers::ControllerKind::kFdoacm, ObjectiveKind::kIse, 2, 0.5},
                      Case{controllers::ControllerKind::kFdoacm, ObjectiveKind::kPeakError, 0, 0.5, true},
                      Case{controllers::ControllerKind::kFdoacm, ObjectiveKind::kPeakObserverError, 0, 0.5, true}));

struct RevCase {
  controllers::ControllerKind controller;
  ObjectiveKind objective;
  bool command_filter;
};

class ReverseVsForward : public ::testing::TestWithParam<RevCase> {};

TEST_P(ReverseVsForward, GradientsAgreeToRoundOff) {
  const RevCase c = GetParam();
  DisturbanceClassParams cp;
  cp.knots = 6;
  cp.rate = Vec3d(40, 40, 40);
  DisturbanceClass cls(cp, 0.0, 1.0, 2e-3);
  ObjectiveParams op;
  op.kind = c.objective;
  op.after = 0.3;
  op.beta = 200.0;
  op.peak_method = PeakMethod::kSoftmax;
  auto loop = scenario2(c.controller);
  loop.command_filter.enabled = c.command_filter;
  loop.plant.u_max = Vec3d::Constant(c.objective == ObjectiveKind::kTimeSaturated ? 0.05 : 0.5);
  Rk4Adjoint adj(loop, cls, op);
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 2; ++trial) {
    const Eigen::VectorXd z = trial ? cls.bang_bang(rng) : cls.random_walk(rng);
    adj.set_vjp_method(VjpMethod::kReverse);
    const auto rv = adj.evaluate(z, true);
    adj.set_vjp_method(VjpMethod::kForward);
    const auto fw = adj.evaluate(z, true);
    ASSERT_TRUE(rv.ok && fw.ok) << rv.message;
    ASSERT_GT(fw.gradient.norm(), 1e-10);
    const double rel = (rv.gradient - fw.gradient).norm() / fw.gradient.norm();
    std::printf("  trial %d: reverse vs forward rel %.2e, |g| %.3e\n", trial, rel, fw.gradient.norm());
    EXPECT_LT(rel, 1e-10) << "trial " << trial;
    const bool hand = c.controller != controllers::ControllerKind::kCcfntsm;
    adj.set_vjp_method(VjpMethod::kAuto);  // the default: hand-derived where supported, else the tape
    const auto au = adj.evaluate(z, true);
    if (!hand) {
      EXPECT_EQ(au.gradient, rv.gradient);
    }
    if (hand) {  // the hand-derived products (closed_loop_vjp.h)
      adj.set_vjp_method(VjpMethod::kHand);
      const auto hd = adj.evaluate(z, true);
      ASSERT_TRUE(hd.ok);
      EXPECT_EQ(au.gradient, hd.gradient);
      const double rel_hf = (hd.gradient - fw.gradient).norm() / fw.gradient.norm();
      const double rel_hr = (hd.gradient - rv.gradient).norm() / rv.gradient.norm();
      std::printf("  trial %d: hand vs forward rel %.2e, hand vs reverse rel %.2e\n", trial, rel_hf, rel_hr);
      EXPECT_LT(rel_hf, 1e-10) << "trial " << trial;
      EXPECT_LT(rel_hr, 1e-10) << "trial " << trial;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Loops, ReverseVsForward,
    ::testing::Values(RevCase{controllers::ControllerKind::kFdoacm, ObjectiveKind::kPeakError, false},
                      RevCase{controllers::ControllerKind::kFdoacm, ObjectiveKind::kIse, true},
                      RevCase{controllers::ControllerKind::kFdoacm, ObjectiveKind::kPeakObserverError, false},
                      RevCase{controllers::ControllerKind::kFdoacm, ObjectiveKind::kTimeSaturated, false},
                      RevCase{controllers::ControllerKind::kFacm, ObjectiveKind::kIse, false},
                      RevCase{controllers::ControllerKind::kNdi, ObjectiveKind::kIse, false},
                      RevCase{controllers::ControllerKind::kCcfntsm, ObjectiveKind::kIse, false},
                      RevCase{controllers::ControllerKind::kCcfntsm, ObjectiveKind::kPeakObserverError, false}));

TEST(ReverseAd, ElementaryDerivatives) {
  // d/dx of each elementary function against its closed form, through a one-node sweep
  constexpr double kClosedFormRoundoffTol = 1e-14;  // O(1) derivatives: chain-rule vs closed-form rounding
  using rev::Var;
  rev::Tape tape;
  auto grad = [&](auto f, double x0) {
    rev::Scope s(tape);
    const Var x = Var::input(x0);
    const Var y = f(x);
    std::vector<double> adj(static_cast<std::size_t>(tape.size()), 0.0);
    adj[static_cast<std::size_t>(y.i)] = 1.0;
    tape.sweep(adj);
    return adj[1];
  };
  const double x = 0.7;
  EXPECT_DOUBLE_EQ(grad([](const Var& v) { return sin(v) * cos(v); }, x), std::cos(2 * x));
  EXPECT_DOUBLE_EQ(grad([](const Var& v) { return tanh(v); }, x), 1 - std::tanh(x) * std::tanh(x));
  EXPECT_NEAR(grad([](const Var& v) { return pow(abs(v), 0.6); }, -x), -0.6 * std::pow(x, -0.4),
              kClosedFormRoundoffTol);
  EXPECT_NEAR(grad([](const Var& v) { return sqrt(v) / (2.0 - v); }, x),
              0.5 / std::sqrt(x) / (2 - x) + std::sqrt(x) / ((2 - x) * (2 - x)), kClosedFormRoundoffTol);
  EXPECT_DOUBLE_EQ(grad([](const Var& v) { return v * v * v - 3.0 * v; }, x), 3 * x * x - 3);  // reuse of one node
}

}  // namespace
}  // namespace quadcert::analysis
