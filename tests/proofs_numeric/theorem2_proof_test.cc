#include "proofs_numeric/theorem2_proof.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "model/disturbance.h"
#include "proofs_numeric/theorem2_field.h"

namespace quadcert::proofs {
namespace {

// The paper's Scenario-2 observer gains (A1 = 100, A2 = 300, k = 100) with ϑ of Table 1's
// disturbance between its jumps, derived as certify does (model::Disturbance::rate_bound over
// the 10-s horizon of configs/paper_s2.yaml).
T2Channel s2_channel(int j) {
  model::DisturbanceParams dp;
  dp.kind = model::DisturbanceKind::kTable1;
  const Vec3d vt = model::Disturbance(dp).rate_bound(0.0, 10.0);
  return {100.0, 300.0, 100.0, vt[j]};
}

TEST(Theorem2Field, TemplateMatchesTheChainRuleAndIsSymmetric) {
  const T2Channel c{100, 300, 100, 6.28};
  const double P11 = 7506;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> le(-12, -0.3), uz(-60, 60);
  // the same few terms grouped differently, with cancellation: ~100 ulps of the largest term
  constexpr double kVdotRelTol = 1e-11;
  // V: three terms, the cross term bounded by the other two (2·P11 > a1²): a few ulps of the scale
  constexpr double kVRelTol = 1e-12;
  for (int i = 0; i < 5000; ++i) {
    const double z1 = std::pow(10.0, le(rng)), z2 = uz(rng), w = std::sqrt(z1);
    const double best = std::max(t2_Vdot(c, P11, z1, z2, c.vartheta), t2_Vdot(c, P11, z1, z2, -c.vartheta));
    const double tmpl = t2_Vdot_sup_w(c, P11, w, z2);
    // both are sums of terms up to a1 z2²/w ~ 1e12: compare relative to the largest term
    const double scale = std::abs(c.a1 * z2 * z2 / w) + c.a1 * c.a1 * std::abs(z2) + 1e5;
    ASSERT_NEAR(best, tmpl, kVdotRelTol * scale) << "z1 = " << z1 << ", z2 = " << z2;
    ASSERT_NEAR(t2_V(c.a1, P11, z1, z2), t2_V_w(c.a1, P11, w, z2), kVRelTol * (P11 * z1 + 2 * z2 * z2 + 1));
    // the symmetry the proofs use to restrict to z1 > 0
    ASSERT_NEAR(t2_Vdot(c, P11, -z1, -z2, -1.0), t2_Vdot(c, P11, z1, z2, 1.0), kVdotRelTol * scale);
  }
}

// Central differences, h = 1e-6 relative: truncation O(h² f''') and round-off O(ε|f|/h) are both
// below 1e-6 relative to the largest term (a1 z2²/w² for ∂_w, 2a1|z2|/w for ∂_z2).
TEST(Theorem2Field, GradientMatchesFiniteDifferences) {
  const T2Channel c{100, 300, 100, 6.28};
  const double P11 = 7506;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uw(0.005, 0.7), uz(-50, 50);
  constexpr double kFiniteDifferenceRelTol = 1e-6;  // the truncation + round-off bound above
  for (int i = 0; i < 2000; ++i) {
    const double w = uw(rng), z2 = uz(rng);
    if (std::abs(4 * z2 - 2 * c.a1 * w) < 1e-3) continue;  // the kink of |·|
    double gw, gz;
    t2_Vdot_sup_w_grad(c, P11, w, z2, gw, gz);
    const double hw = 1e-6 * w, hz = 1e-6 * std::max(1.0, std::abs(z2));
    const double fw = (t2_Vdot_sup_w(c, P11, w + hw, z2) - t2_Vdot_sup_w(c, P11, w - hw, z2)) / (2 * hw);
    const double fz = (t2_Vdot_sup_w(c, P11, w, z2 + hz) - t2_Vdot_sup_w(c, P11, w, z2 - hz)) / (2 * hz);
    const double sw = c.a1 * z2 * z2 / (w * w) + c.a1 * (P11 + 2 * c.a2) * (1 + 2 * c.k * w * w) + 1e4;
    const double sz = 2 * c.a1 * std::abs(z2) / w + P11 + c.a1 * c.a1 + 4 * c.a2;
    ASSERT_NEAR(gw, fw, kFiniteDifferenceRelTol * sw) << "w = " << w << ", z2 = " << z2;
    ASSERT_NEAR(gz, fz, kFiniteDifferenceRelTol * sz) << "w = " << w << ", z2 = " << z2;
  }
}

TEST(Theorem2Field, IntervalVersionEnclosesThePointValues) {
  const T2Channel c{100, 300, 100, 6.28};
  const double P11 = 7506;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> uw(1e-4, 0.7), uz(-50, 50), u01(0, 1);
  for (int i = 0; i < 3000; ++i) {
    double w0 = uw(rng), w1 = uw(rng), a = uz(rng), b = uz(rng);
    if (w0 > w1) std::swap(w0, w1);
    if (a > b) std::swap(a, b);
    const Interval W(w0, w1), Z(a, b);
    const Interval F = t2_Vdot_sup_w(c, P11, W, Z), V = t2_V_w(c.a1, P11, W, Z);
    for (int k = 0; k < 4; ++k) {
      const double w = w0 + u01(rng) * (w1 - w0), z = a + u01(rng) * (b - a);
      ASSERT_TRUE(F.contains(t2_Vdot_sup_w(c, P11, w, z)));
      ASSERT_TRUE(V.contains(t2_V_w(c.a1, P11, w, z)));
    }
  }
}

// T2s.direct's claim on T2s.direct's set, proved; the same claim down to V >= V_b/1000 (inside
// the rectangle S of step 5, where the boundary layer breaks it) refuted at a point where the
// double-precision field also violates it.
TEST(Theorem2Proof, SoundDecreaseProvedAndAPlantedRateRefuted) {
  for (int j : {0, 1}) {
    const T2Channel c = j == 0 ? T2Channel{100, 300, 100, 0.0} : s2_channel(1);
    const T2Sound s = t2_optimise_sound(c, 0.5 * c.a1 * c.a1, 100 * c.a1 * c.a1);
    ASSERT_TRUE(s.ok) << s.why;
    const T2DecreaseProof p = t2_prove_sound_decrease(c, s, 0.5, 50.0, {});
    EXPECT_EQ(p.prover.evidence, Evidence::kProved) << p.message;
    std::printf("[T2s.direct proof] ϑ = %.4g: %s\n", c.vartheta, p.message.c_str());
    T2Sound wrong = s;
    wrong.V_b *= 1e-3;
    const T2DecreaseProof q = t2_prove_sound_decrease(c, wrong, 0.5, 50.0, {});
    ASSERT_EQ(q.prover.evidence, Evidence::kRefuted) << q.message;
    const double w = q.prover.point[0], z2 = q.prover.point[1], z1 = w * w;
    EXPECT_GE(t2_V(c.a1, s.P11, z1, z2), wrong.V_b);
    const double vd = std::max(t2_Vdot(c, s.P11, z1, z2, c.vartheta), t2_Vdot(c, s.P11, z1, z2, -c.vartheta));
    EXPECT_GT(vd + wrong.gamma * std::sqrt(t2_V(c.a1, s.P11, z1, z2)), 0.0);
    // the mirror point (−z1, −z2), as a falsifier would report it, mapped to the prover's
    // coordinates, seeds the refutation at once
    ProverParams seeded;
    seeded.seeds = {t2_prover_point(-z1, -z2)};
    const T2DecreaseProof qs = t2_prove_sound_decrease(c, wrong, 0.5, 50.0, seeded);
    EXPECT_EQ(qs.prover.evidence, Evidence::kRefuted);
    EXPECT_EQ(qs.prover.boxes, 0);
  }
}

TEST(Theorem2Proof, LevelSetBoundsOnScenario2) {
  for (int j = 0; j < 3; ++j) {
    const T2Channel c = s2_channel(j);
    const T2Sound s = t2_optimise_sound(c, 0.5 * c.a1 * c.a1, 100 * c.a1 * c.a1);
    ASSERT_TRUE(s.ok);
    const double V0 = 4 * s.V_b;  // the start of T2s.time_bound_z0 (certify.t2_start_factor = 4)
    T2LevelParams lp;
    lp.c_max = V0;
    const T2LevelResult r = t2_level_set_bounds(c, s.P11, lp);
    ASSERT_EQ(r.evidence, Evidence::kProved) << r.message;
    // consecutive slabs, each proved with a margin
    ASSERT_FALSE(r.slabs.empty());  // else the loop below checks nothing
    for (std::size_t k = 0; k < r.slabs.size(); ++k) {
      EXPECT_LT(r.slabs[k].vdot_upper, 0.0);
      EXPECT_LE(r.slabs[k].vdot_lower, r.slabs[k].vdot_upper);
      if (k > 0) {
        EXPECT_EQ(r.slabs[k].c_hi, r.slabs[k - 1].c_lo);
      }
    }
    EXPECT_EQ(r.slabs.front().c_hi, V0);
    EXPECT_EQ(r.slabs.back().c_lo, r.c_res);
    // sharper than the rectangle argument's residual level
    EXPECT_LT(r.c_res, s.V_b);
    EXPECT_LT(r.z2_bound, s.z2_bound);
    // sound against simulation: from z1 = 0, V(0) = V0, every constant ḋ in {0, ±ϑ} enters
    // {V <= c_res} before the bound (the simulated entry is a time the bound must exceed)
    const double z2_0 = std::sqrt(V0 / 2);
    double worst = 0;
    for (double dd : {0.0, c.vartheta, -c.vartheta}) {
      const double te = t2_simulated_entry(c, s.P11, 0.0, z2_0, dd, r.c_res, std::min(1.0, 2 * r.time_bound), 1e-6);
      ASSERT_FALSE(std::isnan(te)) << "ḋ = " << dd;
      worst = std::max(worst, te);
    }
    EXPECT_LE(worst, r.time_bound);
    // the envelope is monotone: later times, lower levels, ending at (time_bound, c_res)
    const auto env = t2_level_envelope(r, V0);
    ASSERT_GE(env.size(), 2u);
    for (std::size_t k = 1; k < env.size(); ++k) {
      EXPECT_GT(env[k].t, env[k - 1].t);
      EXPECT_LT(env[k].level, env[k - 1].level);
    }
    EXPECT_EQ(env.back().level, r.c_res);
    EXPECT_EQ(env.back().t, r.time_bound);
    const double t_old = t2_sound_time(s, V0);
    const double t_new_Vb = t2_level_time(r, V0, s.V_b);
    EXPECT_LT(t_new_Vb, t_old);
    const double te_Vb = t2_simulated_entry(c, s.P11, 0.0, z2_0, c.vartheta, s.V_b, 1.0, 1e-6);
    for (const T2Slab& sl : r.slabs)
      std::printf("  slab [%.5g, %.5g]: max V̇ in [%.5g, %.5g], %ld boxes\n", sl.c_lo, sl.c_hi, sl.vdot_lower,
                  sl.vdot_upper, sl.boxes);
    std::printf(
        "[T2 level sets] channel %d ϑ = %.4g, P11 = %.5g: c_res = %.4g (|d − d̂| <= %.4g; rectangle: V_b = %.4g, "
        "|d − d̂| <= %.4g); T(V0 = %.4g → c_res) <= %.4g s vs simulated %.4g s (ratio %.3g); "
        "T(V0 → V_b) <= %.4g s (rectangle: %.4g s) vs simulated %.4g s; %zu slabs, %ld boxes\n",
        j, c.vartheta, s.P11, r.c_res, r.z2_bound, s.V_b, s.z2_bound, V0, r.time_bound, worst, r.time_bound / worst,
        t_new_Vb, t_old, te_Vb, r.slabs.size(), r.boxes);
  }
}

TEST(Theorem2Proof, LevelTimeArithmetic) {
  T2LevelResult r;
  r.c_max = 10;
  r.c_res = 1;
  r.slabs = {{5, 10, -5, -6, 0}, {1, 5, -2, -3, 0}};
  constexpr double kRoundoffTol = 1e-12;  // upward-rounded sums of slab widths over rates: a few ulps of 3
  EXPECT_NEAR(t2_level_time(r, 10, 1), 5.0 / 5 + 4.0 / 2, kRoundoffTol);
  EXPECT_GE(t2_level_time(r, 10, 1), 3.0);
  EXPECT_NEAR(t2_level_time(r, 7, 3), 2.0 / 5 + 2.0 / 2, kRoundoffTol);
  EXPECT_TRUE(std::isnan(t2_level_time(r, 11, 1)));
  EXPECT_TRUE(std::isnan(t2_level_time(r, 10, 0.5)));
  EXPECT_EQ(t2_level_time(r, 2, 3), 0.0);
  EXPECT_THROW(t2_level_set_bounds({100, 300, 100, 0}, 4000, {}), InputError);  // 2P11 < a1², c_max = 0
}

}  // namespace
}  // namespace quadcert::proofs
