// The interval-arithmetic proofs (results in the report; docs/PERFORMANCE.md is the
// lead's): Theorem 2's level-set bounds on one Scenario-2 channel, the T2s decrease proof, and
// the comparison-lemma settling bound on Scenario 1's sound Theorem-1 coefficients.
#include <benchmark/benchmark.h>

#include "model/disturbance.h"
#include "proofs_numeric/comparison_bound.h"
#include "proofs_numeric/theorem1_proof.h"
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

// T1s.direct's premise proved (theorem1_proof.h) on Scenario 2's sound constants and set
// (3.846 <= V <= 9.702, |λ1| <= 0.2, |λ2| <= 2, the run's |z| bounds), margin η = range(0)/1000.
void BM_T1SoundPremiseProof(benchmark::State& state) {
  T1ProofInput in;
  in.constants.w1 = in.constants.wb = in.constants.w3 = 1e-4;
  in.constants.d31 = in.constants.d32 = 1e4;
  in.constants.wc = 0.5139;
  in.constants.wl = 1e-4;
  in.constants.wz = 18.91;
  in.a = a_norm(1.0);
  in.with_z = true;
  const T1Coefficients co = t1_sound_joint(in.gains, in.constants, in.a, true);
  in.h1 = co.h1;
  in.h2 = co.h2;
  in.v_target = 3.846;
  in.c_top = 9.702;
  in.lambda1 = 0.2;
  in.lambda2 = 2.0;
  in.z = Vec3d(12.1, 9.878, 14.4);
  T1ProofParams p;
  p.eta = static_cast<double>(state.range(0)) / 1000.0;
  long boxes = 0;
  for (auto _ : state) {
    const T1ProofResult r = t1_prove_sound(in, p);
    if (r.evidence != Evidence::kProved) state.SkipWithError("not proved");
    boxes = r.boxes_evaluated;
  }
  state.counters["boxes"] = static_cast<double>(boxes);
}
BENCHMARK(BM_T1SoundPremiseProof)->Arg(50)->Arg(10)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
