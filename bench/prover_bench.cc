// The interval-arithmetic proofs of issue 11 (results in the report; docs/PERFORMANCE.md is the
// lead's): Theorem 2's level-set bounds on one Scenario-2 channel, the T2s decrease proof, and
// the comparison-lemma settling bound on Scenario 1's sound Theorem-1 coefficients.
#include <benchmark/benchmark.h>

#include "model/disturbance.h"
#include "proofs_numeric/comparison_bound.h"
#include "proofs_numeric/theorem2_proof.h"

namespace {
using namespace quadcert;
using namespace quadcert::proofs;

T2Channel s2_channel(int j) {
  model::DisturbanceParams dp;
  dp.kind = model::DisturbanceKind::kTable1;
  return {100.0, 300.0, 100.0, model::Disturbance(dp).rate_bound(0.0, 10.0)[j]};
}

// All slabs from V0 = 4·V_b down to the proved residual level, channel range(0) (p, q, r).
void BM_T2LevelSetBounds(benchmark::State& state) {
  const T2Channel c = s2_channel(static_cast<int>(state.range(0)));
  const T2Sound s = t2_optimise_sound(c, 0.5 * c.a1 * c.a1, 100 * c.a1 * c.a1);
  T2LevelParams lp;
  lp.c_max = 4 * s.V_b;
  long boxes = 0;
  for (auto _ : state) {
    const T2LevelResult r = t2_level_set_bounds(c, s.P11, lp);
    boxes = r.boxes;
    benchmark::DoNotOptimize(r.time_bound);
  }
  state.counters["boxes"] = static_cast<double>(boxes);
}
BENCHMARK(BM_T2LevelSetBounds)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// T2s.direct's inequality proved on its set (|z1| <= 0.5, |z2| <= 50, V >= V_b), channel q.
void BM_T2SoundDecreaseProof(benchmark::State& state) {
  const T2Channel c = s2_channel(1);
  const T2Sound s = t2_optimise_sound(c, 0.5 * c.a1 * c.a1, 100 * c.a1 * c.a1);
  for (auto _ : state) benchmark::DoNotOptimize(t2_prove_sound_decrease(c, s, 0.5, 50.0, {}).prover.boxes);
}
BENCHMARK(BM_T2SoundDecreaseProof)->Unit(benchmark::kMillisecond);

// The comparison ODE of Scenario 1's T1s row to Lemma 4's residual level.
void BM_ComparisonBound(benchmark::State& state) {
  const double h1 = 4.483147602507993, h2 = 1.8573022753006192;
  const ComparisonOde ode{h1, h2, 202.0 / 206.0, 3.045704474313529 * 0.5 * h1};
  for (auto _ : state) benchmark::DoNotOptimize(comparison_time(ode, 9.702, 3.045704474313529, {}).time_upper);
}
BENCHMARK(BM_ComparisonBound)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
