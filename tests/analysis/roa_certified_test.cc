// Certified inner estimate on systems whose largest certified level is known in closed form:
// ẋ = −x + x³ with Q = 2 (V = x², level 1: Drake's region_of_attraction test) and the
// saturated loop with the invariant ellipse (V = |Tx|², level 4).
#include "analysis/roa_certified.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "roa_test_systems.h"

namespace quadcert::analysis::roa {
namespace {

TEST(RoaCertified, LyapunovEquationResidual) {
  Eigen::MatrixXd A(3, 3);
  A << -1, 2, 0, 0, -3, 1, 0.5, 0, -2;
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(3, 3);
  const Eigen::MatrixXd P = lyapunov(A, Q);
  EXPECT_LT((A.transpose() * P + P * A + Q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(RoaCertified, CubicLevelIsOne) {
  constexpr double kFdJacobianTol = 1e-8;  // central differences of a cubic: h² = 1e-12, round-off 1e-10
  constexpr double kLevelTol = 1e-6;  // Ipopt's tol 1e-10 puts the level within ~1e-9; measure = 2√level
  const testing::Cubic sys(1e-3);
  CertifiedParams p;
  p.equilibrium = {0.0};
  p.Q = {2.0};  // A = −1: P = 1, V = x²
  p.confirm_samples = 500;
  p.trajectory.horizon = 40.0;
  const CertifiedResult r = certified_estimate(sys, p);
  ASSERT_EQ(r.status, CertifiedStatus::kCertified) << r.message;
  EXPECT_NEAR(r.A(0, 0), -1.0, kFdJacobianTol);
  EXPECT_NEAR(r.P(0, 0), 1.0, kFdJacobianTol);
  // exact level 1: Ipopt's tolerance 1e-10 on V̇ = −2x²(1 − x²) puts it within ~1e-9
  EXPECT_NEAR(r.level, 1.0, kLevelTol);
  std::printf("cubic: certified level %.12f (exact 1), sampled %.6f\n", r.level, r.level_sampled);
  EXPECT_LE(r.level, 1.0 + 1e-8);
  EXPECT_GE(r.ipopt_solved, 1);
  EXPECT_LE(r.level, r.level_sampled);
  // the ray search stops at the first grid point s >= 1 (step ds): level_sampled = s² in [1, (1 + ds)²]
  EXPECT_GE(r.level_sampled, 1.0 - 1e-12);
  EXPECT_LE(r.level_sampled, (1 + p.ds) * (1 + p.ds) + 1e-12);
  EXPECT_FALSE(r.limited_by_search);
  EXPECT_EQ(r.evidence, proofs::CheckEvidence::kSampled);
  EXPECT_NEAR(r.measure, 2.0, kLevelTol);  // {x² <= 1} = [−1, 1]
  EXPECT_EQ(r.confirm_counts[static_cast<int>(Outcome::kConverged)], 500);
}

TEST(RoaCertified, SaturatedLoopLevelIsTheInvariantEllipse) {
  constexpr double kLevelTol = 1e-5;    // Ipopt's tol 1e-10 on V̇ at the ellipse |Tx| = 2, with margin
  constexpr double kMeasureTol = 1e-4;  // area π·level/det T: the level's tolerance times π/2, with margin
  const testing::SaturatedEllipse sys;
  CertifiedParams p;
  p.equilibrium = {0.0, 0.0};
  // Q = 2 TᵀT gives P = TᵀT (roa_test_systems.h)
  const double a = sys.t00(), b = sys.t01(), c = sys.t11();
  p.Q = {2 * a * a, 2 * a * b, 2 * a * b, 2 * (b * b + c * c)};
  p.confirm_samples = 1000;
  p.trajectory.horizon = 60.0;
  p.jobs = 2;
  const CertifiedResult r = certified_estimate(sys, p);
  ASSERT_EQ(r.status, CertifiedStatus::kCertified) << r.message;
  Eigen::Matrix2d TtT;
  TtT << a * a, a * b, a * b, b * b + c * c;
  EXPECT_LT((r.P - TtT).cwiseAbs().maxCoeff(), 1e-7);  // the saturation is inactive near 0: A is exact up to h²
  EXPECT_NEAR(r.level, 4.0, kLevelTol);
  std::printf("saturated loop: certified level %.10f (exact 4), sampled %.6f, Ipopt solved %d\n", r.level, r.level_sampled,
              r.ipopt_solved);
  EXPECT_LE(r.level, 4.0 + 1e-7);
  EXPECT_NEAR(r.measure, 4 * std::numbers::pi / sys.det(), kMeasureTol);
  EXPECT_EQ(r.confirm_counts[static_cast<int>(Outcome::kConverged)], 1000);
  // the counterexample that set c lies on the ellipse |Tx| = 2
  ASSERT_EQ(r.counterexample.size(), 2u);
  EXPECT_NEAR(sys.v(r.counterexample[0], r.counterexample[1]), 4.0, kLevelTol);
}

TEST(RoaCertified, NonConvergingSampleIsASoundnessFailure) {
  // a horizon far too short for any run to converge: every confirmation run is undecided, which
  // the estimate must report as a soundness failure (the path `quadcert roa` maps to exit 1)
  const testing::Cubic sys(1e-3);
  CertifiedParams p;
  p.equilibrium = {0.0};
  p.Q = {2.0};
  p.confirm_samples = 50;
  p.trajectory.horizon = 0.01;
  p.trajectory.max_step = 0.001;
  const CertifiedResult r = certified_estimate(sys, p);
  EXPECT_EQ(r.status, CertifiedStatus::kSoundnessFailure);
  EXPECT_NE(r.message.find("SOUNDNESS FAILURE"), std::string::npos) << r.message;
  EXPECT_EQ(r.first_failure.size(), 1u);
}

class UnstableFocus final : public OdeSystem {
 public:
  int dim() const override { return 2; }
  void rhs(double, const double* x, const double*, double* dx) const override {
    dx[0] = 0.1 * x[0] - x[1];
    dx[1] = x[0] + 0.1 * x[1];
  }
  bool converged(double, const double* x) const override { return std::hypot(x[0], x[1]) < 1e-3; }
  double divergence_bound() const override { return 1e3; }
};

TEST(RoaCertified, NotHurwitzIsNotApplicable) {
  const UnstableFocus sys;
  CertifiedParams p;
  p.equilibrium = {0.0, 0.0};
  const CertifiedResult r = certified_estimate(sys, p);
  EXPECT_EQ(r.status, CertifiedStatus::kNotApplicable);
  EXPECT_NE(r.message.find("not Hurwitz"), std::string::npos);
}

TEST(RoaCertified, ProverHookUpgradesTheEvidence) {
  const testing::Cubic sys(1e-3);
  CertifiedParams p;
  p.equilibrium = {0.0};
  p.Q = {2.0};
  p.confirm_samples = 10;
  double seen = 0.0;
  p.prover = [&](const Eigen::MatrixXd&, const Eigen::VectorXd&, double c, double, std::string& d) {
    seen = c;
    d = "test prover";
    return true;
  };
  const CertifiedResult r = certified_estimate(sys, p);
  EXPECT_EQ(r.evidence, proofs::CheckEvidence::kProved);
  EXPECT_EQ(seen, r.level);
  EXPECT_EQ(r.proof_detail, "test prover");
}

TEST(RoaCertified, BadParametersListEveryProblem) {
  CertifiedParams p;
  p.equilibrium = {0.0};
  p.Q = {1.0, 2.0};
  p.ball_radius = 0;
  p.rays = 0;
  EXPECT_EQ(p.validate(2).size(), 4u);
}

}  // namespace
}  // namespace quadcert::analysis::roa
