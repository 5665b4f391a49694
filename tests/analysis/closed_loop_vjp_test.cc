// The hand-derived vector–Jacobian product of closed_loop_rhs (analysis/closed_loop_vjp.h) against
// the reverse-mode AD tape of the same code (analysis/reverse_ad.h), at random points and at the
// points where the code branches (λ = 0, z1 = 0, e1 = 0, 0 < |e1| < ε, saturated channels), for
// every combination of law (ndi, facm, fdoacm), d̂ source (known, zero, observer), command filter,
// AuxSign, FDO variant, plant perturbation and objective signal.
//
// Both differentiate the same operations and take the same branches, so they differ only by the
// round-off of evaluating the same chain rule in another order: required ≤ 1e-10 relative to the
// product's norm, component by component (observed ≈ 1e-16; an error in any one partial shows up
// as O(1)). Every slot is an input of the tape, so slots neither f nor r reads must be 0 in both.
// MatchesCentralDifferencesAtSmoothPoints checks the product against central differences of the
// double RHS itself (independent of any AD). The gradient-level comparisons (against forward mode,
// and against central differences of the objective) are in tests/analysis/adjoint_test.cc.
#include "analysis/closed_loop_vjp.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "analysis/adjoint.h"
#include "analysis/reverse_ad.h"

