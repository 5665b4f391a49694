// The worst-case search end to end on a small Scenario-2 problem (8 knots, 3 s): the result lies in
// the class, is confirmed by the error-controlled re-simulation, and Ipopt (SLP) beats a random
// search with the same number of simulations on a smooth objective; a class with steps is flagged
// as breaking Assumption 1; every Ipopt option is checked (a bad one is reported, not ignored).
#include "analysis/worst_case.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <limits>
#include <set>

namespace quadcert::analysis {
namespace {

controllers::ClosedLoopParams fdoacm() {
  controllers::ClosedLoopParams p;
  p.controller = controllers::ControllerKind::kFdoacm;
  p.dhat = controllers::DisturbanceEstimate::kObserver;
  return p;
}

WorstCaseParams small(ObjectiveKind kind) {
  WorstCaseParams p;
  p.disturbance_class.knots = 8;
  p.horizon = 3.0;
  p.dt = 2e-3;
  p.objective.kind = kind;
  p.objective.after = 1.0;
  p.starts = 2;
  p.screen = 8;
  p.max_iter = 10;
  p.seed = 7;
  // The 416 structured members (and the global stage that follows them) are screened only where a
  // test is about them: they are most of the cost, minutes under the sanitizers.
  p.structured = false;
  return p;
}

TEST(WorstCase, SlpResultIsInTheClassConfirmedAndBeatsRandomSearchOnIse) {
  const WorstCaseParams p = small(ObjectiveKind::kIse);
  const WorstCaseResult r = worst_case(fdoacm(), p);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(r.confirmed) << r.message;
  const long m = steps_per_interval(p.horizon, p.disturbance_class.knots, p.dt);
  const DisturbanceClass cls(p.disturbance_class, p.t0, p.horizon,
                             p.horizon / (p.disturbance_class.knots - 1.0) / static_cast<double>(m));
  EXPECT_LE(cls.max_violation(r.z), 1e-12);
  EXPECT_FALSE(r.breaks_assumption1);
  EXPECT_EQ(r.random_search_simulations, r.simulations);  // the same budget
  // The ISE is smooth: exact gradients must beat random sampling of the same class clearly.
  EXPECT_GT(r.objective, 1.05 * r.random_search_best)
      << "SLP " << r.objective << " vs random search " << r.random_search_best;
  EXPECT_GE(r.objective, r.start_objective);  // the steps only go up
  EXPECT_NEAR(r.objective_true, r.objective, p.confirm_rtol * r.objective + p.confirm_atol);
}

TEST(WorstCase, ReportsEveryFamilyAndIsAtLeastItsBestStructuredMember) {
  // The screen includes the 416 structured members; the result is at least the best of them (the
  // local search starts from the best of the screen and only climbs), and each family reports
  // its best. The optimality label follows the tie rule with random search.
  WorstCaseParams p = small(ObjectiveKind::kIse);
  p.structured = true;
  const WorstCaseResult r = worst_case(fdoacm(), p);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.screen_simulations, std::max(p.screen, p.starts) + structured_count());
  EXPECT_GT(r.global_simulations, 32);  // the grid, then Nelder–Mead
  EXPECT_LE(r.global_simulations, p.global_evals + 1);
  EXPECT_EQ(r.random_search_simulations, r.simulations);  // the same budget, global stage included
  std::set<std::string> names;
  double best_structured = 0;
  for (const FamilyBest& f : r.families) {
    names.insert(f.family);
    EXPECT_GT(f.members, 0) << f.family;
    if (f.family == "ramp" || f.family == "triangle" || f.family == "trapezoid" || f.family == "sine")
      best_structured = std::max(best_structured, f.best);
  }
  EXPECT_EQ(names, (std::set<std::string>{"bang_bang", "random_walk", "ramp", "triangle", "trapezoid", "sine",
                                           "global_stage", "local_search", "random_search"}));
  EXPECT_EQ(r.starts.size(), static_cast<std::size_t>(p.starts + 1));  // + the global stage's start
  EXPECT_EQ(r.starts.back().kind, "global_stage");
  EXPECT_GT(best_structured, 0.0);
  EXPECT_GE(r.objective, best_structured * (1 - 1e-12));
  EXPECT_EQ(r.strategies_agree, random_search_verdict(r.objective, r.random_search_best, 1.0) == "tie");
  EXPECT_EQ(r.optimality, r.strategies_agree ? "two strategies agree" : "local optimum");
  // Without the structured members the screen is the random one alone.
  WorstCaseParams q = p;
  q.structured = false;
  q.random_samples = -1;
  EXPECT_EQ(worst_case(fdoacm(), q).screen_simulations, std::max(p.screen, p.starts));
}

TEST(WorstCase, AuthorityWarningWhenTheClassNeedsMoreTorqueThanThereIs) {
  // Scenario 2's airframe: J = (0.004021, 0.004021, 0.006564) kg·m², ū = 0.5 N·m. J·D for D = 10 is
  // 0.04–0.07 N·m: no warning; D = 100 gives 0.40, 0.40, 0.66 N·m: only the yaw axis r warns.
  const controllers::ClosedLoopParams loop = fdoacm();
  DisturbanceClassParams c;
  EXPECT_TRUE(authority_warnings(c, loop.plant.J, loop.plant.u_max).empty());
  c.bound = Vec3d::Constant(100.0);
  const auto w = authority_warnings(c, loop.plant.J, loop.plant.u_max);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].rfind("axis r:", 0), 0u) << w[0];
  EXPECT_NE(w[0].find("S.authority"), std::string::npos);
}

