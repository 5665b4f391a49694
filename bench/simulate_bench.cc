// Closed-loop simulation throughput (against its performance bar; results in docs/PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include <cmath>
#include <thread>
#include <vector>

#include "controllers/simulation.h"

namespace {
using namespace quadcert;
using namespace quadcert::controllers;

ClosedLoopParams scenario2_fdoacm() {
  ClosedLoopParams p;
  p.controller = ControllerKind::kFdoacm;
  p.dhat = DisturbanceEstimate::kObserver;
  p.disturbance.kind = model::DisturbanceKind::kTable1;
  return p;
}

// One 10-s Scenario-2 FDOACM run at rtol 10^-range(1) (atol 100× smaller); `output_dt` = 0 (range(0)
// = 0) records nothing (metrics-only use, e.g. Monte Carlo), 1e-3 records the 10,001 rows `simulate`
// writes. The CPU time of the 1e-6 case bounds the Monte-Carlo throughput per core.
void BM_Scenario2Fdoacm(benchmark::State& state) {
  const ClosedLoopParams p = scenario2_fdoacm();
  SimulationParams s;
  s.integrator.rtol = std::pow(10.0, -static_cast<double>(state.range(1)));
  s.integrator.atol = s.integrator.rtol * 1e-2;
  s.output_dt = state.range(0) == 0 ? 0.0 : 1e-3;
  long evals = 0;
  for (auto _ : state) {
    auto res = simulate(p, s);
    benchmark::DoNotOptimize(res.final_state);
    evals = res.stats.rhs_evals;
  }
  state.counters["rhs_evals"] = static_cast<double>(evals);
}
BENCHMARK(BM_Scenario2Fdoacm)->Args({0, 8})->Args({1, 8})->Args({0, 6})->Unit(benchmark::kMillisecond);

// Monte-Carlo throughput: independent runs at rtol 1e-6 on `threads` cores (no output recorded).
void BM_MonteCarlo(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const int runs_per_thread = 50;
  SimulationParams s;
  s.integrator.rtol = 1e-6;
  s.integrator.atol = 1e-8;
  s.output_dt = 0.0;
  for (auto _ : state) {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        for (int i = 0; i < runs_per_thread; ++i) {
          ClosedLoopParams p = scenario2_fdoacm();
          p.initial.x1 = Vec3d(0.01 * i, -0.01 * t, 0.3);
          auto res = simulate(p, s);
          benchmark::DoNotOptimize(res.final_state);
        }
      });
    for (auto& th : pool) th.join();
  }
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(threads * runs_per_thread), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MonteCarlo)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
