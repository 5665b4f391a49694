// analysis/worst_case_global.h: the trapezoid family lies in the class and reaches the rate limit;
// on a toy objective with a global optimum hidden behind a local one, the global stage finds the
// global one although it starts on the local one.
//
// The toy (known solution by construction): E(z) = Σ_k h_k exp(−‖z − z_k‖² / (2 s²)) with bumps at
// two triangle waves, z_loc at phase 0 (h = 0.6, the start x0) and z_glob at phase 0.4 (h = 1.0,
// between the grid phases 6/16 and 7/16). A local method from x0 climbs the local bump (its
// neighbours within half a grid cell are lower); the grid sees the global bump's basin at 6/16
// (‖z(6/16) − z_glob‖ ≈ 13 rad/s², value ≈ 0.7 > 0.6 with s = 15) and Nelder–Mead refines to 0.4.
// The SLP is not run on the toy (it needs the simulated loop); the stand-in local method is
// Nelder–Mead alone from x0, which the test shows stays on the local bump.
// Tolerances: the phase to 0.01 (a twentieth of the bump's width in phase), the value to 0.98.
#include "analysis/worst_case_global.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/nelder_mead.h"

namespace quadcert::analysis {
namespace {

DisturbanceClass make_class() {
  DisturbanceClassParams p;  // the default: 50 knots, D = 10, ϑ = 2π
  return DisturbanceClass(p, 0.0, 10.0, 10.0 / 49.0 / 200.0);
}

TEST(GlobalStage, TrapezoidMembersAreInTheClass) {
  const DisturbanceClass cls = make_class();
  for (int pattern = 0; pattern < 8; ++pattern)
    for (double a : {0.05, 0.5, 1.0})
      for (double eta : {0.0, 0.7, 4.0})
        for (double phase : {0.0, 0.33, 0.9}) {
          const Eigen::VectorXd z = trapezoid_member(cls, pattern, a, eta, phase);
          EXPECT_LE(cls.max_violation(z), 1e-12) << pattern << " " << a << " " << eta << " " << phase;
          EXPECT_LE(z.cwiseAbs().maxCoeff(), a * 10.0 + 1e-12);
        }
  // a full-amplitude triangle moves at the rate limit between knots away from its corners
  const Eigen::VectorXd z = trapezoid_member(cls, 0, 1.0, 0.0, 0.1);
  double fastest = 0;
  for (int i = 0; i + 1 < cls.knots(); ++i) fastest = std::max(fastest, std::abs(z[i + 1] - z[i]) / cls.knot_spacing());
  constexpr double kRateRoundoffTol = 1e-9;  // knot differences <= 10 over a spacing of 0.2: round-off
  EXPECT_NEAR(fastest, 2 * M_PI, kRateRoundoffTol);
}

TEST(GlobalStage, FindsTheGlobalOptimumHiddenBehindALocalOne) {
  const DisturbanceClass cls = make_class();
  const Eigen::VectorXd z_loc = trapezoid_member(cls, 0, 1.0, 0.0, 0.0), z_glob = trapezoid_member(cls, 0, 1.0, 0.0, 0.4);
  const double s = 15.0;
  long calls = 0;
  auto E = [&](const Eigen::VectorXd& z) {
    ++calls;
    return 0.6 * std::exp(-(z - z_loc).squaredNorm() / (2 * s * s)) + 1.0 * std::exp(-(z - z_glob).squaredNorm() / (2 * s * s));
  };
  // the start is a local maximum: half a grid cell either side is lower
  const double e0 = E(z_loc);
  EXPECT_GT(e0, E(trapezoid_member(cls, 0, 1.0, 0.0, 1.0 / 32)));
  EXPECT_GT(e0, E(trapezoid_member(cls, 0, 1.0, 0.0, 1.0 - 1.0 / 32)));
  EXPECT_LT(e0, 0.7);
  // a local method alone — Nelder–Mead from x0 with the same budget, no grid — stays on the local bump
  {
    NelderMeadParams nm;
    nm.max_evals = 80;
    nm.initial_step = 1.0 / 32.0;
    auto f = [&](const std::vector<double>& y) {
      return -E(trapezoid_member(cls, 0, std::clamp(y[0], 0.05, 1.0), std::clamp(4 * y[1], 0.0, 4.0), y[2] - std::floor(y[2])));
    };
    const auto local = nelder_mead(f, {1.0, 0.0, 0.0}, nm);
    EXPECT_LT(-local.f, 0.7) << "the local method found the global bump: the toy does not test the grid";
  }
  calls = 0;
  GlobalStageParams p;  // x0 = (1, 0, 0): the local bump
  const GlobalStageResult r = global_stage(E, cls, +1.0, p);
  EXPECT_GT(r.best, 0.98);
  constexpr double kPhaseTol = 0.01;  // a sixth of the phase grid's cell 1/16: Nelder–Mead refines it
  EXPECT_NEAR(r.x[2], 0.4, kPhaseTol);
  EXPECT_EQ(r.evaluations, calls);
  EXPECT_LE(r.evaluations, p.max_evals + 1);  // Nelder–Mead may finish its last step
  EXPECT_LE(cls.max_violation(r.z), 1e-12);
  // minimising (sense −1) goes the other way: far from both bumps
  EXPECT_LT(global_stage(E, cls, -1.0, p).best, 0.05);
}

}  // namespace
}  // namespace quadcert::analysis