TEST(WorstCase, ThresholdGate) {
  // The gate compares the worse of the RK4 and dopri5 values with the threshold, in the search's
  // sense: exceeded for a threshold below the worst peak error, not for one above it.
  WorstCaseParams p = small(ObjectiveKind::kPeakError);
  p.structured = false;
  p.random_samples = -1;
  p.threshold = 1e-9;
  const WorstCaseResult lo = worst_case(fdoacm(), p);
  ASSERT_TRUE(lo.ok) << lo.message;
  EXPECT_TRUE(lo.threshold_exceeded);
  EXPECT_EQ(lo.threshold_value, std::max(lo.objective, lo.objective_true));
  p.threshold = 1.0;
  EXPECT_FALSE(worst_case(fdoacm(), p).threshold_exceeded);
  p.threshold = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(p.validate().empty());
  p.threshold = 1.0;
  p.global_evals = -1;
  const Problems ps = p.validate();
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_EQ(ps[0].field, "worst_case.global_evals");
}

TEST(WorstCase, PeakErrorTargetedNeverBelowItsStart) {
  const WorstCaseResult r = worst_case(fdoacm(), small(ObjectiveKind::kPeakError));
  ASSERT_TRUE(r.ok) << r.message;
  for (const auto& s : r.starts) {
    EXPECT_TRUE(s.ok) << s.status;
    EXPECT_GE(s.exact, s.start_exact * (1 - 1e-12)) << s.status;  // E ≥ Σ_target, which only grows
    EXPECT_FALSE(std::isnan(s.target_time));
  }
}

TEST(WorstCase, StepsBreakAssumption1) {
  WorstCaseParams p = small(ObjectiveKind::kIse);
  p.disturbance_class.steps = 1;
  p.disturbance_class.step_height = Vec3d(2, 2, 2);
  p.starts = 1;
  p.max_iter = 3;
  const WorstCaseResult r = worst_case(fdoacm(), p);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(r.breaks_assumption1);
}

// Configured Ipopt options are checked through WorstCaseParams::validate, for both methods, before
// any simulation (analysis/ipopt_options.h checks each option: tests/analysis/ipopt_options_test.cc).
TEST(WorstCase, IpoptOptionsAreValidatedBeforeAnyRun) {
  // Through WorstCaseParams::validate, for both methods, before any simulation.
  for (auto method : {WorstCaseParams::Method::kSlp, WorstCaseParams::Method::kNlp}) {
    WorstCaseParams p = small(ObjectiveKind::kIse);
    p.method = method;
    p.ipopt_options = {{"no_such_option", "3"}};
    const Problems ps = p.validate();
    ASSERT_EQ(ps.size(), 1u);
    EXPECT_EQ(ps[0].field, "worst_case.ipopt.no_such_option");
    EXPECT_THROW(worst_case(fdoacm(), p), InputError);
  }
}

