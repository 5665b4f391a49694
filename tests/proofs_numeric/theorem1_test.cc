// Theorem 1: hand-computed h1, h2, Ξ; the norm bound of A(x1); the true error field; direct checks
// (the printed per-channel (27) is refuted on the true loop, the sound joint form is not, and a
// planted wrong inequality is found).
#include "proofs_numeric/theorem1.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <random>

#include "model/plant.h"
#include "proofs_numeric/direct_check.h"

namespace quadcert::proofs {
namespace {

// closed forms of size <= 20 through pow and sums: a few ulps, with margin
constexpr double kClosedFormTol = 1e-12;

ChannelGains small() { return {2, 1, 3, 2, 1, 0.5, 1, 0.5, 0.5}; }  // c1..c4, k1..k4, b1

TEST(Theorem1, PrintedCoefficientsByHand) {
  // m = 1, n = 3 (α = 1/3, v = (m+n)/(2n) = 2/3), printed constants (ω = 1, d31 = d32 = 1):
  //   h1 = min{2·2 − 1² − 0.5², 2·3 − 1²} = min{2.75, 5} = 2.75
  //   h2 = 2^{2/3}·min{1 − 0.5·(3/4)·1, 2 − 0.5·(3/4)·1} = 1.587401·0.625 = 0.992126
  constexpr double kRoundoffTol = 1e-15;     // the same pow product of size ~1: a few ulps
  constexpr double kSixDecimalsTol = 1e-6;   // hand values above are written to 6 decimals (±5e-7)
  const T1Coefficients c = t1_printed_coefficients(small(), 1, 3, T1Constants{});
  EXPECT_DOUBLE_EQ(c.h1_e1, 2.75);
  EXPECT_DOUBLE_EQ(c.h1_e2, 5.0);
  EXPECT_DOUBLE_EQ(c.h1, 2.75);
  EXPECT_DOUBLE_EQ(c.h2_e1, 0.625);
  EXPECT_DOUBLE_EQ(c.h2_e2, 1.625);
  EXPECT_NEAR(c.h2, std::pow(2.0, 2.0 / 3.0) * 0.625, kRoundoffTol);
  EXPECT_NEAR(c.h2, 0.992126, kSixDecimalsTol);
  // Ξ(λ1 = 2, λ2 = 1) = ½·4 + 1 + 0.5·(1/4)·1·2^{4/3} + 0.5·(1/4)·1·1 = 3.125 + 0.125·2.519842 = 3.439980
  EXPECT_NEAR(t1_printed_xi(small(), 1, 3, T1Constants{}, 2.0, 1.0), 3.439980, kSixDecimalsTol);
  // d31 = 2: c2 − k2·(3/4)·2^{−1/3} = 1 − 0.375·0.793701 = 0.702362
  T1Constants k;
  k.d31 = 2;
  EXPECT_NEAR(t1_printed_coefficients(small(), 1, 3, k).h2_e1, 0.702362, kSixDecimalsTol);
}

TEST(Theorem1, PaperGainsFailThePrintedH1) {
  // C1 = 3.75, K1 = 5, b1 = 0.05: 2·3.75 − 25 − 0.0025 = −17.5025 < 0 (C3 = 15, K3 = 2: 30 − 4 = 26).
  const ChannelGains g = ChannelGains::of(controllers::FacmGains{}, 0);
  const T1Coefficients c = t1_printed_coefficients(g, 99, 103, T1Constants{});
  EXPECT_NEAR(c.h1, -17.5025, kClosedFormTol);
  EXPECT_LT(c.h1, 0.0);
  EXPECT_GT(c.h2, 0.0);
}

TEST(Theorem1, SoundCoefficientsByHand) {
  // a = 2, all weights 1, with z: h1_e1 = 4 − 1 − 0.25 − 2 − 2 = −1.25, h1_e2 = 6 − 1 − 2 − 1 = 2.
  const T1Coefficients c = t1_sound_coefficients(small(), 1, 3, T1Constants{}, 2.0, true);
  EXPECT_DOUBLE_EQ(c.h1_e1, -1.25);
  EXPECT_DOUBLE_EQ(c.h1_e2, 2.0);
  // Ξ^s(λ1 = 0, λ2 = 1, z = 2) = (½ + ½ + 2/2)·1 + 4/2 + 0.5·¼·1 = 2 + 2 + 0.125 = 4.125
  EXPECT_NEAR(t1_sound_xi(small(), 1, 3, T1Constants{}, 2.0, true, 0.0, 1.0, 2.0), 4.125, kClosedFormTol);
}

TEST(Theorem1, NormOfAMatchesTheSvd) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> ang(-1.4, 1.4), psi(-3, 3);
  constexpr double kSvdRelTol = 1e-12;  // Jacobi SVD of a 3x3: a few ulps relative, with margin
  for (int i = 0; i < 200; ++i) {
    const Vec3d x1(ang(rng), ang(rng), psi(rng));
    const Mat3d A = model::A(x1);
    const double s = Eigen::JacobiSVD<Mat3d>(A).singularValues()(0);
    EXPECT_NEAR(a_norm(x1[1]), s, kSvdRelTol * s);
  }
  EXPECT_DOUBLE_EQ(a_norm(0.0), 1.0);
}

TEST(Theorem1, TrueFieldHasTheCouplingTermTheProofDrops) {
  // At φ = θ = 0, A = I: ė1 = r1 + e2 + λ2 (the proof uses ė1 = r1), and
  // ė2 = −C3e2 − C4 sig^α(e2) + K3λ2 + K4|λ2|^α sign(e2) + z (the proof has z = 0).
  const controllers::ClosedLoopParams p = t1_analysis_loop(controllers::ClosedLoopParams{});
  const auto& g = p.gains;
  const double al = g.alpha();
  const Vec3d x1(0, 0, 0.2), e2(0.3, -0.2, 0.1), l1(0.05, -0.02, 0.01), l2(0.4, 0.1, -0.3), z(0.5, -1, 2);
  const T1Point q = t1_true_field(p, 0.7, x1, e2, l1, l2, z);
  // ė1, ė2 are differences of the closed loop's rates and of x2d's derivative, each a sum of many
  // gain-weighted terms: round-off with cancellation, bounded with wide margin
  constexpr double kRateRoundoffTol = 1e-9;
  // e2 comes back from x2 = x2d + λ2 + e2: one cancellation against x2d
  constexpr double kRoundTripTol = 1e-12;
  for (int j = 0; j < 3; ++j) {
    const double e1 = q.e1[j];
    const double r1 = -g.C1[j] * e1 - g.C2[j] * sig(e1, al) + g.K1[j] * l1[j] +
                      g.K2[j] * pow_abs_sign(l1[j], al, e1) - g.b1[j] * l2[j];
    EXPECT_NEAR(q.e1_dot[j], r1 + e2[j] + l2[j], kRateRoundoffTol) << j;
    const double e2d = -g.C3[j] * e2[j] - g.C4[j] * sig(e2[j], al) + g.K3[j] * l2[j] +
                       g.K4[j] * pow_abs_sign(l2[j], al, e2[j]) + z[j];
    EXPECT_NEAR(q.e2_dot[j], e2d, kRateRoundoffTol) << j;
    EXPECT_NEAR(q.e2[j], e2[j], kRoundTripTol);
  }
}

/// Box over (t, x1, e2, λ1, λ2, z) as certify uses it.
Box box(double theta, double z) {
  Box b;
  b.names = {"t", "phi", "theta", "psi", "e2p", "e2q", "e2r", "l1p", "l1q", "l1r", "l2p", "l2q", "l2r", "zp", "zq", "zr"};
  b.lo = {0, -0.5, -theta, -3, -2, -2, -2, -0.1, -0.1, -0.1, -1, -1, -1, -z, -z, -z};
  b.hi = {10, 0.5, theta, 3, 2, 2, 2, 0.1, 0.1, 0.1, 1, 1, 1, z, z, z};
  return b;
}
T1Point at(const controllers::ClosedLoopParams& p, const std::vector<double>& y) {
  return t1_true_field(p, y[0], {y[1], y[2], y[3]}, {y[4], y[5], y[6]}, {y[7], y[8], y[9]}, {y[10], y[11], y[12]},
                       {y[13], y[14], y[15]});
}

TEST(Theorem1, DirectCheckRefutesThePrintedInequalityOnTheTrueLoop) {
  // Paper gains, printed h1, h2, Ξ of roll (27): the cross-channel terms of A(x1)(e2 + λ2) make
  // V̇1 exceed the claimed bound on a box with |θ| <= 0.8.
  const controllers::ClosedLoopParams p = t1_analysis_loop(controllers::ClosedLoopParams{});
  const auto& g = p.gains;
  const ChannelGains cg = ChannelGains::of(g, 0);
  const T1Coefficients c = t1_printed_coefficients(cg, g.m, g.n, T1Constants{});
  const double v = t1_exponent(g.m, g.n);
  const auto f = [&](const std::vector<double>& y) {
    const T1Point q = at(p, y);
    const double V = 0.5 * q.e1[0] * q.e1[0] + 0.5 * q.e2[0] * q.e2[0];
    return q.e1[0] * q.e1_dot[0] + q.e2[0] * q.e2_dot[0] + c.h1 * V + c.h2 * std::pow(V, v) -
           t1_printed_xi(cg, g.m, g.n, T1Constants{}, q.lambda1[0], q.lambda2[0]);
  };
  DirectCheckParams dp;
  dp.samples = 3000;
  dp.starts = 3;
  const DirectCheckResult r = maximise_violation(f, box(0.8, 0.0), dp);
  EXPECT_EQ(r.status, DirectStatus::kViolated) << r.message;
  EXPECT_GT(r.worst, 0.1);
}

TEST(Theorem1, SoundJointFormHoldsAndAPlantedWrongOneIsFound) {
  const controllers::ClosedLoopParams p = t1_analysis_loop(controllers::ClosedLoopParams{});
  const auto& g = p.gains;
  const double theta = 0.8, a = a_norm(theta), v = t1_exponent(g.m, g.n);
  T1Constants k;  // weights chosen by hand so that h1^s > 0 for the paper's gains:
  k.w1 = 0.05;    // h1_e1 = 2·3.75 − 25·0.05 − 0.0025 − 0.3a − 0.3a = 5.119 with a = a_norm(0.8) = 1.881
  k.wc = 0.3;     // h1_e2 = 30 − 4 − a/0.3 − 1 = 18.73 (ωz = 1)
  k.wl = 0.3;
  const T1Coefficients c = t1_sound_joint(g, k, a, true);
  ASSERT_GT(c.h1, 0.0);
  ASSERT_GT(c.h2, 0.0);
  auto make = [&](double extra) {
    return [&, extra](const std::vector<double>& y) {
      const T1Point q = at(p, y);
      double V = 0, Vd = 0, xi = 0;
      for (int j = 0; j < 3; ++j) {
        V += 0.5 * q.e1[j] * q.e1[j] + 0.5 * q.e2[j] * q.e2[j];
        Vd += q.e1[j] * q.e1_dot[j] + q.e2[j] * q.e2_dot[j];
        xi += t1_sound_xi(ChannelGains::of(g, j), g.m, g.n, k, a, true, q.lambda1[j], q.lambda2[j], q.z[j]);
      }
      return Vd + (c.h1 + extra) * V + c.h2 * std::pow(V, v) - xi;
    };
  };
  DirectCheckParams dp;
  dp.samples = 3000;
  dp.starts = 3;
  const DirectCheckResult ok = maximise_violation(make(0.0), box(theta, 1.0), dp);
  EXPECT_EQ(ok.status, DirectStatus::kHolds) << ok.message << " worst " << ok.worst;
  // Planted: claim a decay rate 40/s larger than derived (h1 + 40 exceeds 2c3 = 30 and 2c1): wrong.
  const DirectCheckResult bad = maximise_violation(make(40.0), box(theta, 1.0), dp);
  EXPECT_EQ(bad.status, DirectStatus::kViolated);
  EXPECT_GT(bad.worst, 1.0);
}

TEST(Theorem1, TimeInForGood) {
  std::vector<controllers::Record> rs(5);
  const double vals[5] = {3, 0.5, 2, 0.5, 0.4};
  for (int i = 0; i < 5; ++i) {
    rs[i].t = i;
    rs[i].e1 = Vec3d(vals[i], 0, 0);
  }
  const auto val = [](const controllers::Record& r) { return r.e1[0]; };
  EXPECT_DOUBLE_EQ(time_in_for_good(rs, val, 1.0), 3.0);  // re-enters for good at t = 3
  EXPECT_DOUBLE_EQ(time_in_for_good(rs, val, 5.0), 0.0);
  EXPECT_TRUE(std::isnan(time_in_for_good(rs, val, 0.1)));
  EXPECT_DOUBLE_EQ(sup_over(rs, val), 3.0);
}

}  // namespace
}  // namespace quadcert::proofs
