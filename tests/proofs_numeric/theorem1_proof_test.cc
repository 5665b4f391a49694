#include "proofs_numeric/theorem1_proof.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "controllers/aux_system.h"
#include "model/math.h"
#include "model/plant.h"

namespace quadcert::proofs {
namespace {

/// The sound constants certify finds for paper_s2.yaml (rounded to 4 digits; h1, h2 are
/// recomputed from them, so the input is consistent whatever the rounding).
T1Constants s2_constants() {
  T1Constants k;
  k.w1 = 1e-4;
  k.wb = 1e-4;
  k.w3 = 1e-4;
  k.d31 = 1e4;
  k.d32 = 1e4;
  k.wc = 0.5139;
  k.wl = 1e-4;
  k.wz = 18.91;
  return k;
}

T1ProofInput s2_input() {
  T1ProofInput in;
  in.constants = s2_constants();
  in.a = a_norm(1.0);
  in.with_z = true;
  const T1Coefficients co = t1_sound_joint(in.gains, in.constants, in.a, in.with_z);
  in.h1 = co.h1;
  in.h2 = co.h2;
  in.v_target = 3.846;
  in.c_top = 9.702;
  in.lambda1 = 0.2;
  in.lambda2 = 2.0;
  in.z = Vec3d(12.1, 9.878, 14.4);  // the run's sup |d − d̂| of paper_s2.yaml
  return in;
}

/// G_j at a point, from the definitions of theorem1.h (r1, (17), the Young splits of the
/// coupling, h1 V_j, h2 2^{-v}(|e1|^{2v} + |e2|^{2v}), t1_sound_xi), independent of the interval code.
double g_point(const T1ProofInput& in, int j, double eta, double e1, double e2, double l1, double l2, double z) {
  const auto& g = in.gains;
  const auto& k = in.constants;
  const double al = g.alpha(), v = t1_exponent(g.m, g.n);
  // the controller's own K2/K4 term of (12)–(13) (sign(e), or sign(λ) with aux_sign: self)
  const double aux1 = controllers::aux_power_term(g, l1, e1), aux2 = controllers::aux_power_term(g, l2, e2);
  const double r1 = -g.C1[j] * e1 - g.C2[j] * sig(e1, al) + g.K1[j] * l1 + g.K2[j] * aux1 - g.b1[j] * l2;
  const double e2d = -g.C3[j] * e2 - g.C4[j] * sig(e2, al) + g.K3[j] * l2 + g.K4[j] * aux2;
  const double phi = e1 * r1 + e2 * e2d + (in.with_z ? e2 * z : 0.0);
  const double coupling = 0.5 * in.a * (k.wc + k.wl) * e1 * e1 + 0.5 * in.a / k.wc * e2 * e2 + 0.5 * in.a / k.wl * l2 * l2;
  const double Vj = 0.5 * (e1 * e1 + e2 * e2);
  const double h2_term = in.h2 * (std::pow(0.5 * e1 * e1, v) + std::pow(0.5 * e2 * e2, v));
  return phi + coupling + (1 - eta) * in.h1 * Vj + h2_term -
         t1_sound_xi(ChannelGains::of(g, j), g.m, g.n, k, in.a, in.with_z, l1, l2, z);
}

TEST(Theorem1Proof, IntervalFunctionEnclosesThePointwiseDefinition) {
  const T1ProofInput in = s2_input();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 500; ++i) {
    const double y[5] = {4 * u(rng), 4 * u(rng), 0.2 * u(rng), 2 * u(rng), 8 * u(rng)};
    const int j = i % 3;
    const double exact = g_point(in, j, 0.01, y[0], y[1], y[2], y[3], y[4]);
    const IBox pt{y[0], y[1], y[2], y[3], y[4]};
    const Interval f = t1_channel_excess(in, j, 0.01, 0.0, pt);
    // the point interval is a few ulps wide; the double evaluation has rounding of the same size
    const double tol = 1e-12 * (1 + std::abs(exact));
    EXPECT_LE(f.lo, exact + tol) << i;
    EXPECT_GE(f.hi, exact - tol) << i;
    EXPECT_LE(f.width(), 1e-9 * (1 + std::abs(exact))) << i;
  }
}

TEST(Theorem1Proof, SelfSignConventionIsEnclosedAndProved) {
  // aux_sign: self (K2 e1 sig^α(λ1) instead of K2|λ1|^α|e1|): the same sound form bounds it, and
  // the interval function follows the convention
  T1ProofInput in = s2_input();
  in.gains.aux_sign = controllers::AuxSign::kSelf;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 300; ++i) {
    const double y[5] = {4 * u(rng), 4 * u(rng), 0.2 * u(rng), 2 * u(rng), 8 * u(rng)};
    const double exact = g_point(in, i % 3, 0.01, y[0], y[1], y[2], y[3], y[4]);
    const IBox pt{y[0], y[1], y[2], y[3], y[4]};
    const Interval f = t1_channel_excess(in, i % 3, 0.01, 0.0, pt);
    const double tol = 1e-12 * (1 + std::abs(exact));
    EXPECT_LE(f.lo, exact + tol) << i;
    EXPECT_GE(f.hi, exact - tol) << i;
  }
  const T1ProofResult r = t1_prove_sound(in, T1ProofParams{});
  EXPECT_EQ(r.evidence, Evidence::kProved) << r.message;
}

