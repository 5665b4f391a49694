// `quadcert sweep CONFIG --param PATH=SPEC [--param ...] [--samples N] [--what LIST] [--run NAME]
//  [--seed S] [--sampler sobol|random] [--chunk N] [--time-limit S] [--jobs N] [--out DIR] [--resume]`
// — a parameter sweep / Monte Carlo of the file (studies/sweep.h). Writes sweep.csv and
// sweep.json atomically; finished chunks are checkpointed in DIR/.sweep_checkpoint/ as they
// complete, so `--resume` after a killed run computes only what is missing. Under
// `mpirun -np N quadcert sweep ...` rank 0 hands out the chunks and writes the files; the CSV is
// byte-identical to the local run's.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "analysis/sweep_runner.h"
#include "apps/cli_flags.h"
#include "apps/commands.h"
#include "apps/config_warnings.h"
#include "apps/exit_codes.h"
#include "configs/config.h"
#include "reports/formats/output_dir.h"
#include "studies/sweep.h"

namespace quadcert::apps {

void add_sweep(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string config, out = "out/sweep", sampler = "sobol", what = "metrics", run;
    std::vector<std::string> params;
    long samples = 0, chunk = 0;
    long seed = 1;
    double time_limit = 0;
    int jobs = 1;
    bool resume = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("sweep", "Parameter sweep or Monte Carlo over any numeric parameter (local cores or MPI ranks)");
  sub->add_option("CONFIG", o->config, "YAML parameter file (its sweep: section; the flags override it)")->required();
  CLI::Option* f_param = sub->add_option(
      "--param", o->params,
      "PATH=SPEC, repeatable (replaces sweep.params): PATH a numeric parameter of the file (controller.C1, "
      "controller.C1[0], plant.J[2], observer.k, initial.x1[1], ...); SPEC lo:hi:n, lo:hi:n:log, a,b,c, "
      "uniform(lo,hi), normal(mu,sigma) or rel(±x%)");
  CLI::Option* f_samples = sub->add_option("--samples", o->samples, "draws per grid point for the distributions (sweep.samples)")
                               ->check(flags::integer(0, 100000000));
  CLI::Option* f_what = sub->add_option(
      "--what", o->what, "quantities per point, comma-separated: metrics, spec, certificate, certificate_all, margins, worst_case (sweep.what)");
  CLI::Option* f_run = sub->add_option("--run", o->run, "run (controller) evaluated: ndi, facm, fdoacm or ccfntsm (sweep.run; default: the first)");
  CLI::Option* f_seed = sub->add_option("--seed", o->seed, "seed of the draws (sweep.seed)")->check(flags::integer(0, 4294967295LL));
  CLI::Option* f_sampler = sub->add_option("--sampler", o->sampler, "draws: sobol (scrambled low-discrepancy) or random (sweep.sampler)")
                               ->check(CLI::IsMember({"sobol", "random"}));
  CLI::Option* f_chunk = sub->add_option("--chunk", o->chunk, "points per chunk, 0: automatic (sweep.chunk)")->check(flags::integer(0, 1000000));
  CLI::Option* f_limit = sub->add_option("--time-limit", o->time_limit,
                                         "per-point wall-time limit, s, 0: none (sweep.time_limit); a point over it is a 'timeout' row")
                             ->check(flags::number(0, true, 1e9));
  CLI::Option* f_jobs = sub->add_option("--jobs", o->jobs, "local worker processes (sweep.jobs; under mpirun: one per rank)")
                            ->check(flags::integer(1, 256));
  sub->add_flag("--resume", o->resume, "reuse the finished chunks of DIR/.sweep_checkpoint (same file, parameters, quantities)");
  sub->add_option("--out", o->out, "output directory (sweep.csv, sweep.json)")->capture_default_str();
  sub->callback([=, &result] {
    const int rank = analysis::sweep::mpi_world_size() > 1 ? analysis::sweep::mpi_rank() : 0;
    const config::Config cfg = config::load_config(o->config);
    if (rank == 0) print_warnings(cfg, std::cerr);
    studies::SweepOptions opts = config::read_sweep(cfg);  // the section, then the flags over it
    if (f_param->count()) opts.params = o->params;
    if (f_samples->count()) opts.samples = o->samples;
    if (f_seed->count()) opts.seed = static_cast<std::uint64_t>(o->seed);
    if (f_sampler->count()) opts.sampler = o->sampler == "random" ? analysis::sweep::Sampler::kRandom : analysis::sweep::Sampler::kSobol;
    if (f_run->count()) opts.run = o->run;
    if (f_chunk->count()) opts.runner.chunk_size = o->chunk;
    if (f_limit->count()) opts.time_limit = o->time_limit;
    if (f_jobs->count()) opts.runner.jobs = o->jobs;
    if (f_what->count()) {
      opts.what.clear();
      for (std::size_t a = 0, b; a <= o->what.size(); a = b + 1) {
        b = o->what.find(',', a);
        if (b == std::string::npos) b = o->what.size();
        if (b > a) opts.what.push_back(o->what.substr(a, b - a));
      }
    }
    std::string what_text;
    for (const auto& w : opts.what) what_text += (what_text.empty() ? "" : ",") + w;
    const std::filesystem::path checkpoint = std::filesystem::path(o->out) / ".sweep_checkpoint";
    opts.runner.checkpoint_dir = checkpoint.string();
    opts.runner.resume = o->resume;
    const analysis::sweep::Design design = studies::sweep_design(cfg, opts);  // every problem, before any rank computes
    std::optional<reports::OutputDir> dir;
    if (rank == 0) {
      dir.emplace(o->out, result.run);  // created (and checked) before the long run
      std::cerr << fmt::format("sweep: {} points ({}) of {}, {} on {}\n", design.size(), design.kind(), cfg.name, what_text,
                               analysis::sweep::mpi_world_size() > 1
                                   ? fmt::format("{} MPI ranks", analysis::sweep::mpi_world_size())
                                   : fmt::format("{} process(es)", opts.runner.jobs));
    }
    const studies::SweepResult r = studies::run_sweep(cfg, opts);
    if (!r.root) {
      result.code = kExitOk;
      return;
    }
    dir->write("sweep.csv", r.csv);
    dir->write("sweep.json", r.json.dump(2) + "\n");
    dir->commit();
    std::error_code ec;
    std::filesystem::remove_all(checkpoint, ec);  // the run is complete: nothing to resume
    for (const auto& n : r.json["notes"]) std::cerr << "sweep: NOTE: " << n.get<std::string>() << "\n";
    const auto& c = r.json["counts"];
    std::cerr << fmt::format("sweep: {} ok, {} failed, {} timeout, {} invalid; {} chunks ({} resumed); {:.1f} s; wrote {}/sweep.csv\n",
                             c["ok"].get<long>(), c["failed"].get<long>(), c["timeout"].get<long>(), c["invalid"].get<long>(),
                             r.run.chunks, r.run.resumed_chunks, r.json["wall_s"].get<double>(), o->out);
    // The per-row probabilities of the certificate's columns ("T2s.Pi[p].holds") are in sweep.json
    // and the report; the terminal gets the summary ones.
    long per_row = 0;
    for (const auto& p : r.json["probabilities"]) {
      const std::string name = p["name"].get<std::string>();
      if (name.find('[') != std::string::npos) {
        ++per_row;
        continue;
      }
      std::cerr << fmt::format("sweep: P({}) = {:.4g}, 95 % CI [{:.4g}, {:.4g}] (Clopper-Pearson, {} of {})\n", name,
                               p["p"].get<double>(), p["ci95"][0].get<double>(), p["ci95"][1].get<double>(),
                               p["successes"].get<long>(), p["trials"].get<long>());
      // the conditions on the gains alone are not the certificate: say which rows they leave out
      if (name == "conditions_hold") std::cerr << fmt::format("sweep:   conditions_hold = {}\n", p.value("description", ""));
    }
    if (per_row > 0)
      std::cerr << fmt::format("sweep: and {} per-row probabilities of the certificate in {}/sweep.json\n", per_row, o->out);
    result.code = kExitOk;
  });
}

}  // namespace quadcert::apps
