// Theorem 2: Π and P by hand, the printed Π is never positive definite, exact r-intervals against
// brute force, the true V̇_FDO against a finite difference, and the sound replacement confirmed
// by the direct check (with a planted too-fast rate found).
#include "proofs_numeric/theorem2.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "proofs_numeric/direct_check.h"

namespace quadcert::proofs {
namespace {

TEST(Theorem2, PiAndPByHand) {
  // a1 = 2, a2 = 1, ϑ = 0.5, P11 = 3, r = 0.5:
  //   Π11 = 2·0.5·3 − 2·2·1·0.5 − 2·2·0.5 = 3 − 2 − 2 = −1
  //   Π12 = −½(3 + 4·0.5 + 4·0.5 + 4·0.5) = −4.5,  Π22 = 2
  //   sound Π12 = −½(|3 + (4 − 4)·0.5| + 2) = −2.5
  const T2Channel c{2, 1, 10, 0.5};
  const Sym2 pi = t2_Pi(c, 3, 0.5, false);
  EXPECT_DOUBLE_EQ(pi.a, -1.0);
  EXPECT_DOUBLE_EQ(pi.b, -4.5);
  EXPECT_DOUBLE_EQ(pi.c, 2.0);
  EXPECT_DOUBLE_EQ(t2_Pi(c, 3, 0.5, true).b, -2.5);
  // P = [[3, −2], [−2, 2]]: det = 6 − 4 = 2 > 0, P ≻ 0 ⇔ 2·3 > 4.
  EXPECT_TRUE(t2_P(2, 3).positive_definite());
  EXPECT_FALSE(t2_P(2, 1.9).positive_definite());
}

TEST(Theorem2, PrintedPiIsNeverPositiveDefinite) {
  // det Π <= −2a1²a2 r − 2a1²ϑ < 0 (AM-GM on the printed off-diagonal), for any draw.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> lg(-3, 3), r(1e-6, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const T2Channel c{std::pow(10, lg(rng)), std::pow(10, lg(rng)), 100, std::pow(10, lg(rng)) - 1e-3};
    const double P11 = std::pow(10, lg(rng) + 2), rr = r(rng);
    const Sym2 pi = t2_Pi(c, P11, rr, false);
    ASSERT_FALSE(pi.positive_definite());
    ASSERT_LE(pi.det(), -2 * c.a1 * c.a1 * c.a2 * rr * (1 - 1e-12));
  }
  const T2Printed pr = t2_analyse_printed({100, 300, 100, 6.28}, 0, 1e6);
  EXPECT_TRUE(pr.r.empty);
  EXPECT_FALSE(pr.holds_on_all);
  // det_at_0 is the limit of det Π(r) at r → 0 for the reported P11: by hand, Π(0) =
  // [[−2a1ϑ, −(P11/2 + 2ϑ)], [·, a1]], so det = −2a1²ϑ − (P11/2 + 2ϑ)²; and t2_Pi at r = 1e-12
  // agrees to the O(r) term (relative 1e-6).
  const T2Channel c{100, 300, 100, 6.28};
  constexpr double kSmallRRelTol = 1e-6;  // the O(r) term at r = 1e-12, relative, with margin
  EXPECT_DOUBLE_EQ(pr.det_at_0, -2 * 100.0 * 100.0 * 6.28 - std::pow(0.5 * pr.P11 + 2 * 6.28, 2));
  EXPECT_NEAR(t2_Pi(c, pr.P11, 1e-12, false).det(), pr.det_at_0, kSmallRRelTol * std::abs(pr.det_at_0));
}

TEST(Theorem2, SoundIntervalMatchesBruteForce) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> a1(5, 150), a2(1, 400), th(0, 10), f(0.51, 3);
  int nonempty = 0;
  for (int i = 0; i < 200; ++i) {
    const T2Channel c{a1(rng), a2(rng), 100, th(rng)};
    const double P11 = f(rng) * c.a1 * c.a1;
    const RInterval iv = t2_pd_interval(c, P11, true);
    nonempty += !iv.empty;
    for (int k = 1; k < 1000; ++k) {
      const double r = k / 1000.0;
      const bool pd = t2_Pi(c, P11, r, true).positive_definite();
      const bool inside = !iv.empty && r > iv.lo && r < iv.hi;
      // skip grid points within 1e-9 of an endpoint (the sign of det is round-off there)
      if (!iv.empty && (std::abs(r - iv.lo) < 1e-9 || std::abs(r - iv.hi) < 1e-9)) continue;
      ASSERT_EQ(pd, inside) << "a1=" << c.a1 << " a2=" << c.a2 << " ϑ=" << c.vartheta << " P11=" << P11 << " r=" << r;
    }
    // the exact minimum of λmin over an interval is <= every grid value on it
    if (!iv.empty) {
      const double lo = iv.lo + 0.25 * (iv.hi - iv.lo), hi = iv.hi;
      const double m = t2_min_eig_on(c, P11, lo, hi, true);
      for (int k = 0; k <= 200; ++k)
        ASSERT_LE(m, t2_Pi(c, P11, lo + (hi - lo) * k / 200.0, true).lambda_min() + 1e-9 * (1 + std::abs(m)));
    }
  }
  EXPECT_GT(nonempty, 20);
}

