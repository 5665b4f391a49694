// Sampled ROA estimate on systems with known basins: the cubic (basin (−1, 1)), the
// reversed-time Van der Pol oscillator (basin = inside the limit cycle, reference area from
// scripts/vdp_limit_cycle_area.py in tests/data/roa/vdp_area.txt) and the saturated loop with the
// invariant ellipse |Tx| < 2.
#include "analysis/roa_sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <string>

#include "roa_test_systems.h"

namespace quadcert::analysis::roa {
namespace {

// The sampled area's error is a boundary strip of about one design spacing (see the tests): 1 %.
constexpr double kBoundaryStripRelTol = 0.01;

double read_reference(const std::string& key) {
  std::ifstream in(std::string(QUADCERT_SOURCE_DIR) + "/tests/data/roa/vdp_area.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    std::string k;
    double v;
    if (is >> k >> v && k == key) return v;
  }
  ADD_FAILURE() << "no " << key << " in vdp_area.txt";
  return std::nan("");
}

TEST(RoaSampling, SobolDesignIsStratifiedAndSeeded) {
  // For N = 2^m the Sobol points are a (0, m, 1)-net in each coordinate: every interval
  // [k/N, (k+1)/N) holds exactly one point; a digital shift (XOR) permutes those intervals, so the
  // scrambled design keeps the property.
  const int m = 10, n = 1 << m, dim = 3;
  const auto a = sobol_design(n, dim, 7);
  for (int j = 0; j < dim; ++j) {
    std::set<int> cells;
    for (int i = 0; i < n; ++i) {
      const double u = a[static_cast<std::size_t>(i * dim + j)];
      ASSERT_GT(u, 0.0);
      ASSERT_LT(u, 1.0);
      cells.insert(static_cast<int>(u * n));
    }
    EXPECT_EQ(static_cast<int>(cells.size()), n) << "coordinate " << j;
  }
  EXPECT_EQ(a, sobol_design(n, dim, 7));
  const auto b = sobol_design(n, dim, 8);
  EXPECT_NE(a, b);
  // a prefix of a longer design is the shorter design
  const auto c = sobol_design(2 * n, dim, 7);
  EXPECT_TRUE(std::equal(a.begin(), a.end(), c.begin()));
}

TEST(RoaSampling, CubicBasinIsMinusOneToOne) {
  const testing::Cubic sys;
  SampledParams p;
  p.samples = 1024;
  const SampledResult r = sample_box(sys, {-2.0}, {2.0}, p);
  // (0, m, 1)-net: the count in any interval differs from N·length by at most 2 (one point per
  // end), so |measure − 2| <= 4·2/N.
  EXPECT_NEAR(r.converged_measure, 2.0, 8.0 / p.samples);
  EXPECT_EQ(r.counts[static_cast<int>(Outcome::kConverged)] + r.counts[static_cast<int>(Outcome::kDiverged)], 1024);
  ASSERT_FALSE(r.outcome.empty());
  for (std::size_t i = 0; i < r.outcome.size(); ++i)
    EXPECT_EQ(r.outcome[i] == Outcome::kConverged, std::fabs(r.points[i]) < 1.0) << r.points[i];
}

TEST(RoaSampling, ReversedVanDerPolAreaMatchesTheLimitCycleReference) {
  const double reference = read_reference("area");
  constexpr double kTwoDecimalsTol = 0.01;  // the file's 13.7222… to two decimals: the file was read
  ASSERT_NEAR(reference, 13.72, kTwoDecimalsTol);
  const testing::ReversedVanDerPol sys;
  SampledParams p;
  p.samples = 1 << 14;
  p.jobs = 2;
  p.trajectory.horizon = 60.0;
  const SampledResult r = sample_box(sys, {-3.0, -3.5}, {3.0, 3.5}, p);
  // Tolerance 1 % of the area: with spacing h = sqrt(42/N) ≈ 0.05 and perimeter ≈ 15, about 300
  // design points lie within h of the cycle; their ±h²/2 errors with random signs give an error
  // of order 0.02 (0.15 %), so 1 % is about six of those.
  EXPECT_NEAR(r.converged_measure, reference, kBoundaryStripRelTol * reference);
  std::printf("reversed Van der Pol: sampled area %.5f, reference %.10f, iid s.e. %.4f\n", r.converged_measure, reference,
              r.iid_standard_error);
  EXPECT_EQ(r.counts[static_cast<int>(Outcome::kUndecided)], 0);
  EXPECT_EQ(r.counts[static_cast<int>(Outcome::kSingular)], 0);
  EXPECT_GT(r.iid_standard_error, 0.0);
}

TEST(RoaSampling, SaturatedLoopBasinIsTheInvariantEllipse) {
  const testing::SaturatedEllipse sys;
  SampledParams p;
  p.samples = 1 << 13;
  p.trajectory.horizon = 40.0;
  const SampledResult r = sample_box(sys, {-3.0, -1.5}, {3.0, 1.5}, p);
  const double area = 4.0 * std::numbers::pi / sys.det();
  // same boundary-strip argument as for Van der Pol (h ≈ 0.047, perimeter ≈ 10): 1 %
  EXPECT_NEAR(r.converged_measure, area, kBoundaryStripRelTol * area);
  std::printf("saturated loop: sampled area %.5f, exact 4π/det T = %.5f\n", r.converged_measure, area);
  ASSERT_FALSE(r.outcome.empty());
  for (std::size_t i = 0; i < r.outcome.size(); ++i) {
    const double v = sys.v(r.points[2 * i], r.points[2 * i + 1]);
    if (v < 4.0 - 1e-6) {
      EXPECT_EQ(r.outcome[i], Outcome::kConverged) << v;
    } else if (v > 4.0 + 1e-6) {
      EXPECT_EQ(r.outcome[i], Outcome::kDiverged) << v;
    }
  }
}

// ẋ = x with the chart edge at x = 1 (singular beyond it): a start in (1, 2] is singular at its
// start, a start in (0, 1] grows and becomes singular later, a start below 0 diverges. Starts
// outside the chart (for the quadrotor: past θ = π/2) are counted apart from later singular runs.
class GrowingToTheChartEdge final : public OdeSystem {
 public:
  int dim() const override { return 1; }
  void rhs(double, const double* x, const double*, double* dx) const override { dx[0] = x[0]; }
  bool converged(double, const double* x) const override { return std::fabs(x[0]) < 1e-9; }
  double divergence_bound() const override { return 10.0; }
  bool singular(double, const double* x) const override { return x[0] > 1.0; }
};

TEST(RoaSampling, SingularRunsThatStartOutsideTheChartAreCountedApart) {
  const GrowingToTheChartEdge sys;
  SampledParams p;
  p.samples = 256;
  p.trajectory.horizon = 30.0;
  const SampledResult r = sample_box(sys, {-0.5}, {2.0}, p);
  long at_start = 0, later = 0;
  for (std::size_t i = 0; i < r.outcome.size(); ++i) {
    if (r.points[i] > 1.0) ++at_start;
    if (r.points[i] > 0.0 && r.points[i] <= 1.0) ++later;
    if (r.points[i] > 0.0) {
      EXPECT_EQ(r.outcome[i], Outcome::kSingular) << r.points[i];
    }
  }
  ASSERT_GT(at_start, 0);
  ASSERT_GT(later, 0);
  EXPECT_EQ(r.counts[static_cast<int>(Outcome::kSingular)], at_start + later);
  EXPECT_EQ(r.singular_at_start, at_start);
}

TEST(RoaSampling, SliceFixesTheOtherCoordinates) {
  // slice (y, x) of the cubic × stable system: basin |x| < 1 whatever y
  const testing::CubicTimesStable sys;
  Slice s;
  s.name = "y_x";
  s.axis = {1, 0};
  s.lo = {-1.0, -2.0};
  s.hi = {1.0, 2.0};
  s.base = {0.0, 0.0};
  SampledParams p;
  p.samples = 2048;
  const SampledResult r = sample_slice(sys, s, p);
  ASSERT_EQ(r.dim, 2);
  EXPECT_DOUBLE_EQ(r.box_measure, 8.0);
  ASSERT_FALSE(r.outcome.empty());
  for (std::size_t i = 0; i < r.outcome.size(); ++i)
    EXPECT_EQ(r.outcome[i] == Outcome::kConverged, std::fabs(r.points[2 * i + 1]) < 1.0);
  // (0, m, 1)-net in the x coordinate: |fraction − 1/2| <= 2/N
  EXPECT_NEAR(r.converged_measure, 4.0, 8.0 * 2.0 / p.samples);
}

TEST(RoaSampling, ResultsDoNotDependOnJobs) {
  const testing::ReversedVanDerPol sys;
  SampledParams p;
  p.samples = 3000;  // not a multiple of the chunk size
  p.seed = 11;
  p.jobs = 1;
  const SampledResult a = sample_box(sys, {-3.0, -3.5}, {3.0, 3.5}, p);
  p.jobs = 2;
  const SampledResult b = sample_box(sys, {-3.0, -3.5}, {3.0, 3.5}, p);
  p.jobs = 5;
  const SampledResult c = sample_box(sys, {-3.0, -3.5}, {3.0, 3.5}, p);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.outcome, c.outcome);
  EXPECT_EQ(a.rhs_evals, b.rhs_evals);
  for (std::size_t i = 0; i < a.t_converge.size(); ++i) {
    if (std::isnan(a.t_converge[i])) {
      EXPECT_TRUE(std::isnan(b.t_converge[i]));
    } else {
      EXPECT_EQ(a.t_converge[i], b.t_converge[i]);  // bitwise
      EXPECT_EQ(a.t_converge[i], c.t_converge[i]);
    }
  }
}

TEST(RoaSampling, BadInputListsEveryProblem) {
  const testing::ReversedVanDerPol sys;
  SampledParams p;
  p.samples = 0;
  p.jobs = 0;
  try {
    sample_box(sys, {1.0, 0.0}, {0.0, 0.0}, p);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 4u) << e.what();  // samples, jobs, hi[0] <= lo[0], hi[1] <= lo[1]
  }
  Slice s;
  s.name = "bad";
  s.axis = {0, 7};
  s.lo = {1.0, 0.0};
  s.hi = {0.0, 1.0};
  s.base = {0.0};
  const Problems pr = s.validate(2, "roa.slices.bad");
  EXPECT_EQ(pr.size(), 3u);  // axis[1] out of range, hi[0] <= lo[0], base size
}

}  // namespace
}  // namespace quadcert::analysis::roa
