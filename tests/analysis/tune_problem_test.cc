#include "analysis/tune_problem.h"

#include <gtest/gtest.h>

#include <cmath>

#include "proofs_numeric/theorem1.h"
#include "proofs_numeric/theorem2.h"

namespace quadcert::analysis::tune {
namespace {

// The paper's Scenario-2 gains are the defaults of FacmGains and FdoParams; ϑ is Table 1's
// rate bound per channel (0.1π·2, 2π, 0.6π rad/s³: configs/paper_s2.yaml's disturbance).
SmoothInputs s2_inputs(TuneObjective objective) {
  SmoothInputs in;
  in.vartheta = Vec3d(0.2 * M_PI, 2 * M_PI, 0.6 * M_PI);
  in.a = proofs::a_norm(1.0);
  in.objective = objective;
  for (const char* p : {"controller.C1", "controller.C2", "controller.C3", "controller.C4", "controller.K1", "controller.K2",
                        "controller.K3", "controller.K4", "controller.b1", "observer.A1", "observer.A2", "observer.k"}) {
    const double v = [&] {
      const auto s = gain_slot(p);
      const controllers::FacmGains g;
      const controllers::FdoParams f;
      const Vec3d* all[12] = {&g.C1, &g.C2, &g.C3, &g.C4, &g.K1, &g.K2, &g.K3, &g.K4, &g.b1, &f.A1, &f.A2, &f.k};
      return (*all[static_cast<int>(s->gain)])[0];
    }();
    in.variables.push_back({p, v / 4, v * 4, v});
  }
  return in;
}

TEST(TuneProblem, GainSlotsOfPaths) {
  const auto c1 = gain_slot("controller.C1");
  ASSERT_TRUE(c1);
  EXPECT_EQ(c1->gain, GainSlot::Gain::C1);
  EXPECT_EQ(c1->channel, -1);
  const auto k2 = gain_slot("observer.k[2]");
  ASSERT_TRUE(k2);
  EXPECT_EQ(k2->gain, GainSlot::Gain::k);
  EXPECT_EQ(k2->channel, 2);
  EXPECT_FALSE(gain_slot("controller.A1"));  // an observer gain under controller
  EXPECT_FALSE(gain_slot("observer.C1"));
  EXPECT_FALSE(gain_slot("controller.m"));
  EXPECT_FALSE(gain_slot("ccfntsm.k1"));
  EXPECT_FALSE(gain_slot("controller.C1[3]"));
}

// At the file's point the rows are the certificate's own numbers: Theorem 1's entries with the
// printed constants (all 1) equal t1_sound_coefficients, and Theorem 2's smallest λmin over the
// four ends equals t2_sound's π0 for the same (P11, r0) — the same functions, so to rounding.
TEST(TuneProblem, FilePointRowsAreTheCertificatesNumbers) {
  constexpr double kSameFunctionRelTol = 1e-12;  // the same functions on the same inputs: rounding
  constexpr double kNormalisedPiTol = 1e-9;      // λmin rows normalised to <= 1: rounding of the solve
  const CertificateProblem cp(s2_inputs(TuneObjective::kMargin));
  const auto m = cp.margins_at(cp.file_point());
  ASSERT_EQ(m.size(), 12u + 15u);
  const auto co = proofs::t1_sound_coefficients(proofs::ChannelGains::of(controllers::FacmGains{}, 0), 99, 103,
                                                proofs::T1Constants{}, proofs::a_norm(1.0), true);
  EXPECT_EQ(m[0].first, "T1s.h1[p].e1");
  EXPECT_NEAR(m[0].second * std::max(1.0, std::abs(co.h1_e1)), co.h1_e1, kSameFunctionRelTol * std::abs(co.h1_e1));
  EXPECT_NEAR(m[1].second * std::max(1.0, std::abs(co.h1_e2)), co.h1_e2, kSameFunctionRelTol * std::abs(co.h1_e2));
  const proofs::T2Channel c{100, 300, 100, 2 * M_PI};
  const auto so = proofs::t2_optimise_sound(c, 0.0, 100.0 * 1e4);
  ASSERT_TRUE(so.ok);
  // channel q's rows: 12 + 5 .. 12 + 9
  EXPECT_EQ(m[17].first, "T2s.P[q]");
  double pi_min = INFINITY;
  for (int i = 18; i < 22; ++i) pi_min = std::min(pi_min, m[static_cast<std::size_t>(i)].second);
  EXPECT_NEAR(pi_min, so.pi0 / std::max(1.0, so.pi0), kNormalisedPiTol);
}

// The assembled problem's AD derivatives against central differences in every coordinate, at
// the file's point and at two Sobol starts. The differences are taken in long double (eval_ld,
// the same template): Π_s's entries reach 1e9 beside a λmin of order 1, so in double the
// difference quotient at h = 1e-6 has a rounding error of ~1e-16·1e9/1e-6 = 0.1, in long double
// (ε = 1.1e-19) ~1e-4 of the entry scale, while h = 1e-6 in the log coordinates keeps the
// truncation error (h² times the third derivative) below 1e-9 relative.
// The AD side is double: a partial that is a small difference of large chain terms (∂λmin/∂ln P11
// sums terms of the size of the Π entries, 1e6 and more, to a result of 1e-3) carries their
// rounding, ε·(the terms) ≈ 1e-16·1e7; the row's largest partial is of the size of those terms.
// Tolerance: 1e-6 relative + 1e-9·(the row's largest partial) + 1e-9 absolute.
// Also with only some gains free (the others are constants of the AD type: a zero derivative
// vector, which Eigen's AutoDiffScalar needs to combine them with the variables).
SmoothInputs some_free(TuneObjective o) {
  SmoothInputs in = s2_inputs(o);
  std::vector<TuneVariable> keep;
  for (const auto& v : in.variables)
    if (v.path == "controller.C1" || v.path == "controller.C3" || v.path == "observer.A2") keep.push_back(v);
  in.variables = keep;
  return in;
}

TEST(TuneProblem, DerivativesMatchCentralDifferences) {
  // the tolerance argued above: relative, times the row's largest partial, absolute
  constexpr double kFdRelTol = 1e-6, kChainRoundoffTol = 1e-9, kFdAbsTol = 1e-9;
  for (TuneObjective o : {TuneObjective::kMargin, TuneObjective::kResidual})
   for (bool all : {true, false}) {
    const CertificateProblem cp(all ? s2_inputs(o) : some_free(o));
    const auto& p = cp.problem();
    auto points = tune_starts(p, cp.file_point(), 3, 5);
    ASSERT_FALSE(points.empty());
    for (const auto& y : points) {
      std::vector<AD> ya(y.size());
      for (std::size_t i = 0; i < y.size(); ++i) ya[i] = AD(y[i], static_cast<Eigen::Index>(y.size()), static_cast<Eigen::Index>(i));
      AD fa;
      std::vector<AD> ga(static_cast<std::size_t>(p.m));
      p.eval_ad(ya, fa, ga);
      std::vector<double> row_max(static_cast<std::size_t>(p.m), 0.0);
      for (std::size_t r = 0; r < row_max.size(); ++r)
        for (Eigen::Index i = 0; i < ga[r].derivatives().size(); ++i)
          row_max[r] = std::max(row_max[r], std::abs(ga[r].derivatives()[i]));
      for (std::size_t i = 0; i < y.size(); ++i) {
        const double h = 1e-6;
        std::vector<long double> yp(y.begin(), y.end()), ym(y.begin(), y.end());
        std::vector<long double> gp(static_cast<std::size_t>(p.m)), gm(static_cast<std::size_t>(p.m));
        yp[i] += h;
        ym[i] -= h;
        long double fp, fm;
        p.eval_ld(yp, fp, gp);
        p.eval_ld(ym, fm, gm);
        if (!std::isfinite(fp) || !std::isfinite(fm)) continue;  // a start outside det P > 0
        for (std::size_t r = 0; r < gp.size(); ++r) {
          if (!std::isfinite(gp[r]) || !std::isfinite(gm[r]) || ga[r].derivatives().size() == 0) continue;
          const double fd = static_cast<double>((gp[r] - gm[r]) / (2 * h));
          const double ad = ga[r].derivatives()[static_cast<Eigen::Index>(i)];
          EXPECT_NEAR(ad, fd, kFdRelTol * std::abs(fd) + kChainRoundoffTol * row_max[r] + kFdAbsTol)
              << p.constraint_names[r] << " d/dy" << i << " (row's largest partial " << row_max[r] << ")";
        }
      }
    }
  }
}

// Stage 1 on the paper's gains: from the file's point Ipopt reaches a feasible point whose
// smallest relative margin is at least the file's (the file's point is feasible for μ = 0.05
// only if its margins allow; the optimum can only be better than a feasible start).
TEST(TuneProblem, MarginObjectiveImprovesOnThePaperGains) {
  const CertificateProblem cp(s2_inputs(TuneObjective::kMargin));
  const auto sol = solve_smooth(cp.problem(), cp.file_point());
  ASSERT_TRUE(sol.feasible) << sol.status << " worst g " << sol.worst_g;
  EXPECT_GE(cp.objective_at(sol.y), cp.objective_at(cp.file_point()) - 1e-9);
  for (const auto& [name, m] : cp.margins_at(sol.y)) EXPECT_GE(m, 0.05 - 1e-6) << name;
  // the gains stay in their bounds
  const auto g = cp.gains_of(sol.y);
  const auto in = s2_inputs(TuneObjective::kMargin);
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_GE(g[i], in.variables[i].lo * (1 - 1e-12)) << in.variables[i].path;
    EXPECT_LE(g[i], in.variables[i].hi * (1 + 1e-12)) << in.variables[i].path;
  }
}

TEST(TuneProblem, ResidualObjectiveLowersTheObserverBound) {
  const CertificateProblem cp(s2_inputs(TuneObjective::kResidual));
  const auto sol = solve_smooth(cp.problem(), cp.file_point());
  ASSERT_TRUE(sol.feasible) << sol.status;
  EXPECT_LT(cp.objective_at(sol.y), cp.objective_at(cp.file_point()));
}

// A gain at its upper bound stays inside it: exp(ln hi) can round to hi·(1 + ε), which the tuned
// file's own `tune:` bounds would then refuse.
TEST(TuneProblem, GainsAtTheirBoundsStayInside) {
  SmoothInputs in = s2_inputs(TuneObjective::kMargin);
  for (auto& v : in.variables) v.hi = v.file_value * 1.1;  // ln(1.1 v) is not exact
  const CertificateProblem cp(in);
  std::vector<double> y = cp.file_point();
  for (std::size_t i = 0; i < in.variables.size(); ++i) y[i] = std::log(in.variables[i].hi);
  const auto g = cp.gains_of(y);
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_LE(g[i], in.variables[i].hi) << in.variables[i].path;
}

TEST(TuneProblem, PullBackEndsAtTheFile) {
  const CertificateProblem cp(s2_inputs(TuneObjective::kMargin));
  const auto sol = solve_smooth(cp.problem(), cp.file_point());
  EXPECT_EQ(cp.toward_file(sol.y, 0.0), cp.file_point());
  const auto end = cp.toward_file(sol.y, 1.0);
  constexpr double kEndpointRoundoffTol = 1e-12;  // the path's end point is sol.y up to rounding
  ASSERT_FALSE(end.empty());
  for (std::size_t i = 0; i < end.size(); ++i)
    EXPECT_NEAR(end[i], sol.y[i], kEndpointRoundoffTol * (1 + std::abs(sol.y[i]))) << i;
}

}  // namespace
}  // namespace quadcert::analysis::tune