namespace quadcert::analysis {
namespace {

using controllers::ClosedLoopParams;
using controllers::ControllerKind;
using controllers::DisturbanceEstimate;
constexpr int kNx = controllers::kStateDim;
using Out = std::array<double, kVjpDim>;

// The same product from the tape, with every slot an input (node 1 + i) and d (nodes 25..27).
Out taped(const ClosedLoopParams& p, const model::ReferenceSample& ref, const double* x, const Vec3d& d,
          const double* abar, const Vec3d* seed, ObjectiveKind kind) {
  using rev::Var;
  rev::Tape tape;
  rev::Scope scope(tape);
  std::array<Var, kNx> xa, fa;
  for (int i = 0; i < kNx; ++i) xa[static_cast<std::size_t>(i)] = Var::input(x[i]);
  Vec3<Var> da;
  for (int j = 0; j < 3; ++j) da[j] = Var::input(d[j]);
  controllers::Signals<Var> sig;
  controllers::closed_loop_rhs(p, ref, xa.data(), da, fa.data(), &sig);
  const Vec3<Var> r = objective_signal(kind, sig, xa.data(), ref, da);
  std::vector<double> adj(static_cast<std::size_t>(tape.size()), 0.0);
  for (int i = 0; i < kNx; ++i) adj[static_cast<std::size_t>(fa[static_cast<std::size_t>(i)].i)] += abar[i];
  if (seed)
    for (int j = 0; j < 3; ++j) adj[static_cast<std::size_t>(r[j].i)] += (*seed)[j];
  adj[0] = 0.0;  // the sink of constants
  tape.sweep(adj);
  Out out{};
  for (int i = 0; i < kVjpDim; ++i) out[static_cast<std::size_t>(i)] = adj[static_cast<std::size_t>(1 + i)];
  return out;
}

struct Coverage {
  long points = 0, saturated = 0, unsaturated = 0, zero_lambda = 0, zero_z1 = 0, zero_e1 = 0, tiny_e1 = 0;
};

// One point: random state (with the branch points of `special`), random w̄ and seed; compares.
void check_point(const ClosedLoopParams& p, ObjectiveKind kind, std::mt19937_64& rng, int special, Coverage& cov,
                 double& worst) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const model::ReferenceSample ref = model::evaluate(p.reference, 5.0 * (U(rng) + 1.0));
  std::array<double, kNx> x{};
  for (int j = 0; j < 3; ++j) {
    x[static_cast<std::size_t>(controllers::slot::kX1 + j)] = ref.x1d[j] + 0.3 * U(rng);
    x[static_cast<std::size_t>(controllers::slot::kX2 + j)] = 2.0 * U(rng);
    x[static_cast<std::size_t>(controllers::slot::kLambda1 + j)] = 0.05 * U(rng);
    x[static_cast<std::size_t>(controllers::slot::kLambda2 + j)] = 0.5 * U(rng);
    x[static_cast<std::size_t>(controllers::slot::kXhat2 + j)] = x[static_cast<std::size_t>(controllers::slot::kX2 + j)] + 0.1 * U(rng);
    x[static_cast<std::size_t>(controllers::slot::kDhat + j)] = 5.0 * U(rng);
    x[static_cast<std::size_t>(controllers::slot::kX2df + j)] = 2.0 * U(rng);
    x[static_cast<std::size_t>(controllers::slot::kX2dfDot + j)] = 20.0 * U(rng);
  }
  const int j = special % 3;
  auto at = [&](int s) -> double& { return x[static_cast<std::size_t>(s + j)]; };
  switch (special / 3) {
    case 1:  // λ1 = λ2 = 0 on channel j (|λ|^α at 0)
      at(controllers::slot::kLambda1) = 0.0;
      at(controllers::slot::kLambda2) = 0.0;
      ++cov.zero_lambda;
      break;
    case 2:  // z1 = x2 − x̂2 = 0 (√|z1| at 0)
      at(controllers::slot::kXhat2) = at(controllers::slot::kX2);
      ++cov.zero_z1;
      break;
    case 3:  // e1 = 0 exactly (λ1 = 0, x1 = x1d)
      at(controllers::slot::kLambda1) = 0.0;
      at(controllers::slot::kX1) = ref.x1d[j];
      ++cov.zero_e1;
      break;
    case 4:  // 0 < |e1| < ε: the guarded dsig is a constant
      at(controllers::slot::kLambda1) = 0.0;
      at(controllers::slot::kX1) = ref.x1d[j] + 0.3 * p.gains.guard_eps;
      ++cov.tiny_e1;
      break;
    default: break;
  }
  Vec3d d(10.0 * U(rng), 10.0 * U(rng), 10.0 * U(rng));
  std::array<double, kNx> abar{};
  for (auto& v : abar) v = U(rng);
  const Vec3d seed(U(rng), U(rng), U(rng));
  {  // which channels saturate here (the double evaluation the simulator does)
    std::array<double, kNx> f{};
    controllers::Signals<double> sig;
    controllers::closed_loop_rhs(p, ref, x.data(), d, f.data(), &sig);
    for (int c = 0; c < 3; ++c) (model::is_saturated(sig.u[c], p.plant.u_max[c]) ? cov.saturated : cov.unsaturated)++;
  }
  for (const Vec3d* s : {static_cast<const Vec3d*>(nullptr), &seed}) {
    const Out ref_out = taped(p, ref, x.data(), d, abar.data(), s, kind);
    Out hand{};
    closed_loop_vjp(p, ref, x.data(), d, abar.data(), s, kind, hand.data());
    double norm = 0.0;
    for (double v : ref_out) norm = std::max(norm, std::abs(v));
    ASSERT_GT(norm, 1e-6);
    for (int i = 0; i < kVjpDim; ++i) {
      const double err = std::abs(hand[static_cast<std::size_t>(i)] - ref_out[static_cast<std::size_t>(i)]) / norm;
      worst = std::max(worst, err);
      EXPECT_LE(err, 1e-10) << "entry " << i << " (" << (i < kNx ? controllers::state_name(i) : "d")
                            << "): hand " << hand[static_cast<std::size_t>(i)] << " tape "
                            << ref_out[static_cast<std::size_t>(i)] << ", special " << special << ", seeded "
                            << (s != nullptr);
    }
    ++cov.points;
  }
}

TEST(ClosedLoopVjp, MatchesTheTapeForEveryLoopVariant) {
  std::mt19937_64 rng(2024);
  Coverage cov;
  double worst = 0.0;
  const ObjectiveKind kinds[] = {ObjectiveKind::kPeakError, ObjectiveKind::kIse, ObjectiveKind::kPeakObserverError,
                                 ObjectiveKind::kTimeSaturated, ObjectiveKind::kMinSaturationMargin};
  for (ControllerKind law : {ControllerKind::kNdi, ControllerKind::kFacm, ControllerKind::kFdoacm})
    for (DisturbanceEstimate est : {DisturbanceEstimate::kKnown, DisturbanceEstimate::kZero, DisturbanceEstimate::kObserver})
      for (int variant = 0; variant < 16; ++variant) {
        ClosedLoopParams p;
        p.controller = law;
        p.dhat = est;
        p.command_filter.enabled = variant & 1;
        p.gains.aux_sign = variant & 2 ? controllers::AuxSign::kSelf : controllers::AuxSign::kError;
        p.fdo.sqrt_in_dhat = variant & 4;
        if (variant & 8) {
          p.perturbation.inertia_factor = Vec3d(1.2, 0.9, 1.1);
          p.perturbation.effectiveness = Vec3d(0.8, 1.0, 0.7);
        }
        p.plant.u_max = Vec3d::Constant(variant % 3 == 0 ? 0.5 : 0.02);  // some points saturate
        ASSERT_TRUE(closed_loop_vjp_supported(p));
        for (ObjectiveKind kind : kinds)
          for (int special = 0; special < 15; ++special) check_point(p, kind, rng, special, cov, worst);
      }
  std::printf("  %ld products, worst relative difference %.2e; channels saturated %ld / not %ld\n", cov.points, worst,
              cov.saturated, cov.unsaturated);
  // the branch points were visited
  EXPECT_GT(cov.saturated, 100);
  EXPECT_GT(cov.unsaturated, 100);
  EXPECT_GT(cov.zero_lambda, 0);
  EXPECT_GT(cov.zero_z1, 0);
  EXPECT_GT(cov.zero_e1, 0);
  EXPECT_GT(cov.tiny_e1, 0);
}

// Central differences of wᵀf + sᵀr in each of the 27 inputs, at smooth points (no saturation,
// |e1|, |e2|, |z1|, |λ| ≥ 0.02 so that the |·|^α terms are smooth within ±ε). ε = 1e-6: the
// truncation ε²/6·|∂³| (|∂³| ≲ 1e4 here, powers 1/2 and 0.6 at ≥ 0.02 with gains ≤ 300) and the
// round-off 1e-16·|wᵀf|/ε (|wᵀf| ≲ 1e4) are both ≲ 1e-6 absolute; required 1e-5 of the
// product's largest entry (≥ 1 at these points), observed 8.8e-9.
TEST(ClosedLoopVjp, MatchesCentralDifferencesAtSmoothPoints) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst = 0.0;
  int points = 0;
  for (int variant = 0; variant < 12; ++variant) {
    ClosedLoopParams p;
    p.controller = variant % 3 == 0 ? ControllerKind::kNdi : (variant % 3 == 1 ? ControllerKind::kFacm : ControllerKind::kFdoacm);
    p.dhat = variant % 3 == 1 ? DisturbanceEstimate::kKnown : DisturbanceEstimate::kObserver;
    p.command_filter.enabled = variant & 4;
    p.fdo.sqrt_in_dhat = variant & 8;
    p.plant.u_max = Vec3d::Constant(1e6);
    const ObjectiveKind kind = static_cast<ObjectiveKind>(variant % 5);
    const model::ReferenceSample ref = model::evaluate(p.reference, 1.0 + variant);
    for (int tries = 0; tries < 100 && points < (variant + 1) * 10; ++tries) {
      std::array<double, kNx> x{};
      for (auto& v : x) v = U(rng);
      for (int j = 0; j < 3; ++j) x[static_cast<std::size_t>(j)] = ref.x1d[j] + 0.3 * U(rng);
      const Vec3d d(5 * U(rng), 5 * U(rng), 5 * U(rng));
      std::array<double, kNx> f{};
      controllers::Signals<double> sig;
      controllers::closed_loop_rhs(p, ref, x.data(), d, f.data(), &sig);
      bool smooth = true;
      for (int j = 0; j < 3; ++j) {
        const auto ju = static_cast<std::size_t>(j);
        smooth = smooth && std::abs(sig.e1[j]) > 0.02 && std::abs(sig.e2[j]) > 0.02 &&
                 std::abs(x[3 + ju] - x[12 + ju]) > 0.02 && std::abs(x[6 + ju]) > 0.02 && std::abs(x[9 + ju]) > 0.02;
      }
      if (!smooth) continue;
      std::array<double, kNx> abar{};
      for (auto& v : abar) v = U(rng);
      const Vec3d seed(U(rng), U(rng), U(rng));
      auto scalar = [&](std::array<double, kNx> xx, Vec3d dd) {
        std::array<double, kNx> ff{};
        controllers::Signals<double> sg;
        controllers::closed_loop_rhs(p, ref, xx.data(), dd, ff.data(), &sg);
        double v = seed.dot(objective_signal(kind, sg, xx.data(), ref, dd));
        for (int i = 0; i < kNx; ++i) v += abar[static_cast<std::size_t>(i)] * ff[static_cast<std::size_t>(i)];
        return v;
      };
      Out hand{};
      closed_loop_vjp(p, ref, x.data(), d, abar.data(), &seed, kind, hand.data());
      double scale = 0.0;
      for (double v : hand) scale = std::max(scale, std::abs(v));
      ASSERT_GT(scale, 1.0);
      const double eps = 1e-6;
      for (int i = 0; i < kVjpDim; ++i) {
        auto xp = x, xm = x;
        Vec3d dp = d, dm = d;
        if (i < kNx) {
          xp[static_cast<std::size_t>(i)] += eps;
          xm[static_cast<std::size_t>(i)] -= eps;
        } else {
          dp[i - kNx] += eps;
          dm[i - kNx] -= eps;
        }
        const double fd = (scalar(xp, dp) - scalar(xm, dm)) / (2 * eps);
        const double err = std::abs(fd - hand[static_cast<std::size_t>(i)]) / scale;
        worst = std::max(worst, err);
        EXPECT_LE(err, 1e-5) << "variant " << variant << " entry " << i << ": hand " << hand[static_cast<std::size_t>(i)]
                             << " fd " << fd;
      }
      ++points;
    }
  }
  std::printf("  %d smooth points, worst |hand − central difference| / max|hand| = %.2e\n", points, worst);
  EXPECT_GE(points, 100);
}

TEST(ClosedLoopVjp, CcfntsmIsLeftToTheTape) {
  ClosedLoopParams p;
  p.controller = ControllerKind::kCcfntsm;
  EXPECT_FALSE(closed_loop_vjp_supported(p));
  DisturbanceClassParams cp;
  cp.knots = 4;
  DisturbanceClass cls(cp, 0.0, 0.3, 1e-2);
  Rk4Adjoint adj(p, cls, ObjectiveParams{});
  EXPECT_EQ(adj.effective_vjp_method(), VjpMethod::kReverse);  // kAuto falls back to the tape
  EXPECT_THROW(adj.set_vjp_method(VjpMethod::kHand), std::invalid_argument);
  Rk4Adjoint fdoacm(ClosedLoopParams{}, cls, ObjectiveParams{});
  EXPECT_EQ(fdoacm.effective_vjp_method(), VjpMethod::kHand);
}

}  // namespace
}  // namespace quadcert::analysis
