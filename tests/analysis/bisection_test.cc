// Scan + bisection for the edge of a pass/fail spec (analysis/bisection.h).
#include "analysis/bisection.h"

#include "common/wire.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace quadcert::analysis {
namespace {

// First-order loop with saturation, ẋ = sat(−k x) + d, x(0) = 0, constant d >= 0, in closed
// form: while k x < u_max, x = (d/k)(1 − e^{−kt}); if d > u_max the torque saturates at
// t_1 = −ln(1 − u_max/d)/k and then x = u_max/k + (d − u_max)(t − t_1) grows without bound.
// A constant disturbance is rejected iff |d| <= u_max (the analytic margin).
double first_order_x(double d, double k, double u_max, double t) {
  if (d <= u_max) return d / k * (1 - std::exp(-k * t));
  const double t1 = -std::log(1 - u_max / d) / k;
  if (t <= t1) return d / k * (1 - std::exp(-k * t));
  return u_max / k + (d - u_max) * (t - t1);
}

TEST(Bisection, FirstOrderSaturatedLoopDisturbanceMarginIsUmax) {
  const double k = 2.0, u_max = 0.7, d0 = 0.2, T = 1e7;
  // spec: |x(T)| <= 2 u_max / k. Just above the edge, d = u_max(1 + ε) reaches it after
  // ~(u_max/k)/(ε u_max) s, so with T = 1e7 s the finite-horizon edge is within 1e-7 of u_max.
  const Evaluator f = [&](double s) {
    const double x = first_order_x(s * d0, k, u_max, T);
    return Evaluation{x <= 2 * u_max / k, x / (2 * u_max / k), x <= 2 * u_max / k ? "" : "error grows"};
  };
  BisectionParams p;
  p.start = 1.0;
  p.limit = 20.0;
  p.rtol = 1e-4;
  const EdgeResult r = find_edge(f, p);
  ASSERT_EQ(r.status, EdgeStatus::kFound) << r.message;
  const double analytic = u_max / d0;  // 3.5
  EXPECT_LE(r.passing, analytic * (1 + 1e-7));
  EXPECT_GE(r.failing, analytic * (1 - 1e-7));
  EXPECT_LE(r.failing - r.passing, p.rtol * r.passing);
  EXPECT_NEAR(r.value, analytic, p.rtol * analytic);
  EXPECT_EQ(r.evaluations, static_cast<int>(r.scan.size() + r.bisection.size()));
  EXPECT_EQ(r.scan.size(), 17u);
}

TEST(Bisection, NonMonotoneSpecReportsTheFirstFailingScale) {
  // passes on [0, 2) and again on [3, 5): a bisection over [1, 10] could land on 5
  const Evaluator f = [](double v) {
    const bool ok = v < 2.0 || (v >= 3.0 && v < 5.0);
    return Evaluation{ok, ok ? 0.5 : 2.0, ok ? "" : "fails"};
  };
  BisectionParams p;
  p.start = 1.0;
  p.limit = 10.0;
  p.scan_points = 20;
  const EdgeResult r = find_edge(f, p);
  EXPECT_EQ(r.status, EdgeStatus::kNonMonotone);
  EXPECT_NEAR(r.value, 2.0, p.rtol * 2.0);
  EXPECT_LT(r.passing, 2.0);
  EXPECT_GE(r.failing, 2.0);
  ASSERT_FALSE(r.passes_again.empty());
  for (double v : r.passes_again) EXPECT_TRUE(v >= 3.0 && v < 5.0) << v;
  EXPECT_NE(r.message.find("non-monotone"), std::string::npos);
}

TEST(Bisection, DownwardScanFindsTheSmallestPassingValue) {
  const Evaluator f = [](double v) { return Evaluation{v >= 0.3, 0.3 / v, v >= 0.3 ? "" : "too small"}; };
  BisectionParams p;
  p.start = 1.0;
  p.limit = 0.01;
  const EdgeResult r = find_edge(f, p);
  ASSERT_EQ(r.status, EdgeStatus::kFound);
  EXPECT_GE(r.passing, 0.3);
  EXPECT_LT(r.failing, 0.3);
  EXPECT_LE(r.passing - r.failing, p.rtol * r.passing);
}

TEST(Bisection, GeometricScanFromZeroStartsAtFirst) {
  const Evaluator f = [](double v) { return Evaluation{v <= 0.0123, v / 0.0123, ""}; };
  BisectionParams p;
  p.start = 0.0;
  p.first = 1e-4;
  p.limit = 0.1;
  p.atol = 1e-6;
  p.rtol = 0;
  const auto grid = scan_grid(p);
  EXPECT_EQ(grid.front(), 0.0);
  EXPECT_DOUBLE_EQ(grid[1], 1e-4);
  EXPECT_EQ(grid.back(), 0.1);
  const EdgeResult r = find_edge(f, p);
  ASSERT_EQ(r.status, EdgeStatus::kFound);
  EXPECT_NEAR(r.value, 0.0123, p.atol);  // the bisection stops within its absolute tolerance
}

TEST(Bisection, StatusesWithoutAnEdge) {
  BisectionParams p;
  const EdgeResult none = find_edge([](double) { return Evaluation{true, 0.1, ""}; }, p);
  EXPECT_EQ(none.status, EdgeStatus::kNoEdge);
  EXPECT_EQ(none.value, p.limit);
  EXPECT_TRUE(none.bisection.empty());
  const EdgeResult nominal = find_edge([](double) { return Evaluation{false, 3.0, "diverged"}; }, p);
  EXPECT_EQ(nominal.status, EdgeStatus::kNominalFails);
  EXPECT_TRUE(std::isnan(nominal.value));
  EXPECT_NE(nominal.message.find("diverged"), std::string::npos);
}

TEST(Bisection, ResultDoesNotDependOnJobs) {
  std::atomic<int> calls{0};
  const Evaluator f = [&](double v) {
    ++calls;
    return Evaluation{std::sin(v) > -0.2, std::sin(v), ""};
  };
  BisectionParams p;
  p.limit = 30.0;
  const EdgeResult a = find_edge(f, p, 1), b = find_edge(f, p, 3);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.failing, b.failing);
  EXPECT_EQ(a.passes_again, b.passes_again);
  EXPECT_EQ(a.evaluations, b.evaluations);
  // with 3 jobs the scan runs in forked workers, whose copies of the counter this process never
  // sees; the bisection runs here
  EXPECT_EQ(calls.load(), a.evaluations + static_cast<int>(b.bisection.size()));
  ASSERT_EQ(a.scan.size(), b.scan.size());
  for (std::size_t i = 0; i < a.scan.size(); ++i) {
    EXPECT_EQ(a.scan[i].value, b.scan[i].value);
    EXPECT_EQ(a.scan[i].eval.metric, b.scan[i].eval.metric);  // bit for bit through the pipe
    EXPECT_EQ(a.scan[i].eval.pass, b.scan[i].eval.pass);
  }
}