TEST(Theorem2, VdotMatchesTheChainRule) {
  // central difference of V along the flow direction (ż1, ż2) of (32)–(33): O(h²) accurate.
  const T2Channel c{100, 300, 100, 5};
  const double P11 = 8000;
  // h ≈ 1e-7·|z1|/|ż1|: O(h²) truncation and ε|V|/h round-off, both below 1e-5 relative
  constexpr double kFiniteDifferenceRelTol = 1e-5;
  for (double z1 : {0.3, -0.02, 1e-3}) {
    for (double z2 : {4.0, -7.0}) {
      const double dd = 3.0;
      const double z1d = -c.a1 * std::sqrt(std::abs(z1)) * std::tanh(c.k * z1) + z2;
      const double z2d = -c.a2 * std::tanh(c.k * z1) + dd;
      const double h = 1e-7 * std::abs(z1) / (std::abs(z1d) + 1);
      const double fd =
          (t2_V(c.a1, P11, z1 + h * z1d, z2 + h * z2d) - t2_V(c.a1, P11, z1 - h * z1d, z2 - h * z2d)) / (2 * h);
      const double an = t2_Vdot(c, P11, z1, z2, dd);
      EXPECT_NEAR(an, fd, kFiniteDifferenceRelTol * (1 + std::abs(an))) << z1 << " " << z2;
    }
  }
}

TEST(Theorem2, SoundReplacementConfirmedAndPlantedRateRefuted) {
  // Scenario 2's observer, the pitch channel's ϑ = 2π rad/s³ of Table 1.
  const T2Channel c{100, 300, 100, 2 * M_PI};
  const T2Sound s = t2_optimise_sound(c, 0, 100 * c.a1 * c.a1);
  ASSERT_TRUE(s.ok) << s.why;
  ASSERT_GT(s.gamma, 0.0);
  Box b;
  b.names = {"z1", "z2", "ddot"};
  b.lo = {-0.5, -60, -c.vartheta};
  b.hi = {0.5, 60, c.vartheta};
  b.log_scale = {true, false, false};
  auto viol = [&](double gamma) {
    return [&, gamma](const std::vector<double>& y) {
      const double z1 = std::abs(y[0]) < 1e-300 ? 1e-300 : y[0];
      return t2_Vdot(c, s.P11, z1, y[1], y[2]) + gamma * std::sqrt(std::max(0.0, t2_V(c.a1, s.P11, z1, y[1])));
    };
  };
  const auto outside = [&](const std::vector<double>& y) { return t2_V(c.a1, s.P11, y[0], y[1]) - s.V_b; };
  DirectCheckParams dp;
  dp.samples = 20000;
  dp.starts = 4;
  const DirectCheckResult ok = maximise_violation(viol(s.gamma), b, dp, outside);
  EXPECT_EQ(ok.status, DirectStatus::kHolds) << ok.message << " worst " << ok.worst << " at " << ok.where(b.names);
  // Planted: the same inequality claimed on the whole box (no V >= V_b restriction) is false
  // near z1 = 0, z2 = 0 (the tanh boundary layer).
  const DirectCheckResult bad = maximise_violation(viol(s.gamma), b, dp);
  EXPECT_EQ(bad.status, DirectStatus::kViolated);
  EXPECT_GT(bad.worst, 0.0);
}

