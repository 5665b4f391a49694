#include "model/reference.h"

#include <gtest/gtest.h>

#include <numbers>

namespace quadcert::model {
namespace {

// closed-form values of size <= 1: a few ulps (ulp(1) ≈ 2.2e-16)
constexpr double kRoundoffTol = 1e-15;

TEST(Reference, PaperValuesAtZero) {
  const ReferenceParams p;
  const auto s = evaluate(p, 0.0);
  EXPECT_NEAR(s.x1d[0], 0.32 + 0.3, kRoundoffTol);  // φd(0) = 0.32 sin(0.5π) + 0.3
  EXPECT_NEAR(s.x1d[1], 0.5, kRoundoffTol);         // θd(0) = 0.32 sin 0 + 0.5
  EXPECT_EQ(s.x1d[2], 0.0);
  EXPECT_NEAR(s.x1d_d[1], 0.32 * 1.3, kRoundoffTol);
}

// Derivatives against central differences; h = 1e-5 gives truncation O(h²) ≈ 1e-10 and
// round-off ≈ 1e-16/h ≈ 1e-11, so 1e-8 is a safe bound for O(1) signals.
void expect_derivatives(const ReferenceParams& p, double t) {
  const double h = 1e-5;
  constexpr double kFiniteDifferenceTol = 1e-8;  // the truncation + round-off bound above, with margin
  const auto a = evaluate(p, t - h), b = evaluate(p, t + h), s = evaluate(p, t);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(s.x1d_d[j], (b.x1d[j] - a.x1d[j]) / (2 * h), kFiniteDifferenceTol) << "channel " << j << " t " << t;
    EXPECT_NEAR(s.x1d_dd[j], (b.x1d_d[j] - a.x1d_d[j]) / (2 * h), kFiniteDifferenceTol) << "channel " << j << " t " << t;
  }
}

TEST(Reference, DerivativesMatchFiniteDifferences) {
  ReferenceParams p;
  for (double t : {0.1, 0.77, 2.5, 9.3}) expect_derivatives(p, t);
  p.channel[2].kind = ReferenceKind::kSmoothStep;
  p.channel[2].from = 0.1;
  p.channel[2].to = 0.6;
  p.channel[2].start = 1.0;
  p.channel[2].duration = 0.8;
  for (double t : {0.5, 1.1, 1.4, 1.79, 2.5}) expect_derivatives(p, t);
  p.scale = 1.7;
  for (double t : {0.3, 1.2, 1.6}) expect_derivatives(p, t);
}

TEST(Reference, SmoothStepReachesTargetWithZeroRates) {
  ReferenceParams p;
  p.channel[0].kind = ReferenceKind::kSmoothStep;
  p.channel[0].from = -0.2;
  p.channel[0].to = 0.4;
  p.channel[0].start = 1.0;
  p.channel[0].duration = 2.0;
  // 1e-9 s before the end ẍ ≈ −60·(1e-9/T)·Δ/T² ≈ −5e-9 (Δ = 0.6, T = 2), plus round-off
  constexpr double kNearEndAccelTol = 1e-6;
  EXPECT_DOUBLE_EQ(evaluate(p, 0.0).x1d[0], -0.2);
  EXPECT_NEAR(evaluate(p, 2.0).x1d[0], 0.1, kRoundoffTol);  // symmetric quintic: midpoint at t0 + T/2
  EXPECT_DOUBLE_EQ(evaluate(p, 3.5).x1d[0], 0.4);
  EXPECT_NEAR(evaluate(p, 3.0 - 1e-9).x1d_dd[0], 0.0, kNearEndAccelTol);  // C² at the end of the ramp
}

TEST(Reference, PitchNearSingularityIsRejected) {
  ReferenceParams p;
  p.channel[1].offset = 1.3;  // 1.3 + 0.32 > π/2 − 0.05
  const auto ps = p.validate();
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_EQ(ps[0].field, "reference.channels[1]");
}

TEST(Reference, PeakAbsBoundsEveryChannelOverADenseGrid) {
  // the bound is >= |x1d_j(t)| everywhere, and within 1e-6 of the sampled max for the paper's
  // reference (θd = 0.32 sin(1.3t) + 0.5 reaches 0.82 at 1.3t = π/2)
  // a 1e-4 s grid misses a sine's peak by at most A·ω²·(h/2)²/2 ≈ 1e-9 (A = 0.48, ω = 1.3)
  constexpr double kGridPeakTol = 1e-6;
  ReferenceParams p;
  p.channel[2] = {ReferenceKind::kSmoothStep, 0, 0, 0, 0, 0.1, -0.4, 1.0, 2.0};
  p.scale = 1.5;  // step: from 0.1 to 0.1 + 1.5·(−0.5) = −0.65
  double sampled[3] = {0, 0, 0};
  for (int k = 0; k <= 200000; ++k) {
    const ReferenceSample r = evaluate(p, 1e-4 * k);
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE(std::abs(r.x1d[j]), peak_abs(p, j) + kRoundoffTol) << j;
      sampled[j] = std::max(sampled[j], std::abs(r.x1d[j]));
    }
  }
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(sampled[j], peak_abs(p, j), kGridPeakTol) << j;
  EXPECT_NEAR(peak_abs(p, 1), 1.5 * 0.32 + 0.5, kRoundoffTol);
  EXPECT_NEAR(peak_abs(p, 2), 0.65, kRoundoffTol);
}

}  // namespace
}  // namespace quadcert::model
