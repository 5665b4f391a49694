#include "proofs_numeric/certify_rows.h"

#include <gtest/gtest.h>

#include <cmath>

#include "proofs_numeric/theorem1.h"

namespace quadcert::proofs::certify_rows {
namespace {

TEST(CertifyRows, InvariantDomainIsTheClosedFormLevel) {
  // c_θ = ½(θ̄ − max|θd| − λ̄1)²: θ̄ = 1, max|θd| = 0.5, λ̄1 = 0.1 → ½·0.4² = 0.08
  constexpr double kRoundoffTol = 1e-15;  // outward rounding of O(0.1) values: a few ulps
  CertifyParams s;
  s.theta_max = 1.0;
  s.box_lambda1 = 0.1;
  const Check fits = t1_invariant_domain_row(s, 0.5, 0.05, "Theorem 1");
  EXPECT_NEAR(fits.value, 0.08, kRoundoffTol);
  EXPECT_LE(fits.value, 0.08);  // outward: the lower end of the enclosure
  EXPECT_TRUE(fits.holds);
  EXPECT_EQ(fits.evidence, CheckEvidence::kProved);
  EXPECT_NEAR(fits.margin, 0.03, kRoundoffTol);
  const Check too_big = t1_invariant_domain_row(s, 0.5, 0.1, "Theorem 1");
  EXPECT_FALSE(too_big.holds);
  EXPECT_EQ(too_big.evidence, CheckEvidence::kComputed);
  EXPECT_NE(too_big.note.find("NO sublevel set"), std::string::npos) << too_big.note;
  // the paper's pitch reference (0.32 + 0.5 = 0.82 rad) with the default box: no room at all
  const Check paper = t1_invariant_domain_row(CertifyParams{}, 0.82, 9.702, "Theorem 1");
  EXPECT_EQ(paper.value, 0.0);
  EXPECT_FALSE(paper.holds);
}

TEST(CertifyRows, IdentityCheckIsRoundingSizedOnTheTrueLoop) {
  // step (i) of the T1s proof on the T1s box (x1 sampled, |θ| <= 1): V̇ of the simulator's field
  // equals Σ_j Φ_j + e1ᵀA(x1)(e2 + λ2) to rounding
  const controllers::ClosedLoopParams ap = t1_analysis_loop(controllers::ClosedLoopParams{});
  const Box box = t1_box(CertifyParams{}, 0.0, 10.0, 1.0, Vec3d(5, 5, 5));
  const double worst = t1_identity_check(ap, box, 500, 17u);
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(worst, 0.0);  // rounding is there: the check evaluates, it does not return a constant
  // deterministic for a seed
  EXPECT_EQ(worst, t1_identity_check(ap, box, 500, 17u));
}

}  // namespace
}  // namespace quadcert::proofs::certify_rows