TEST(Theorem2, SoundBoundAgainstTheSimulatedObserverError) {
  // From V0 = 4·V_b the simulated error of (32)–(33) must enter V <= V_b before T_s, for
  // ḋ = 0 and ḋ = ±ϑ; and the sharper γ = π0/λmax(P)^{1/2} of step 4 is what t2_sound uses.
  const T2Channel c{100, 300, 100, 2 * M_PI};
  const T2Sound s = t2_optimise_sound(c, 0, 100 * c.a1 * c.a1);
  ASSERT_TRUE(s.ok);
  constexpr double kSameFormulaTol = 1e-15;  // t2_optimise_sound evaluates this same expression
  constexpr double kRelRoundoffTol = 1e-9;   // T_s from a sqrt, a difference and a division: round-off
  EXPECT_NEAR(s.gamma, s.pi0 / std::sqrt(t2_P(c.a1, s.P11).lambda_max()), kSameFormulaTol);
  const double V0 = 4 * s.V_b, T = t2_sound_time(s, V0);
  // T_s = 2(V0^{1/2} − V_b^{1/2})/γ = 2·V_b^{1/2}/γ for V0 = 4V_b
  EXPECT_NEAR(T, 2 * std::sqrt(s.V_b) / s.gamma, kRelRoundoffTol * T);
  for (double dd : {0.0, c.vartheta, -c.vartheta}) {
    const double te = t2_simulated_entry(c, s.P11, 0.0, std::sqrt(V0 / 2), dd, s.V_b, 2.0, 1e-5);
    ASSERT_FALSE(std::isnan(te)) << dd;
    EXPECT_GT(te, 0.0);
    EXPECT_LE(te, T);
  }
  // A level the error never reaches (far below the boundary-layer band): NaN, not a time.
  EXPECT_TRUE(std::isnan(t2_simulated_entry(c, s.P11, 0.0, 30.0, c.vartheta, 1e-12, 0.2, 1e-5)));
}

// t2_simulate is t2_simulated_entry's run with V recorded: the same entry time, the start as the
// first sample, and the bucket maxima: the recorded maximum after the start equals the maximum
// over a recording of every step (max_points larger than the step count).
TEST(Theorem2, SimulatedRunRecordsTheBucketMaxima) {
  const T2Channel c{100, 300, 100, 2 * M_PI};
  const double P11 = 2 * c.a1 * c.a1, z2 = 20.0, t_max = 0.2, h = 1e-5;
  const double level = 0.01 * t2_V(c.a1, P11, 0.0, z2);
  const T2SimulatedRun few = t2_simulate(c, P11, 0.0, z2, c.vartheta, level, t_max, h, 40);
  const T2SimulatedRun all = t2_simulate(c, P11, 0.0, z2, c.vartheta, level, t_max, h, 100000);
  EXPECT_EQ(few.entry, t2_simulated_entry(c, P11, 0.0, z2, c.vartheta, level, t_max, h));
  EXPECT_EQ(all.entry, few.entry);
  ASSERT_FALSE(std::isnan(few.entry));
  EXPECT_EQ(few.t.front(), 0.0);
  EXPECT_EQ(few.V.front(), t2_V(c.a1, P11, 0.0, z2));
  EXPECT_LE(few.t.size(), 41u + 1u);  // the start + at most 40 buckets (+ a partial last one)
  EXPECT_GT(all.t.size(), 19000u);   // every step: t_max/h = 20000 (to rounding of the step count)
  // bucket b (b >= 1) holds the steps (b−1)·per + 1 … b·per, per = ⌈⌈t_max/h⌉/40⌉; its kept V is their maximum
  const std::size_t per = static_cast<std::size_t>(std::ceil(std::ceil(t_max / h) / 40.0));
  ASSERT_GT(few.t.size(), 1u);  // at least one bucket after the start, else the loop checks nothing
  for (std::size_t b = 1; b < few.t.size(); ++b) {
    const std::size_t lo = (b - 1) * per + 1, hi = std::min(b * per, all.t.size() - 1);
    ASSERT_LE(lo, hi);
    EXPECT_EQ(few.V[b], *std::max_element(all.V.begin() + static_cast<long>(lo), all.V.begin() + static_cast<long>(hi) + 1)) << b;
  }
  EXPECT_EQ(*std::max_element(few.V.begin() + 1, few.V.end()), *std::max_element(all.V.begin() + 1, all.V.end()));
  EXPECT_TRUE(t2_simulate(c, P11, 0.0, z2, 0.0, level, t_max, h, 0).t.empty());
}

TEST(Theorem2, TimeBoundForms) {
  // λ(P) are written to 6 decimals below: the expected times are off by <= 2e-5 (≈ 1e-6 relative)
  constexpr double kSixDecimalsTol = 1e-4;
  // P11 = 3, a1 = 2: P = [[3, −2], [−2, 2]], λ = (5 ± sqrt(17))/2 = 4.5616, 0.4384.
  // derived (45): 2·4.5616/(π·0.4384^{1/2}) V0^{1/2}; with π = 1, V0 = 4: 2·4.5616·2/0.66212 = 27.557
  EXPECT_NEAR(t2_time_bound(2, 3, 1, 4, false), 2 * 4.561553 * 2 / std::sqrt(0.438447), kSixDecimalsTol);
  // printed: λmin(P) instead: 2·4.5616·2/0.4384 = 41.616
  EXPECT_NEAR(t2_time_bound(2, 3, 1, 4, true), 2 * 4.561553 * 2 / 0.438447, kSixDecimalsTol);
  EXPECT_TRUE(std::isnan(t2_time_bound(2, 3, -1, 4, false)));
}

}  // namespace
}  // namespace quadcert::proofs
