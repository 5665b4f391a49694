// Worst-case search on Scenario 2, FDOACM, N = 50 knots per channel, D = 10 rad/s², ϑ = 2π rad/s³,
// T = 10 s, RK4 h ≈ 1 ms (the numbers go to docs/PERFORMANCE.md and docs/worst_case.md):
//   BM_Simulation       one forward RK4 run of the discretised objective
//   BM_Gradient         forward run + discrete adjoint (the gradient); counter `ratio_vs_simulation`
//                       is the gradient's cost in simulations (forward run included);
//                       /0: hand-derived products (VjpMethod::kHand, analysis/closed_loop_vjp.h;
//                           what the default kAuto uses for fdoacm),
//                       /1: reverse-mode AD tape (kReverse, analysis/reverse_ad.h; the default before),
//                       /2: forward-mode AD products (kForward, Eigen AutoDiffScalar, the first method)
//   BM_StageProduct     one RK4 stage of the adjoint at a state of a run: /0 the double RHS (what a
//                       simulation stage costs), /1 the hand-derived product, /2 the taped RHS plus
//                       its sweep
//   BM_WorstCaseSearch  the whole search (screening, Ipopt starts, dopri5 confirmation, random search),
//                       /0: method slp (sequential LPs solved by Ipopt, the default), /1: method nlp
//                       (Ipopt on the whole NLP, L-BFGS); objective peak_error, PeakMethod::kTarget
#include <benchmark/benchmark.h>

#include <ctime>
#include <random>

#include "analysis/adjoint.h"
#include "analysis/closed_loop_vjp.h"
#include "analysis/worst_case.h"

