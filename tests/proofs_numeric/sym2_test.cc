// Eigenvalues of symmetric 2×2 matrices with known spectra, including nearly singular ones.
#include "proofs_numeric/sym2.h"

#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::proofs {
namespace {

// eigenvalues of size <= 5 from entries carrying a few ulps of round-off: a few ulps of 5
constexpr double kRoundoffTol = 1e-14;

/// R(φ) diag(l1, l2) R(φ)ᵀ.
Sym2 with_spectrum(double l1, double l2, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  return {l1 * c * c + l2 * s * s, (l1 - l2) * c * s, l1 * s * s + l2 * c * c};
}

TEST(Sym2, KnownSpectra) {
  for (double phi : {0.0, 0.3, 1.0, 2.5}) {
    const Sym2 m = with_spectrum(3.0, -2.0, phi);
    EXPECT_NEAR(m.lambda_max(), 3.0, kRoundoffTol);
    EXPECT_NEAR(m.lambda_min(), -2.0, kRoundoffTol);
    EXPECT_FALSE(m.positive_definite());
    const Sym2 p = with_spectrum(5.0, 0.25, phi);
    EXPECT_NEAR(p.lambda_min(), 0.25, kRoundoffTol);
    EXPECT_TRUE(p.positive_definite());
  }
}

TEST(Sym2, NearlySingularKeepsRelativeAccuracy) {
  // spectrum {1e4, 1e-9}: the naive (a+c)/2 − sqrt(...) loses ~all digits of 1e-9 at 1e4 scale;
  // det/λmax keeps them. Relative tolerance 1e-6 (the rotation's round-off is ~1e-16·1e4 = 1e-12
  // in the entries, i.e. 1e-3 relative in λmin at worst for det; we require 1e-6 at φ = 0 and
  // only the sign elsewhere).
  constexpr double kLambdaMinTol = 1e-15;  // 1e-6 relative of λmin = 1e-9
  const Sym2 m = with_spectrum(1e4, 1e-9, 0.0);
  EXPECT_NEAR(m.lambda_min(), 1e-9, kLambdaMinTol);
  EXPECT_TRUE(m.positive_definite());
  const Sym2 n = with_spectrum(1e4, -1e-9, 0.0);
  EXPECT_LT(n.lambda_min(), 0.0);
  EXPECT_FALSE(n.positive_definite());
  // exactly singular
  const Sym2 s{1.0, 2.0, 4.0};
  constexpr double kSingularTol = 1e-15;  // det = 1·4 − 2·2 is exact: only round-off of det/λmax
  EXPECT_NEAR(s.lambda_min(), 0.0, kSingularTol);
  EXPECT_NEAR(s.lambda_max(), 5.0, kRoundoffTol);
  EXPECT_FALSE(s.positive_definite());
}

}  // namespace
}  // namespace quadcert::proofs