TEST(Theorem1Proof, ShearedCoordinatesEncloseTheSameFunction) {
  // with w = z − ωz·e2 as the fifth coordinate, G_j at (e1, e2, λ1, λ2, w) is G_j at z = w + ωz·e2
  const T1ProofInput in = s2_input();
  const double s = in.constants.wz;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 300; ++i) {
    const double y[5] = {4 * u(rng), 4 * u(rng), 0.2 * u(rng), 2 * u(rng), 8 * u(rng)};
    const double w = y[4] - s * y[1];
    const double exact = g_point(in, i % 3, 0.01, y[0], y[1], y[2], y[3], y[4]);
    const IBox pt{y[0], y[1], y[2], y[3], w};
    const Interval f = t1_channel_excess(in, i % 3, 0.01, 0.0, pt, {}, s);
    const double tol = 1e-11 * (1 + std::abs(exact) + s * s);  // w carries the rounding of s·e2
    EXPECT_LE(f.lo, exact + tol) << i;
    EXPECT_GE(f.hi, exact - tol) << i;
  }
}

TEST(Theorem1Proof, GradientEnclosureContainsCentralDifferences) {
  const T1ProofInput in = s2_input();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    std::vector<double> y = {4 * u(rng), 4 * u(rng), 0.2 * u(rng), 2 * u(rng), 8 * u(rng)};
    const int j = i % 3;
    // a small box around y (none of the coordinates at 0, where |λ|^α is not differentiable)
    const double w = 1e-3;
    IBox box;
    for (double c : y) box.emplace_back(c - w, c + w);
    std::vector<Interval> grad(5);
    t1_channel_excess(in, j, 0.01, 0.0, box, grad);
    for (int d = 0; d < 5; ++d) {
      auto yp = y, ym = y;
      const double h = 1e-6;  // central difference, error O(h²·f''') far below the box's spread
      yp[static_cast<std::size_t>(d)] += h;
      ym[static_cast<std::size_t>(d)] -= h;
      const double fd = (g_point(in, j, 0.01, yp[0], yp[1], yp[2], yp[3], yp[4]) -
                         g_point(in, j, 0.01, ym[0], ym[1], ym[2], ym[3], ym[4])) / (2 * h);
      EXPECT_TRUE(grad[static_cast<std::size_t>(d)].lo <= fd + 1e-5 && fd - 1e-5 <= grad[static_cast<std::size_t>(d)].hi)
          << "i=" << i << " d=" << d << " fd=" << fd << " enclosure " << grad[static_cast<std::size_t>(d)].str();
    }
  }
}

TEST(Theorem1Proof, ProvesThePaperS2PremiseWithTheMargin) {
  const T1ProofInput in = s2_input();
  const T1ProofResult r = t1_prove_sound(in, T1ProofParams{});
  EXPECT_EQ(r.evidence, Evidence::kProved) << r.message;
  EXPECT_DOUBLE_EQ(r.h1_proved, (1 - 1.5 * 0.01) * in.h1);
  for (const auto& c : r.channels) EXPECT_EQ(c.evidence, Evidence::kProved) << c.message;
}

