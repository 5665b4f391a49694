// analysis/sweep_design.h: every SPEC form parses to the values it names (grid end points exact),
// every bad SPEC is refused with its rule (all of them listed), the points are in the documented
// order (first grid parameter slowest, the same draws at every grid point), and the draws have
// the distributions they claim.
#include "analysis/sweep_design.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::analysis::sweep {
namespace {

using ::testing::HasSubstr;

ParamSpec parsed(const std::string& arg) {
  Problems ps;
  ParamSpec s = parse_param(arg, "--param", ps);
  EXPECT_TRUE(ps.empty()) << arg << ": " << (ps.empty() ? "" : ps.front().str());
  return s;
}

TEST(SweepDesign, EverySpecFormParses) {
  const ParamSpec g = parsed("controller.C1[0]=2:8:4");
  EXPECT_EQ(g.path, "controller.C1[0]");
  EXPECT_EQ(g.kind, SpecKind::kGrid);
  EXPECT_EQ(g.values, (std::vector<double>{2, 4, 6, 8}));
  const ParamSpec lg = parsed("observer.k=0.1:1000:5:log");
  EXPECT_EQ(lg.kind, SpecKind::kLogGrid);
  ASSERT_EQ(lg.values.size(), 5u);
  EXPECT_EQ(lg.values.front(), 0.1);  // end points exact, not exp(log(.))
  EXPECT_EQ(lg.values.back(), 1000.0);
  constexpr double kExpLogRoundoffTol = 1e-12;  // exp of a sum of logs, of magnitude 10: round-off
  EXPECT_NEAR(lg.values[2], 10.0, kExpLogRoundoffTol);  // the geometric midpoint
  EXPECT_EQ(parsed("a=1.5, 2 ,3e-1").values, (std::vector<double>{1.5, 2, 0.3}));
  EXPECT_EQ(parsed("a=4").values, (std::vector<double>{4}));
  const ParamSpec u = parsed("a=uniform(-1, 2)");
  EXPECT_EQ(u.kind, SpecKind::kUniform);
  EXPECT_EQ(u.lo, -1);
  EXPECT_EQ(u.hi, 2);
  const ParamSpec n = parsed("a=normal(0.5,0.1)");
  EXPECT_EQ(n.mu, 0.5);
  EXPECT_EQ(n.sigma, 0.1);
  for (const char* r : {"a=rel(±10%)", "a=rel(10%)", "a=rel(+-10%)"}) {
    ParamSpec s = parsed(r);
    EXPECT_EQ(s.kind, SpecKind::kRel) << r;
    s.resolve_nominal(2.0);
    EXPECT_DOUBLE_EQ(s.lo, 1.8);
    EXPECT_DOUBLE_EQ(s.hi, 2.2);
  }
  ParamSpec neg = parsed("a=rel(50%)");
  neg.resolve_nominal(-4.0);  // a negative nominal: the bounds in order
  EXPECT_DOUBLE_EQ(neg.lo, -6.0);
  EXPECT_DOUBLE_EQ(neg.hi, -2.0);
}

TEST(SweepDesign, BadSpecsAreRefusedWithTheirRule) {
  struct Case {
    const char* arg;
    const char* rule;
  };
  for (const Case& c : {Case{"a", "PATH=SPEC"}, Case{"a=", "empty"}, Case{"a=3:1:4", "lo must be <= hi"},
                        Case{"a=1:2:0", "n must be an integer"}, Case{"a=1:2:2.5", "n must be an integer"},
                        Case{"a=1:2:1", "n = 1 needs lo = hi"}, Case{"a=0:1:3:log", "log grid needs lo > 0"},
                        Case{"a=1:2", "lo:hi:n"}, Case{"a=uniform(2,1)", "lo < hi"}, Case{"a=uniform(1)", "two numbers"},
                        Case{"a=normal(0,0)", "sigma > 0"}, Case{"a=normal(0,-1)", "sigma > 0"},
                        Case{"a=rel(10)", "percentage"}, Case{"a=rel(150%)", "0 < x < 100"}, Case{"a=1,x,3", "not a number"},
                        Case{"a=nan", "not a number"}, Case{"a=1:inf:3", "three numbers"}}) {
    Problems ps;
    parse_param(c.arg, "--param", ps);
    ASSERT_EQ(ps.size(), 1u) << c.arg;
    EXPECT_THAT(ps[0].rule, HasSubstr(c.rule)) << c.arg << ": " << ps[0].rule;
  }
  DesignParams dp;
  dp.params = {parsed("a=uniform(0,1)"), parsed("a=1,2")};
  const Problems ps = dp.validate();
  ASSERT_EQ(ps.size(), 2u);  // swept twice, and a distribution without samples
  EXPECT_THAT(ps[0].rule, HasSubstr("swept twice"));
  EXPECT_THAT(ps[1].rule, HasSubstr("needs draws"));
  DesignParams huge;
  huge.params = {parsed("a=1:2:20000"), parsed("b=1:2:20000")};
  EXPECT_THAT(huge.validate().at(0).rule, HasSubstr("at most"));
}

TEST(SweepDesign, GridPointsInOrderFirstParameterSlowest) {
  DesignParams dp;
  dp.params = {parsed("a=1,2"), parsed("b=10,20,30")};
  const Design d(dp);
  EXPECT_EQ(d.size(), 6);
  EXPECT_EQ(d.kind(), "grid");
  const std::vector<std::vector<double>> want = {{1, 10}, {1, 20}, {1, 30}, {2, 10}, {2, 20}, {2, 30}};
  for (long i = 0; i < 6; ++i) EXPECT_EQ(d.point(i), want[static_cast<std::size_t>(i)]) << i;
}

TEST(SweepDesign, TheSameDrawsAtEveryGridPoint) {
  DesignParams dp;
  dp.params = {parsed("a=1,2,3"), parsed("j=rel(±10%)")};
  dp.params[1].resolve_nominal(5.0);
  dp.samples = 4;
  const Design d(dp);
  EXPECT_EQ(d.kind(), "grid_monte_carlo");
  EXPECT_EQ(d.size(), 12);
  for (long g = 0; g < 3; ++g)
    for (long s = 0; s < 4; ++s) {
      const auto p = d.point(g * 4 + s);
      EXPECT_EQ(p[0], g + 1.0);
      EXPECT_EQ(p[1], d.point(s)[1]);  // common random numbers
      EXPECT_GE(p[1], 4.5);
      EXPECT_LE(p[1], 5.5);
    }
}

// 8192 scrambled-Sobol draws of N(0.5, 0.1²) and U(−1, 3): sample mean and standard deviation
// within 3 standard errors of the true values (the Sobol design is much closer than that; the
// bound is what an i.i.d. sample would meet, so it cannot fail by bad luck more than 0.3 % of the time).
TEST(SweepDesign, DrawsHaveTheirDistributions) {
  constexpr double kStandardErrors = 3;  // an i.i.d. sample exceeds 3 s.e. 0.3 % of the time
  for (Sampler sampler : {Sampler::kSobol, Sampler::kRandom}) {
    DesignParams dp;
    dp.params = {parsed("n=normal(0.5,0.1)"), parsed("u=uniform(-1,3)")};
    dp.samples = 8192;
    dp.sampler = sampler;
    dp.seed = 7;
    const Design d(dp);
    EXPECT_EQ(d.kind(), "monte_carlo");
    double s1[2] = {0, 0}, s2[2] = {0, 0};
    for (long i = 0; i < d.size(); ++i) {
      const auto p = d.point(i);
      for (int k = 0; k < 2; ++k) {
        s1[k] += p[static_cast<std::size_t>(k)];
        s2[k] += p[static_cast<std::size_t>(k)] * p[static_cast<std::size_t>(k)];
      }
      EXPECT_GE(p[1], -1.0);
      EXPECT_LT(p[1], 3.0);
    }
    const double n = static_cast<double>(d.size());
    const double mean[2] = {s1[0] / n, s1[1] / n};
    const double sd[2] = {std::sqrt(s2[0] / n - mean[0] * mean[0]), std::sqrt(s2[1] / n - mean[1] * mean[1])};
    const double true_sd[2] = {0.1, 4.0 / std::sqrt(12.0)};
    EXPECT_NEAR(mean[0], 0.5, kStandardErrors * true_sd[0] / std::sqrt(n)) << to_string(sampler);
    EXPECT_NEAR(mean[1], 1.0, kStandardErrors * true_sd[1] / std::sqrt(n)) << to_string(sampler);
    // s.e. of the sample sd ≈ σ/√(2n) (normal); for the uniform, σ·√((κ−1)/(4n)), κ = 1.8
    EXPECT_NEAR(sd[0], true_sd[0], kStandardErrors * true_sd[0] / std::sqrt(2 * n)) << to_string(sampler);
    EXPECT_NEAR(sd[1], true_sd[1], kStandardErrors * true_sd[1] * std::sqrt(0.8 / (4 * n))) << to_string(sampler);
  }
}

TEST(SweepDesign, DrawsDependOnTheSeedOnly) {
  DesignParams dp;
  dp.params = {parsed("u=uniform(0,1)")};
  dp.samples = 16;
  const Design a(dp), b(dp);
  dp.seed = 2;
  const Design c(dp);
  for (long i = 0; i < 16; ++i) {
    EXPECT_EQ(a.point(i), b.point(i));
    EXPECT_NE(a.point(i), c.point(i));
  }
}

}  // namespace
}  // namespace quadcert::analysis::sweep
