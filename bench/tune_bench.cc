// Gain tuning, studies/tune.h and analysis/tune_solver.h:
//   BM_TuneScenario/<file>/<jobs>   the whole `quadcert tune` on configs/paper_s2.yaml (0) or
//                                   configs/paper_s1.yaml (1) with the file's tune: settings (defaults):
//                                   Stage 1 multi-start, random search, Stage 2 re-certification.
//                                   The target: under 5 minutes on 2 cores.
//   BM_SmoothStage/<jobs>           Stage 1 alone on Scenario 2: the certificate's smooth problem
//                                   from the default 8 starts.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "analysis/tune_problem.h"
#include "configs/config.h"
#include "configs/tune_section.h"
#include "model/disturbance.h"
#include "proofs_numeric/certify_conditions.h"
#include "studies/tune.h"

namespace {

using namespace quadcert;

config::Config load(const char* name) {
  std::ifstream in(std::string(QUADCERT_SOURCE_DIR) + "/configs/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return config::parse_config(ss.str(), name);
}

void BM_TuneScenario(benchmark::State& state) {
  const config::Config cfg = load(state.range(0) == 0 ? "paper_s2.yaml" : "paper_s1.yaml");
  analysis::TuneParams p = config::read_tune(cfg, std::string(controllers::to_string(cfg.runs.front().controller)));
  p.jobs = static_cast<int>(state.range(1));
  int tuned = 0, trials = 0;
  for (auto _ : state) {
    const studies::TuneResult r = studies::run_tune(cfg, p);
    tuned = r.result.status == analysis::TuneResult::Status::kTuned;
    trials = static_cast<int>(r.result.trials.size());
  }
  state.counters["tuned"] = tuned;
  state.counters["trials"] = trials;
}
BENCHMARK(BM_TuneScenario)->Args({0, 1})->Args({0, 2})->Args({1, 2})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_SmoothStage(benchmark::State& state) {
  const config::Config cfg = load("paper_s2.yaml");
  const analysis::TuneParams p = config::read_tune(cfg, "fdoacm");
  analysis::tune::SmoothInputs in;
  in.gains = cfg.loop.gains;
  in.fdo = cfg.loop.fdo;
  in.vartheta = model::Disturbance(cfg.loop.disturbance).rate_bound(cfg.simulation.t0, cfg.simulation.t0 + cfg.simulation.horizon);
  in.a = proofs::a_norm(cfg.certify.theta_max);
  in.variables = p.free;
  in.margin = p.margin;
  const analysis::tune::CertificateProblem cp(in);
  const auto starts = analysis::tune::tune_starts(cp.problem(), cp.file_point(), p.starts, p.seed);
  int evaluations = 0;
  for (auto _ : state) {
    const auto sols = analysis::tune::solve_multistart(cp.problem(), starts, {p.max_iter, 1e-8}, static_cast<int>(state.range(0)));
    evaluations = 0;
    for (const auto& s : sols) evaluations += s.evaluations;
  }
  state.counters["evaluations"] = evaluations;
}
BENCHMARK(BM_SmoothStage)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