TEST(Theorem1Proof, RefutesAPlantedViolationWithAVerifiedPoint) {
  // h1 + 40 makes the claimed decrease faster than the field allows: G_j > ε somewhere
  T1ProofInput in = s2_input();
  in.h1 += 40;
  const T1ProofResult r = t1_prove_sound(in, T1ProofParams{});
  ASSERT_EQ(r.evidence, Evidence::kRefuted) << r.message;
  const ProverResult& c = r.channels[0];
  ASSERT_EQ(c.point.size(), 5u);
  EXPECT_GT(c.point_lower, 0.0);
  // the reported point violates the claim by the independent pointwise definition too
  EXPECT_GT(g_point(in, 0, T1ProofParams{}.eta, c.point[0], c.point[1], c.point[2], c.point[3],
                    c.point[4] + in.constants.wz * c.point[1]) - r.eps, 0.0);
}

TEST(Theorem1Proof, RefutesTheCoefficientsThatDropTheCouplingTerm) {
  // h1 computed with a = 0 (the paper's ė1 = r1, no e1ᵀA(e2 + λ2)) while the field has ‖A‖ <= 2.512:
  // the proof must not accept it
  T1ProofInput in = s2_input();
  const T1Coefficients no_coupling = t1_sound_joint(in.gains, in.constants, 0.0, in.with_z);
  ASSERT_GT(no_coupling.h1, in.h1 + 1);
  in.h1 = no_coupling.h1;
  EXPECT_EQ(t1_prove_sound(in, T1ProofParams{}).evidence, Evidence::kRefuted);
}

TEST(Theorem1Proof, LeavesATooSmallBudgetUndecided) {
  T1ProofParams p;
  p.max_boxes = 50;
  const T1ProofResult r = t1_prove_sound(s2_input(), p);
  EXPECT_EQ(r.evidence, Evidence::kUndecided) << r.message;
  EXPECT_GT(r.channels[0].undecided_fraction, 0.0);
  EXPECT_NE(r.message.find("undecided"), std::string::npos);
}

TEST(Theorem1Proof, ProvesTheKnownDisturbanceCaseWithoutZ) {
  // d̂ = d (Scenario 1's FACM): no z terms, four coordinates in effect
  T1ProofInput in = s2_input();
  in.with_z = false;
  const T1Coefficients co = t1_sound_joint(in.gains, in.constants, in.a, false);
  in.h1 = co.h1;
  in.h2 = co.h2;
  const T1ProofResult r = t1_prove_sound(in, T1ProofParams{});
  EXPECT_EQ(r.evidence, Evidence::kProved) << r.message;
  EXPECT_EQ(r.boxes[0].z, 0.0);
}

TEST(Theorem1Proof, BadInputNamesTheField) {
  T1ProofInput in = s2_input();
  in.v_target = 0;
  in.c_top = -1;
  try {
    t1_prove_sound(in, T1ProofParams{});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("t1_proof.v_target"), std::string::npos) << m;
    EXPECT_NE(m.find("t1_proof.c_top"), std::string::npos) << m;
  }
  T1ProofParams p;
  p.eta = 0.7;
  EXPECT_THROW(t1_prove_sound(s2_input(), p), InputError);
}

TEST(Theorem1Proof, IdentityHoldsOnTheSimulatorsField) {
  // step (i): V̇ of the closed-loop right-hand side = Σ_j Φ_j + e1ᵀA(x1)(e2 + λ2) at attitudes where
  // A(x1) is far from I; with the coupling evaluated at a wrong attitude the residual is large.
  controllers::ClosedLoopParams p = t1_analysis_loop(controllers::ClosedLoopParams{});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0, wrong_worst = 0;
  for (int i = 0; i < 300; ++i) {
    // both sign conventions of (12)–(13)
    p.gains.aux_sign = i % 2 ? controllers::AuxSign::kSelf : controllers::AuxSign::kError;
    const Vec3d x1(0.8 * u(rng), 0.95 * u(rng), 3 * u(rng));
    const Vec3d e2(2 * u(rng), 2 * u(rng), 2 * u(rng)), l1(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)),
        l2(u(rng), u(rng), u(rng)), z(3 * u(rng), 3 * u(rng), 3 * u(rng));
    const T1Point q = t1_true_field(p, 5 * (u(rng) + 1), x1, e2, l1, l2, z);
    worst = std::max(worst, t1_identity_residual(p.gains, x1, q));
    wrong_worst = std::max(wrong_worst, t1_identity_residual(p.gains, Vec3d(0, 0, x1[2]), q));
  }
  EXPECT_LT(worst, 1e-12);   // rounding of ~20 terms
  EXPECT_GT(wrong_worst, 1e-2);
}

}  // namespace
}  // namespace quadcert::proofs