// A search in which no start succeeded is not confirmed, however well the re-simulation agrees:
// the point is only the best one reached (it was "confirmed": true before).
TEST(WorstCase, NoSucceededStartIsInconclusive) {
  struct Case {
    WorstCaseParams::Method method;
    std::vector<std::pair<std::string, std::string>> opts;
    int max_iter;
    const char* status;
  };
  const Case cases[] = {
      {WorstCaseParams::Method::kNlp, {{"max_cpu_time", "1e-9"}}, 10, "Maximum_CpuTime_Exceeded"},
      {WorstCaseParams::Method::kNlp, {}, 0, "Maximum_Iterations_Exceeded"},
      // slp honours the options in its LPs: the first LP runs out of CPU time
      {WorstCaseParams::Method::kSlp, {{"max_cpu_time", "1e-9"}}, 10, "SLP_STOPPED"},
      {WorstCaseParams::Method::kSlp, {}, 0, "SLP_MAXITER"},
  };
  for (const Case& c : cases) {
    WorstCaseParams p = small(ObjectiveKind::kIse);
    p.method = c.method;
    p.ipopt_options = c.opts;
    p.max_iter = c.max_iter;
    p.random_samples = -1;
    const WorstCaseResult r = worst_case(fdoacm(), p);
    ASSERT_TRUE(r.ok) << r.message;  // a usable point (the start) came back
    EXPECT_TRUE(r.resim_agrees) << r.message;
    EXPECT_FALSE(r.any_succeeded);
    EXPECT_FALSE(r.confirmed) << c.status;
    EXPECT_NE(r.inconclusive_reason.find("no start succeeded"), std::string::npos) << r.inconclusive_reason;
    EXPECT_EQ(r.ipopt_status, c.status) << r.ipopt_status_message;
    EXPECT_FALSE(r.ipopt_status_message.empty());
    for (const auto& s : r.starts) EXPECT_FALSE(s.succeeded) << s.status;
  }
  // and a search that converges is confirmed
  const WorstCaseResult ok = worst_case(fdoacm(), small(ObjectiveKind::kIse));
  EXPECT_TRUE(ok.any_succeeded);
  EXPECT_TRUE(ok.confirmed) << ok.inconclusive_reason;
  EXPECT_EQ(ok.inconclusive_reason, "");
}

TEST(WorstCase, RandomSearchVerdictHasATieBand) {
  EXPECT_EQ(random_search_verdict(8.588e-4 * 1.00007, 8.588e-4, 1.0), "tie");  // the +0.007 % of docs/worst_case.md
  EXPECT_EQ(random_search_verdict(1.0095, 1.0, 1.0), "tie");
  EXPECT_EQ(random_search_verdict(0.9905, 1.0, 1.0), "tie");
  EXPECT_EQ(random_search_verdict(1.02, 1.0, 1.0), "win");
  EXPECT_EQ(random_search_verdict(0.98, 1.0, 1.0), "loss");
  EXPECT_EQ(random_search_verdict(0.98, 1.0, -1.0), "win");  // minimised (min_saturation_margin)
  EXPECT_EQ(random_search_verdict(1.0, std::nan(""), 1.0), "");
}

TEST(WorstCase, ClassLpFindsTheVertex) {
  // max Σ c_i y_i with c = +1 on channel p: every knot of d_p at +D where the rate allows.
  DisturbanceClassParams cp;
  cp.knots = 5;
  cp.bound = Vec3d(1, 1, 1);
  cp.rate = Vec3d(100, 100, 100);  // the rate does not bind
  const DisturbanceClass cls(cp, 0.0, 1.0, 0.05);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(cls.size());
  for (int i = 0; i < 5; ++i) c[cls.knot_index(0, i)] = 1.0;
  for (int i = 0; i < 5; ++i) c[cls.knot_index(1, i)] = -1.0;
  Eigen::VectorXd y;
  std::string status;
  ASSERT_TRUE(class_lp(cls, c, y, status)) << status;
  constexpr double kInteriorPointTol = 1e-6;  // Ipopt's LP (tol 1e-9) ends just inside the vertex
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(y[cls.knot_index(0, i)], 1.0, kInteriorPointTol);
    EXPECT_NEAR(y[cls.knot_index(1, i)], -1.0, kInteriorPointTol);
  }
  EXPECT_LE(cls.max_violation(y), 1e-12);
}

}  // namespace
}  // namespace quadcert::analysis

