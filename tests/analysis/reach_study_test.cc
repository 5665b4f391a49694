// The reachable-tube study (analysis/reach_study.h): its rows on loops whose outcome is known from
// reach_quadrotor_test.cc, and that a stopped tube never yields a proved row.
#include "analysis/reach_study.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/simulation.h"
#include "tests/analysis/reach_records.h"

namespace quadcert::analysis {
namespace {

controllers::ClosedLoopParams facm(controllers::DisturbanceEstimate dhat, Vec3d u_max) {
  controllers::ClosedLoopParams p;
  p.controller = controllers::ControllerKind::kFacm;
  p.dhat = dhat;
  p.plant.u_max = u_max;
  return p;
}

const ReachRow& find(const ReachStudyResult& r, const std::string& id) {
  for (const ReachRow& row : r.rows)
    if (row.id == id) return row;
  throw std::runtime_error("no row " + id);
}

TEST(ReachVerdict, EveryNameRoundTripsAndAnUnknownNameIsRefused) {
  for (ReachVerdict v : {ReachVerdict::kProved, ReachVerdict::kUndecided, ReachVerdict::kRefuted})
    EXPECT_EQ(parse_reach_verdict(to_string(v)), v) << v;
  EXPECT_EQ(to_string(ReachVerdict::kProved), "proved");  // the name reach.json writes
  EXPECT_EQ(to_string(ReachVerdict::kUndecided), "undecided");
  EXPECT_EQ(to_string(ReachVerdict::kRefuted), "refuted");
  EXPECT_FALSE(parse_reach_verdict("Proved").has_value());
  EXPECT_FALSE(parse_reach_verdict("").has_value());
}

TEST(ReachStudy, FacmWithKnownDisturbanceProvesTheBandAndItsRowsAgreeWithASimulatedRun) {
  const auto loop = facm(controllers::DisturbanceEstimate::kKnown, {0.5, 0.5, 0.5});
  ReachStudyParams p;
  p.disturbance = {Vec3d(8.0, 10.0, 6.6), Vec3d(0.63, 6.3, 1.9)};
  p.horizon = 1.5;
  p.step = 2e-3;
  p.record_every = 5;
  p.settle_by = 1.2;
  p.band = Vec3d::Constant(0.02);
  const ReachStudyResult r = reach_study(loop, p);
  ASSERT_EQ(r.status, ReachVerdict::kProved) << r.message;
  for (int j = 0; j < 3; ++j) {
    const ReachRow& pe = find(r, "R.peak_error[" + std::to_string(j) + "]");
    EXPECT_EQ(pe.evidence, ReachVerdict::kProved);
    EXPECT_TRUE(pe.holds);
    EXPECT_LT(pe.value, 0.02);
    EXPECT_LE(find(r, "R.settle[" + std::to_string(j) + "]").value, 1.2);
    EXPECT_EQ(find(r, "R.observer[" + std::to_string(j) + "]").value, 0.0);  // d̂ = d
  }
  EXPECT_LT(find(r, "R.attitude_domain").value, 1.0);
  // The worst-case search in the same class (on by default) is one solution of the class: every
  // proved bound is at least its value, so [attack, value] brackets the truth.
  EXPECT_FALSE(r.contradiction) << r.attack_message;
  EXPECT_NE(r.attack_message.find("confirmed by re-simulation"), std::string::npos) << r.attack_message;
  for (const ReachRow& row : r.rows) {
    ASSERT_TRUE(std::isfinite(row.attack)) << row.id;
    if (row.id.rfind("R.settle", 0) == 0) continue;  // a time: the attack may settle at t0 (ratio NaN)
    EXPECT_GE(row.value, row.attack) << row.id;
    if (row.attack > 0.0) {
      EXPECT_GE(row.ratio_to_attack, 1.0) << row.id;
    }
  }
  EXPECT_GT(find(r, "R.peak_error[0]").attack, 0.0);
  // The file's own kind of run (constant d at a corner of the class) has its attitude error inside
  // the proved band at every recorded time, and its peak after 1.2 s below R.peak_error.
  controllers::ClosedLoopParams q = loop;
  q.disturbance.kind = model::DisturbanceKind::kConstant;
  q.disturbance.constant = p.disturbance.D;
  controllers::SimulationParams s;
  s.horizon = 1.5;
  s.integrator.rtol = 1e-12;
  const controllers::SimulationResult sim = controllers::simulate(q, s);
  ASSERT_TRUE(sim.ok);
  for (const controllers::Record& rec : sim.records) {
    for (const ReachBand& b : r.bands) {
      if (!(b.t_lo <= rec.t && rec.t <= b.t_hi)) continue;
      for (int j = 0; j < 3; ++j) EXPECT_TRUE(b.attitude_error[j].contains(rec.x1[j] - rec.x1d[j])) << rec.t << " " << j;
    }
  }
}

// ReachStudyParams::own_run: the loop's own run (a constant d at the class's corner, a member) is
// simulated and checked inside the proved band; moved by 0.05 rad — what a bug in the tube or the
// simulator would look like — its records are outside, and a run that is no member, or an
// integrator too loose to compare with, is not checked and says why.
TEST(ReachStudy, TheLoopsOwnRunIsCheckedInsideTheBandWhenItIsAMember) {
  auto loop = facm(controllers::DisturbanceEstimate::kKnown, {0.5, 0.5, 0.5});
  loop.disturbance.kind = model::DisturbanceKind::kConstant;
  loop.disturbance.constant = Vec3d(8.0, 10.0, 6.6);
  ReachStudyParams p;
  p.attack = false;  // tested above
  p.disturbance = {Vec3d(8.0, 10.0, 6.6), Vec3d(0.63, 6.3, 1.9)};
  p.horizon = 1.5;
  p.step = 2e-3;
  p.record_every = 5;
  p.settle_by = 1.2;
  p.band = Vec3d::Constant(0.02);
  p.own_run = controllers::SimulationParams{};
  const ReachStudyResult r = reach_study(loop, p);
  ASSERT_EQ(r.status, ReachVerdict::kProved) << r.message;
  const ReachOwnRun& o = r.own_run;
  EXPECT_TRUE(o.simulated && o.ok && o.member) << o.member_note;
  ASSERT_TRUE(o.checked) << o.not_checked;
  EXPECT_EQ(o.outside, 0);
  EXPECT_FALSE(r.contradiction);
  EXPECT_GT(o.records.size(), 100u);
  EXPECT_DOUBLE_EQ(o.records.back().t, 1.5);
  EXPECT_GE(o.allowance, 1e-6);
  EXPECT_LT(o.allowance, 1e-4);

  // the check itself: the same records moved by 0.05 rad on one axis leave the band at once
  std::vector<controllers::Record> moved = o.records;
  for (controllers::Record& rec : moved) rec.x1[1] += 0.05;
  const BandExcursion ex = outside_band(moved, r.bands, o.allowance);
  EXPECT_GT(ex.outside, static_cast<long>(moved.size()) / 2);
  EXPECT_EQ(ex.first, moved.front().t);
  EXPECT_EQ(outside_band(o.records, r.bands, o.allowance).outside, 0);

  // not a member (d above D): simulated, not checked, and the reason is given
  auto big = loop;
  big.disturbance.constant = Vec3d(9.0, 10.0, 6.6);
  ReachStudyParams q = p;
  q.horizon = 0.3;
  q.settle_by = 0.2;
  const ReachStudyResult rb = reach_study(big, q);
  EXPECT_TRUE(rb.own_run.simulated);
  EXPECT_FALSE(rb.own_run.member);
  EXPECT_FALSE(rb.own_run.checked);
  EXPECT_NE(rb.own_run.not_checked.find("not a member"), std::string::npos) << rb.own_run.not_checked;
  // RK4 (no error control): not compared with the tube
  q.own_run->integrator.kind = model::IntegratorKind::kRk4;
  const ReachStudyResult rk = reach_study(loop, q);
  EXPECT_TRUE(rk.own_run.member);
  EXPECT_FALSE(rk.own_run.checked);
  EXPECT_NE(rk.own_run.not_checked.find("rk4"), std::string::npos) << rk.own_run.not_checked;
  // without own_run, nothing is simulated
  q.own_run.reset();
  EXPECT_FALSE(reach_study(loop, q).own_run.simulated);
}

TEST(ReachStudy, ABandTheLoopCannotMeetIsUndecidedWithTheRowNamed) {
  // d̂ = 0 leaves |x1 − x1d| ~ D/C3 = 0.3 rad: a 0.01-rad band is not proved (and not refuted: the
  // tube is an over-approximation, so exceeding the band proves nothing about the loop).
  const auto loop = facm(controllers::DisturbanceEstimate::kZero, {0.5, 0.5, 0.5});
  ReachStudyParams p;
  p.attack = false;  // the attack is tested above
  p.disturbance = {Vec3d(3.0, 3.0, 2.0), Vec3d(2.0, 2.0, 2.0)};
  p.horizon = 1.0;
  p.settle_by = 0.5;
  const ReachStudyResult r = reach_study(loop, p);
  EXPECT_EQ(r.status, ReachVerdict::kUndecided);
  EXPECT_NE(r.message.find("R.peak_error[0]"), std::string::npos) << r.message;
  EXPECT_EQ(find(r, "R.peak_error[0]").evidence, ReachVerdict::kProved);
  EXPECT_FALSE(find(r, "R.peak_error[0]").holds);
}

TEST(ReachStudy, AStoppedTubeMakesEveryRowUndecided) {
  // Scenario 1 saturates at the start; its tube stops at ≈ 0.44 s (reach.md §6).
  const auto loop = facm(controllers::DisturbanceEstimate::kKnown, {0.03, 0.03, 0.005});
  ReachStudyParams p;
  p.attack = false;  // the attack is tested above
  p.horizon = 1.0;
  p.settle_by = 0.5;
  const ReachStudyResult r = reach_study(loop, p);
  EXPECT_EQ(r.status, ReachVerdict::kUndecided);
  EXPECT_EQ(r.tube.status, ReachStatus::kUndecided);
  for (const ReachRow& row : r.rows) {
    EXPECT_EQ(row.evidence, ReachVerdict::kUndecided) << row.id;
    EXPECT_FALSE(row.holds) << row.id;
    EXPECT_TRUE(std::isnan(row.value)) << row.id;
  }
  EXPECT_NE(r.message.find("undecided at t ="), std::string::npos) << r.message;
}

TEST(ReachStudy, FdoacmWithTheObserverOwnTubeSaysWhereItStops) {
  controllers::ClosedLoopParams loop;  // fdoacm with the FDO
  ReachStudyParams p;
  p.attack = false;  // the attack is tested above
  p.disturbance = {Vec3d::Constant(0.05), Vec3d::Constant(1.0)};
  p.horizon = 0.1;
  p.settle_by = 0.05;
  p.observer_bound = "tube";
  const ReachStudyResult r = reach_study(loop, p);
  ASSERT_TRUE(r.has_observer);
  EXPECT_EQ(r.status, ReachVerdict::kUndecided);
  const auto* tb = dynamic_cast<const ObserverTubeBound*>(r.observer.get());
  ASSERT_NE(tb, nullptr);
  EXPECT_LT(tb->tubes()[0].t_reached, 0.1);  // reach.md §5: about one period of the observer
  EXPECT_GT(r.tube.t_reached, 0.0);
}

TEST(ReachStudy, FdoacmWithTheDefaultObserverBoundReachesTheHorizonAndBoundsTheObserverRow) {
  // The same loop with the default observer bound (the level sets, then the cells): the tube reaches the
  // horizon, so every row is decided, and R.observer reports the proved bound after settle_by.
  controllers::ClosedLoopParams loop;
  ReachStudyParams p;
  p.attack = false;  // the attack is tested above
  p.disturbance = {Vec3d::Constant(0.05), Vec3d::Constant(1.0)};
  p.horizon = 0.2;
  p.settle_by = 0.1;
  p.observer_cells.max_grids = 4;  // the wiring is tested here; the bound's depth in reach_observer_test
  const ReachStudyResult r = reach_study(loop, p);
  ASSERT_TRUE(r.has_observer);
  const auto* lb = dynamic_cast<const ObserverCellBound*>(r.observer.get());
  ASSERT_NE(lb, nullptr);
  EXPECT_EQ(r.tube.status, ReachStatus::kComplete) << r.tube.message;
  for (int j = 0; j < 3; ++j) {
    const ReachRow& o = find(r, "R.observer[" + std::to_string(j) + "]");
    EXPECT_EQ(o.evidence, ReachVerdict::kProved);
    EXPECT_LE(o.value, lb->over(j, p.t0 + p.settle_by, p.t0 + p.settle_by).hi);
    EXPECT_GT(o.value, 0.0);
  }
}

TEST(ReachStudy, DeclaredStepsSplitTheTubeAndARunThatJumpsThereStaysInIt) {
  // FACM without an estimate, so d enters the error dynamics itself; a constant disturbance that
  // jumps at 0.5 s by (−1.5, 1.5, −1.5) stays within |d| <= 3 (its analytic bound |c| + |H| does).
  // With the step declared the run is a member of the class and lies in the tube, in every
  // coordinate, at every recorded time; the recorded steps tile [t0, T] with 0.5 s a boundary.
  // (Here the tube's d spans [−D, D] from the start — the start box holds every d(0) — so the
  // height cannot narrow it; it matters through the observer's bound, reach_observer_test.cc.)
  auto loop = facm(controllers::DisturbanceEstimate::kZero, {0.5, 0.5, 0.5});
  loop.disturbance.kind = model::DisturbanceKind::kConstant;
  loop.disturbance.constant = Vec3d(1.0, -1.0, 0.5);
  loop.disturbance.steps = {{0.5, Vec3d(-1.5, 1.5, -1.5)}};
  ReachStudyParams p;
  p.attack = false;  // the attack is tested above
  p.disturbance = {Vec3d::Constant(3.0), Vec3d::Constant(1.0), {0.5}, Vec3d::Constant(1.5)};
  p.horizon = 1.0;
  p.settle_by = 0.8;
  p.step = 2e-3;
  p.record_every = 5;
  p.band = Vec3d::Constant(1.0);
  std::string note;
  ASSERT_TRUE(disturbance_in_class(loop.disturbance, p.disturbance, p.t0, p.t0 + p.horizon, note)) << note;
  const ReachStudyResult r = reach_study(loop, p);
  ASSERT_EQ(r.tube.status, ReachStatus::kComplete) << r.tube.message;
  EXPECT_DOUBLE_EQ(r.tube.t_reached, 1.0);
  EXPECT_EQ(testing::first_exit(QuadrotorReachLoop(loop, p.disturbance), r.tube, loop), -1.0);
  bool boundary = false;
  for (std::size_t k = 1; k < r.tube.steps.size(); ++k) {
    EXPECT_EQ(r.tube.steps[k].t_lo, r.tube.steps[k - 1].t_hi);
    boundary |= r.tube.steps[k].t_lo == 0.5;
  }
  EXPECT_TRUE(boundary);
  for (int j = 0; j < 3; ++j) {
    const Interval d = r.tube.at(0.7)[reach_slot::kD + j];
    EXPECT_EQ(d.lo, -3.0);
    EXPECT_EQ(d.hi, 3.0);
  }
  // Not declared, the jump is outside the class and says where.
  ReachDisturbanceClass smooth = p.disturbance;
  smooth.step_times.clear();
  EXPECT_FALSE(disturbance_in_class(loop.disturbance, smooth, p.t0, p.t0 + p.horizon, note));
  EXPECT_NE(note.find("0.5 s"), std::string::npos) << note;
}

TEST(ReachStudy, AStartBoxOutsideTheAttitudeDomainIsBadInput) {
  const auto loop = facm(controllers::DisturbanceEstimate::kKnown, {0.5, 0.5, 0.5});
  ReachStudyParams p;
  p.attack = false;
  p.start_attitude = Vec3d(0.0, 1.5 - std::fabs(loop.initial.x1[1]), 0.0);  // reaches |θ| = 1.5 > θ̄ = 1.4
  try {
    reach_study(loop, p);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reach.start.attitude"), std::string::npos) << e.what();
  }
}

TEST(ReachStudy, BadSettingsNameTheField) {
  ReachStudyParams p;
  p.horizon = -1.0;
  p.band = Vec3d(0.01, 0.0, 0.01);
  p.theta_max = 2.0;
  p.observer_bound = "lyapunov";
  p.attack_knots = 1;
  p.disturbance.L = Vec3d(-1.0, 0.0, 0.0);
  try {
    reach_study(facm(controllers::DisturbanceEstimate::kKnown, {0.5, 0.5, 0.5}), p);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    for (const char* f : {"reach.horizon", "reach.band[1]", "reach.theta_max", "reach.observer_bound", "reach.attack_knots", "reach.class.L[0]"})
      EXPECT_NE(m.find(f), std::string::npos) << f << " in " << m;
  }
}

}  // namespace
}  // namespace quadcert::analysis
