// The Nelder–Mead simplex used for the free proof constants: known minima first.
#include "common/nelder_mead.h"

#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::proofs {
namespace {

// Rosenbrock's function (Rosenbrock 1960; Nocedal & Wright, Numerical Optimization, eq. (2.22)):
// f(x, y) = 100 (y − x²)² + (1 − x)², unique minimum f = 0 at (1, 1), from the classic start
// (−1.2, 1). Tolerance 1e-4 on x: ftol = 1e-12 on f ≈ 100·δ² ⇒ δ ~ 1e-6, well inside it.
TEST(NelderMead, FindsRosenbrocksMinimum) {
  const auto f = [](const std::vector<double>& v) {
    return 100.0 * std::pow(v[1] - v[0] * v[0], 2) + std::pow(1.0 - v[0], 2);
  };
  const NelderMeadResult r = nelder_mead(f, {-1.2, 1.0});
  constexpr double kRosenbrockXTol = 1e-4;  // ftol = 1e-12 ⇒ δ ~ 1e-6 (above): 100× inside it
  ASSERT_EQ(r.x.size(), 2u);
  EXPECT_NEAR(r.x[0], 1.0, kRosenbrockXTol);
  EXPECT_NEAR(r.x[1], 1.0, kRosenbrockXTol);
  EXPECT_LT(r.f, 1e-8);
  EXPECT_LE(r.evals, NelderMeadParams{}.max_evals * (NelderMeadParams{}.restarts + 1));
}

// A non-smooth objective of the kind it is used for (a max of affine pieces):
// f(x) = max(|x0 − 2|, |x1 + 1|) has its minimum 0 at (2, −1).
TEST(NelderMead, HandlesNonSmoothMaxObjectives) {
  const auto f = [](const std::vector<double>& v) { return std::max(std::abs(v[0] - 2.0), std::abs(v[1] + 1.0)); };
  // f bounds both coordinates' errors, so one tolerance serves x and f; at the kinks the simplex
  // converges only linearly and may stop short of ftol's accuracy, so 1e-4 of the unit-scale start
  constexpr double kNonSmoothTol = 1e-4;
  const NelderMeadResult r = nelder_mead(f, {0.0, 0.0});
  EXPECT_NEAR(r.x[0], 2.0, kNonSmoothTol);
  EXPECT_NEAR(r.x[1], -1.0, kNonSmoothTol);
  EXPECT_NEAR(r.f, 0.0, kNonSmoothTol);
}

// The evaluation budget is honoured: with max_evals = 20 and no restarts it stops early, and the
// reported f is the objective at the reported x.
TEST(NelderMead, RespectsTheBudgetAndReportsAConsistentPoint) {
  int calls = 0;
  const auto f = [&calls](const std::vector<double>& v) {
    ++calls;
    return v[0] * v[0] + 3.0 * v[1] * v[1] + v[2] * v[2];
  };
  NelderMeadParams p;
  p.max_evals = 20;
  p.restarts = 0;
  const NelderMeadResult r = nelder_mead(f, {5.0, 5.0, 5.0}, p);
  EXPECT_LE(calls, 25);  // the budget, plus at most one simplex rebuild past it
  EXPECT_DOUBLE_EQ(r.f, f(r.x));
  EXPECT_LT(r.f, 75.0);  // it made progress from f(x0) = 125
}

}  // namespace
}  // namespace quadcert::proofs
