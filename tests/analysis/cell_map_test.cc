// Sparse Markov-chain analysis on hand-made chains with known answers, and cell mapping of the
// cubic × stable system (basin |x| < 1).
#include "analysis/cell_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "roa_test_systems.h"

namespace quadcert::analysis::roa {
namespace {

// The basin test leaves the cells within 0.05 of x = ±1 open; its band has area 2 · 0.1 · 2 = 0.4.
constexpr double kOpenBandHalfWidth = 0.05;
constexpr double kOpenBandArea = 0.4;

TEST(CellMapChain, GamblersRuinCaptureProbabilities) {
  // states 0..N, step +1 with probability p, −1 with q = 1 − p; 0 and N absorbing; target N.
  // P(reach N from i) = (1 − (q/p)^i) / (1 − (q/p)^N)   (Feller, vol. I, XIV.2)
  const int N = 10;
  const double p = 0.4, q = 0.6;
  std::vector<Transition> t;
  t.push_back({0, 0, 1.0});
  for (int i = 1; i < N; ++i) {
    t.push_back({i, i + 1, p});
    t.push_back({i, i - 1, q});
  }
  std::vector<char> target(N + 1, 0);
  target[N] = 1;
  constexpr double kLuSolveTol = 1e-12;  // a direct sparse LU solve of an 11-state chain: round-off
  const ChainAnalysis c = analyse_chain(N + 1, t, target, true);
  EXPECT_EQ(c.closed_components, 2);  // {0} and {N}
  EXPECT_EQ(c.target_components, 1);
  EXPECT_EQ(c.components, 3);         // {0}, {1..N−1}, {N}
  for (int i = 0; i <= N; ++i) {
    const double exact = (1 - std::pow(q / p, i)) / (1 - std::pow(q / p, N));
    EXPECT_NEAR(c.capture[static_cast<std::size_t>(i)], exact, kLuSolveTol) << i;
    EXPECT_EQ(c.reaches_target[static_cast<std::size_t>(i)], i > 0);
  }
}

TEST(CellMapChain, ClosedCycleIsAnotherAttractor) {
  // 0 → 1 or 2 (½ each); 1 ↔ 3 a closed 2-cycle (a periodic attractor); 2 the target; 4 → 0 or 3
  std::vector<Transition> t = {{0, 1, 0.5}, {0, 2, 0.5}, {1, 3, 1.0}, {3, 1, 1.0}, {2, 0, 1.0}, {4, 0, 0.5}, {4, 3, 0.5}};
  const std::vector<char> target = {0, 0, 1, 0, 0};  // 2 → 0 is dropped: targets are absorbing
  constexpr double kDyadicTol = 1e-15;  // ½ and ¼ from products of ½: exact but for an ulp of the solve
  const ChainAnalysis c = analyse_chain(5, t, target, true);
  EXPECT_EQ(c.closed_components, 2);
  EXPECT_EQ(c.component[1], c.component[3]);
  EXPECT_TRUE(c.closed[static_cast<std::size_t>(c.component[1])]);
  EXPECT_FALSE(c.closed[static_cast<std::size_t>(c.component[0])]);
  EXPECT_NEAR(c.capture[0], 0.5, kDyadicTol);
  EXPECT_NEAR(c.capture[4], 0.25, kDyadicTol);
  EXPECT_EQ(c.capture[1], 0.0);
  EXPECT_EQ(c.capture[2], 1.0);
  const std::vector<char> reach = {1, 0, 1, 0, 1};
  EXPECT_EQ(c.reaches_target, reach);
}

Slice cubic_slice() {
  Slice s;
  s.name = "x_y";
  s.axis = {0, 1};
  s.lo = {-2.0, -1.0};
  s.hi = {2.0, 1.0};
  s.base = {0.0, 0.0};
  return s;
}

double centre_x(const CellMapResult& r, int c) {
  return r.slice.lo[0] + (c % r.nx + 0.5) * (r.slice.hi[0] - r.slice.lo[0]) / r.nx;
}

TEST(CellMap, SimpleCellMappingFindsTheCubicBasin) {
  const testing::CubicTimesStable sys;
  CellMapParams p;  // 200 × 200
  p.tau = 1.0;
  p.jobs = 2;
  const CellMapResult r = cell_map(sys, cubic_slice(), p);
  ASSERT_EQ(r.image.size(), 40000u);
  EXPECT_TRUE(r.message.empty());
  EXPECT_GT(r.target_cells, 0);
  int wrong = 0;
  for (int c = 0; c < 40000; ++c) {
    const double x = std::fabs(centre_x(r, c));
    const bool in = r.scm.reaches_target[static_cast<std::size_t>(c)];
    if ((x < 0.95 && !in) || (x > 1.05 && in)) ++wrong;
  }
  EXPECT_EQ(wrong, 0);
  // the cells within 0.05 of x = ±1 (area 2 · 0.1 · 2 = 0.4) are the only ones the test leaves open
  EXPECT_NEAR(r.scm_basin_area, 4.0, kOpenBandArea);
  // any other attractor (a closed class that is neither the target nor the escape) must be a
  // discretisation artefact at an equilibrium: the unstable ones x = ±1 (cells that map onto
  // themselves) — never elsewhere
  const int sink_comp = r.scm.component[40000];
  int artefact_cells = 0;
  for (int c = 0; c < 40000; ++c) {
    const int b = r.scm.component[static_cast<std::size_t>(c)];
    if (r.scm.closed[static_cast<std::size_t>(b)] && b != sink_comp && !r.target[static_cast<std::size_t>(c)] &&
        !r.scm.reaches_target[static_cast<std::size_t>(c)]) {
      ++artefact_cells;
      EXPECT_NEAR(std::fabs(centre_x(r, c)), 1.0, kOpenBandHalfWidth) << c;
    }
  }
  std::printf("SCM basin area %.4f (exact 4), other attractors %d (%d cells)\n", r.scm_basin_area,
              r.scm_other_attractors, artefact_cells);
  // jobs do not change the map
  p.jobs = 1;
  const CellMapResult s = cell_map(sys, cubic_slice(), p);
  EXPECT_EQ(r.image, s.image);
  EXPECT_EQ(r.scm.reaches_target, s.scm.reaches_target);
}

TEST(CellMap, GeneralisedCellMappingCaptureProbabilities) {
  // ẋ = −x + x³ + w, |w| <= 0.02: the unstable equilibria move by at most 0.01 from ±1, the stable
  // one stays inside the target disk. Capture is sure well inside, impossible well outside.
  // capture is left free on 0.9 < |x| < 1.1 (area 0.8); its total there may be off by half of that
  constexpr double kGcmOpenBandTol = 0.4;
  const testing::CubicTimesStable sys;
  CellMapParams p;
  p.nx = 100;
  p.ny = 50;
  p.tau = 1.0;
  p.gcm_samples = 8;
  p.gcm_amplitude = 0.02;
  p.jobs = 2;
  const CellMapResult r = cell_map(sys, cubic_slice(), p);
  ASSERT_TRUE(r.has_gcm);
  int strictly_between = 0;
  for (int c = 0; c < p.nx * p.ny; ++c) {
    const double x = std::fabs(centre_x(r, c)), v = r.gcm.capture[static_cast<std::size_t>(c)];
    ASSERT_GE(v, -1e-12);
    ASSERT_LE(v, 1 + 1e-12);
    if (x < 0.9) {
      EXPECT_GE(v, 0.99) << x;
    }
    if (x > 1.1) {
      EXPECT_LE(v, 0.01) << x;
    }
    strictly_between += v > 1e-6 && v < 1 - 1e-6;
  }
  EXPECT_GT(strictly_between, 0);
  EXPECT_NEAR(r.gcm_capture_area, 4.0, kGcmOpenBandTol);
  EXPECT_LE(r.gcm_sure_area, r.gcm_capture_area);
  EXPECT_GT(r.gcm_nonzeros, p.nx * p.ny);  // cells with more than one image
  std::printf("GCM capture area %.4f (exact 4 for w = 0), sure area %.4f\n", r.gcm_capture_area, r.gcm_sure_area);
  p.jobs = 1;
  const CellMapResult s = cell_map(sys, cubic_slice(), p);
  EXPECT_EQ(r.gcm.capture, s.gcm.capture);  // bitwise: same streams, same matrix, same solve
}

TEST(CellMap, NoTargetCellIsReported) {
  const testing::CubicTimesStable sys;
  Slice s = cubic_slice();
  s.axis = {0, 1};
  s.lo = {0.5, 0.5};  // the target disk |(x, y)| < 0.05 is outside this box
  CellMapParams p;
  p.nx = 10;
  p.ny = 10;
  const CellMapResult r = cell_map(sys, s, p);
  EXPECT_EQ(r.target_cells, 0);
  EXPECT_EQ(r.scm_basin_area, 0.0);
  EXPECT_FALSE(r.message.empty());
}

// Simple cell mapping of the reversed Van der Pol with the tests' own target (|x| <
// 0.01, one target cell on a coarse grid) finds a tiny fraction of the true basin and spurious
// attractors without a word. The result says so: a target of one cell and the spurious closed
// classes are warnings; with a target wider than a cell and τ = 0.5 s neither target warning is
// given.
TEST(CellMap, ATargetSmallerThanACellAndSpuriousAttractorsAreWarnings) {
  const testing::ReversedVanDerPol sys;
  Slice s;
  s.name = "vdp";
  s.axis = {0, 1};
  s.lo = {-3.0, -3.0};
  s.hi = {3.0, 3.0};
  s.base = {0.0, 0.0};
  CellMapParams p;
  p.nx = 41;  // odd: the origin is a cell centre, the only one within 0.01 of it
  p.ny = 41;
  p.tau = 0.1;
  const CellMapResult r = cell_map(sys, s, p);
  ASSERT_EQ(r.target_cells, 1);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("the target set covers a single cell"), std::string::npos) << r.warnings[0];
  EXPECT_GT(r.scm_other_attractors, 0);  // measured: 120 closed classes, basin 0.02 of the true ~10
  bool said = false;
  for (const auto& w : r.warnings) said = said || w.find("spurious attractors") != std::string::npos;
  EXPECT_TRUE(said);
  std::printf("tiny target: basin %.4f of the true ~10.3, %d other attractors\n", r.scm_basin_area, r.scm_other_attractors);

  // a target of radius 0.3 (several cells) and τ = 0.5 s: no target warning
  class WideTarget final : public OdeSystem {
   public:
    int dim() const override { return 2; }
    void rhs(double t, const double* x, const double* w, double* dx) const override { vdp_.rhs(t, x, w, dx); }
    bool converged(double, const double* x) const override { return std::hypot(x[0], x[1]) < 0.3; }
    double divergence_bound() const override { return 20.0; }

   private:
    testing::ReversedVanDerPol vdp_;
  } wide;
  p.tau = 0.5;
  const CellMapResult w = cell_map(wide, s, p);
  EXPECT_GT(w.target_cells, 1);
  for (const auto& m : w.warnings) EXPECT_EQ(m.find("single cell"), std::string::npos) << m;
  EXPECT_EQ(w.scm_other_attractors == 0, w.warnings.empty());
}

TEST(CellMap, BadParametersListEveryProblem) {
  CellMapParams p;
  p.nx = 1;
  p.tau = 0;
  p.gcm_samples = -1;
  EXPECT_EQ(p.validate().size(), 3u);
}

}  // namespace
}  // namespace quadcert::analysis::roa
