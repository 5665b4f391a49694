// The certified inner estimate of the quadrotor loop with Theorem 1's V
// (docs/proofs/roa_certified.md): known levels first (attitude-limited: c = ½(θ_lim − |θd|)² in
// closed form; torque-limited: below the hand-computed roll-rate-axis value), the decrease
// V̇ <= −h1V − h2V^v checked on the TRUE closed-loop field, a planted unsound level caught by the
// confirmation, and the loops it must refuse.
#include "analysis/roa_quadrotor_certified.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "controllers/ndi.h"
#include "proofs_numeric/theorem1.h"

namespace quadcert::analysis::roa {
namespace {

// FDOACM with a consistent observer, d = 0, a constant reference (θd = theta_d), huge u_max.
controllers::ClosedLoopParams constant_loop(double theta_d = 0.0, double u_max = 1e6) {
  controllers::ClosedLoopParams p;
  for (auto& c : p.reference.channel) c = model::ReferenceChannel{};
  p.reference.channel[1].offset = theta_d;
  p.disturbance = model::DisturbanceParams{};
  p.plant.u_max = Vec3d::Constant(u_max);
  return p;
}

QuadrotorRoaParams sys_params() {
  QuadrotorRoaParams q;
  q.horizon = 3.0;
  return q;
}

TrajectoryParams traj() {
  TrajectoryParams t;
  t.horizon = 3.0;
  t.dwell = 0.3;
  t.max_step = 0.01;
  return t;
}

QuadCertifiedParams quick() {
  QuadCertifiedParams c;
  c.directions = 32;
  c.times = 4;
  c.confirm_samples = 16;
  return c;
}

QuadCertifiedResult run(const controllers::ClosedLoopParams& loop, const QuadCertifiedParams& c = quick()) {
  const QuadrotorSystem sys(loop, false, sys_params());
  return quadrotor_certified(sys, sys_params(), traj(), 1, c);
}

// h1 = 2 λ_min([[c1, −a/2], [−a/2, c3]]) from Eigen's eigen-solver (independent of the closed form)
double h1_by_eigen(const controllers::FacmGains& g, double theta_max) {
  const double a = proofs::a_norm(theta_max);
  Eigen::Matrix2d M;
  M << g.C1.minCoeff(), -a / 2, -a / 2, g.C3.minCoeff();
  return 2 * Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(M).eigenvalues()[0];
}

TEST(RoaQuadrotorCertified, AttitudeLimitedLevelIsTheClosedForm) {
  // u_max huge: only |θ| <= θ_lim binds, and V >= ½e_θ² with equality on the e_θ axis, so
  // c = ½(θ_lim − |θd|)² exactly (tolerance: round-off)
  // (third case: θ̄ = 1.3 and cos θ >= 0.5 binds first, θ_lim = acos 0.5 = π/3)
  constexpr double kClosedFormTol = 1e-12;  // c and h1 are closed forms (eigenvalue of a 2×2): round-off
  for (const auto& [theta_d, cos_min, theta_max, theta_lim] :
       {std::tuple{0.0, 1e-6, 1.0, 1.0}, std::tuple{0.3, 1e-6, 1.0, 1.0}, std::tuple{0.0, 0.5, 1.3, std::acos(0.5)}}) {
    controllers::ClosedLoopParams loop = constant_loop(theta_d);
    loop.plant.cos_theta_min = cos_min;
    QuadCertifiedParams c = quick();
    c.theta_max = theta_max;
    const QuadCertifiedResult r = run(loop, c);
    ASSERT_EQ(r.status, CertifiedStatus::kCertified) << r.reason;
    EXPECT_NEAR(r.level, 0.5 * (theta_lim - theta_d) * (theta_lim - theta_d), kClosedFormTol) << theta_d << " " << cos_min;
    EXPECT_EQ(r.limited_by, "attitude");
    EXPECT_NEAR(r.h1, h1_by_eigen(loop.gains, theta_max), kClosedFormTol);
    EXPECT_EQ(r.confirm_runs, 16);
    EXPECT_EQ(r.confirm_failures, 0);
    EXPECT_EQ(r.confirm_counts[static_cast<std::size_t>(Outcome::kConverged)], 16) << "t_settle " << r.t_settle;
  }
}

TEST(RoaQuadrotorCertified, TorqueLimitedLevelIsBelowTheRollRateAxisValue) {
  // Hand value on the roll-rate axis (e1 = 0, e2 = (w, 0, 0), x1d = 0): x2d = 0, ė1 = x2 = e2,
  // ẋ2d = −(C1 + C2·σ')e2 with σ' = α·eps^{α−1} (the guard's slope at e1 = 0, model/math.h),
  // B(x2) = 0 for a single-axis rate, so |u_φ| = J_x((C1 + C2σ' + C3)w + C4 w^α). The level
  // cannot exceed ½w*² where |u_φ(w*)| = u_max (bisection here); the search must find it or less.
  const double u_max = 0.02;
  const controllers::ClosedLoopParams loop = constant_loop(0.0, u_max);
  const auto& g = loop.gains;
  const double al = g.alpha(), sp = al * std::pow(g.guard_eps, al - 1.0);
  auto u_axis = [&](double w) { return loop.plant.J[0] * ((g.C1[0] + g.C2[0] * sp + g.C3[0]) * w + g.C4[0] * std::pow(w, al)); };
  double lo = 0, hi = 10;
  for (int i = 0; i < 200; ++i) (u_axis(0.5 * (lo + hi)) < u_max ? lo : hi) = 0.5 * (lo + hi);
  const double c_axis = 0.5 * hi * hi;
  // the formula agrees with the law's own torque on the axis
  constexpr double kSameArithmeticRelTol = 1e-12;  // the same arithmetic in another order: round-off
  EXPECT_NEAR(std::fabs(certified_torque(loop, 0.0, Vec3d::Zero(), Vec3d(hi, 0, 0))[0]), u_max,
              kSameArithmeticRelTol * u_max);
  QuadCertifiedParams c = quick();
  c.confirm_samples = 8;
  const QuadCertifiedResult r = run(loop, c);
  ASSERT_EQ(r.status, CertifiedStatus::kCertified) << r.reason;
  EXPECT_EQ(r.limited_by, "torque");
  EXPECT_LT(r.level, r.level_theta);
  EXPECT_LE(r.level, c_axis * (1 + 1e-9));
  EXPECT_GT(r.level, 0.0);
  // the counterexample that set c: V = c (bisection to 1e-9 of the radius) and a torque at u_max
  ASSERT_EQ(r.counterexample.size(), 8u);
  const Vec3d e1(r.counterexample[1], r.counterexample[2], r.counterexample[3]);
  const Vec3d e2(r.counterexample[4], r.counterexample[5], r.counterexample[6]);
  constexpr double kBisectedLevelRelTol = 1e-8;  // radius to 1e-9: V = ½|e|² within ~2e-9 relative
  EXPECT_NEAR(0.5 * (e1.squaredNorm() + e2.squaredNorm()), r.level, kBisectedLevelRelTol * r.level);
  const int ch = static_cast<int>(r.counterexample[7]);
  ASSERT_GE(ch, 0);
  EXPECT_GE(std::fabs(certified_torque(loop, r.counterexample[0], e1, e2)[ch]), u_max * (1 - 1e-12));
  // an independent sample (other generator) of {V <= 0.99c}: no torque reaches u_max
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n01;
  std::uniform_real_distribution<double> u01;
  for (int i = 0; i < 3000; ++i) {
    double w[6], norm = 0;
    for (double& x : w) {
      x = n01(rng);
      norm += x * x;
    }
    const double R = std::sqrt(2 * 0.99 * r.level) * std::pow(u01(rng), 1.0 / 6);
    const Vec3d a(R * w[0] / std::sqrt(norm), R * w[1] / std::sqrt(norm), R * w[2] / std::sqrt(norm));
    const Vec3d b(R * w[3] / std::sqrt(norm), R * w[4] / std::sqrt(norm), R * w[5] / std::sqrt(norm));
    const Vec3d u = certified_torque(loop, 3.0 * u01(rng), a, b);
    EXPECT_LT(u.cwiseAbs().maxCoeff(), u_max) << i;
  }
}

TEST(RoaQuadrotorCertified, DecreaseInequalityHoldsOnTheTrueField) {
  // V̇ from the closed-loop right-hand side (ė1 = A(x1)x2 − ẋ1d, ė2 = ẋ2 − ẋ2d with the law's
  // analytic ẋ2d), λ = 0, z = 0, at random (t, e) with |θ| <= θ̄ on a sinusoidal reference:
  // V̇ <= −h1V − h2V^v up to round-off (1e-10 of the terms' scale).
  controllers::ClosedLoopParams loop;  // the paper's reference
  loop.disturbance = model::DisturbanceParams{};
  loop.plant.u_max = Vec3d::Constant(1e6);
  const QuadCertifiedResult r = run(loop);
  ASSERT_EQ(r.status, CertifiedStatus::kCertified) << r.reason;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  double worst = -1e300;
  for (int i = 0; i < 4000; ++i) {
    const double t = 5 * (u(rng) + 1);
    const auto ref = model::evaluate(loop.reference, t);
    const Vec3d e1(0.6 * u(rng), 0.6 * u(rng), 0.6 * u(rng)), e2(3 * u(rng), 3 * u(rng), 3 * u(rng));
    const Vec3d x1 = ref.x1d + e1;
    if (std::fabs(x1[1]) > 1.0) continue;
    controllers::NdiTerms<double> nt;
    controllers::virtual_control(loop.gains, x1, Vec3d::Zero().eval(), Vec3d::Zero().eval(), Vec3d::Zero().eval(), true, ref, nt);
    const Vec3d x2 = nt.x2d + e2;
    controllers::State x{};
    for (int j = 0; j < 3; ++j) x[static_cast<std::size_t>(j)] = x1[j], x[static_cast<std::size_t>(3 + j)] = x2[j],
                                x[static_cast<std::size_t>(12 + j)] = x2[j];
    controllers::State dx{};
    controllers::Signals<double> sig;
    controllers::closed_loop_rhs(loop, ref, x.data(), Vec3d::Zero().eval(), dx.data(), &sig);
    controllers::NdiTerms<double> at;
    controllers::virtual_control(loop.gains, x1, x2, Vec3d::Zero().eval(), Vec3d::Zero().eval(), true, ref, at);
    double Vdot = 0;
    for (int j = 0; j < 3; ++j)
      Vdot += e1[j] * (dx[static_cast<std::size_t>(j)] - ref.x1d_d[j]) + e2[j] * (dx[static_cast<std::size_t>(3 + j)] - at.x2d_dot[j]);
    const double V = 0.5 * (e1.squaredNorm() + e2.squaredNorm());
    const double rhs = -r.h1 * V - r.h2 * std::pow(V, r.v);
    const double scale = std::fabs(Vdot) + std::fabs(rhs);
    worst = std::max(worst, (Vdot - rhs) / scale);
    EXPECT_LE(Vdot, rhs + 1e-10 * scale) << "t " << t << " e1 " << e1.transpose() << " e2 " << e2.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LT(worst, 0.0);
}

TEST(RoaQuadrotorCertified, PlantedUnsoundLevelIsCaughtByTheConfirmation) {
  // c x 100 on the attitude-limited loop: radius 10 rad, so confirmation points with e_θ past
  // π/2 go singular — the confirmation must report it as a soundness failure.
  QuadCertifiedParams c = quick();
  c.level_factor = 100;
  c.confirm_samples = 24;
  const QuadCertifiedResult r = run(constant_loop(), c);
  EXPECT_EQ(r.status, CertifiedStatus::kSoundnessFailure);
  EXPECT_GT(r.confirm_failures, 0);
  EXPECT_EQ(r.first_failure.size(), 6u);
  EXPECT_NE(r.reason.find("SOUNDNESS FAILURE"), std::string::npos);
}

TEST(RoaQuadrotorCertified, RefusesLoopsOutsideTheArgument) {
  {  // the paper's Table 1 disturbance with the observer: z has no a-priori bound
    controllers::ClosedLoopParams loop = constant_loop();
    loop.disturbance.kind = model::DisturbanceKind::kTable1;
    const QuadCertifiedResult r = run(loop);
    EXPECT_EQ(r.status, CertifiedStatus::kNotApplicable);
    EXPECT_NE(r.reason.find("no a-priori bound"), std::string::npos) << r.reason;
    EXPECT_EQ(r.confirm_runs, 0);
  }
  {  // the same disturbance known to the law (d̂ = d): z ≡ 0, certified
    controllers::ClosedLoopParams loop = constant_loop();
    loop.disturbance.kind = model::DisturbanceKind::kTable1;
    loop.controller = controllers::ControllerKind::kFacm;
    loop.dhat = controllers::DisturbanceEstimate::kKnown;
    EXPECT_EQ(run(loop).status, CertifiedStatus::kCertified);
  }
  {  // λ(0) != 0
    controllers::ClosedLoopParams loop = constant_loop();
    loop.initial.lambda2 = Vec3d(0.1, 0, 0);
    EXPECT_EQ(run(loop).status, CertifiedStatus::kNotApplicable);
  }
  {  // the command filter
    controllers::ClosedLoopParams loop = constant_loop();
    loop.command_filter.enabled = true;
    EXPECT_EQ(run(loop).status, CertifiedStatus::kNotApplicable);
  }
}

}  // namespace
}  // namespace quadcert::analysis::roa
