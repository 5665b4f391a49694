// Full margins run of Scenario 2 (configs/paper_s2.yaml, FDOACM; all 15 margins, default scans
// and tolerances, dopri5 rtol 1e-8, max_step 0.01 s), target: <= 20 s on 2 cores.
//   BM_MarginsScenario2/<jobs>  wall time; counters: simulations in total and per margin
//   BM_SpecEvaluation           one simulation of the spec at the nominal loop
#include <benchmark/benchmark.h>

#include <string>

#include "analysis/margins.h"

namespace {

using namespace quadcert;

controllers::ClosedLoopParams scenario2() {
  controllers::ClosedLoopParams p;  // defaults: the paper's gains, FDOACM with its observer
  p.disturbance.kind = model::DisturbanceKind::kTable1;
  return p;
}

controllers::SimulationParams s2_sim() {
  controllers::SimulationParams s;
  s.horizon = 10.0;
  s.integrator.max_step = 0.01;
  return s;
}

void BM_MarginsScenario2(benchmark::State& state) {
  analysis::MarginsParams mp;
  mp.jobs = static_cast<int>(state.range(0));
  analysis::MarginsResult r;
  for (auto _ : state) {
    r = analysis::compute_margins(scenario2(), s2_sim(), mp);
    benchmark::DoNotOptimize(r.simulations);
  }
  state.counters["simulations"] = r.simulations;
  for (const auto& m : r.margins) state.counters[std::string(analysis::to_string(m.kind))] = m.edge.evaluations;
}
BENCHMARK(BM_MarginsScenario2)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void BM_SpecEvaluation(benchmark::State& state) {
  const analysis::MarginSpec spec;
  for (auto _ : state) benchmark::DoNotOptimize(analysis::evaluate_spec(scenario2(), s2_sim(), spec).metric);
}
BENCHMARK(BM_SpecEvaluation)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