// A metric with narrow failing spikes between scan points (the shape of Scenario 2's delay
// metric): m = 0.8 except on [1.795, 1.835] and [2.395, 2.425], where it is 1.1, and
// m = 1.2 from 3 on. A linear scan of step 1 sees only the edge at 3; the refinement of step
// h = 0.01 finds the first spike, reports the passes after it and bisects inside its grid step.
Evaluation spiky(double v) {
  const bool spike = (v >= 1.795 && v <= 1.835) || (v >= 2.395 && v <= 2.425);
  const double m = v >= 3.0 ? 1.2 : spike ? 1.1 : 0.8;
  return Evaluation{m <= 1.0, m, m <= 1.0 ? "" : "spike"};
}

// The coarse edge at 3 is bracketed to spiky_scan()'s atol = 1e-4; twice that bounds the bracket's end.
constexpr double kCoarseEdgeTol = 2e-4;

BisectionParams spiky_scan() {
  BisectionParams p;
  p.start = 0.0;
  p.limit = 5.0;
  p.scan_points = 5;  // 1, 2, 3, 4, 5
  p.spacing = ScanSpacing::kLinear;
  p.rtol = 0;
  p.atol = 1e-4;
  return p;
}

TEST(Bisection, RefinementFindsANarrowFirstFailureBetweenScanPoints) {
  BisectionParams p = spiky_scan();
  const EdgeResult coarse = find_edge(spiky, p);
  ASSERT_EQ(coarse.status, EdgeStatus::kFound) << coarse.message;
  EXPECT_NEAR(coarse.failing, 3.0, kCoarseEdgeTol);  // the coarse edge steps over both spikes

  p.resolution = 0.01;
  const EdgeResult r = find_edge(spiky, p);
  ASSERT_EQ(r.status, EdgeStatus::kNonMonotone) << r.message;
  // the first failure, to the bisection's absolute tolerance 1e-4 inside one grid step
  EXPECT_GE(r.failing, 1.795);
  EXPECT_LE(r.failing, 1.795 + 1e-4 + 1e-12);
  EXPECT_LT(r.passing, 1.795);
  EXPECT_GE(r.passing, 1.795 - 1e-4 - 1e-12);
  // every evaluated point before the first failure passes (the refinement's statement)
  for (const auto* v : {&r.scan, &r.refinement, &r.bisection})
    for (const ScanPoint& sp : *v)
      if (sp.value < r.failing) {
        EXPECT_TRUE(sp.eval.pass) << sp.value;
      }
  // the grid covers [0, 1] (metric 0.8 >= 1 − near) and [1, 2] up to its end, not [2, 3]:
  // the failing interval's grid is completed so that the passes after the spike are seen
  EXPECT_EQ(r.refinement.size(), 99u + 99u);
  EXPECT_EQ(r.resolution, 0.01);
  ASSERT_FALSE(r.passes_again.empty());
  constexpr double kGridPointTol = 1e-9;  // the grid point a + (b − a)·k/n is 1.84 but for round-off
  EXPECT_NEAR(r.passes_again.front(), 1.84, kGridPointTol);
  EXPECT_EQ(r.passes_again.back(), 2.0);  // the coarse point after the spike passes too
  EXPECT_TRUE(std::is_sorted(r.passes_again.begin(), r.passes_again.end()));
  EXPECT_NE(r.message.find("first failure searched on a grid of step 0.01"), std::string::npos) << r.message;
  EXPECT_EQ(r.evaluations, static_cast<int>(r.scan.size() + r.refinement.size() + r.bisection.size()));
}

