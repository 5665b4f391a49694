// Consistency between modules: the law (14)–(16) applied to the plant (7)–(8) produces the
// closed-loop error dynamics the paper derives, (17), whenever the actuator does not saturate.
#include "controllers/ndi.h"

#include <gtest/gtest.h>

#include <random>

#include "test_loops.h"

namespace quadcert::controllers {
namespace {
using testing::get3;

State random_state(std::mt19937& rng, bool aux) {
  std::uniform_real_distribution<double> a(-0.8, 0.8), w(-2, 2), l(-0.05, 0.05);
  State x{};
  for (int j = 0; j < 3; ++j) {
    x[slot::kX1 + j] = a(rng);
    x[slot::kX2 + j] = w(rng);
    if (aux) {
      x[slot::kLambda1 + j] = l(rng);
      x[slot::kLambda2 + j] = l(rng);
    }
  }
  return x;
}

// Unsaturated NDI with the true d reproduces the commanded angular acceleration:
//   ẋ2 = B + G u + d = ẋ2d − C3 e2 − C4 sig^α(e2)   (λ ≡ 0, (16) with d̂ = d).
TEST(Ndi, UnsaturatedLawReproducesCommandedAcceleration) {
  std::mt19937 rng(7);
  ClosedLoopParams p;
  p.controller = ControllerKind::kNdi;
  p.dhat = DisturbanceEstimate::kKnown;
  p.plant.u_max = Vec3d::Constant(1e6);  // never saturates
  const Vec3d d(1.5, -3.0, 0.7);
  for (int i = 0; i < 100; ++i) {
    const State x = random_state(rng, false);
    const double t = 0.37 * i;
    const auto ref = model::evaluate(p.reference, t);
    State dx{};
    Signals<double> sig;
    closed_loop_rhs(p, ref, x.data(), d, dx.data(), &sig);
    NdiTerms<double> terms;
    virtual_control(p.gains, get3(x, 0), get3(x, 3), Vec3d::Zero().eval(), Vec3d::Zero().eval(), false, ref, terms);
    const double alpha = p.gains.alpha();
    for (int j = 0; j < 3; ++j) {
      const double commanded = terms.x2d_dot[j] - p.gains.C3[j] * sig.e2[j] - p.gains.C4[j] * quadcert::sig(sig.e2[j], alpha);
      // both sides are sums of O(10..100) terms: 1e-9 relative is round-off
      constexpr double kRelRoundOffTol = 1e-9;
      EXPECT_NEAR(dx[slot::kX2 + j], commanded, kRelRoundOffTol * (1 + std::abs(commanded)));
    }
  }
}

// FACM, unsaturated: ė2 = ẋ2 − ẋ2d − λ̇2 equals (17):
//   ė2 = −C3 e2 − C4 sig^α(e2) + K3 λ2 + K4 |λ2|^α sign(e2),
// and ė1 = A(x1)x2 − ẋ1d − λ̇1 — *not* the paper's "ė1 = r1" unless e2 = 0.
TEST(Facm, ErrorDynamicsMatchEquation17WhenUnsaturated) {
  std::mt19937 rng(8);
  ClosedLoopParams p;
  p.controller = ControllerKind::kFacm;
  p.dhat = DisturbanceEstimate::kKnown;
  p.plant.u_max = Vec3d::Constant(1e6);
  const Vec3d d(-2.0, 1.0, 0.3);
  const double alpha = p.gains.alpha();
  for (int i = 0; i < 100; ++i) {
    const State x = random_state(rng, true);
    const auto ref = model::evaluate(p.reference, 0.11 * i);
    State dx{};
    Signals<double> sig;
    closed_loop_rhs(p, ref, x.data(), d, dx.data(), &sig);
    NdiTerms<double> terms;
    virtual_control(p.gains, get3(x, 0), get3(x, 3), get3(x, slot::kLambda1), get3(x, slot::kLambda2), true, ref, terms);
    for (int j = 0; j < 3; ++j) {
      const double l2 = x[slot::kLambda2 + j];
      const double e2_dot = dx[slot::kX2 + j] - terms.x2d_dot[j] - dx[slot::kLambda2 + j];
      const double eq17 = -p.gains.C3[j] * sig.e2[j] - p.gains.C4[j] * quadcert::sig(sig.e2[j], alpha) +
                          p.gains.K3[j] * l2 + p.gains.K4[j] * pow_abs_sign(l2, alpha, sig.e2[j]);
      // (17) and the right-hand side are sums of O(10..100) terms: 1e-9 relative is round-off
      constexpr double kRelRoundOffTol = 1e-9;
      EXPECT_NEAR(e2_dot, eq17, kRelRoundOffTol * (1 + std::abs(eq17)));
    }
  }
}

// λ̇1 + r1 = −C1 e1 − C2 sig^α(e1): x2d = A⁻¹(x1)(ẋ1d − C1 e1 − C2 sig^α(e1)) for both aux_sign options.
TEST(Facm, VirtualControlUsesTheExactCancellation) {
  for (AuxSign s : {AuxSign::kError, AuxSign::kSelf}) {
    FacmGains g;
    g.aux_sign = s;
    const Vec3d x1(0.2, -0.3, 0.1), x2(0.5, -0.2, 0.3), l1(0.01, -0.02, 0.03), l2(-0.04, 0.05, 0.01);
    model::ReferenceParams rp;
    const auto ref = model::evaluate(rp, 0.4);
    NdiTerms<double> t;
    virtual_control(g, x1, x2, l1, l2, true, ref, t);
    const double a = g.alpha();
    Vec3d r1, w;
    for (int j = 0; j < 3; ++j) {
      const double e1 = t.e1[j];
      const double k2term = s == AuxSign::kError ? pow_abs_sign(l1[j], a, e1) : sig(l1[j], a);
      r1[j] = -g.C1[j] * e1 - g.C2[j] * sig(e1, a) + g.K1[j] * l1[j] + g.K2[j] * k2term - g.b1[j] * l2[j];  // (14)
      w[j] = ref.x1d_d[j] + t.lambda1_dot[j] + r1[j];
    }
    EXPECT_TRUE(t.x2d.isApprox(model::A_inv(x1) * w, 1e-13));
  }
}

// The analytic ẋ2d against a central difference of x2d along a simulated trajectory.
TEST(Ndi, AnalyticX2dDotMatchesFiniteDifferenceAlongTrajectory) {
  for (ControllerKind k : {ControllerKind::kNdi, ControllerKind::kFacm}) {
    ClosedLoopParams p = testing::scenario1(k);  // saturates: λ ≠ 0 for FACM
    SimulationParams s;
    s.horizon = 1.0;
    s.output_dt = 1e-4;
    s.integrator.rtol = 1e-12;
    s.integrator.atol = 1e-14;
    const auto res = simulate(p, s);
    ASSERT_TRUE(res.ok) << res.message;
    const double h = s.output_dt;
    double worst = 0;
    for (std::size_t i = 1; i + 1 < res.records.size(); ++i) {
      const auto& r = res.records[i];
      if (r.e1.cwiseAbs().minCoeff() < 1e-3) continue;  // |e|^α is not smooth at 0 (guarded there)
      // skip instants next to a saturation switch: ẋ2d is only piecewise smooth there (λ̇2 jumps)
      bool switch_near = false;
      for (std::size_t k2 = i - 1; k2 <= i + 1; ++k2)
        for (int j = 0; j < 3; ++j)
          switch_near |= (std::abs(res.records[k2].u[j]) > p.plant.u_max[j]) != (std::abs(r.u[j]) > p.plant.u_max[j]);
      if (switch_near) continue;
      NdiTerms<double> t;
      const auto ref = model::evaluate(p.reference, r.t);
      virtual_control(p.gains, r.x1, r.x2, r.lambda1, r.lambda2, p.has_aux(), ref, t);
      const Vec3d fd = (res.records[i + 1].x2d - res.records[i - 1].x2d) / (2 * h);
      worst = std::max(worst, (fd - t.x2d_dot).cwiseAbs().maxCoeff() / (1 + t.x2d_dot.cwiseAbs().maxCoeff()));
    }
    // truncation h²/6·|x2d'''| with h = 1e-4 and |x2d'''| up to ~1e3 rad/s⁴: ≈ 2e-6 relative
    EXPECT_LT(worst, 1e-5) << to_string(k);
  }
}

}  // namespace
}  // namespace quadcert::controllers
