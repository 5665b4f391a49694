// Hints of failing certificate rows (proofs_numeric/certify_hints.h): the central differences on
// functions with known derivatives, the choice of the parameters of largest relative effect, and
// the hints of the S.authority and T2s.residual rows checked against their own formulas moved by
// a finite, different step (what re-certifying with the moved parameter gives for these rows:
// their margins depend on the parameters only through these computations).
#include "proofs_numeric/certify_hints.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/disturbance.h"
#include "proofs_numeric/theorem2.h"

namespace quadcert::proofs {
namespace {

using ::testing::HasSubstr;

Check failing(const std::string& id, const std::string& ch, double margin) {
  Check c;
  c.id = id;
  c.channel = ch;
  c.form = CheckForm::kSound;
  c.margin = margin;
  c.holds = false;
  c.required = true;
  return c;
}

TEST(CertifyHints, CentralDifferencesOfKnownDerivativesAndTheLargestRelativeEffectsFirst) {
  // m(a, b, c) = 0.1 a + 3 b² − 4 at a = 10, b = 1, c = 5 (c does not enter): ∂m/∂a = 0.1
  // (effect 0.1·10 = 1), ∂m/∂b = 6 (effect 6·1 = 6). A central difference of a quadratic is
  // exact up to round-off: 1e-9 relative.
  constexpr double kSlopeBTol = 6e-9;   // 1e-9 × |∂m/∂b| = 6
  constexpr double kSlopeATol = 1e-10;  // 1e-9 × |∂m/∂a| = 0.1
  constexpr double kSlopeUTol = 4e-9;   // 1e-9 × |d(−u²)/du| = 4 at u = 2
  const double a = 10, b = 1, c = 5;
  auto m = [](double x, double y) { return 0.1 * x + 3 * y * y - 4; };
  std::vector<HintParameter> ps{{"a", "N·m", a, [&](double x) { return m(x, b); }},
                                {"b", "1/s", b, [&](double y) { return m(a, y); }},
                                {"c", "1", c, [&](double) { return m(a, b); }}};
  const Hint h = compute_hint(failing("X.row", "p", m(a, b)), "rad", "test margin", ps);
  ASSERT_EQ(h.terms.size(), 2u) << h.text;
  EXPECT_EQ(h.terms[0].parameter, "b");
  EXPECT_NEAR(h.terms[0].derivative, 6.0, kSlopeBTol);
  EXPECT_NEAR(h.terms[0].derivative_2h, 6.0, kSlopeBTol);
  EXPECT_DOUBLE_EQ(h.terms[0].step, kHintRelativeStep * 1.0);
  EXPECT_EQ(h.terms[1].parameter, "a");
  EXPECT_NEAR(h.terms[1].derivative, 0.1, kSlopeATol);
  EXPECT_THAT(h.text, HasSubstr("X.row[p] fails"));
  EXPECT_THAT(h.text, HasSubstr("raising b (now 1 1/s) raises it: +6 rad per 1/s"));
  EXPECT_EQ(h.text.find("raising c"), std::string::npos) << "c does not move the margin";
  // a decreasing margin says "lowers"
  const Hint d = compute_hint(failing("X.row", "q", -1), "rad", "test", {{"u", "1", 2.0, [](double x) { return -x * x; }}});
  ASSERT_EQ(d.terms.size(), 1u);
  EXPECT_NEAR(d.terms[0].derivative, -4.0, kSlopeUTol);
  EXPECT_THAT(d.text, HasSubstr("lowers it: -4 rad per unit"));
  // nothing moves the margin: said so, no terms
  const Hint z = compute_hint(failing("X.row", "r", -1), "rad", "test", {{"u", "1", 2.0, [](double) { return -1.0; }}});
  EXPECT_TRUE(z.terms.empty());
  EXPECT_THAT(z.text, HasSubstr("no parameter of its formula moves it"));
}

TEST(CertifyHints, AMinimumOfTiedTermsIsNotRaisedByOneOfThem) {
  // m = min(a, b) at a = b = 1: raising either alone leaves m at 1 (the central difference
  // would say +0.5 each); lowering either lowers it. m = min(2a, b) at a = 1, b = 3: no tie,
  // ∂m/∂a = 2, b does not move it.
  // Differences on a linear piece are exact up to round-off: 1e-9 relative of the known slope.
  constexpr double kUntiedSlopeTol = 2e-9;  // 1e-9 × 2
  constexpr double kKinkSlopeTol = 1e-9;    // 1e-9 × |−1|
  std::vector<HintParameter> tied{{"a", "1", 1.0, [](double x) { return std::min(x, 1.0); }},
                                  {"b", "1", 1.0, [](double y) { return std::min(1.0, y); }}};
  const Hint h = compute_hint(failing("T1s.h1", "all", -1e-8), "1/s", "test", tied);
  EXPECT_TRUE(h.terms.empty()) << h.text;
  EXPECT_THAT(h.text, HasSubstr("no single parameter raises it"));
  EXPECT_THAT(h.text, HasSubstr("a, b"));
  std::vector<HintParameter> untied{{"a", "1", 1.0, [](double x) { return std::min(2 * x, 3.0); }},
                                    {"b", "1", 3.0, [](double y) { return std::min(2.0, y); }}};
  const Hint u = compute_hint(failing("T1s.h1", "all", -1), "1/s", "test", untied);
  ASSERT_EQ(u.terms.size(), 1u) << u.text;
  EXPECT_NEAR(u.terms[0].derivative, 2.0, kUntiedSlopeTol);
  // a kink with both one-sided slopes nonzero: m = a − 2|a − 1| at a = 1 has forward slope −1
  // and backward slope +3; "raising a" is the forward slope (the central one would say +1)
  const Hint k = compute_hint(failing("X", "p", -1), "1", "test",
                              {{"a", "1", 1.0, [](double x) { return x - 2 * std::abs(x - 1); }}});
  ASSERT_EQ(k.terms.size(), 1u) << k.text;
  EXPECT_NEAR(k.terms[0].derivative, -1.0, kKinkSlopeTol);
  EXPECT_THAT(k.text, HasSubstr("forward difference"));
  EXPECT_THAT(k.text, HasSubstr("a tie here: lowering it changes the margin by +3"));
}

TEST(CertifyHints, AuthorityHintAgreesWithTheMovedFormula) {
  // A constant wind torque of 0.09 N·m on roll with u_max = 0.07 N·m: m = u_max − J(D + ẍ + B).
  controllers::ClosedLoopParams loop;
  loop.plant.J = Vec3d(0.004021, 0.004021, 0.006564);
  loop.plant.u_max = Vec3d(0.07, 0.07, 0.07);
  loop.disturbance.kind = model::DisturbanceKind::kConstant;
  loop.disturbance.constant = Vec3d(0.09 / 0.004021, 0, 0);
  HintContext ctx;
  ctx.loop1 = ctx.loop2 = &loop;
  ctx.horizon = 2;
  ctx.xdd_max = Vec3d(0.5, 0, 0);
  ctx.b_max = Vec3d(0.9, 0, 0);
  const double m0 = 0.07 - 0.004021 * (0.09 / 0.004021 + 0.5 + 0.9);
  const Hint h = hint_for(failing("S.authority", "p", m0), ctx);
  ASSERT_EQ(h.terms.size(), 2u) << h.text;
  // known answers: ∂m/∂scale = −J·D = −0.09 N·m (effect 0.09), ∂m/∂u_max = 1 (effect 0.07)
  // m is linear in both, so the differences carry round-off only (~eps·|m|/step); the u_max step,
  // 1e-4 × 0.07, is 14× smaller than the scale's, so its quotient is allowed more
  constexpr double kScaleSlopeTol = 1e-9;
  constexpr double kUmaxSlopeTol = 1e-8;
  EXPECT_EQ(h.terms[0].parameter, "disturbance.scale");
  EXPECT_NEAR(h.terms[0].derivative, -0.09, kScaleSlopeTol);
  EXPECT_EQ(h.terms[1].parameter, "plant.u_max[p]");
  EXPECT_NEAR(h.terms[1].derivative, 1.0, kUmaxSlopeTol);
  EXPECT_EQ(h.margin_unit, "N·m");
}

TEST(CertifyHints, ObserverResidualHintSignAndSizeAgreeWithAFinitelyMovedGain) {
  // T2s.residual with a target of 10 rad/s² on the paper's observer (A1 = 100, A2 = 300,
  // k = 100, ϑ = 0): the guaranteed residual (~25 rad/s²) misses it.
  controllers::ClosedLoopParams loop;
  loop.fdo.A1 = Vec3d::Constant(100);
  loop.fdo.A2 = Vec3d::Constant(300);
  loop.fdo.k = Vec3d::Constant(100);
  HintContext ctx;
  ctx.loop1 = ctx.loop2 = &loop;
  ctx.horizon = 10;
  ctx.z2_target = 10;
  auto margin = [&](double a1, double a2, double k) {
    const T2Sound so = t2_optimise_sound(T2Channel{a1, a2, k, 0.0}, 0.0, 100 * a1 * a1);
    return ctx.z2_target - so.z2_bound;
  };
  const double m0 = margin(100, 300, 100);
  ASSERT_LT(m0, 0);
  const Hint h = hint_for(failing("T2s.residual", "p", m0), ctx);
  ASSERT_FALSE(h.terms.empty()) << h.text;
  EXPECT_EQ(h.margin_unit, "rad/s²");
  for (const HintTerm& t : h.terms) {
    // FD sanity: steps h and 2h agree to 1% (the optimum over the (P11, r0) grid is smooth in
    // the gains between switches of the grid point; a switch within 2h would show here)
    EXPECT_NEAR(t.derivative_2h, t.derivative, 0.01 * std::abs(t.derivative)) << t.parameter;
    // the stated direction, by moving the parameter 5% (500× the difference step) and
    // re-evaluating the row's computation: the margin moves the way the hint says, and by about
    // the predicted amount (to 25%: the 5% step sees the curvature of the grid optimum)
    const double dp = 0.05 * t.value;
    double a1 = 100, a2 = 300, k = 100;
    if (t.parameter == "observer.A1[p]") a1 += dp;
    else if (t.parameter == "observer.A2[p]") a2 += dp;
    else if (t.parameter == "observer.k[p]") k += dp;
    else continue;  // disturbance.scale does not enter with ϑ = 0
    const double moved = margin(a1, a2, k) - m0;
    EXPECT_GT(moved * t.derivative, 0) << t.parameter << ": moved " << moved << ", stated " << t.derivative;
    EXPECT_NEAR(moved, t.derivative * dp, 0.25 * std::abs(t.derivative * dp)) << t.parameter << "; " << h.text;
  }
  std::cout << h.text << "\n";
}

// A hint proposes only what makes the system better: never a worse start such as
// |d(0) − d̂(0)| > 3.04 rad/s² ("start the observer wrong"), even where that would make
// T2s.time_bound_levels pass; a row without a gain hint says so and never names a start.
TEST(CertifyHints, NoHintProposesAWorseStartARowWithoutAGainHintSaysSo) {
  controllers::ClosedLoopParams loop;
  HintContext ctx;
  ctx.loop1 = ctx.loop2 = &loop;
  for (const bool vac : {true, false}) {
    Check row = failing("T2s.time_bound_levels", "q", 0.0);
    row.vacuous = vac;
    row.evidence = CheckEvidence::kSimulated;
    const Hint h = hint_for(row, ctx);
    EXPECT_TRUE(h.terms.empty());
    EXPECT_THAT(h.text, HasSubstr("no gain hint is computed for this row"));
    EXPECT_THAT(h.text, ::testing::Not(HasSubstr("d(0)")));
    EXPECT_THAT(h.text, ::testing::Not(HasSubstr("initial")));
  }
}

}  // namespace
}  // namespace quadcert::proofs