namespace {

using namespace quadcert;

analysis::WorstCaseParams bench_params() {
  analysis::WorstCaseParams p;
  p.horizon = 10.0;
  p.disturbance_class.knots = 50;
  p.disturbance_class.bound = Vec3d::Constant(10.0);
  p.disturbance_class.rate = Vec3d::Constant(6.283185307179586);
  p.objective.kind = analysis::ObjectiveKind::kPeakError;
  p.objective.after = 2.0;
  p.dt = 1e-3;
  p.starts = 2;
  p.screen = 32;
  p.max_iter = 60;
  p.jobs = 1;
  return p;
}

controllers::ClosedLoopParams scenario2_fdoacm() { return controllers::ClosedLoopParams{}; }  // defaults: Scenario 2, fdoacm

analysis::Rk4Adjoint make_adjoint() {
  const auto p = bench_params();
  const long m = analysis::steps_per_interval(p.horizon, p.disturbance_class.knots, p.dt);
  const double h = p.horizon / (p.disturbance_class.knots - 1.0) / static_cast<double>(m);
  analysis::DisturbanceClass cls(p.disturbance_class, 0.0, p.horizon, h);
  analysis::ObjectiveParams obj = p.objective;
  obj.beta = 1e5;  // ≈ κ/E for E ≈ 1e-3 rad
  return analysis::Rk4Adjoint(scenario2_fdoacm(), cls, obj);
}

void BM_Simulation(benchmark::State& state) {
  auto adj = make_adjoint();
  std::mt19937_64 rng(1);
  Eigen::VectorXd z = adj.disturbance_class().bang_bang(rng);
  double sink = 0;
  for (auto _ : state) {
    z[0] = -z[0];  // a new point: no cached run
    sink += adj.evaluate(z, false).exact;
  }
  benchmark::DoNotOptimize(sink);
  state.counters["grid_steps"] = static_cast<double>(adj.grid_steps());
}
BENCHMARK(BM_Simulation)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_Gradient(benchmark::State& state) {
  auto adj = make_adjoint();
  const analysis::VjpMethod methods[] = {analysis::VjpMethod::kHand, analysis::VjpMethod::kReverse,
                                         analysis::VjpMethod::kForward};
  adj.set_vjp_method(methods[state.range(0)]);
  std::mt19937_64 rng(1);
  Eigen::VectorXd z = adj.disturbance_class().bang_bang(rng);
  // the cost of one simulation, for the ratio; CPU time of this process (the 2-core machine is
  // shared, and wall time under load mixes in other processes' work)
  auto cpu = [] {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  const double c0 = cpu();
  for (int i = 0; i < 20; ++i) {
    z[0] = -z[0];
    benchmark::DoNotOptimize(adj.evaluate(z, false).exact);
  }
  const double sim_s = (cpu() - c0) / 20;
  double total = 0;
  long n = 0;
  for (auto _ : state) {
    z[0] = -z[0];
    const double a = cpu();
    benchmark::DoNotOptimize(adj.evaluate(z, true).gradient[0]);
    total += cpu() - a;
    ++n;
  }
  state.counters["params"] = static_cast<double>(adj.disturbance_class().size());
  state.counters["ratio_vs_simulation"] = total / static_cast<double>(n) / sim_s;
  state.counters["fd_would_cost_simulations"] = 2.0 * adj.disturbance_class().size();
}
BENCHMARK(BM_Gradient)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_StageProduct(benchmark::State& state) {
  const controllers::ClosedLoopParams loop = scenario2_fdoacm();
  const model::ReferenceSample ref = model::evaluate(loop.reference, 3.0);
  controllers::State x = controllers::initial_state(loop, 0.0);
  for (int i = 0; i < controllers::kStateDim; ++i) x[static_cast<std::size_t>(i)] += 1e-3 * (i + 1);  // off the zeros
  const Vec3d d(2.0, -1.0, 0.5);
  controllers::State abar{}, f{};
  for (int i = 0; i < controllers::kStateDim; ++i) abar[static_cast<std::size_t>(i)] = 1.0 / (i + 1);
  double out[analysis::kVjpDim];
  analysis::rev::Tape tape;
  std::vector<double> adj;
  double sink = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x.data());
    switch (state.range(0)) {
      case 0: controllers::closed_loop_rhs(loop, ref, x.data(), d, f.data()); sink += f[4]; break;
      case 1:
        analysis::closed_loop_vjp(loop, ref, x.data(), d, abar.data(), nullptr, analysis::ObjectiveKind::kPeakError, out);
        sink += out[4];
        break;
      default: {
        using analysis::rev::Var;
        analysis::rev::Scope scope(tape);
        std::array<Var, controllers::kStateDim> xa, fa;
        for (int i = 0; i < 18; ++i) xa[static_cast<std::size_t>(i)] = Var::input(x[static_cast<std::size_t>(i)]);
        for (int i = 18; i < controllers::kStateDim; ++i) xa[static_cast<std::size_t>(i)] = Var(x[static_cast<std::size_t>(i)]);
        Vec3<Var> da;
        for (int j = 0; j < 3; ++j) da[j] = Var::input(d[j]);
        controllers::closed_loop_rhs(loop, ref, xa.data(), da, fa.data());
        adj.assign(static_cast<std::size_t>(tape.size()), 0.0);
        for (int i = 0; i < controllers::kStateDim; ++i) adj[static_cast<std::size_t>(fa[static_cast<std::size_t>(i)].i)] += abar[static_cast<std::size_t>(i)];
        adj[0] = 0.0;
        tape.sweep(adj);
        sink += adj[5];
        state.counters["tape_nodes"] = tape.size();
      }
    }
    benchmark::DoNotOptimize(sink);
  }
}
BENCHMARK(BM_StageProduct)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kNanosecond)->MinTime(1.0);

void BM_WorstCaseSearch(benchmark::State& state) {
  auto p = bench_params();
  p.method = state.range(0) == 0 ? analysis::WorstCaseParams::Method::kSlp : analysis::WorstCaseParams::Method::kNlp;
  analysis::WorstCaseResult r;
  for (auto _ : state) r = analysis::worst_case(scenario2_fdoacm(), p);
  state.counters["wall_s"] = r.wall_s;
  state.counters["ipopt_wall_s"] = r.ipopt_wall_s;
  state.counters["random_wall_s"] = r.random_wall_s;
  state.counters["random_search_simulations"] = static_cast<double>(r.random_search_simulations);
  state.counters["ipopt_over_random_pct"] = 100.0 * (r.objective - r.random_search_best) / r.random_search_best;
  state.counters["objective_rad"] = r.objective;
  state.counters["objective_true_rad"] = r.objective_true;
  state.counters["start_objective_rad"] = r.start_objective;
  state.counters["random_search_best_rad"] = r.random_search_best;
  state.counters["simulations"] = static_cast<double>(r.simulations);
  state.counters["gradients"] = static_cast<double>(r.gradients);
  state.counters["iterations_total"] = r.iterations_total;
  state.counters["confirmed"] = r.confirmed ? 1 : 0;
  const double sim = r.sim_seconds / std::max(1L, r.simulations - r.screen_simulations);
  state.counters["gradient_cost_ratio"] = r.gradients ? r.grad_seconds / static_cast<double>(r.gradients) / sim : 0;
}
BENCHMARK(BM_WorstCaseSearch)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
