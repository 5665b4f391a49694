// Sweeps, studies/sweep.h and analysis/sweep_runner.h:
//   BM_SweepScenario2/<jobs>     200 Scenario-2 points (controller.C1[0] grid, FDOACM, 10 s, metrics)
//                                on 1 and 2 worker processes: points/s, the throughput target's numerator
//   BM_PointFile                 what a point costs beyond its simulation: set the values in the
//                                file's YAML tree, emit it, parse and validate it (config::parse_config)
//   BM_RunnerOverhead/<jobs>     run_points over 100,000 trivial points: the scheduling cost per point
//   BM_RunnerCheckpoint          the same with every chunk written atomically to a checkpoint directory
// The MPI throughput (mpirun -np 2 vs the local run) is measured by bench/sweep_mpi.sh.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/sweep_runner.h"
#include "configs/config.h"
#include "configs/param_path.h"
#include "studies/sweep.h"

namespace {

using namespace quadcert;

const config::Config& s2() {
  static const config::Config c = [] {
    std::ifstream in(std::string(QUADCERT_SOURCE_DIR) + "/configs/paper_s2.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    return config::parse_config(ss.str(), "paper_s2.yaml");
  }();
  return c;
}

void BM_SweepScenario2(benchmark::State& state) {
  studies::SweepOptions o;
  o.params = {"controller.C1[0]=2:6:200"};
  o.run = "fdoacm";
  o.runner.jobs = static_cast<int>(state.range(0));
  long points = 0;
  for (auto _ : state) {
    const studies::SweepResult r = studies::run_sweep(s2(), o);
    points += static_cast<long>(r.run.rows.size());
  }
  state.counters["points_per_s"] = benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SweepScenario2)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void BM_PointFile(benchmark::State& state) {
  const YAML::Node root = YAML::Load(s2().text);
  Problems ps;
  const std::vector<config::ParamPath> paths = {config::parse_param_path("controller.C1[0]", "", ps)};
  double v = 3.0;
  for (auto _ : state) {
    const config::Config c = config::parse_config(config::with_values(root, paths, {v}), "point");
    benchmark::DoNotOptimize(c.loop.gains.C1[0]);
    v += 1e-6;
  }
}
BENCHMARK(BM_PointFile)->Unit(benchmark::kMicrosecond);

void BM_RunnerOverhead(benchmark::State& state) {
  analysis::sweep::RunnerParams p;
  p.jobs = static_cast<int>(state.range(0));
  const long n = 100'000;
  for (auto _ : state) {
    const auto r = analysis::sweep::run_points(n, [](long i) { return std::to_string(i); }, p);
    benchmark::DoNotOptimize(r.rows.size());
  }
  state.counters["ns_per_point"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RunnerOverhead)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RunnerCheckpoint(benchmark::State& state) {
  analysis::sweep::RunnerParams p;
  p.jobs = 1;
  p.checkpoint_dir = (std::filesystem::temp_directory_path() / ("quadcert_sweep_bench_" + std::to_string(::getpid()))).string();
  p.key = "bench";
  const long n = 100'000;
  for (auto _ : state) {
    const auto r = analysis::sweep::run_points(n, [](long i) { return std::to_string(i); }, p);
    benchmark::DoNotOptimize(r.rows.size());
  }
  state.counters["ns_per_point"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["chunks"] = static_cast<double>(analysis::sweep::run_points(n, [](long i) { return std::to_string(i); }, p).chunks);
  std::filesystem::remove_all(p.checkpoint_dir);
}
BENCHMARK(BM_RunnerCheckpoint)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
