#include "analysis/tune_solver.h"

#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::analysis::tune {
namespace {

// Toy certificate with an analytic optimum. The scalar loop ẋ = −k x + d, |d| <= D, has
// V = x²/2 and V̇ <= −k x² + D|x| < 0 for |x| > D/k: the sound ultimate bound is D/k. Its control
// effort from x(0) = x0 peaks at k·x0, so the saturation constraint u_max − k x0 >= 0 caps k at
// u_max/x0 and the best bound is D·x0/u_max. The search runs in y = ln k.
struct ScalarLoop {
  double D = 2.0, x0 = 0.5, u_max = 4.0;
  template <class T>
  void operator()(const std::vector<T>& y, T& f, std::vector<T>& g) const {
    using std::exp;
    const T k = exp(y[0]);
    f = D / k;
    g[0] = (u_max - k * x0) / u_max;  // relative margin of the effort constraint
  }
};

// Tolerance on the optimum: Ipopt's tol = 1e-8 on a problem of order 1, with the active
// constraint held to its feasibility tolerance.
constexpr double kOptimumTol = 1e-6;

SmoothProblem scalar_problem(const ScalarLoop& s) {
  return make_problem(1, 1, {std::log(0.1)}, {std::log(100.0)}, {"effort"}, s);
}

TEST(TuneSolver, FindsTheAnalyticOptimumOfTheScalarLoop) {
  const ScalarLoop s;
  const auto sol = solve_smooth(scalar_problem(s), {std::log(1.0)});
  ASSERT_TRUE(sol.feasible) << sol.status;
  EXPECT_EQ(sol.status, "Solve_Succeeded");
  EXPECT_NEAR(std::exp(sol.y[0]), s.u_max / s.x0, kOptimumTol * s.u_max / s.x0);
  EXPECT_NEAR(sol.f, s.D * s.x0 / s.u_max, kOptimumTol);
  EXPECT_GT(sol.evaluations, 0);
}

// A two-variable quadratic whose constrained optimum is the projection of (1, 2) onto the
// half-plane y0 + y1 <= 1: (0, 1), f = 2 (Lagrange: ∇f = λ∇(y0 + y1)).
struct Projection {
  template <class T>
  void operator()(const std::vector<T>& y, T& f, std::vector<T>& g) const {
    f = (y[0] - 1.0) * (y[0] - 1.0) + (y[1] - 2.0) * (y[1] - 2.0);
    g[0] = 1.0 - y[0] - y[1];
  }
};

TEST(TuneSolver, ProjectionOntoAHalfPlane) {
  const auto p = make_problem(2, 1, {-5.0, -5.0}, {5.0, 5.0}, {"half_plane"}, Projection{});
  const auto sol = solve_smooth(p, {-3.0, 4.0});
  ASSERT_TRUE(sol.feasible);
  EXPECT_NEAR(sol.y[0], 0.0, kOptimumTol);
  EXPECT_NEAR(sol.y[1], 1.0, kOptimumTol);
  EXPECT_NEAR(sol.f, 2.0, kOptimumTol);
}

// g = y − 10 >= 0 with y <= 5: no feasible point; the result must say so.
struct Infeasible {
  template <class T>
  void operator()(const std::vector<T>& y, T& f, std::vector<T>& g) const {
    f = y[0] * y[0];
    g[0] = y[0] - 10.0;
  }
};

TEST(TuneSolver, InfeasibleProblemIsReportedNotFeasible) {
  const auto p = make_problem(1, 1, {-5.0}, {5.0}, {"impossible"}, Infeasible{});
  const auto sol = solve_smooth(p, {0.0});
  EXPECT_FALSE(sol.feasible);
  EXPECT_LT(sol.worst_g, -1.0);
  const auto rs = random_search(p, 50, 3);
  EXPECT_FALSE(rs.feasible);
  EXPECT_TRUE(std::isnan(rs.f));
  // the closest point is the upper bound y = 5; of 50 uniform draws on [−5, 5] the largest lies
  // within 0.5 of it (seed 3; an i.i.d. draw would miss that with probability 0.95^50 ≈ 8 %)
  constexpr double kLargestDrawTol = 0.5;
  EXPECT_NEAR(rs.worst_g, -5.0, kLargestDrawTol);
}

TEST(TuneSolver, MultistartIsTheSameForAnyNumberOfWorkers) {
  const ScalarLoop s;
  const auto p = scalar_problem(s);
  const auto starts = tune_starts(p, {0.0}, 5, 7);
  ASSERT_EQ(starts.size(), 5u);
  EXPECT_EQ(starts[0][0], 0.0);
  const auto a = solve_multistart(p, starts, {}, 1);
  const auto b = solve_multistart(p, starts, {}, 2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].y, b[i].y) << i;
    EXPECT_EQ(a[i].f, b[i].f) << i;
    EXPECT_EQ(a[i].status, b[i].status) << i;
    EXPECT_EQ(a[i].evaluations, b[i].evaluations) << i;
  }
}

TEST(TuneSolver, RandomSearchOnTheSameBudgetIsNoBetterThanTheOptimum) {
  const ScalarLoop s;
  const auto p = scalar_problem(s);
  const auto sol = solve_smooth(p, {0.0});
  const auto rs = random_search(p, sol.evaluations, 11);
  ASSERT_TRUE(rs.feasible);
  EXPECT_GE(rs.f, sol.f - kOptimumTol);
}

TEST(TuneSolver, StartsLieInTheBox) {
  const auto p = make_problem(2, 1, {-1.0, 2.0}, {1.0, 3.0}, {"half_plane"}, Projection{});
  for (const auto& y : tune_starts(p, {0.0, 2.5}, 9, 5)) {
    EXPECT_GE(y[0], -1.0);
    EXPECT_LE(y[0], 1.0);
    EXPECT_GE(y[1], 2.0);
    EXPECT_LE(y[1], 3.0);
  }
}

}  // namespace
}  // namespace quadcert::analysis::tune