TEST(Bisection, RefinementSkipsIntervalsFarFromTheSpecAndStopsAtItsGuard) {
  // near = 0.1: only intervals with an end metric >= 0.9 are refined — here only [2, 3], whose
  // far end fails: the spikes in [1, 2] (ends at 0.8) are not searched and the second spike at
  // 2.395 is the first failure found (what the statement in bisection.h says can happen).
  BisectionParams p = spiky_scan();
  p.resolution = 0.01;
  p.near = 0.1;
  const EdgeResult r = find_edge(spiky, p);
  EXPECT_EQ(r.refinement.size(), 99u);  // 2.01 … 2.99: the failing interval's whole grid
  EXPECT_GE(r.failing, 2.395);
  EXPECT_LE(r.failing, 2.395 + 1e-4 + 1e-12);
  EXPECT_EQ(r.status, EdgeStatus::kNonMonotone);  // 2.43 … 2.99 pass again

  // after_failure bounds the grid run past the first failure: 2 points after 2.40
  p.after_failure = 2;
  const EdgeResult w = find_edge(spiky, p);
  EXPECT_EQ(w.refinement.size(), 40u + 2u);
  EXPECT_EQ(w.failing, r.failing);

  // the guard: a grid larger than max_refinement is not run, and the message says so
  p = spiky_scan();
  p.resolution = 0.01;
  p.max_refinement = 50;
  const EdgeResult g = find_edge(spiky, p);
  EXPECT_TRUE(g.refinement_truncated);
  EXPECT_TRUE(g.refinement.empty());
  EXPECT_NEAR(g.failing, 3.0, kCoarseEdgeTol);
  EXPECT_NE(g.message.find("the refinement stopped at max_refinement = 50"), std::string::npos) << g.message;
}