namespace quadcert::analysis {
namespace {

// The class follows the file: with class_from_file the search explores the class of the
// loop's own disturbance (here sines of 0.5 rad/s², slopes 0.5 and 1 rad/s³), not the library's
// default |d| ≤ 10; the winner lies in that class and no "not a member" warning is raised.
TEST(WorstCase, ClassFollowsTheLoopsDisturbance) {
  controllers::ClosedLoopParams loop;
  loop.controller = controllers::ControllerKind::kFdoacm;
  loop.dhat = controllers::DisturbanceEstimate::kObserver;
  loop.disturbance.kind = model::DisturbanceKind::kSines;
  loop.disturbance.sines = {{0, 0.5, 1.0, 0.0}, {1, 0.5, 2.0, 0.0}, {2, 0.5, 1.0, 1.0}};
  WorstCaseParams p;
  p.disturbance_class.knots = 6;
  p.horizon = 3.0;
  p.dt = 2e-3;
  p.objective.after = 1.0;
  p.starts = 1;
  p.screen = 2;
  p.max_iter = 2;
  p.structured = false;
  p.random_samples = 4;
  p.class_from_file = true;
  p.class_given.knots = "test";
  const WorstCaseResult r = worst_case(loop, p);
  ASSERT_TRUE(r.ok) << r.message;
  const ResolvedClass expect = class_from_file(loop.disturbance, p.t0, p.horizon, p.disturbance_class, p.class_given);
  EXPECT_EQ(r.disturbance_class.bound, expect.params.bound);
  EXPECT_EQ(r.disturbance_class.rate, expect.params.rate);
  constexpr double kClosedFormTol = 1e-12;  // sup|d| = |a|, sup|ḋ| = |a|ω in double: round-off
  EXPECT_NEAR(r.disturbance_class.bound[0], 0.5, kClosedFormTol);
  EXPECT_NEAR(r.disturbance_class.rate[1], 1.0, kClosedFormTol);
  EXPECT_EQ(r.class_source.D, kDerivedFromDisturbance);
  EXPECT_EQ(r.class_source.knots, "test");
  EXPECT_EQ(r.file_bound, r.disturbance_class.bound);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  const long m = steps_per_interval(p.horizon, p.disturbance_class.knots, p.dt);
  const DisturbanceClass cls(r.disturbance_class, p.t0, p.horizon, p.horizon / 5.0 / static_cast<double>(m));
  EXPECT_LE(cls.max_violation(r.z), 1e-12);
  EXPECT_LE(r.z.cwiseAbs().maxCoeff(), 0.5 + 1e-12);  // not the default D = 10
}

}  // namespace
}  // namespace quadcert::analysis

namespace quadcert::analysis {
namespace {

// The joint worst case over the plant's inertia, on a loop where the worst inertia is at
// the upper bound on every axis: FACM without disturbance estimate (d̂ = 0) commands u = J v with
// the NOMINAL J, so the plant sees ẋ2 = (J/J_p) v + d + B_{J_p}(x2): a larger J_p scales the
// feedback by J/J_p < 1 and weakens the rejection of d on each axis (for a constant d the
// steady-state error grows ∝ J_p/J; the gyroscopic B_{J_p} is of second order in the small rates),
// so the ISE over the three channels is largest at J_p = J(1 + ρ). The reference is held at 0 and
// the loop starts at rest on it: with the paper's sinusoidal reference the feedforward J·ẍ_d is
// mis-scaled by J/J_p too, an error ∝ |1 − J/J_p| that is larger for a SMALLER J_p (the first
// version of this test, on that reference, found roll at J(1 − ρ) — correctly). The search must find
// θ = +1 on every axis; the premise is checked too: at the disturbance found, the ISE grows along θ.
TEST(WorstCase, JointInertiaWorstCaseIsAtTheUpperBound) {
  controllers::ClosedLoopParams loop;
  loop.controller = controllers::ControllerKind::kFacm;
  loop.dhat = controllers::DisturbanceEstimate::kZero;
  for (auto& c : loop.reference.channel) c = model::ReferenceChannel{};  // constant 0
  loop.initial.x1 = Vec3d::Zero();
  loop.initial.x2 = Vec3d::Zero();
  WorstCaseParams p;
  p.disturbance_class.knots = 6;
  p.disturbance_class.bound = Vec3d(1, 1, 1);
  p.disturbance_class.rate = Vec3d(2, 2, 2);
  p.inertia_rel = 0.2;
  p.horizon = 3.0;
  p.dt = 2e-3;
  p.objective.kind = ObjectiveKind::kIse;
  p.objective.after = 0.5;
  p.starts = 2;
  p.screen = 8;
  p.max_iter = 10;
  p.structured = false;
  p.seed = 3;
  const WorstCaseResult r = worst_case(loop, p);
  ASSERT_TRUE(r.ok) << r.message;
  // at a bound means |θ| >= 1 − 1e-9, so the factor 1 + 0.2θ is within 2e-10 of 1.2
  constexpr double kAtBoundTol = 1e-8;
  for (int j = 0; j < 3; ++j) {
    EXPECT_TRUE(r.inertia_at_bound[static_cast<std::size_t>(j)]) << j;
    EXPECT_NEAR(r.worst_inertia_factor[j], 1.2, kAtBoundTol) << j;
    EXPECT_NEAR(r.worst_inertia[j], 1.2 * loop.plant.J[j], kAtBoundTol * loop.plant.J[j]) << j;
  }
  EXPECT_EQ(r.random_search_simulations, r.simulations);  // the same budget
  // the premise: at the worst disturbance, Σ grows with θ (all axes together)
  DisturbanceClassParams cp = r.disturbance_class;
  const long m = steps_per_interval(p.horizon, cp.knots, p.dt);
  const DisturbanceClass cls(cp, p.t0, p.horizon, p.horizon / (cp.knots - 1.0) / static_cast<double>(m));
  ASSERT_EQ(r.z.size(), cls.size());
  EXPECT_LE(cls.max_violation(r.z), 1e-12);
  Rk4Adjoint adj(loop, cls, p.objective);
  for (int j = 0; j < 3; ++j) {  // axis by axis, the others at the worst found
    double prev = -1;
    for (double th : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
      Eigen::VectorXd z = r.z;
      z[cls.inertia_index(j)] = th;
      const double e = adj.evaluate(z, false).exact;
      EXPECT_GT(e, prev) << "axis " << j << " theta " << th;
      prev = e;
    }
  }
}

}  // namespace
}  // namespace quadcert::analysis

