// Region-of-attraction throughput (performance bars; numbers in docs/PERFORMANCE.md):
// 100,000 sampled initial states of configs/paper_s2.yaml's FDOACM loop in <= 60 s on 2 cores,
// and a 200 × 200 simple cell map of one slice in <= 30 s.
//
// Run from the source tree (it reads configs/paper_s2.yaml):
//   build/bench/roa_bench --benchmark_filter=Sampled/100000
#include <benchmark/benchmark.h>

#include <cmath>

#include "analysis/cell_map.h"
#include "analysis/roa_quadrotor.h"
#include "analysis/roa_sampling.h"
#include "configs/config.h"

namespace {
using namespace quadcert;
using namespace quadcert::analysis::roa;

struct Loop {
  controllers::ClosedLoopParams loop;
  double settle_band;
};

Loop fdoacm() {
  const config::Config cfg = config::load_config("configs/paper_s2.yaml");
  return {cfg.loop_for(cfg.run("fdoacm")), cfg.metrics.settle_band};
}

TrajectoryParams trajectory() {
  TrajectoryParams t;
  t.horizon = 6.0;  // s: the loop settles in about 1 s (Fig. 7); dwell 1 s
  t.dwell = 1.0;
  t.rtol = 1e-6;
  t.atol = 1e-8;
  t.max_step = 0.01;
  return t;
}

// N = range(0) samples of the 6-D box |e| <= 1.2 rad, |ω| <= 15 rad/s, jobs = range(1)
void BM_Sampled(benchmark::State& state) {
  const Loop l = fdoacm();
  QuadrotorRoaParams qp;
  qp.settle_band = l.settle_band;
  qp.horizon = 6.0;
  const QuadrotorSystem sys(l.loop, false, qp);
  SampledParams p;
  p.samples = static_cast<int>(state.range(0));
  p.jobs = static_cast<int>(state.range(1));
  p.trajectory = trajectory();
  const std::vector<double> lo = {-1.2, -1.2, -1.2, -15, -15, -15}, hi = {1.2, 1.2, 1.2, 15, 15, 15};
  SampledResult r;
  for (auto _ : state) {
    r = sample_box(sys, lo, hi, p);
    benchmark::DoNotOptimize(r.counts);
  }
  state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(p.samples) * static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
  state.counters["converged"] = static_cast<double>(r.counts[0]);
  state.counters["diverged"] = static_cast<double>(r.counts[1]);
  state.counters["singular"] = static_cast<double>(r.counts[2]);
  state.counters["undecided"] = static_cast<double>(r.counts[3]);
  state.counters["rhs_per_run"] = static_cast<double>(r.rhs_evals) / p.samples;
}
BENCHMARK(BM_Sampled)->Args({2000, 1})->Args({2000, 2})->Args({100000, 2})->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// 200 × 200 simple cell map of the roll-error × roll-rate slice, τ = range(0) ms, 2 workers
void BM_CellMap(benchmark::State& state) {
  const Loop l = fdoacm();
  QuadrotorRoaParams qp;
  qp.settle_band = l.settle_band;
  qp.horizon = 1.0;
  const QuadrotorSystem sys(l.loop, false, qp);
  Slice s;
  s.name = "roll";
  s.axis = {0, 3};
  s.lo = {-1.0, -10.0};
  s.hi = {1.0, 10.0};
  s.base = std::vector<double>(6, 0.0);  // off-slice: zero error and rates (the target must be reachable)
  CellMapParams p;
  p.tau = static_cast<double>(state.range(0)) * 1e-3;
  p.jobs = 2;
  p.trajectory = trajectory();
  CellMapResult r;
  for (auto _ : state) {
    r = cell_map(sys, s, p);
    benchmark::DoNotOptimize(r.image);
  }
  state.counters["map_s"] = r.map_seconds;
  state.counters["graph_s"] = r.graph_seconds;
  state.counters["basin_area"] = r.scm_basin_area;
  state.counters["components"] = r.scm.components;
  state.counters["target_cells"] = r.target_cells;
  state.counters["other_attractors"] = r.scm_other_attractors;
}
BENCHMARK(BM_CellMap)->Arg(100)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