TEST(Bisection, EdgeResultSurvivesTheTripBetweenProcessesBitForBit) {
  const Evaluator f = [](double v) {
    const bool ok = v < 2.0 || (v >= 3.0 && v < 5.0);
    return Evaluation{ok, std::exp(v) / 7.0, ok ? "" : "fails at " + std::to_string(v)};
  };
  BisectionParams p;
  p.limit = 10.0;
  p.scan_points = 20;
  p.resolution = 0.05;  // the refinement's grid travels too
  const EdgeResult a = find_edge(f, p);
  ASSERT_FALSE(a.refinement.empty());
  wire::Writer w;
  encode(a, w);
  wire::Reader r{w.buf};
  const EdgeResult b = decode_edge(r);
  EXPECT_TRUE(r.done());
  EXPECT_EQ(b.status, a.status);
  EXPECT_EQ(b.message, a.message);
  EXPECT_EQ(b.value, a.value);
  EXPECT_EQ(b.passing, a.passing);
  EXPECT_EQ(b.failing, a.failing);
  EXPECT_EQ(b.tolerance, a.tolerance);
  EXPECT_EQ(b.evaluations, a.evaluations);
  EXPECT_EQ(b.passes_again, a.passes_again);
  EXPECT_EQ(b.resolution, a.resolution);
  EXPECT_EQ(b.refinement_truncated, a.refinement_truncated);
  ASSERT_EQ(b.refinement.size(), a.refinement.size());
  for (std::size_t i = 0; i < a.refinement.size(); ++i) {
    EXPECT_EQ(b.refinement[i].value, a.refinement[i].value);
    EXPECT_EQ(b.refinement[i].eval.metric, a.refinement[i].eval.metric);
  }
  ASSERT_EQ(b.scan.size(), a.scan.size());
  ASSERT_EQ(b.bisection.size(), a.bisection.size());
  for (std::size_t i = 0; i < a.scan.size(); ++i) {
    EXPECT_EQ(b.scan[i].value, a.scan[i].value);
    EXPECT_EQ(b.scan[i].eval.metric, a.scan[i].eval.metric);
    EXPECT_EQ(b.scan[i].eval.why, a.scan[i].eval.why);
  }
  // a truncated buffer is an error, not garbage
  std::string cut = w.buf.substr(0, w.buf.size() - 3);
  wire::Reader rc{cut};
  EXPECT_THROW(decode_edge(rc), NumericalError);
}

TEST(Bisection, ValidateReportsEveryProblem) {
  BisectionParams p;
  p.limit = p.start;
  p.scan_points = 0;
  p.rtol = 0;
  p.max_bisections = 0;
  p.resolution = -1;
  p.near = 2;
  p.max_refinement = 0;
  const Problems pr = p.validate();
  EXPECT_GE(pr.size(), 7u);
  for (const char* f : {"bisection.resolution", "bisection.near", "bisection.max_refinement"})
    EXPECT_TRUE(std::any_of(pr.begin(), pr.end(), [&](const Problem& q) { return q.field == f; })) << f;
  EXPECT_THROW(find_edge([](double) { return Evaluation{}; }, p), InputError);
}

}  // namespace
}  // namespace quadcert::analysis
