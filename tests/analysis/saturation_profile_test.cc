// Saturation profile at full rate (analysis/saturation_profile.h).
#include "analysis/saturation_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "analysis/metrics.h"

namespace quadcert::analysis {
namespace {

using controllers::ClosedLoopParams;
using controllers::SimulationParams;

// A loop whose commanded torque is known in closed form: the plant ignores the torque
// (effectiveness k = 0) and rests at x = 0, the NDI law (C2 = C4 ≈ 0, no λ) tracks
// φd = a sin(ωt). From (14) and (16) with e1 = −φd, ė1 = −φ̇d:
//   u_p / J_x = ẍ1d + (C1 + C3) ẋ1d + C1 C3 x1d = a [(C1C3 − ω²) sin ωt + (C1+C3) ω cos ωt],
// a sinusoid U sin(ωt + ϕ). With u_max = U/2 the channel saturates while |sin(ωt + ϕ)| > 1/2:
// on θ = ωt + ϕ ∈ (mπ + π/6, mπ + 5π/6), episodes of length (2π/3)/ω.
struct KnownLoop {
  ClosedLoopParams p;
  double omega, phase, U;
};
KnownLoop known_loop() {
  KnownLoop k;
  auto& p = k.p;
  p.controller = controllers::ControllerKind::kNdi;
  p.dhat = controllers::DisturbanceEstimate::kZero;
  p.gains.C2 = Vec3d::Constant(1e-12);
  p.gains.C4 = Vec3d::Constant(1e-12);
  p.perturbation.effectiveness = Vec3d::Zero();
  p.initial.x1 = Vec3d::Zero();
  k.omega = 2.0;
  const double a = 0.1;
  p.reference.channel[0] = {model::ReferenceKind::kSinusoid, a, k.omega, 0.0, 0.0, 0, 0, 0, 1};
  p.reference.channel[1] = {model::ReferenceKind::kConstant, 0, 0, 0, 0.0, 0, 0, 0, 1};
  p.reference.channel[2] = p.reference.channel[1];
  const double C1 = p.gains.C1[0], C3 = p.gains.C3[0], J = p.plant.J[0];
  const double s = C1 * C3 - k.omega * k.omega, c = (C1 + C3) * k.omega;
  k.U = J * a * std::hypot(s, c);
  k.phase = std::atan2(c, s);
  p.plant.u_max = Vec3d(k.U / 2, 1.0, 1.0);
  return k;
}

TEST(SaturationProfile, MatchesTheClosedFormPatternOfASinusoidalTorque) {
  const KnownLoop k = known_loop();
  SimulationParams s;
  s.horizon = 10.0;
  s.output_dt = 0.0;
  s.integrator.max_step = 1e-3;
  const auto run = saturation_profile(k.p, s);
  ASSERT_TRUE(run.ok) << run.message;
  // the exact intervals within [0, T]
  const double pi = std::numbers::pi, T = s.horizon, w = k.omega;
  std::vector<std::pair<double, double>> ep;
  for (int m = -2; m < 20; ++m) {
    const double a = std::max(0.0, (m * pi + pi / 6 - k.phase) / w), b = std::min(T, (m * pi + 5 * pi / 6 - k.phase) / w);
    if (b > a) ep.push_back({a, b});
  }
  ASSERT_GE(ep.size(), 5u);
  double total = 0, longest = 0;
  for (auto [a, b] : ep) {
    total += b - a;
    longest = std::max(longest, b - a);
  }
  const auto& c = run.profile.channel[0];
  // crossings from linear interpolation of |u| − u_max over steps h = 1e-3 s: error ~ h²·|g''|/|g'|
  // ≈ 1e-6·ω·tan(π/6)… ≲ 1e-5 s per crossing
  const double kCrossTol = 1e-5;
  constexpr double kSampledPeakTol = 1e-6;  // the peak between steps is missed by ≤ ω²h²/8·2
  EXPECT_NEAR(c.peak_u_ratio, 2.0, kSampledPeakTol);
  EXPECT_EQ(c.episodes, static_cast<int>(ep.size()));
  EXPECT_NEAR(c.first_entry, ep.front().first, kCrossTol);
  EXPECT_NEAR(c.time_to_leave, ep.front().second - ep.front().first, 2 * kCrossTol);
  EXPECT_NEAR(c.longest_episode, longest, 2 * kCrossTol);
  EXPECT_NEAR(c.time_saturated, total, 2 * kCrossTol * static_cast<double>(ep.size()));
  EXPECT_EQ(c.saturated_at_end, ep.back().second >= T);
  EXPECT_EQ(c.peak_lambda1, 0.0);  // NDI has no auxiliary system
  // the other channels never saturate (u = 0 there)
  EXPECT_EQ(run.profile.channel[1].episodes, 0);
  EXPECT_TRUE(std::isnan(run.profile.channel[1].first_entry));
  EXPECT_EQ(run.profile.channel[1].time_saturated, 0.0);
}

TEST(SaturationProfile, IndependentOfTheOutputGrid) {
  ClosedLoopParams p;
  p.disturbance.kind = model::DisturbanceKind::kTable1;  // Scenario 2, FDOACM, with tighter limits
  p.plant.u_max = Vec3d::Constant(0.05);                  // so that it saturates
  SimulationParams s;
  s.horizon = 10.0;
  s.output_dt = 1e-4;
  const auto ref = saturation_profile(p, s);
  ASSERT_TRUE(ref.ok);
  ASSERT_GT(ref.profile.channel[2].episodes, 0);
  std::vector<double> grid_time_saturated;
  for (double dt : {1e-3, 1e-2, 0.1, 0.5, 0.0}) {
    s.output_dt = dt;
    const auto r = saturation_profile(p, s);
    for (int j = 0; j < 3; ++j) {
      const auto& a = ref.profile.channel[static_cast<std::size_t>(j)];
      const auto& b = r.profile.channel[static_cast<std::size_t>(j)];
      EXPECT_EQ(a.peak_u_ratio, b.peak_u_ratio) << dt;
      EXPECT_EQ(a.time_saturated, b.time_saturated) << dt;
      EXPECT_EQ(a.episodes, b.episodes) << dt;
      EXPECT_EQ(a.longest_episode, b.longest_episode) << dt;
      EXPECT_EQ(a.time_to_leave, b.time_to_leave) << dt;
      EXPECT_EQ(a.peak_lambda2, b.peak_lambda2) << dt;
    }
    EXPECT_EQ(ref.profile.samples, r.profile.samples);
    if (dt > 0) {
      const auto res = controllers::simulate(p, s);
      grid_time_saturated.push_back(compute_metrics(res.records, p, MetricsParams{}).channel[2].time_saturated);
    }
  }
  // the output-grid measure (summary.json) moves with the grid, which is why the profile exists
  EXPECT_NE(grid_time_saturated.front(), grid_time_saturated.back());
}

}  // namespace
}  // namespace quadcert::analysis
