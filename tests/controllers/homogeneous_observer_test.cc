#include "controllers/homogeneous_observer.h"

#include <gtest/gtest.h>

namespace quadcert::controllers {
namespace {

TEST(Fig3, BothObserversTrackTheScalarDisturbance) {
  ScalarExampleParams p;
  const auto res = simulate_fig3(p);
  ASSERT_TRUE(res.ok) << res.message;
  double fdo = 0, hom = 0;
  for (const auto& r : res.records)
    if (r.t >= 3.0) {
      fdo = std::max(fdo, std::abs(r.d - r.dhat_fdo));
      hom = std::max(hom, std::abs(r.d - r.dhat_hom));
    }
  // d has |ḋ| <= 4 rad/s³: a tanh boundary layer leaves an O(ϑ/a2) lag; both must be within 0.5
  EXPECT_LT(fdo, 0.5);
  EXPECT_LT(hom, 0.5);
}

TEST(Fig3, ValidateRejectsADegenerateHomogeneity) {
  ScalarExampleParams p;
  p.tau = -0.3;  // r5 = 1 + 4τ < 0
  const auto ps = p.validate();
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_EQ(ps[0].field, "fig3.tau");
}

}  // namespace
}  // namespace quadcert::controllers
