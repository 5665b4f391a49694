// The templated certificate quantities (proofs_numeric/certificate_functions.h): hand-computed
// values first, then agreement with the double code they mirror (theorem1.cc, sym2.h,
// theorem2.cc) on seeded random points in realistic ranges, then every AutoDiffScalar derivative
// against central differences for every input variable.
#include "proofs_numeric/certificate_functions.h"

// Eigen's AutoDiff module needs Eigen/Core first.
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "proofs_numeric/sym2.h"
#include "proofs_numeric/theorem1.h"
#include "proofs_numeric/theorem2.h"

namespace quadcert::proofs::smooth {
namespace {

using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
using LD = long double;

// --- tolerances ------------------------------------------------------------------------------

/// Templates vs the double code: the same operations in the same order, so equal up to the
/// compiler's freedom (fused multiply-add contraction); 1e-12 relative (≈ 4500 ulps of the
/// term scale) admits that and nothing else — any formula difference shows at >= 1e-8.
constexpr double kAgreeRel = 1e-12;
/// Hand-computed values are given to >= 15 significant digits: 1e-13 relative.
constexpr double kHandRel = 1e-13;
/// Central differences: f'(x) ≈ (f(x+h) − f(x−h))/2h with h = 1e-6·max(1, |x|), evaluated in
/// long double (the same template, T = long double): truncation h²|f'''|/6 ~ 1e-12 relative on
/// these smooth closed forms, rounding ε_ld·F/h ~ 1e-19·F/1e-6 ~ 1e-13·F even where the
/// entries F of Π are 10⁴–10⁹ times λmin. 1e-6 relative to max(|AD|, |FD|) therefore has a
/// margin >= 10⁴ over both errors and still rejects any wrong derivative term.
constexpr double kFdStep = 1e-6;
constexpr double kFdRel = 1e-6;
/// The rounding floor of the central difference: each long-double evaluation of f rounds a few
/// times at the magnitude M of its largest intermediate (passed per function), so the quotient
/// carries up to ~ kFdRoundUlps·ε_ld·M/h. It matters only where a derivative is tiny next to
/// the function (e.g. ∂λmax/∂d ≈ 1e-7 for d ≪ a); a wrong derivative term is far above it.
constexpr double kFdRoundUlps = 64;
constexpr double kEpsLd = static_cast<double>(std::numeric_limits<long double>::epsilon());
/// Points closer than this (relative) to a branch switch of c_s / c_x are skipped in the
/// derivative test: a central difference straddling the switch would mix the two pieces.
constexpr double kBranchGap = 1e-3;

bool close_rel(double x, double y, double rel, double scale) { return std::abs(x - y) <= rel * scale; }

// --- random points in realistic ranges --------------------------------------------------------

/// The paper's Scenario-2 gains (configs/paper_s2.yaml) times 4^u, u ∈ [−1, 1] each.
ChannelGains random_gains(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  auto f = [&](double v) { return v * std::pow(4.0, u(rng)); };
  return {f(3.75), f(1), f(15), f(1), f(5), f(1), f(2), f(0.1), f(0.05)};
}
T1Constants random_constants(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> lg(-2, 2);
  auto f = [&] { return std::pow(10.0, lg(rng)); };
  T1Constants k;
  k.w1 = f(); k.wb = f(); k.w3 = f(); k.wc = f(); k.wl = f(); k.wz = f(); k.d31 = f(); k.d32 = f();
  return k;
}
/// (m, n): the paper's 99/103, two other odd pairs and α = 1.
std::pair<int, int> random_mn(std::mt19937_64& rng) {
  static constexpr std::pair<int, int> kPairs[] = {{99, 103}, {3, 5}, {5, 7}, {1, 1}};
  return kPairs[std::uniform_int_distribution<int>(0, 3)(rng)];
}
double random_a(std::mt19937_64& rng) { return a_norm(std::uniform_real_distribution<double>(0.2, 1.2)(rng)); }

/// a1, a2, k of paper_s2 (100, 300, 100) times 4^u, ϑ ∈ [0, 20].
T2Channel random_channel(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1), th(0, 20);
  return {100 * std::pow(4.0, u(rng)), 300 * std::pow(4.0, u(rng)), 100 * std::pow(4.0, u(rng)), th(rng)};
}
/// P11 log-uniform in (a1²/2, 100 a1²] (P ≻ 0 up to 100 times the smallest).
double random_P11(std::mt19937_64& rng, double a1) {
  std::uniform_real_distribution<double> u(std::log(1 + 1e-3), std::log(200.0));
  return 0.5 * a1 * a1 * std::exp(u(rng));
}

/// The sums of the magnitudes of each t1s entry's terms (the entries cancel; the rounding scale).
std::array<double, 4> t1_term_scales(const ChannelGains& g, int m, int n, const T1Constants& k, double a) {
  const double mn = static_cast<double>(m) / n;
  return {2 * g.c1 + g.k1 * g.k1 * k.w1 + g.b1 * g.b1 * k.wb + a * k.wc + a * k.wl,
          2 * g.c3 + g.k3 * g.k3 * k.w3 + a / k.wc + k.wz, g.c2 + g.k2 * std::pow(k.d31, -mn),
          g.c4 + g.k4 * std::pow(k.d32, -mn)};
}

ChannelGainsT<double> to_t(const ChannelGains& g) { return {g.c1, g.c2, g.c3, g.c4, g.k1, g.k2, g.k3, g.k4, g.b1}; }
T1ConstantsT<double> to_t(const T1Constants& k) { return {k.w1, k.wb, k.w3, k.wc, k.wl, k.wz, k.d31, k.d32}; }

// --- known values -----------------------------------------------------------------------------

TEST(CertificateFunctions, KnownValuesByHand) {
  // 2×2 eigenvalues: [[2, 1], [1, 2]] has 1, 3; [[5, 2], [2, 2]] has 1, 6 (trace 7, det 6).
  EXPECT_DOUBLE_EQ(sym2_lambda_min(2.0, 1.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(sym2_lambda_max(2.0, 1.0, 2.0), 3.0);
  EXPECT_DOUBLE_EQ(sym2_lambda_min(5.0, 2.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(sym2_lambda_max(5.0, -2.0, 2.0), 6.0);
  // Nearly singular (the det/λmax branch): [[1, 1], [1, 1 + ε]], ε = 2⁻²⁷ (exact in double):
  // det = ε, λmax = 1 + ε/2 + √(1 + ε²/4), λmin = ε/λmax = 3.72529029152302e-9 (the plain
  // (a+d)/2 − √(…) would keep only ~8 of these digits).
  const double eps = std::ldexp(1.0, -27);
  EXPECT_TRUE(close_rel(sym2_lambda_min(1.0, 1.0, 1.0 + eps), 3.72529029152302e-9, kHandRel, 3.7e-9));

  // Theorem 1, paper_s2 gains (c1 3.75, c2 1, c3 15, c4 1, k1 5, k2 1, k3 2, k4 0.1, b1 0.05),
  // m/n = 99/103, θ̄ = π/6 so a = √(1 + ½)/(√3/2) = √2, ω1 = 0.2, ωb = ω3 = ωc = 1, ωl = 0.5,
  // ωz = 2, d31 = d32 = 1:
  //   h1_e1 = 7.5 − 25·0.2 − 0.0025 − √2 − √2/2 = 2.4975 − 1.5√2  = 0.376179656440357
  //   h1_e2 = 30 − 4 − √2 − 2 (with z)         = 24 − √2        = 22.5857864376269
  //         = 26 − √2 (without z)                                = 24.5857864376269
  //   h2_e1 = 1 − 1·103/202                    = 99/202         = 0.490099009900990
  //   h2_e2 = 1 − 0.1·103/202                  = 191.7/202      = 0.949009900990099
  const ChannelGainsT<double> g{3.75, 1, 15, 1, 5, 1, 2, 0.1, 0.05};
  T1ConstantsT<double> k{0.2, 1, 1, 1, 0.5, 2, 1, 1};
  const double a = a_norm(std::numbers::pi / 6);
  EXPECT_TRUE(close_rel(a, std::sqrt(2.0), kHandRel, 1.0));
  const auto e = t1s_entries(g, 99, 103, k, a, true);
  EXPECT_TRUE(close_rel(e[0], 0.376179656440357, kHandRel, 30.0)) << e[0];  // scale: 2c1 + k1²ω1 + …
  EXPECT_TRUE(close_rel(e[1], 22.5857864376269, kHandRel, 30.0)) << e[1];
  EXPECT_TRUE(close_rel(e[2], 0.490099009900990, kHandRel, 1.0)) << e[2];
  EXPECT_TRUE(close_rel(e[3], 0.949009900990099, kHandRel, 1.0)) << e[3];
  EXPECT_TRUE(close_rel(t1s_entries(g, 99, 103, k, a, false)[1], 24.5857864376269, kHandRel, 30.0));
  // α = m/n = 1 exercises d^{−m/n} = 1/d: d31 = 2, d32 = 0.5, n/(m+n) = ½:
  //   h2_e1 = 1 − 1·½·½ = 0.75,   h2_e2 = 1 − 0.1·½·2 = 0.9.
  k.d31 = 2;
  k.d32 = 0.5;
  const auto e1 = t1s_entries(g, 1, 1, k, a, true);
  EXPECT_DOUBLE_EQ(e1[2], 0.75);
  EXPECT_DOUBLE_EQ(e1[3], 0.9);

  // Theorem 2 at the paper's observer a1 = 100, a2 = 300, k = 100 with ϑ = 1, P11 = 7500, r0 = 0.6:
  //   det P = 15000 − 10⁴ = 5000; λ(P) of [[7500, −100], [−100, 2]] = 3751 ∓ √(3749² + 10⁴)
  //     = 0.666548158684064, 7501.33345184132.
  //   Π11(0.6) = 100·0.6·7500 − 2·100·300·0.6 − 2·100·1 = 413800,  Π11(1) = 689800;
  //   ℓ(0.6) = 7500 + (10⁴ − 1200)·0.6 = 12780,  ℓ(1) = 16300; off-diagonals −½(±ℓ + 4):
  //   (+, 0.6): b = −6392, (+, 1): b = −8152, (−, 0.6): b = 6388, (−, 1): b = 8148, and
  //   λmin([[Π11, b], [b, 100]]) = 1.26198983478701, 3.65981938582104, 1.38549871854723,
  //   3.75432685167431 (the + sign, |ℓ| + 4ϑ, is the smaller at each r).
  const double a1 = 100, a2 = 300, kk = 100, th = 1, P11 = 7500, r0 = 0.6;
  EXPECT_DOUBLE_EQ(t2s_det_P(a1, P11), 5000.0);
  EXPECT_TRUE(close_rel(t2s_P_lambda_min(a1, P11), 0.666548158684064, kHandRel, 1.0));
  EXPECT_TRUE(close_rel(t2s_P_lambda_max(a1, P11), 7501.33345184132, kHandRel, 7501.0));
  const auto pi = t2s_pi_lambda_mins(a1, a2, th, P11, r0);
  const double want[4] = {1.26198983478701, 3.65981938582104, 1.38549871854723, 3.75432685167431};
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(close_rel(pi[i], want[i], kHandRel, 10.0)) << i << ": " << pi[i];
  //   δ = atanh(0.6)/100 = ½ln(1.6/0.4)/100 = ln2/100 = 0.00693147180559945;
  //   c_s = 2·100·1 + 100·0.6·max(0, 600 − 7500) = 200;  c_x = max(7500, 12780) + 4 = 12784;
  //   g = 1: ρ = (12785 + √(12785² + 400·201))/200 = 127.865719615907;
  //   V_b = δ(7500 + 200ρ + 2ρ²) = 455.899733241204; |z2| <= √(V_b·7500/5000) = 26.1505181566600;
  //   |z1| <= 2V_b/5000 = 0.182359893296482.
  const T2sBoundT<double> b = t2s_ultimate_bound(a1, a2, kk, th, P11, r0, 1.0);
  EXPECT_TRUE(close_rel(b.delta, 0.00693147180559945, kHandRel, 0.007));
  EXPECT_DOUBLE_EQ(b.c_s, 200.0);
  EXPECT_DOUBLE_EQ(b.c_x, 12784.0);
  EXPECT_TRUE(close_rel(b.rho, 127.865719615907, kHandRel, 128.0));
  EXPECT_TRUE(close_rel(b.V_b, 455.899733241204, kHandRel, 456.0));
  EXPECT_TRUE(close_rel(b.z2_bound, 26.1505181566600, kHandRel, 26.0));
  EXPECT_TRUE(close_rel(b.z1_bound, 0.182359893296482, kHandRel, 0.18));
  // The other branches of c_s, c_x: a1 = 30, a2 = 600, P11 = 600 (> a1²/2 = 450, so P ≻ 0;
  // < 2a2 = 1200):
  //   c_s = 2·30·1 + 30·0.6·(1200 − 600) = 60 + 10800 = 10860;
  //   ℓ(0.6) = 600 + (900 − 2400)·0.6 = −300, |ℓ| < P11, so c_x = 600 + 4 = 604.
  const T2sBoundT<double> b2 = t2s_ultimate_bound(30.0, 600.0, kk, th, 600.0, r0, 1.0);
  EXPECT_DOUBLE_EQ(b2.c_s, 10860.0);
  EXPECT_DOUBLE_EQ(b2.c_x, 604.0);
}

// --- agreement with the double code -----------------------------------------------------------

TEST(CertificateFunctions, T1sEntriesMatchT1SoundCoefficients) {
  std::mt19937_64 rng(141);
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    const ChannelGains g = random_gains(rng);
    const T1Constants k = random_constants(rng);
    const auto mn = random_mn(rng);
    const int m = mn.first, n = mn.second;
    const double a = random_a(rng);
    for (const bool with_z : {false, true}) {
      const T1Coefficients c = t1_sound_coefficients(g, m, n, k, a, with_z);
      const auto e = t1s_entries(to_t(g), m, n, to_t(k), a, with_z);
      const std::array<double, 4> scale = t1_term_scales(g, m, n, k, a);
      const double want[4] = {c.h1_e1, c.h1_e2, c.h2_e1, c.h2_e2};
      for (std::size_t j = 0; j < 4; ++j) {
        ASSERT_TRUE(close_rel(e[j], want[j], kAgreeRel, scale[j]))
            << "point " << i << " entry " << j << ": " << e[j] << " vs " << want[j];
        worst = std::max(worst, std::abs(e[j] - want[j]) / scale[j]);
      }
      // The rows' h1, h2 are the minima of these entries (h2 with the factor 2^v).
      EXPECT_EQ(std::min(e[0], e[1]), c.h1);
      EXPECT_DOUBLE_EQ(std::pow(2.0, t1_exponent(m, n)) * std::min(e[2], e[3]), c.h2);
    }
  }
  RecordProperty("worst_relative_difference", std::to_string(worst));
}

TEST(CertificateFunctions, Sym2EigenvaluesMatchSym2) {
  // Random matrices, a third of them within 1e-6 relative of singular (the det/λmax branch).
  std::mt19937_64 rng(142);
  std::uniform_real_distribution<double> lg(-3, 6), u(-1, 1);
  int near_singular = 0;
  for (int i = 0; i < 600; ++i) {
    const double a = std::pow(10, lg(rng)) * (u(rng) < 0.8 ? 1 : -1), d = std::pow(10, lg(rng));
    double b = u(rng) * std::pow(10, lg(rng));
    if (i % 3 == 0 && a > 0) b = std::sqrt(a * d) * (1 - 1e-6 * (u(rng) + 1.5));
    const Sym2 s{a, b, d};
    const double scale = std::abs(a) + std::abs(b) + std::abs(d);
    near_singular += std::abs(s.lambda_min()) < 1e-3 * s.lambda_max();
    ASSERT_TRUE(close_rel(sym2_lambda_min(a, b, d), s.lambda_min(), kAgreeRel, scale)) << i;
    ASSERT_TRUE(close_rel(sym2_lambda_max(a, b, d), s.lambda_max(), kAgreeRel, scale)) << i;
  }
  EXPECT_GE(near_singular, 100);  // the det/λmax branch is exercised
}

/// The largest entry magnitude of Π_s(r) for r ∈ [0, 1] (the rounding scale of its λmin).
double pi_scale(const T2Channel& c, double P11) {
  return c.a1 * P11 + 2 * c.a1 * c.a2 + 2 * c.a1 * c.vartheta + P11 + std::abs(c.a1 * c.a1 - 4 * c.a2) +
         4 * c.vartheta + c.a1;
}

TEST(CertificateFunctions, PiLambdaMinsMatchT2MinEigOn) {
  std::mt19937_64 rng(143);
  std::uniform_real_distribution<double> ur(1e-3, 1 - 1e-3);
  int positive = 0, sign_switch = 0, bitwise = 0;
  for (int i = 0; i < 400; ++i) {
    const T2Channel c = random_channel(rng);
    const double P11 = random_P11(rng, c.a1), r0 = ur(rng);
    const auto e = t2s_pi_lambda_mins(c.a1, c.a2, c.vartheta, P11, r0);
    const double mine = std::min({e[0], e[1], e[2], e[3]});
    const double want = t2_min_eig_on(c, P11, r0, 1.0, true);
    const double scale = pi_scale(c, P11);
    ASSERT_TRUE(close_rel(mine, want, kAgreeRel, scale)) << "point " << i << ": " << mine << " vs " << want;
    bitwise += mine == want;
    // The active sign's entries are t2_Pi's λmin at r0 and at 1.
    for (const double r : {r0, 1.0}) {
      const bool plus = P11 + (c.a1 * c.a1 - 4 * c.a2) * r >= 0;
      const double entry = e[(plus ? 0u : 2u) + (r == 1.0 ? 1u : 0u)];
      ASSERT_TRUE(close_rel(entry, t2_Pi(c, P11, r, true).lambda_min(), kAgreeRel, scale)) << i;
    }
    // Independent of t2_min_eig_on: no r on a grid of [r0, 1] has a smaller λmin(Π_s(r)).
    for (int j = 0; j <= 200; ++j) {
      const double r = r0 + (1 - r0) * j / 200.0;
      ASSERT_GE(t2_Pi(c, P11, r, true).lambda_min(), mine - kAgreeRel * scale) << i << " r = " << r;
    }
    positive += mine > 0;
    const double l0 = P11 + (c.a1 * c.a1 - 4 * c.a2) * r0, l1 = P11 + (c.a1 * c.a1 - 4 * c.a2);
    sign_switch += (l0 > 0) != (l1 > 0);
  }
  EXPECT_GE(positive, 20);    // both signs of π0 are covered
  EXPECT_LE(positive, 380);
  RecordProperty("points_with_sign_switch_in_r0_1", sign_switch);
  RecordProperty("bitwise_equal_points", bitwise);
}

TEST(CertificateFunctions, UltimateBoundMatchesT2Sound) {
  // Points where t2_sound is ok: r0 drawn in (r_lo, 1) of the exact PD interval of Π_s.
  std::mt19937_64 rng(144);
  std::uniform_real_distribution<double> u(0.01, 0.99);
  int ok = 0, attempts = 0, bitwise = 0;
  while (ok < 300 && attempts < 20000) {
    ++attempts;
    const T2Channel c = random_channel(rng);
    const double P11 = random_P11(rng, c.a1);
    const RInterval iv = t2_pd_interval(c, P11, true);
    if (iv.empty || iv.hi < 1.0) continue;
    const double r0 = iv.lo + (1 - iv.lo) * u(rng);
    const T2Sound s = t2_sound(c, P11, r0);
    if (!s.ok) continue;
    ++ok;
    const double g = s.gamma * std::sqrt(t2_P(c.a1, P11).lambda_max());
    const T2sBoundT<double> b = t2s_ultimate_bound(c.a1, c.a2, c.k, c.vartheta, P11, r0, g);
    // All positive sums of positive terms, so relative to the value itself (det P = 2P11 − a1²
    // cancels by at most 1e3 here, P11 >= (1 + 1e-3)a1²/2: both codes share that rounding).
    bitwise += b.delta == s.delta && b.rho == s.rho && b.V_b == s.V_b && b.z2_bound == s.z2_bound &&
               b.z1_bound == s.z1_bound;
    ASSERT_TRUE(close_rel(b.delta, s.delta, kAgreeRel, s.delta)) << ok;
    ASSERT_TRUE(close_rel(b.rho, s.rho, kAgreeRel, s.rho)) << ok;
    ASSERT_TRUE(close_rel(b.V_b, s.V_b, kAgreeRel, s.V_b)) << ok;
    ASSERT_TRUE(close_rel(b.z2_bound, s.z2_bound, kAgreeRel, s.z2_bound)) << ok;
    ASSERT_TRUE(close_rel(b.z1_bound, s.z1_bound, kAgreeRel, s.z1_bound)) << ok;
    // π0 of the row is the minimum of the four entries, and g = γλmax(P)^{1/2} is π0 itself.
    const auto e = t2s_pi_lambda_mins(c.a1, c.a2, c.vartheta, P11, r0);
    EXPECT_TRUE(close_rel(std::min({e[0], e[1], e[2], e[3]}), s.pi0, kAgreeRel, pi_scale(c, P11)));
    EXPECT_TRUE(close_rel(g, s.pi0, kAgreeRel, s.pi0));
  }
  EXPECT_GE(ok, 200);
  RecordProperty("ok_points", ok);
  RecordProperty("bitwise_equal_points", bitwise);
  RecordProperty("attempts", attempts);
}

// --- derivatives ------------------------------------------------------------------------------

/// Checks every output's AD derivative against the long-double central difference for every
/// input, and the AD value against the double value. f is generic: it maps std::vector<S> to
/// std::vector<S> for S = double, long double and AD; `magnitude` is the largest intermediate
/// value of f at x (the rounding scale, kFdRoundUlps).
template <class F>
void check_derivatives(const F& f, const std::vector<double>& x, double magnitude, const std::string& what,
                       double& worst) {
  const int n = static_cast<int>(x.size());
  std::vector<AD> xa;
  for (int i = 0; i < n; ++i) xa.emplace_back(x[static_cast<std::size_t>(i)], n, i);
  const std::vector<AD> ya = f(xa);
  const std::vector<double> yd = f(x);
  std::vector<LD> xl(x.begin(), x.end());
  for (std::size_t o = 0; o < yd.size(); ++o)
    ASSERT_TRUE(close_rel(ya[o].value(), yd[o], kAgreeRel, std::max(1.0, std::abs(yd[o])))) << what << " value " << o;
  for (int i = 0; i < n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    const LD h = static_cast<LD>(kFdStep * std::max(1.0, std::abs(x[iu])));
    std::vector<LD> xp = xl, xm = xl;
    xp[iu] += h;
    xm[iu] -= h;
    const std::vector<LD> fp = f(xp), fm = f(xm);
    for (std::size_t o = 0; o < yd.size(); ++o) {
      const double fd = static_cast<double>((fp[o] - fm[o]) / (xp[iu] - xm[iu]));
      const double ad = ya[o].derivatives().size() == 0 ? 0.0 : ya[o].derivatives()[i];
      const double err = std::abs(ad - fd), scale = std::max(std::abs(ad), std::abs(fd));
      const double tol = kFdRel * scale + kFdRoundUlps * kEpsLd * magnitude / static_cast<double>(h);
      ASSERT_LE(err, tol) << what << ": d(output " << o << ")/d(x" << i << ") AD " << ad << " FD " << fd << " at x"
                          << i << " = " << x[iu];
      worst = std::max(worst, err / tol);
    }
  }
}

TEST(CertificateFunctions, T1sEntriesDerivatives) {
  std::mt19937_64 rng(151);
  double worst = 0;
  for (int i = 0; i < 200; ++i) {
    const ChannelGains g = random_gains(rng);
    const T1Constants k = random_constants(rng);
    const auto mn = random_mn(rng);
    const int m = mn.first, n = mn.second;
    const double a = random_a(rng);
    const bool with_z = i % 2 == 0;
    const std::vector<double> x{g.c1, g.c2, g.c3, g.c4, g.k1, g.k2, g.k3, g.k4, g.b1,
                                k.w1, k.wb, k.w3, k.wc, k.wl, k.wz, k.d31, k.d32};
    const auto f = [&](const auto& v) {
      using S = std::decay_t<decltype(v[0])>;
      const ChannelGainsT<S> gs{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]};
      const T1ConstantsT<S> ks{v[9], v[10], v[11], v[12], v[13], v[14], v[15], v[16]};
      const auto e = t1s_entries(gs, m, n, ks, a, with_z);
      return std::vector<S>(e.begin(), e.end());
    };
    const std::array<double, 4> sc = t1_term_scales(g, m, n, k, a);
    check_derivatives(f, x, *std::max_element(sc.begin(), sc.end()), "t1s_entries #" + std::to_string(i), worst);
    if (HasFatalFailure()) return;
  }
  RecordProperty("worst_fraction_of_fd_tolerance", std::to_string(worst));
}

TEST(CertificateFunctions, Sym2AndPDerivatives) {
  std::mt19937_64 rng(152);
  std::uniform_real_distribution<double> lg(-2, 4), u(-1, 1);
  double worst = 0;
  for (int i = 0; i < 200; ++i) {
    const double a = std::pow(10, lg(rng)), d = std::pow(10, lg(rng));
    double b = u(rng) * std::pow(10, lg(rng));
    if (i % 2 == 0) b = std::sqrt(a * d) * (1 - 1e-4 * (u(rng) + 1.5));  // det/λmax branch
    const auto f = [](const auto& v) {
      using S = std::decay_t<decltype(v[0])>;
      return std::vector<S>{sym2_lambda_min(v[0], v[1], v[2]), sym2_lambda_max(v[0], v[1], v[2])};
    };
    check_derivatives(f, {a, b, d}, std::abs(a) + std::abs(b) + std::abs(d), "sym2 #" + std::to_string(i), worst);
    if (HasFatalFailure()) return;
    const T2Channel c = random_channel(rng);
    const auto fp = [](const auto& v) {
      using S = std::decay_t<decltype(v[0])>;
      return std::vector<S>{t2s_det_P(v[0], v[1]), t2s_P_lambda_min(v[0], v[1]), t2s_P_lambda_max(v[0], v[1])};
    };
    const double P11 = random_P11(rng, c.a1);
    check_derivatives(fp, {c.a1, P11}, P11 + c.a1 * c.a1 + 2, "P #" + std::to_string(i), worst);
    if (HasFatalFailure()) return;
  }
  RecordProperty("worst_fraction_of_fd_tolerance", std::to_string(worst));
}

TEST(CertificateFunctions, PiLambdaMinsDerivatives) {
  std::mt19937_64 rng(153);
  std::uniform_real_distribution<double> ur(0.01, 0.95);
  double worst = 0;
  for (int i = 0; i < 200; ++i) {
    const T2Channel c = random_channel(rng);
    const double P11 = random_P11(rng, c.a1), r0 = ur(rng);
    const auto f = [&](const auto& v) {
      using S = std::decay_t<decltype(v[0])>;
      const auto e = t2s_pi_lambda_mins(v[0], v[1], c.vartheta, v[2], v[3]);
      return std::vector<S>(e.begin(), e.end());
    };
    check_derivatives(f, {c.a1, c.a2, P11, r0}, pi_scale(c, P11), "Pi #" + std::to_string(i), worst);
    if (HasFatalFailure()) return;
  }
  RecordProperty("worst_fraction_of_fd_tolerance", std::to_string(worst));
}

TEST(CertificateFunctions, UltimateBoundDerivatives) {
  // Both pieces of c_s and of c_x are covered; points within kBranchGap of a switch are skipped.
  std::mt19937_64 rng(154);
  std::uniform_real_distribution<double> ur(0.01, 0.95), lg(-2, 2);
  double worst = 0;
  int checked = 0, skipped = 0, cs_active = 0, cx_ell = 0, cx_P11 = 0;
  std::uniform_real_distribution<double> u(0.5, 1);
  while (checked < 300) {
    T2Channel c = random_channel(rng);
    // Every third point: a small a1 and a large a2 (still within paper_s2 × [1/4, 4]) so that
    // a1² < 4a2, where the other pieces of c_s (P11 < 2a2) and c_x (|ℓ(r0)| < P11) live.
    if (checked % 3 == 0) {
      c.a1 = 100 * std::pow(4.0, -u(rng));
      c.a2 = 300 * std::pow(4.0, u(rng));
    }
    const double P11 = random_P11(rng, c.a1), r0 = ur(rng), g = std::pow(10, lg(rng));
    const double slack = 2 * c.a2 - P11, ell0 = P11 + (c.a1 * c.a1 - 4 * c.a2) * r0;
    if (std::abs(slack) < kBranchGap * std::max(2 * c.a2, P11) ||
        std::abs(std::abs(ell0) - P11) < kBranchGap * std::max(std::abs(ell0), P11)) {
      ++skipped;
      continue;
    }
    ++checked;
    cs_active += slack > 0;
    (std::abs(ell0) > P11 ? cx_ell : cx_P11) += 1;
    const auto f = [&](const auto& v) {
      using S = std::decay_t<decltype(v[0])>;
      const T2sBoundT<S> b = t2s_ultimate_bound(v[0], v[1], v[2], c.vartheta, v[3], v[4], v[5]);
      return std::vector<S>{b.delta, b.c_s, b.c_x, b.rho, b.V_b, b.z2_bound, b.z1_bound};
    };
    // The largest intermediates: (c_x + g)², 4a1(c_s + g), V_b·P11, a1² (det P).
    const T2sBoundT<double> bd = t2s_ultimate_bound(c.a1, c.a2, c.k, c.vartheta, P11, r0, g);
    const double mag = std::max({(bd.c_x + g) * (bd.c_x + g), 4 * c.a1 * (bd.c_s + g), bd.V_b * P11, c.a1 * c.a1});
    check_derivatives(f, {c.a1, c.a2, c.k, P11, r0, g}, mag, "bound #" + std::to_string(checked), worst);
    if (HasFatalFailure()) return;
  }
  EXPECT_GE(cs_active, 10);
  EXPECT_GE(cx_ell, 10);
  EXPECT_GE(cx_P11, 10);
  RecordProperty("worst_fraction_of_fd_tolerance", std::to_string(worst));
  RecordProperty("skipped_near_branch", skipped);
  RecordProperty("cs_active_cx_ell_cx_P11",
                 std::to_string(cs_active) + "/" + std::to_string(cx_ell) + "/" + std::to_string(cx_P11));
}

}  // namespace
}  // namespace quadcert::proofs::smooth
