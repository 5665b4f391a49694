// Plant perturbations (controllers/closed_loop.h PlantPerturbation) and the per-step observer of
// simulate().
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controllers/simulation.h"
#include "common/errors.h"
#include "tests/controllers/test_loops.h"

namespace quadcert::controllers {
namespace {

// Roll-only NDI with C2 = C4 ≈ 0 and a constant zero reference: with θ = ψ = 0, A(x1) maps p to φ̇
// exactly and (14), (16) give u_p/J_x = −(C1 + C3) p − C1 C3 φ, so under an input delay τ
//   φ̈(t) = −k_p φ(t − τ) − k_d φ̇(t − τ),  k_p = C1 C3,  k_d = C1 + C3,   (u = 0 for t < τ).
ClosedLoopParams roll_pd_loop(double phi0) {
  ClosedLoopParams p;
  p.controller = ControllerKind::kNdi;
  p.dhat = DisturbanceEstimate::kZero;
  p.gains.C2 = Vec3d::Constant(1e-12);  // validate() wants > 0; 1e-12 · |e|^α is below round-off
  p.gains.C4 = Vec3d::Constant(1e-12);
  for (auto& c : p.reference.channel) {
    c.kind = model::ReferenceKind::kConstant;
    c.offset = 0.0;
  }
  p.plant.u_max = Vec3d::Constant(1e3);
  p.initial.x1 = Vec3d(phi0, 0.0, 0.0);
  return p;
}

// A polynomial in s on [0, τ] (coefficients c[i] s^i).
using Poly = std::vector<double>;
double eval(const Poly& c, double s) {
  double v = 0;
  for (std::size_t i = c.size(); i-- > 0;) v = v * s + c[i];
  return v;
}
Poly deriv(const Poly& c) {
  Poly d;
  for (std::size_t i = 1; i < c.size(); ++i) d.push_back(static_cast<double>(i) * c[i]);
  return d;
}

// The exact solution of the delay equation above by the method of steps: on [kτ, (k+1)τ] it is a
// polynomial φ_k(s), s = t − kτ, with φ_{k+1}'' = −k_p φ_k − k_d φ_k' and C¹ continuity.
std::vector<Poly> method_of_steps(double phi0, double kp, double kd, double tau, int pieces) {
  std::vector<Poly> out{{phi0}};
  for (int k = 1; k < pieces; ++k) {
    const Poly& prev = out.back();
    const Poly dprev = deriv(prev);
    Poly acc(prev.size(), 0.0);
    for (std::size_t i = 0; i < prev.size(); ++i) acc[i] -= kp * prev[i];
    for (std::size_t i = 0; i < dprev.size(); ++i) acc[i] -= kd * dprev[i];
    Poly next(acc.size() + 2, 0.0);
    next[0] = eval(prev, tau);
    next[1] = eval(dprev, tau);
    for (std::size_t i = 0; i < acc.size(); ++i) next[i + 2] = acc[i] / static_cast<double>((i + 1) * (i + 2));
    out.push_back(next);
  }
  return out;
}

TEST(Perturbation, InputDelayMatchesTheMethodOfStepsSolution) {
  const double phi0 = 0.2, tau = 0.05;
  ClosedLoopParams p = roll_pd_loop(phi0);
  p.perturbation.input_delay = tau;
  SimulationParams s;
  s.horizon = 6 * tau;
  s.output_dt = tau / 10;
  s.integrator.rtol = 1e-10;
  s.integrator.atol = 1e-12;
  const auto res = simulate(p, s);
  ASSERT_TRUE(res.ok) << res.message;
  const double kp = p.gains.C1[0] * p.gains.C3[0], kd = p.gains.C1[0] + p.gains.C3[0];
  const auto exact = method_of_steps(phi0, kp, kd, tau, 6);
  double worst = 0;
  for (const auto& r : res.records) {
    const int k = std::min(5, static_cast<int>(std::floor(r.t / tau + 1e-9)));
    worst = std::max(worst, std::abs(r.x1[0] - eval(exact[static_cast<std::size_t>(k)], r.t - k * tau)));
    EXPECT_EQ(r.x1[1], 0.0);  // roll only
  }
  // rtol 1e-10 on |φ| <= 0.2 rad: the integration itself is good to ~1e-10 rad; measured 2e-11.
  // A cubic history with one step per τ (the first version) was off by 1.1e-6 rad here.
  EXPECT_LT(worst, 1e-9);
  // and the delay matters: without it the trajectory differs by far more
  ClosedLoopParams q = roll_pd_loop(phi0);
  const auto nominal = simulate(q, s);
  EXPECT_GT(std::abs(nominal.records.back().x1[0] - res.records.back().x1[0]), 1e-3);  // measured 5.9e-3
}

TEST(Perturbation, UniformInertiaAndEffectivenessCancel) {
  // J_p = 2J and k = 2: J_p^{-1} k u = J^{-1} u, and B depends on ratios of J only, so the plant is
  // unchanged; each alone changes the trajectory.
  auto p = testing::scenario2(ControllerKind::kFdoacm, DisturbanceEstimate::kObserver);
  SimulationParams s;
  s.horizon = 3.0;
  s.output_dt = 0.01;
  const auto nominal = simulate(p, s);
  p.perturbation.inertia_factor = Vec3d::Constant(2.0);
  p.perturbation.effectiveness = Vec3d::Constant(2.0);
  const auto both = simulate(p, s);
  ASSERT_TRUE(nominal.ok && both.ok);
  ASSERT_EQ(nominal.records.size(), both.records.size());
  double diff = 0;
  for (std::size_t i = 0; i < both.records.size(); ++i)
    diff = std::max(diff, (nominal.records[i].x1 - both.records[i].x1).cwiseAbs().maxCoeff());
  EXPECT_LT(diff, 1e-12);
  p.perturbation.effectiveness = Vec3d::Constant(1.0);
  const auto heavy = simulate(p, s);
  double diff2 = 0;
  for (std::size_t i = 0; i < heavy.records.size(); ++i)
    diff2 = std::max(diff2, (nominal.records[i].x1 - heavy.records[i].x1).cwiseAbs().maxCoeff());
  EXPECT_GT(diff2, 1e-4);
}

TEST(Perturbation, EffectivenessScalesTheAppliedTorque) {
  // open loop at rest under NDI with zero gains is not available; instead: a constant disturbance
  // that the law cancels exactly (d̂ = d known) leaves x2 at rest only when k = 1.
  auto p = testing::scenario1(ControllerKind::kNdi);
  p.plant.u_max = Vec3d::Constant(10.0);
  p.disturbance.kind = model::DisturbanceKind::kConstant;
  p.disturbance.constant = Vec3d(5.0, 0.0, 0.0);
  for (auto& c : p.reference.channel) {
    c.kind = model::ReferenceKind::kConstant;
    c.offset = 0.0;
  }
  p.initial.x1 = Vec3d::Zero();
  SimulationParams s;
  s.horizon = 0.5;
  s.output_dt = 0.5;
  const auto exact = simulate(p, s);
  ASSERT_TRUE(exact.ok);
  EXPECT_LT(exact.final_state[3], 1e-9);
  p.perturbation.effectiveness = Vec3d(0.5, 1.0, 1.0);
  const auto weak = simulate(p, s);
  ASSERT_TRUE(weak.ok);
  EXPECT_GT(weak.final_state[0], 1e-3);  // half the cancelling torque: the roll drifts positive
}

TEST(Perturbation, ValidateReportsEveryProblem) {
  ClosedLoopParams p;
  p.perturbation.effectiveness[1] = -1.0;
  p.perturbation.inertia_factor[2] = 0.0;
  p.perturbation.input_delay = 0.01;
  p.sampled.enabled = true;
  const Problems pr = p.validate();
  auto has = [&](const std::string& f) {
    for (const auto& x : pr)
      if (x.field == f) return true;
    return false;
  };
  EXPECT_TRUE(has("perturbation.effectiveness[1]"));
  EXPECT_TRUE(has("perturbation.inertia_factor[2]"));
  EXPECT_TRUE(has("perturbation.input_delay"));  // delay with sampled mode
}

struct CountingObserver : StepObserver {
  std::vector<double> times;
  double stop_after = 1e9;
  bool on_step(const StepSample& s) override {
    times.push_back(s.t);
    return s.t <= stop_after;
  }
};

TEST(StepObserver, SeesEveryAcceptedStepInOrderAndCanStop) {
  auto p = testing::scenario2(ControllerKind::kFdoacm, DisturbanceEstimate::kObserver);
  SimulationParams s;
  s.horizon = 2.0;
  s.output_dt = 0.0;
  CountingObserver obs;
  obs.times.reserve(100000);
  const auto res = simulate(p, s, &obs);
  ASSERT_TRUE(res.ok);
  // t0, each accepted step, and one call per breakpoint after its jump
  EXPECT_GE(static_cast<long>(obs.times.size()), res.stats.steps + 1);
  EXPECT_LE(static_cast<long>(obs.times.size()), res.stats.steps + res.stats.segments + 1);
  for (std::size_t i = 1; i < obs.times.size(); ++i) EXPECT_GE(obs.times[i], obs.times[i - 1]);
  EXPECT_DOUBLE_EQ(obs.times.back(), 2.0);
  CountingObserver stopper;
  stopper.stop_after = 0.5;
  const auto cut = simulate(p, s, &stopper);
  EXPECT_FALSE(cut.ok);
  EXPECT_TRUE(cut.stopped_by_observer);
  EXPECT_GT(cut.t_end, 0.5);
  EXPECT_LT(cut.t_end, 0.6);
}

}  // namespace
}  // namespace quadcert::controllers
