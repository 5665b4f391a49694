#include "proofs_numeric/box_prover.h"

#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::proofs {
namespace {

// Known answers: f(x, y) = x(1−x) + y(1−y) on [0, 1]² has max 1/2 at (1/2, 1/2).
Interval bowl(std::span<const Interval> y) { return y[0] * (Interval(1.0) - y[0]) + y[1] * (Interval(1.0) - y[1]); }
ProverProblem shifted(double c) {
  return {[c](std::span<const Interval> y) { return bowl(y) - Interval(c); }, {}, {}};
}
const IBox kUnit{Interval(0, 1), Interval(0, 1)};

TEST(BoxProver, ProvesATrueBoundOfAPolynomial) {
  const ProverResult r = prove_nonpositive(shifted(0.5 + 1e-3), kUnit, {});
  EXPECT_EQ(r.evidence, Evidence::kProved) << r.message;
  EXPECT_GT(r.boxes, 1);
  EXPECT_EQ(r.undecided_fraction, 0.0);
}

TEST(BoxProver, RefutesABoundBelowTheMaximumWithThePoint) {
  const ProverResult r = prove_nonpositive(shifted(0.49), kUnit, {});
  ASSERT_EQ(r.evidence, Evidence::kRefuted) << r.message;
  ASSERT_EQ(r.point.size(), 2u);
  const double x = r.point[0], y = r.point[1];
  EXPECT_TRUE(kUnit[0].contains(x) && kUnit[1].contains(y));
  EXPECT_GT(x * (1 - x) + y * (1 - y), 0.49);  // the point really violates
  EXPECT_GT(r.point_lower, 0.0);
}

TEST(BoxProver, BoundMaximumBracketsTheKnownMaximum) {
  // natural extension: x(1 − x) overestimates by O(w), so 1e-3 relative is reached
  MaxParams mp;
  mp.rel_tol = 1e-3;
  const MaxResult m = bound_maximum({bowl, {}, {}}, kUnit, mp);
  EXPECT_TRUE(m.converged) << m.message;
  EXPECT_GE(m.upper, 0.5);
  EXPECT_LE(m.lower, 0.5);
  EXPECT_LE(m.upper - m.lower, 1e-3 * m.upper);
  // the centred form (∇f = (1 − 2x, 1 − 2y)) reaches 1e-6 relative within the same budget
  const GradientFn grad = [](std::span<const Interval> y, std::span<Interval> g) {
    g[0] = Interval(1.0) - Interval(2.0) * y[0];
    g[1] = Interval(1.0) - Interval(2.0) * y[1];
  };
  mp.rel_tol = 1e-6;
  const MaxResult c = bound_maximum({bowl, grad, {}}, kUnit, mp);
  EXPECT_TRUE(c.converged) << c.message;
  EXPECT_GE(c.upper, 0.5);
  EXPECT_LE(c.lower, 0.5);
  EXPECT_LE(c.upper - c.lower, 1e-6 * c.upper);
}

// f(x) = x³ − 3x on [−2, 2]: max 2 (at x = −1 and x = 2), f' = 3x² − 3. The centred form
// needs fewer boxes than the natural extension (the dependency on x is cubic).
Interval cubic(std::span<const Interval> y) { return y[0] * sqr(y[0]) - Interval(3.0) * y[0]; }
void cubic_grad(std::span<const Interval> y, std::span<Interval> g) { g[0] = Interval(3.0) * sqr(y[0]) - Interval(3.0); }

TEST(BoxProver, CentredFormProvesWithFewerBoxes) {
  const IBox box{Interval(-2, 2)};
  const auto f = [](std::span<const Interval> y) { return cubic(y) - Interval(2.0 + 1e-4); };
  const ProverResult plain = prove_nonpositive({f, {}, {}}, box, {});
  const ProverResult centred = prove_nonpositive({f, cubic_grad, {}}, box, {});
  ASSERT_EQ(plain.evidence, Evidence::kProved) << plain.message;
  ASSERT_EQ(centred.evidence, Evidence::kProved) << centred.message;
  EXPECT_LT(centred.boxes, plain.boxes);
  const auto g = [](std::span<const Interval> y) { return cubic(y) - Interval(1.99); };
  const ProverResult ref = prove_nonpositive({g, cubic_grad, {}}, box, {});
  ASSERT_EQ(ref.evidence, Evidence::kRefuted);
  const double x = ref.point[0];
  EXPECT_GT(x * x * x - 3 * x, 1.99);
}

// A saturated linear system: ẋ = −sat(k x, L) per coordinate (k = 10, L = 1), V = ½|x|²,
// V̇ = −Σ x_i sat(k x_i, L). On {|x| >= δ} with δ = 0.05 < L/k the minimum of Σ x_i sat(k x_i)
// is k δ² = 0.025 (attained on the circle inside the linear zone), so V̇ <= −0.024 holds and
// V̇ <= −0.026 does not.
TEST(BoxProver, SaturatedLinearSystemOutsideABall) {
  const double k = 10, L = 1, delta = 0.05;
  const auto vdot = [=](std::span<const Interval> y) {
    return -(y[0] * sat(Interval(k) * y[0], L) + y[1] * sat(Interval(k) * y[1], L));
  };
  const IntervalFn outside = [=](std::span<const Interval> y) { return Interval(delta * delta) - (sqr(y[0]) + sqr(y[1])); };
  const IBox box{Interval(-2, 2), Interval(-2, 2)};
  const ProverResult ok = prove_nonpositive({[&](auto y) { return vdot(y) + Interval(0.024); }, {}, {outside}}, box, {});
  EXPECT_EQ(ok.evidence, Evidence::kProved) << ok.message;
  const ProverResult bad =
      prove_nonpositive({[&](auto y) { return vdot(y) + Interval(0.026); }, {}, {outside}}, box, {});
  ASSERT_EQ(bad.evidence, Evidence::kRefuted) << bad.message;
  const double r2 = bad.point[0] * bad.point[0] + bad.point[1] * bad.point[1];
  EXPECT_GE(r2, delta * delta);           // the point is in the set
  EXPECT_LT(r2, (0.026 / k) * 1.0001);    // and where the bound fails: k|x|² < 0.026
}

// A planted violation: a narrow bump of height 1 at (0.3, −0.2) on a function that is −1
// elsewhere. Found by the search, and at once from a seed.
TEST(BoxProver, FindsAPlantedViolation) {
  const auto f = [](std::span<const Interval> y) {
    const Interval r2 = sqr(y[0] - Interval(0.3)) + sqr(y[1] + Interval(0.2));
    return Interval(-1.0) + Interval(2.0) * exp(-r2 / Interval(1e-4));
  };
  // f > 0 only where r² < 1e-4·ln 2, i.e. within 0.0083 of the bump's centre
  constexpr double kBumpRadiusTol = 0.01;
  const IBox box{Interval(-1, 1), Interval(-1, 1)};
  const ProverResult r = prove_nonpositive({f, {}, {}}, box, {});
  ASSERT_EQ(r.evidence, Evidence::kRefuted) << r.message;
  EXPECT_NEAR(r.point[0], 0.3, kBumpRadiusTol);
  EXPECT_NEAR(r.point[1], -0.2, kBumpRadiusTol);
  ProverParams seeded;
  seeded.seeds = {{0.3, -0.2}};
  const ProverResult s = prove_nonpositive({f, {}, {}}, box, seeded);
  ASSERT_EQ(s.evidence, Evidence::kRefuted);
  EXPECT_EQ(s.boxes, 0);
}

// xy − (x² + y²)/2 − 1e-9 <= 0 is true (max −1e-9 on the diagonal) but the natural extension
// overestimates by O(w) near x = y: within 2000 boxes it must stay undecided, not guess.
TEST(BoxProver, LeavesAHardTrueClaimUndecidedWithinASmallBudget) {
  const auto f = [](std::span<const Interval> y) {
    return y[0] * y[1] - (sqr(y[0]) + sqr(y[1])) * Interval(0.5) - Interval(1e-9);
  };
  ProverParams p;
  p.max_boxes = 2000;
  const IBox box{Interval(-1, 1), Interval(-1, 1)};
  const ProverResult r = prove_nonpositive({f, {}, {}}, box, p);
  EXPECT_EQ(r.evidence, Evidence::kUndecided) << r.message;
  EXPECT_GT(r.undecided_fraction, 0.0);
  EXPECT_LT(r.undecided_fraction, 1.0);
  ASSERT_EQ(r.worst_box.size(), 2u);
  EXPECT_GT(r.worst_upper, 0.0);
  // the worst box is not a counterexample: the claim is true at its midpoint
  const double x = r.worst_box[0].mid(), y = r.worst_box[1].mid();
  EXPECT_LT(x * y - 0.5 * (x * x + y * y) - 1e-9, 0.0);
  EXPECT_LE(r.boxes, p.max_boxes + 1);
  // deterministic: the same answer twice
  const ProverResult again = prove_nonpositive({f, {}, {}}, box, p);
  EXPECT_EQ(again.boxes, r.boxes);
  EXPECT_EQ(again.undecided_fraction, r.undecided_fraction);
}

TEST(BoxProver, RejectsBadInput) {
  ProverParams p;
  p.max_boxes = 0;
  EXPECT_THROW(prove_nonpositive(shifted(1), kUnit, p), InputError);
  ProverParams s;
  s.seeds = {{2.0, 0.5}};
  EXPECT_THROW(prove_nonpositive(shifted(1), kUnit, s), InputError);
  EXPECT_THROW(prove_nonpositive(shifted(1), IBox{Interval::entire()}, {}), InputError);
}

}  // namespace
}  // namespace quadcert::proofs
