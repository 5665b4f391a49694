// Scale margins by scan + bisection (analysis/margins.h).
#include "analysis/margins.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace quadcert::analysis {
namespace {

using controllers::ClosedLoopParams;
using controllers::ControllerKind;
using controllers::DisturbanceEstimate;
using controllers::SimulationParams;

// Scenario 2 (configs/paper_s2.yaml, FDOACM) as the simulation the file configures.
ClosedLoopParams scenario2() {
  ClosedLoopParams p;
  p.disturbance.kind = model::DisturbanceKind::kTable1;
  return p;
}
SimulationParams s2_sim() {
  SimulationParams s;
  s.horizon = 10.0;
  s.integrator.max_step = 0.01;
  return s;
}

void set_constant_reference(ClosedLoopParams& p) {
  for (auto& c : p.reference.channel) {
    c.kind = model::ReferenceKind::kConstant;
    c.offset = 0.0;
  }
}

TEST(Margins, DisturbanceMarginOfAConstantDisturbanceIsUmaxOverJd) {
  // NDI with d̂ = d (known) at rest on a zero reference: the law commands u = −J d exactly, so a
  // constant d on p is rejected iff J_x |d| <= u_max; beyond, the roll acceleration
  // (J_x d − u_max)/J_x never vanishes and the error grows quadratically.
  ClosedLoopParams p;
  p.controller = ControllerKind::kNdi;
  p.dhat = DisturbanceEstimate::kKnown;
  set_constant_reference(p);
  p.initial.x1 = Vec3d::Zero();
  p.disturbance.kind = model::DisturbanceKind::kConstant;
  const double d0 = 20.0;
  p.disturbance.constant = Vec3d(d0, 0.0, 0.0);
  MarginsParams mp;
  mp.margins = {MarginKind::kDisturbance};
  mp.spec.error_bound = 1e-3;
  mp.spec.error_after = 0.0;
  mp.rtol = 1e-4;
  const auto r = compute_margins(p, s2_sim(), mp);
  ASSERT_EQ(r.margins.size(), 1u);
  const auto& e = r.margins[0].edge;
  ASSERT_EQ(e.status, EdgeStatus::kFound) << e.message;
  const double analytic = p.plant.u_max[0] / (p.plant.J[0] * d0);  // 6.2174…
  // just above the edge the error ½(Δd)t² reaches 1e-3 rad in 10 s when Δd > 2e-5 rad/s², a
  // relative 2e-7 of d: the finite-horizon edge equals the analytic one well inside rtol
  EXPECT_LE(e.passing, analytic * (1 + 1e-6));
  EXPECT_GE(e.failing, analytic * (1 - 1e-6));
  EXPECT_NEAR(e.value, analytic, mp.rtol * analytic);
}

TEST(Margins, DelayMarginOfPdDoubleIntegratorIsPhaseMarginOverCrossover) {
  // The roll channel of NDI with C2 = C4 ≈ 0 at θ = ψ = 0 is φ̈ = −k_p φ(t−τ) − k_d φ̇(t−τ) with
  // k_p = C1C3, k_d = C1 + C3 (tests/controllers/perturbation_test.cc). Open loop
  // L(s) = (k_d s + k_p) e^{−sτ}/s²: crossover ω_c⁴ = k_d²ω_c² + k_p², phase margin
  // PM = atan(k_d ω_c / k_p), delay margin τ* = PM/ω_c (the classical result, e.g. Åström &
  // Murray, "Feedback Systems", §10.3).
  ClosedLoopParams p;
  p.controller = ControllerKind::kNdi;
  p.dhat = DisturbanceEstimate::kZero;
  p.gains.C2 = Vec3d::Constant(1e-12);
  p.gains.C4 = Vec3d::Constant(1e-12);
  set_constant_reference(p);
  p.plant.u_max = Vec3d::Constant(1e3);
  p.initial.x1 = Vec3d(0.05, 0.0, 0.0);
  const double C1 = p.gains.C1[0], C3 = p.gains.C3[0], kp = C1 * C3, kd = C1 + C3;
  const double wc = std::sqrt(0.5 * (kd * kd + std::sqrt(kd * kd * kd * kd + 4 * kp * kp)));
  const double tau_star = std::atan(kd * wc / kp) / wc;
  SimulationParams s;
  s.horizon = 200.0;
  s.integrator.max_step = 0.01;
  MarginsParams mp;
  mp.margins = {MarginKind::kInputDelay};
  // spec: after 150 s the error stays below the initial 0.05 rad. Near τ* the dominant pair
  // decays/grows like e^{σt} with σ ≈ σ'(τ*)(τ − τ*); the finite horizon moves the spec's edge by
  // |ln(C)|/(150 |σ'|) — measured below to be inside the bisection tolerance.
  mp.spec.error_bound = 0.05;
  mp.spec.error_after = 150.0;
  mp.spec.divergence_bound = 0.5;
  mp.spec.max_steps = 5'000'000;
  mp.rtol = 2e-3;
  BisectionParams scan = default_scan(MarginKind::kInputDelay);
  scan.first = 0.02;  // small delays cap the step at τ/4 over 200 s: start the scan near the answer
  scan.limit = 0.2;
  scan.scan_points = 6;
  scan.rtol = mp.rtol;
  mp.scan[static_cast<std::size_t>(MarginKind::kInputDelay)] = scan;
  const auto r = compute_margins(p, s, mp);
  const auto& e = r.margins[0].edge;
  ASSERT_EQ(e.status, EdgeStatus::kFound) << e.message;
  std::printf("tau* = %.6f s, bracket [%.6f, %.6f], %d simulations\n", tau_star, e.passing, e.failing, e.evaluations);
  EXPECT_NEAR(e.value, tau_star, mp.rtol * tau_star);
}

TEST(Margins, Scenario2MonotoneMarginsAreConsistentAt98And102Percent) {
  const ClosedLoopParams p = scenario2();
  const SimulationParams s = s2_sim();
  MarginsParams mp;
  mp.jobs = 2;
  // every margin but the input delay (its first-failure search is ~400 simulations of ~0.1 s;
  // Scenario2DelayAndZohEdgesAreTheirFirstFailures below)
  for (int i = 0; i < kMarginKinds; ++i)
    if (static_cast<MarginKind>(i) != MarginKind::kInputDelay) mp.margins.push_back(static_cast<MarginKind>(i));
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = compute_margins(p, s, mp);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(r.nominal.pass) << r.nominal.why;
  std::printf("S2 margins: %d simulations, %.2f s wall (informational)\n", r.simulations, wall);
  for (const auto& m : r.margins) {
    const auto& e = m.edge;
    std::printf("  %-17s %-13s value %-10.5g bracket [%.5g, %.5g] sims %d  %s\n", std::string(to_string(m.kind)).c_str(),
                std::string(to_string(e.status)).c_str(), e.value, e.passing, e.failing, e.evaluations, e.message.c_str());
    if (e.status != EdgeStatus::kFound) continue;
    // 0.98× and 1.02× the edge, measured from the start of the scan (for start = 0: of v itself)
    const double inside = e.value * (e.failing > e.passing ? 0.98 : 1.02);
    const double outside = e.value * (e.failing > e.passing ? 1.02 : 0.98);
    EXPECT_TRUE(evaluate_spec(apply_margin(p, m.kind, inside), s, mp.spec).pass) << to_string(m.kind) << " at " << inside;
    // The sampling period is not monotone at the 1 % scale: the ZOH phase against the reference
    // moves the peak error (measured: metric 0.997 at 3.35 ms, 1.042 at 3.40 ms, < 1 at 3.417 ms,
    // 1.072 at 3.45 ms), so 1.02× its edge may pass; the margin is the first failure on the scan.
    if (m.kind == MarginKind::kSamplingPeriod) continue;
    EXPECT_FALSE(evaluate_spec(apply_margin(p, m.kind, outside), s, mp.spec).pass) << to_string(m.kind) << " at " << outside;
  }
}

// An independent check (own simulator, converged in step size) puts Scenario 2's input delay's
// first failure at 18.75–18.80 ms (a scan without refinement reports 21.13 ms "found") and the
// ZOH period's at 3.344 ms (without refinement: 3.350, passes_again: []), the spec flipping
// between pass and fail up to 3.43 ms. With the default first-failure resolution (50 µs,
// 1 µs) the default run reports the first failure and flags both non-monotone. This simulator's
// own fine scan: delay metric 0.894 at 18.70 ms, 1.005 at 18.75 ms; ZOH metric 0.997 at 3.350 ms
// and 1.006 at 3.365 ms on a 5-µs grid, with failures between (the 1-µs grid finds 3.3428 ms).
TEST(Margins, Scenario2DelayAndZohEdgesAreTheirFirstFailures) {
  const ClosedLoopParams p = scenario2();
  const SimulationParams s = s2_sim();
  MarginsParams mp;
  mp.jobs = 2;
  mp.margins = {MarginKind::kInputDelay, MarginKind::kSamplingPeriod};
  const auto r = compute_margins(p, s, mp);
  ASSERT_EQ(r.margins.size(), 2u);
  const EdgeResult& delay = r.margins[0].edge;
  const EdgeResult& zoh = r.margins[1].edge;
  std::printf("delay: %s\nzoh: %s\n", delay.message.c_str(), zoh.message.c_str());
  EXPECT_EQ(delay.status, EdgeStatus::kNonMonotone) << delay.message;
  EXPECT_GT(delay.failing, 0.01870);  // 18.70 ms passes (metric 0.894)
  EXPECT_LE(delay.failing, 0.01880);  // the independent check's first-failure bracket
  EXPECT_EQ(zoh.status, EdgeStatus::kNonMonotone) << zoh.message;
  EXPECT_LE(zoh.failing, 0.003344);   // at or below the independent check's first failure
  EXPECT_GT(zoh.failing, 0.0033);     // 3.30 ms passes (metric 0.964)
  for (const EdgeResult* e : {&delay, &zoh}) {
    EXPECT_FALSE(e->passes_again.empty());
    EXPECT_GT(e->resolution, 0.0);
    EXPECT_FALSE(e->refinement.empty());
    // the statement: no evaluated point below the first failure fails
    for (const auto* v : {&e->scan, &e->refinement, &e->bisection})
      for (const ScanPoint& sp : *v)
        if (sp.value < e->failing) {
          EXPECT_TRUE(sp.eval.pass) << sp.value;
        }
  }
}

TEST(Margins, ResultDoesNotDependOnJobs) {
  const ClosedLoopParams p = scenario2();
  MarginsParams mp;
  mp.margins = {MarginKind::kTorqueLimit, MarginKind::kManoeuvre, MarginKind::kInertiaJointHi};
  mp.scan_points = 6;
  const auto a = compute_margins(p, s2_sim(), mp);
  mp.jobs = 3;
  const auto b = compute_margins(p, s2_sim(), mp);
  ASSERT_EQ(a.margins.size(), b.margins.size());
  for (std::size_t i = 0; i < a.margins.size(); ++i) {
    EXPECT_EQ(a.margins[i].edge.value, b.margins[i].edge.value);
    EXPECT_EQ(a.margins[i].edge.failing, b.margins[i].edge.failing);
    EXPECT_EQ(a.margins[i].edge.evaluations, b.margins[i].edge.evaluations);
  }
  EXPECT_EQ(a.simulations, b.simulations);
}

TEST(Margins, ValidateReportsEveryProblem) {
  MarginsParams mp;
  mp.spec.error_enabled = false;
  mp.spec.settle_enabled = false;
  mp.spec.divergence_bound = -1;
  mp.scan_points = 1;
  mp.jobs = 0;
  mp.margins = {MarginKind::kDisturbance, MarginKind::kDisturbance};
  mp.resolution[static_cast<std::size_t>(MarginKind::kInputDelay)] = -1;
  mp.resolution[static_cast<std::size_t>(MarginKind::kDisturbance)] = std::nan("");
  mp.refine_near = 1.5;
  const Problems pr = mp.validate();
  EXPECT_GE(pr.size(), 8u);
  for (const char* f : {"margins.resolution.input_delay", "margins.resolution.disturbance", "margins.refine_near"})
    EXPECT_TRUE(std::any_of(pr.begin(), pr.end(), [&](const Problem& q) { return q.field == f; })) << f;
  EXPECT_THROW(parse_margin_kind("gain", "margins.margins[0]"), InputError);
  EXPECT_EQ(parse_margin_kind("input_delay", "x"), MarginKind::kInputDelay);
  // A scan override brings its own resolution: resolution[k] is unused for it and not judged
  // against the default range (a delay scan to 2 s with a 0.6-s step was refused before).
  MarginsParams wide;
  BisectionParams b = default_scan(MarginKind::kInputDelay);
  b.limit = 2.0;
  wide.scan[static_cast<std::size_t>(MarginKind::kInputDelay)] = b;
  wide.resolution[static_cast<std::size_t>(MarginKind::kInputDelay)] = 0.6;
  EXPECT_TRUE(wide.validate().empty());
  wide.scan[static_cast<std::size_t>(MarginKind::kInputDelay)].reset();
  EXPECT_FALSE(wide.validate().empty());  // 0.6 s >= the default range of 0.5 s
}

}  // namespace
}  // namespace quadcert::analysis