namespace quadcert::analysis {
namespace {

// The joint worst case over the initial attitude, on a loop where it lies on the box's boundary:
// zero reference, the file's x1(t0) = 0, a negligible disturbance class (|d| ≤ 1e-3): the ISE from
// t0 is then set by the initial error e0 = x1(t0), and a stable loop's ISE grows with |e0_j| on
// each axis (quadratically for a linear loop, ISE = e0ᵀ P e0; the finite-time terms are odd in e
// and do not change that), so the worst has |ψ_j| = 1 on every axis. Checked: the search finds
// it, and along ψ_j at the found point the ISE grows with |ψ_j|.
TEST(WorstCase, JointInitialAttitudeWorstCaseIsOnTheBox) {
  controllers::ClosedLoopParams loop;  // FDOACM with observer, the paper's gains
  for (auto& c : loop.reference.channel) c = model::ReferenceChannel{};
  loop.initial.x1 = Vec3d::Zero();
  WorstCaseParams p;
  p.disturbance_class.knots = 6;
  p.disturbance_class.bound = Vec3d::Constant(1e-3);
  p.disturbance_class.rate = Vec3d::Constant(1e-2);
  p.attitude_box = 0.05;
  p.horizon = 3.0;
  p.dt = 2e-3;
  p.objective.kind = ObjectiveKind::kIse;
  p.objective.after = 0.0;
  p.starts = 2;
  p.screen = 8;
  p.max_iter = 10;
  p.structured = false;
  const WorstCaseResult r = worst_case(loop, p);
  ASSERT_TRUE(r.ok) << r.message;
  // at a bound means |z| >= 1 − 1e-9, so the attitude 0.05·z is within 5e-11 of ±0.05
  constexpr double kAtBoundTol = 1e-9;
  for (int j = 0; j < 3; ++j) {
    EXPECT_TRUE(r.attitude_at_bound[static_cast<std::size_t>(j)]) << j;
    EXPECT_NEAR(std::abs(r.worst_initial_attitude[j]), 0.05, kAtBoundTol) << j;
  }
  const DisturbanceClassParams& cp = r.disturbance_class;
  const long m = steps_per_interval(p.horizon, cp.knots, p.dt);
  const DisturbanceClass cls(cp, p.t0, p.horizon, p.horizon / (cp.knots - 1.0) / static_cast<double>(m));
  ASSERT_EQ(r.z.size(), cls.size());
  Rk4Adjoint adj(loop, cls, p.objective);
  for (int j = 0; j < 3; ++j) {
    const double s = r.z[cls.attitude_index(j)] >= 0 ? 1.0 : -1.0;
    double prev = -1;
    for (double psi : {0.0, 0.5, 1.0}) {
      Eigen::VectorXd z = r.z;
      z[cls.attitude_index(j)] = s * psi;
      const double e = adj.evaluate(z, false).exact;
      EXPECT_GT(e, prev) << "axis " << j << " psi " << psi;
      prev = e;
    }
  }
}

}  // namespace
}  // namespace quadcert::analysis
