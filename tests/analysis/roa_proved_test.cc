// Proved cells of an ROA slice (analysis/roa_proved.h): on a loop the tube follows (FACM with
// d̂ = d, no observer), the cells tile the slice, certified cells hold only converging runs of
// members of the class (checked by simulation), a failed sample refutes its cell, one inside a
// certified cell is a contradiction, and a budget of one tube leaves the slice undecided.
#include "analysis/roa_proved.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis/roa_trajectory.h"

namespace quadcert::analysis::roa {
namespace {

controllers::ClosedLoopParams facm_known() {
  controllers::ClosedLoopParams p;
  p.controller = controllers::ControllerKind::kFacm;
  p.dhat = controllers::DisturbanceEstimate::kKnown;
  p.plant.u_max = Vec3d::Constant(0.5);
  p.disturbance.kind = model::DisturbanceKind::kConstant;
  p.disturbance.constant = Vec3d::Constant(0.5);  // a member of the class below
  return p;
}

QuadrotorRoaParams roa_params() {
  QuadrotorRoaParams q;
  q.settle_band = 0.02;
  q.horizon = 2.0;
  return q;
}

Slice roll_slice(double e, double w) {
  Slice s;
  s.name = "roll";
  s.axis = {0, 3};  // e_phi × p
  s.lo = {-e, -w};
  s.hi = {e, w};
  s.base.assign(6, 0.0);
  return s;
}

ProvedCellsParams settings() {
  ProvedCellsParams p;
  p.reach.disturbance = {Vec3d::Constant(1.0), Vec3d::Constant(1.0)};
  p.reach.step = 5e-3;
  p.reach.record_every = 2;
  p.max_tubes = 12;
  p.min_width = 0.25;
  return p;
}

constexpr double kHorizon = 2.0, kDwell = 0.3;

SampledResult no_samples() {
  SampledResult r;
  r.dim = 2;
  return r;
}

TEST(ProvedCellsStatus, EveryNameRoundTripsAndAnUnknownNameIsRefused) {
  for (ProvedCellsStatus s : {ProvedCellsStatus::kOk, ProvedCellsStatus::kNotApplicable})
    EXPECT_EQ(parse_proved_cells_status(to_string(s)), s) << to_string(s);
  EXPECT_EQ(to_string(ProvedCellsStatus::kOk), "ok");  // the names roa.json writes
  EXPECT_EQ(to_string(ProvedCellsStatus::kNotApplicable), "not_applicable");
  EXPECT_FALSE(parse_proved_cells_status("not applicable").has_value());
  EXPECT_FALSE(parse_proved_cells_status("").has_value());
}

TEST(RoaProved, CertifiedCellsTileTheSliceAndHoldOnlyConvergingRunsOfTheClass) {
  const QuadrotorSystem sys(facm_known(), false, roa_params());
  // sums over the leaves (bisections of the slice): round-off of fractions of 1 and of the area 3.6
  constexpr double kFractionSumTol = 1e-12;
  constexpr double kAreaSumTol = 1e-9;
  const Slice slice = roll_slice(0.3, 3.0);
  const ProvedCellsResult r = prove_slice_cells(sys, slice, no_samples(), kHorizon, 0.02, kDwell, settings());
  ASSERT_EQ(r.status, ProvedCellsStatus::kOk) << r.message;
  EXPECT_TRUE(r.comparable) << r.class_note;
  EXPECT_GT(r.certified, 0.0) << r.message;
  EXPECT_NEAR(r.certified + r.refuted + r.undecided, 1.0, kFractionSumTol);  // the leaves tile the slice
  EXPECT_EQ(r.refuted, 0.0);  // no design sample to refute with
  EXPECT_LE(r.tubes, 12);
  double area = 0.0;
  for (const ProvedCell& c : r.cells) area += (c.hi[0] - c.lo[0]) * (c.hi[1] - c.lo[1]);
  EXPECT_NEAR(area, 0.6 * 6.0, kAreaSumTol);
  // Every start of a certified cell converges for members of the class: corners and centre, with
  // the constant disturbances ±D of the class (the sampled study's own classifier).
  int checked = 0;
  for (const ProvedCell& c : r.cells) {
    if (c.verdict != CellVerdict::kCertified) continue;
    for (const double d : {1.0, -1.0}) {
      controllers::ClosedLoopParams loop = facm_known();
      loop.disturbance.constant = Vec3d::Constant(d);
      const QuadrotorSystem member(loop, false, roa_params());
      Workspace ws(member);
      for (const double fx : {0.0, 0.5, 1.0})
        for (const double fy : {0.0, 0.5, 1.0}) {
          std::vector<double> s(6, 0.0);
          s[0] = c.lo[0] + fx * (c.hi[0] - c.lo[0]);
          s[3] = c.lo[1] + fy * (c.hi[1] - c.lo[1]);
          TrajectoryParams tp;
          tp.horizon = kHorizon;
          tp.dwell = kDwell;
          const TrajectoryResult o = ws.run(s.data(), nullptr, tp);
          EXPECT_EQ(o.outcome, Outcome::kConverged) << s[0] << " " << s[3] << " d = " << d;
          ++checked;
        }
    }
  }
  EXPECT_GT(checked, 0);
  // Two threads over the cells' tubes give the same partition, cell for cell (the batches keep
  // the breadth-first order; only the time limit could differ, and it is not reached here).
  ProvedCellsParams two = settings();
  two.jobs = 2;
  const ProvedCellsResult r2 = prove_slice_cells(sys, slice, no_samples(), kHorizon, 0.02, kDwell, two);
  ASSERT_EQ(r2.cells.size(), r.cells.size());
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    EXPECT_EQ(r2.cells[i].lo, r.cells[i].lo) << i;
    EXPECT_EQ(r2.cells[i].hi, r.cells[i].hi) << i;
    EXPECT_EQ(r2.cells[i].verdict, r.cells[i].verdict) << i;
  }
  EXPECT_EQ(r2.tubes, r.tubes);
}

TEST(RoaProved, AFailedSampleRefutesItsCellAndOneInACertifiedCellIsAContradiction) {
  const QuadrotorSystem sys(facm_known(), false, roa_params());
  // A slice the tube cannot certify as a whole at this budget: the cell holding the failed sample
  // is refuted.
  SampledResult design = no_samples();
  design.points = {1.2, 15.0};
  design.outcome = {Outcome::kDiverged};
  ProvedCellsParams one = settings();
  one.max_tubes = 1;
  const ProvedCellsResult big = prove_slice_cells(sys, roll_slice(1.3, 18.0), design, kHorizon, 0.02, kDwell, one);
  EXPECT_TRUE(big.budget_exhausted);
  EXPECT_GT(big.refuted, 0.0);
  EXPECT_EQ(big.certified, 0.0);
  bool named = false;
  for (const ProvedCell& c : big.cells) named = named || (c.verdict == CellVerdict::kRefuted && c.why.find("diverged") != std::string::npos);
  EXPECT_TRUE(named);
  // The same kind of sample inside a slice the tube certifies: a contradiction (a member of the
  // class fails where every member is proved to converge) — a fabricated one, to see it caught.
  SampledResult fake = no_samples();
  fake.points = {0.01, 0.1};
  fake.outcome = {Outcome::kDiverged};
  const ProvedCellsResult small = prove_slice_cells(sys, roll_slice(0.05, 0.5), fake, kHorizon, 0.02, kDwell, settings());
  ASSERT_EQ(small.certified, 1.0) << small.message;
  EXPECT_EQ(small.contradictions, 1);
  EXPECT_NE(small.message.find("CONTRADICTION"), std::string::npos);
}

TEST(RoaProved, BadSettingsNameTheField) {
  ProvedCellsParams p = settings();
  p.max_tubes = 0;
  p.min_width = 0.0;
  p.time_limit = -1;
  const Problems pr = p.validate();
  for (const char* f : {"roa.proved.max_tubes", "roa.proved.min_width", "roa.proved.time_limit"})
    EXPECT_TRUE(std::any_of(pr.begin(), pr.end(), [&](const Problem& q) { return q.field == f; })) << f;
  const QuadrotorSystem sys(facm_known(), false, roa_params());
  EXPECT_THROW(prove_slice_cells(sys, roll_slice(0.1, 1), no_samples(), kHorizon, 0.02, kDwell, p), InputError);
}

}  // namespace
}  // namespace quadcert::analysis::roa
