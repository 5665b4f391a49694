// The validated tubes (analysis/reach_engine.h, analysis/reach_quadrotor.h; results in
// docs/PERFORMANCE.md): the box engine on Scenario 2's loops over the full 10 s, the affine method
// on a rotation, and the observer's error tube.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "analysis/arch_quad.h"
#include "analysis/reach_engine.h"
#include "analysis/reach_observer.h"
#include "analysis/reach_quadrotor.h"
#include "analysis/reach_study.h"
#include "analysis/reach_taylor.h"

namespace {
using namespace quadcert;
using namespace quadcert::analysis;

/// Scenario 2 (paper gains, u_max = 0.5 N·m) with the given d̂, from the paper's start, for every d
/// with |d| <= Table 1's peaks (8, 10, 6.6) rad/s² and |ḋ| <= its rates (0.63, 6.3, 1.9) rad/s³.
void BM_ReachScenario2(benchmark::State& state) {
  controllers::ClosedLoopParams p;
  p.controller = controllers::ControllerKind::kFacm;
  p.dhat = state.range(0) == 0 ? controllers::DisturbanceEstimate::kKnown : controllers::DisturbanceEstimate::kZero;
  const ReachDisturbanceClass cls{Vec3d(8.0, 10.0, 6.6), Vec3d(0.63, 6.3, 1.9)};
  const QuadrotorReachLoop sys(p, cls);
  std::array<Interval, 3> x1b, x2b, zero, db;
  for (int j = 0; j < 3; ++j) {
    x1b[j] = Interval(p.initial.x1[j]);
    x2b[j] = Interval(0.0);
    zero[j] = Interval(0.0);
    db[j] = Interval(-cls.D[j], cls.D[j]);
  }
  const IBox X0 = sys.error_box(0.0, x1b, x2b, zero, zero, db);
  ReachParams rp;
  rp.T = 10.0;
  rp.h = 1e-3;
  rp.record_every = 10;
  double peak_after_5s = 0.0;
  ReachResult r;
  for (auto _ : state) {
    r = reach(sys.system(), X0, rp);
    benchmark::DoNotOptimize(r.t_reached);
  }
  for (const ReachStep& s : r.steps) {
    if (s.t_lo < 5.0) continue;
    const ReachLoopSignals sg = sys.signals(Interval(s.t_lo, s.t_hi), s.over);
    for (int j = 0; j < 3; ++j)
      peak_after_5s = std::max({peak_after_5s, -sg.attitude_error[j].lo, sg.attitude_error[j].hi});
  }
  state.counters["complete"] = r.status == ReachStatus::kComplete ? 1 : 0;
  state.counters["peak_err_after_5s_rad"] = peak_after_5s;
  state.counters["substeps"] = static_cast<double>(r.substeps);
  state.counters["field_evals"] = static_cast<double>(r.field_evaluations);
}
BENCHMARK(BM_ReachScenario2)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1);

/// ẋ1 = −x2, ẋ2 = x1.
struct Rotation {
  template <class S>
  void rhs(const S&, std::span<const S> x, std::span<const S>, std::span<S> dx) const {
    dx[0] = -x[1];
    dx[1] = x[0];
  }
};

/// A rotation over three turns by the affine method at h = 1e-3 (18,850 substeps).
void BM_ReachAffineRotation(benchmark::State& state) {
  const Rotation rot;
  ReachSystem s;
  s.dim = 2;
  s.f = interval_field(rot);
  const IntervalJacobian jac = [](const Interval&, std::span<const Interval>, std::span<const Interval>,
                                  std::span<Interval> J) {
    J[0] = Interval(0.0);
    J[1] = Interval(-1.0);
    J[2] = Interval(1.0);
    J[3] = Interval(0.0);
  };
  ReachParams p;
  p.T = 6 * std::numbers::pi;
  p.h = 1e-3;
  p.record_every = 100;
  for (auto _ : state) {
    const ReachResult r = reach_affine(s, jac, {Interval(0.9, 1.1), Interval(-0.1, 0.1)}, p);
    benchmark::DoNotOptimize(r.t_reached);
  }
}
BENCHMARK(BM_ReachAffineRotation)->Unit(benchmark::kMillisecond);

/// The FDO's error tubes (three channels) for z2(0) ∈ ±0.05, |ḋ| <= 1, as far as they go in 1 s.
void BM_ReachObserverErrorTube(benchmark::State& state) {
  const controllers::FdoParams fdo;
  const ReachDisturbanceClass cls{Vec3d::Constant(0.05), Vec3d::Constant(1.0)};
  std::array<Interval, 3> z1b, z2b;
  for (int j = 0; j < 3; ++j) z1b[j] = Interval(0.0), z2b[j] = Interval(-0.05, 0.05);
  ReachParams p;
  p.T = 1.0;
  p.h = 1e-4;
  double reached = 0.0;
  for (auto _ : state) {
    const ObserverTubes t = observer_error_tubes(fdo, cls, z1b, z2b, p);
    reached = t[0].t_reached;
  }
  state.counters["t_reached_s"] = reached;
}
BENCHMARK(BM_ReachObserverErrorTube)->Unit(benchmark::kMillisecond);

/// The observer's error bound of Scenario 2's class (|d| <= (8, 8, 8.4), |ḋ| <= (0.63, 6.3, 1.9),
/// d̂(0) = 0): Theorem 2's level sets, then the cell iteration (three channels in parallel).
void BM_ReachObserverCellBound(benchmark::State& state) {
  const controllers::FdoParams fdo;
  const ReachDisturbanceClass cls{Vec3d(8.0, 8.0, 8.4), Vec3d(0.63, 6.3, 1.9)};
  std::array<Interval, 3> z1b, z2b;
  for (int j = 0; j < 3; ++j) z1b[j] = Interval(0.0), z2b[j] = Interval(-cls.D[j], cls.D[j]);
  double q_tail = 0.0, from = 0.0;
  for (auto _ : state) {
    const ObserverCellBound b = observer_cell_bound(fdo, cls, z1b, z2b, 0.0);
    q_tail = b.cells()[1].tail.hi;
    from = b.cells()[1].tail_from;
  }
  state.counters["q_residual"] = q_tail;
  state.counters["q_from_s"] = from;
}
BENCHMARK(BM_ReachObserverCellBound)->Unit(benchmark::kSecond)->Iterations(1);

/// The study of `quadcert reach` on the default FDOACM loop with its observer over 10 s, h = 10 ms
/// (range 0) or 2 ms (range 1), band 0.05 rad after 2 s.
void BM_ReachStudyScenario2Fdoacm(benchmark::State& state) {
  controllers::ClosedLoopParams loop;  // the default loop: fdoacm with the FDO (controllers/closed_loop.h)
  ReachStudyParams p;
  p.disturbance = {Vec3d(8.0, 8.0, 8.4), Vec3d(0.63, 6.3, 1.9)};
  p.horizon = 10.0;
  p.step = state.range(0) == 0 ? 0.01 : 0.002;
  p.band = Vec3d::Constant(0.05);
  p.settle_by = 2.0;
  ReachStudyResult r;
  for (auto _ : state) r = reach_study(loop, p);
  state.counters["proved"] = r.status == ReachVerdict::kProved ? 1 : 0;
  double peak = 0.0;
  for (const ReachRow& row : r.rows)
    if (row.id.rfind("R.peak_error", 0) == 0) peak = std::max(peak, row.value);
  state.counters["peak_err_after_2s_rad"] = peak;
}
BENCHMARK(BM_ReachStudyScenario2Fdoacm)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1);

/// The ARCH-COMP QUAD benchmark, Δ = range(0)/10, by the Taylor method (order 4, h = 10 ms).
void BM_ReachArchQuad(benchmark::State& state) {
  const ArchQuad q;
  ReachSystem s;
  s.dim = 12;
  s.f = interval_field(q);
  const double D = static_cast<double>(state.range(0)) / 10.0;
  IBox X0(12, Interval(0.0));
  for (int i = 0; i < 6; ++i) X0[i] = Interval(-D, D);
  ReachParams p;
  p.T = 5.0;
  p.h = 1e-2;
  ReachResult r;
  for (auto _ : state) {
    r = reach_taylor<12>(q, s, X0, p, 4);
    benchmark::DoNotOptimize(r.t_reached);
  }
  double max_x3 = -1e300, min_after_1 = 1e300;
  for (const ReachStep& st : r.steps) {
    max_x3 = std::max(max_x3, st.over[2].hi);
    if (st.t_lo >= 1.0 - 1e-12) min_after_1 = std::min(min_after_1, st.over[2].lo);
  }
  const Interval x5 = r.steps.back().end[2];
  state.counters["max_x3"] = max_x3;
  state.counters["min_x3_after_1s"] = min_after_1;
  state.counters["verified"] = max_x3 < 1.4 && min_after_1 > 0.9 && x5.lo >= 0.98 && x5.hi <= 1.02;
}
BENCHMARK(BM_ReachArchQuad)->Arg(1)->Arg(4)->Arg(8)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
