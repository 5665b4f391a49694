// `quadcert reproduce [--out DIR] [--jobs N] [--configs DIR]`: everything of the paper's Section 4
// (Scenario 1, Scenario 2, Fig. 3), the claims of MODEL.md §7 checked, and the HTML report.
//
// Writes into DIR (all or nothing, through OutputDir):
//   s1_facm.csv s1_ndi.csv s2_fdoacm.csv s2_facm.csv s2_ccfntsm.csv fig3.csv   every plotted series, 5 ms
//   full/<same names>                                                        the same at the full 1 ms rate
//   certificate_paper_s1.json certificate_paper_s2.json   `quadcert certify` of both gain sets
//   worst_case.json worst_disturbance.csv trajectory.csv worst_progress.csv   `quadcert worst-case` on Scenario 2 (--worst-case)
//   margins.json scans/<margin>.csv edges/<margin>.csv   `quadcert margins` of Scenario 2 (paper_s2.yaml's margins:; --margins)
//   summary.json   configs (text + SHA-256), per-run settings, status and metrics, claims with verdicts,
//                  the certificates' verdicts (every check: value, margin, holds, required, vacuous)
//   index.html     the self-contained report (reports/html_report.h)
// Independent simulations run on --jobs threads; each result lands in its own slot, so the files
// are byte-identical whatever --jobs is.
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "analysis/metrics.h"
#include "analysis/worst_case.h"
#include "configs/certify_config.h"
#include "configs/margins_section.h"
#include "proofs_numeric/certify.h"
#include "reports/certificate_json.h"
#include "apps/cli_flags.h"
#include "apps/commands.h"
#include "configs/config.h"
#include "apps/exit_codes.h"
#include "reports/roa_outputs.h"
#include "reports/worst_case_outputs.h"
#include "model/disturbance.h"
#include "reports/claims.h"
#include "reports/data_dirs.h"
#include "reports/fig3_csv.h"
#include "reports/html_report.h"
#include "reports/margins_files.h"
#include "reports/output_dir.h"
#include "reports/run_inputs.h"
#include "reports/run_json.h"
#include "reports/trajectory_csv.h"

namespace quadcert::apps {
namespace {

using nlohmann::json;

/// The plotted CSVs keep every 5th row of the 1 ms output (5 ms).
constexpr double kPlotDt = 5e-3;

struct RunJob {
  std::string role;            ///< s1_facm, ...
  const config::Config* cfg;
  const config::RunSpec* spec;
  // results
  controllers::SimulationResult result;
  analysis::RunMetrics metrics{};
  std::string csv, full_csv;
  double wall_s = 0;
};

std::size_t stride_for(double output_dt) {
  const double s = kPlotDt / output_dt;
  return s < 1.5 ? 1 : static_cast<std::size_t>(std::lround(s));
}

json integrator_json(const model::IntegratorParams& p) {
  return {{"kind", std::string(model::to_string(p.kind))}, {"rtol", p.rtol}, {"atol", p.atol}, {"dt", p.dt},
          {"max_step", p.max_step}};
}

json config_json(const config::Config& c) {
  return {{"name", c.name}, {"title", c.title}, {"path", c.path}, {"sha256", c.sha256}, {"text", c.text}};
}

/// Runs `tasks` on `jobs` threads (each task once); progress lines go to stderr as tasks finish.
void run_parallel(std::vector<std::function<std::string()>>& tasks, int jobs) {
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex mu;
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next++;
      if (i >= tasks.size()) return;
      {
        std::lock_guard<std::mutex> lock(mu);
        if (error) return;
      }
      try {
        const std::string what = tasks[i]();
        std::lock_guard<std::mutex> lock(mu);
        std::cerr << fmt::format("reproduce: [{}/{}] {}\n", ++done, tasks.size(), what);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
      }
    }
  };
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(tasks.size())));
  std::vector<std::thread> threads;
  for (int k = 1; k < n; ++k) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

void add_reproduce(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string out = "out/reproduce", configs, worst_case = "config", margins = "config", roa = "quick";
    int jobs = 1;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "reproduce",
      "Reproduce the paper's Section 4 (Scenario 1, Scenario 2, Fig. 3), check its claims and write the HTML report");
  sub->add_option("--out", o->out, "output directory (index.html, summary.json, CSVs)")->capture_default_str();
  sub->add_option("--jobs", o->jobs, "simulations run in parallel (results do not depend on it)")
      ->capture_default_str()
      ->check(flags::integer(1, 64));
  sub->add_option("--configs", o->configs,
                  "directory holding paper_s1.yaml, paper_s2.yaml, paper_fig3.yaml (default: the installed "
                  "<prefix>/share/quadcert/configs next to this executable, else the source tree's, else ./configs)");
  sub->add_option("--worst-case", o->worst_case,
                  "worst-case disturbance search on Scenario 2: config (paper_s2.yaml's worst_case: settings; a few "
                  "seconds with the default SLP method), quick (2 starts x 15 iterations) or none")
      ->capture_default_str()
      ->check(CLI::IsMember({"quick", "config", "none"}));
  sub->add_option("--margins", o->margins,
                  "margins of Scenario 2 (reports/margins_files.h, as `quadcert margins`): config (paper_s2.yaml's "
                  "margins: section; all 15 margins take ~6 s CPU) or none")
      ->capture_default_str()
      ->check(CLI::IsMember({"config", "none"}));
  sub->add_option("--roa", o->roa,
                  "region of attraction of Scenario 2's FDOACM run (reports/roa_outputs.h, as `quadcert roa`): quick "
                  "(paper_s2.yaml's roa: settings at 2,048 box samples, 512 per slice, 100 x 100 cells), config "
                  "(the section as it is) or none")
      ->capture_default_str()
      ->check(CLI::IsMember({"quick", "config", "none"}));
  sub->callback([o, &result] {
    const auto t_start = std::chrono::steady_clock::now();
    const std::string dir = o->configs.empty() ? reports::paper_configs_dir().string() : o->configs;
    const config::Config s1 = config::load_config(dir + "/paper_s1.yaml");
    const config::Config s2 = config::load_config(dir + "/paper_s2.yaml");
    const config::Config f3 = config::load_config(dir + "/paper_fig3.yaml");
    if (!f3.fig3) throw InputError(f3.path + ": fig3", "", "missing: the Fig. 3 comparison needs a `fig3:` section");

    // Scenario 2's FACM is the run without observer; find each run by controller.
    std::vector<RunJob> jobs = {{"s1_facm", &s1, &s1.run("facm"), {}, {}, {}, {}, 0},
                                {"s1_ndi", &s1, &s1.run("ndi"), {}, {}, {}, {}, 0},
                                {"s2_fdoacm", &s2, &s2.run("fdoacm"), {}, {}, {}, {}, 0},
                                {"s2_facm", &s2, &s2.run("facm"), {}, {}, {}, {}, 0},
                                {"s2_ccfntsm", &s2, &s2.run("ccfntsm"), {}, {}, {}, {}, 0}};
    controllers::ScalarResult fig3;
    std::string fig3_csv, fig3_full;

    std::vector<std::function<std::string()>> tasks;
    // The slowest first (CCFNTSM runs RK4 at 1e-5 s), so two threads finish together.
    for (std::size_t k : {std::size_t{4}, std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{3}}) {
      tasks.push_back([&, k] {
        RunJob& j = jobs[k];
        const auto t0 = std::chrono::steady_clock::now();
        const auto loop = j.cfg->loop_for(*j.spec);
        const auto sp = j.cfg->simulation_for(*j.spec);
        analysis::MetricsRun mr = analysis::simulate_with_metrics(loop, sp, j.cfg->metrics);  // full-rate metrics
        j.result = std::move(mr.result);
        j.metrics = mr.metrics;
        if (!j.result.ok)
          throw NumericalError(fmt::format("{} ({}): {}", j.role, j.spec->label, j.result.message), j.result.t_end,
                               j.result.variable);
        j.csv = reports::trajectory_csv(j.result.records, stride_for(sp.output_dt));
        j.full_csv = reports::trajectory_csv(j.result.records);
        j.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return fmt::format("{} ({}, {}) simulated in {:.2f} s, {} rhs evaluations", j.role, j.cfg->name, j.spec->label,
                           j.wall_s, j.result.stats.rhs_evals);
      });
    }
    tasks.push_back([&] {
      const auto t0 = std::chrono::steady_clock::now();
      fig3 = controllers::simulate_fig3(*f3.fig3);
      if (!fig3.ok) throw NumericalError("fig3: " + fig3.message);
      fig3_csv = reports::fig3_csv(fig3.records, stride_for(f3.fig3->output_dt));
      fig3_full = reports::fig3_csv(fig3.records);
      return fmt::format("fig3 (FDO vs [31]) simulated in {:.2f} s",
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    });
    std::cerr << fmt::format("reproduce: {} simulations on {} thread(s) → {}\n", tasks.size(), o->jobs, o->out);
    run_parallel(tasks, o->jobs);

    // Certificates of both gain sets (proofs_numeric/certify.h, the same as `quadcert certify`) and the
    // worst-case search on Scenario 2 (reports/worst_case_outputs.h, the same as `quadcert worst-case`).
    // Ipopt's MUMPS is not thread-safe, so with --jobs > 1 they run in forked processes; the
    // simulation threads above have all joined. Bad settings are found here, in this process.
    const std::vector<const config::Config*> cert_cfgs = {&s1, &s2};
    std::optional<config::WorstCaseConfig> wc;
    if (o->worst_case != "none") {
      wc = config::read_worst_case(s2);
      if (o->worst_case == "quick") {
        // For a worst_case: section set up for minutes; the report shows these settings next to the result.
        wc->params.starts = 2;
        wc->params.max_iter = 15;
        wc->params.screen = 32;
      }
      wc->params.jobs = 1;  // inside one worker process
    }
    std::optional<config::MarginsConfig> mc;
    if (o->margins != "none") {
      mc = config::read_margins(s2);
      mc->params.jobs = 1;  // inside one worker process (the result does not depend on it)
      (void)s2.run(mc->controller);
    }
    std::optional<config::RoaConfig> rc;
    if (o->roa != "none") {
      rc = config::read_roa(s2);
      rc->controller = "fdoacm";
      if (o->roa == "quick") {
        rc->box_params.samples = std::min(rc->box_params.samples, 2048);
        rc->slice_samples = std::min(rc->slice_samples, 512);
        rc->cells.nx = std::min(rc->cells.nx, 100);
        rc->cells.ny = std::min(rc->cells.ny, 100);
      }
      rc->box_params.jobs = rc->cells.jobs = 1;  // inside one worker process
      (void)s2.run(rc->controller);
    }
    // task order: certificates, [worst case], [margins], [roa]; with 2 workers, worker w runs tasks w, w + 2
    const int n_cert = static_cast<int>(cert_cfgs.size());
    const int i_worst = wc ? n_cert : -1, i_margins = mc ? n_cert + (wc ? 1 : 0) : -1;
    const int i_roa = rc ? n_cert + (wc ? 1 : 0) + (mc ? 1 : 0) : -1;
    const int n_tasks = n_cert + (wc ? 1 : 0) + (mc ? 1 : 0) + (rc ? 1 : 0);
    const auto t_cert = std::chrono::steady_clock::now();
    std::cerr << fmt::format("reproduce: certifying {} and {}{}{}{} ({} process(es))\n", s1.name, s2.name,
                             wc ? fmt::format(", worst-case search on {} ({})", s2.name, o->worst_case) : "",
                             mc ? fmt::format(", margins of {}", s2.name) : "",
                             rc ? fmt::format(", region of attraction of {} ({})", s2.name, o->roa) : "", std::min(o->jobs, n_tasks));
    std::vector<json> certificates;
    std::optional<json> worst, margins, roa;
    {
      const auto texts = analysis::process_map(n_tasks, o->jobs, [&](int i) -> std::string {
        if (i < static_cast<int>(cert_cfgs.size()))
        {
          const config::Config& c = *cert_cfgs[static_cast<std::size_t>(i)];
          // as `quadcert certify`: the theorems plus the margin rows of margins.thresholds
          const proofs::CertifyResult r = config::certify_config(c).result;
          return reports::certificate_json(c, r.checks, r.policy).dump();
        }
        if (i == i_roa) {
          const reports::RoaOutputs r = reports::roa_outputs(s2, *rc);
          json files = {{"roa.json", r.json.dump(2) + "\n"}, {"roa_samples.csv", r.samples_csv}};
          for (const auto& [name, text] : r.cell_csvs) files[name] = text;
          for (const auto& [name, text] : r.slice_csvs) files[name] = text;
          const auto& c = r.study.box.counts;
          return json{{"files", files}, {"counts", {c[0], c[1], c[2], c[3]}}}.dump();
        }
        if (i == i_margins) {
          const reports::MarginsFiles m = reports::margins_files(s2, *mc);
          return json{{"files", m.files}, {"summary", m.summary}, {"simulations", m.result.simulations},
                      {"wall_s", m.wall_s}}.dump();
        }
        const reports::WorstCaseFiles f = reports::run_worst_case(s2, *wc, {});
        return json{{"json", f.json}, {"disturbance_csv", f.disturbance_csv}, {"trajectory_csv", f.trajectory_csv},
                    {"progress_csv", f.progress_csv}}.dump();
      });
      for (std::size_t i = 0; i < texts.size(); ++i) {
        if (i < cert_cfgs.size()) certificates.push_back(json::parse(texts[i]));
        else if (static_cast<int>(i) == i_worst) worst = json::parse(texts[i]);
        else if (static_cast<int>(i) == i_margins) margins = json::parse(texts[i]);
        else if (static_cast<int>(i) == i_roa) roa = json::parse(texts[i]);
      }
    }
    std::cerr << fmt::format("reproduce: checked the theorems{}{} in {:.1f} s\n", worst ? ", searched the worst case" : "",
                             margins ? ", measured the margins" : "",
                             std::chrono::duration<double>(std::chrono::steady_clock::now() - t_cert).count());
    if (worst) {
      const json& w = (*worst)["json"];
      std::cerr << fmt::format("reproduce: worst case ({}): {} = {:.6g} {} (re-simulated {:.6g}), random search {:.6g} ({}), {}\n",
                               o->worst_case, w["objective_name"].get<std::string>(), w["objective"].get<double>(),
                               w["objective_unit"].get<std::string>(), w["objective_true"].get<double>(),
                               w["random_search_best"].is_number() ? w["random_search_best"].get<double>() : std::nan(""),
                               w["ipopt_vs_random_search"].is_string() ? w["ipopt_vs_random_search"].get<std::string>() : "no comparison",
                               w["confirmed"].get<bool>() ? "confirmed" : "INCONCLUSIVE: " + w["inconclusive_reason"].get<std::string>());
    }

    // Claims, from the full-rate signals.
    reports::ClaimInputs ci;
    auto sig = [&](std::size_t k) {
      return reports::run_signals(jobs[k].role, jobs[k].spec->label, jobs[k].result.records, jobs[k].metrics);
    };
    ci.s1_facm = sig(0);
    ci.s1_ndi = sig(1);
    ci.s2_fdoacm = sig(2);
    ci.s2_facm = sig(3);
    ci.s2_ccfntsm = sig(4);
    const auto s2_sim = s2.simulation_for(*jobs[2].spec);
    for (const auto& jump : model::Disturbance(s2.loop_for(*jobs[2].spec).disturbance)
                                .jumps(s2_sim.t0, s2_sim.t0 + s2_sim.horizon))
      ci.s2_steps.push_back(jump.time);
    ci.fig3 = reports::fig3_signals(fig3.records);
    ci.settle_band = s2.metrics.settle_band;
    ci.observer_after = s2.metrics.observer_after;
    const reports::ClaimThresholds th;
    const auto claims = reports::evaluate_claims(ci, th);

    json runs = json::array();
    reports::FileTexts files;
    for (const auto& j : jobs) {
      const auto loop = j.cfg->loop_for(*j.spec);
      const auto sp = j.cfg->simulation_for(*j.spec);
      const std::string csv = j.role + ".csv";
      runs.push_back({{"role", j.role},
                      {"scenario", j.cfg->name},
                      {"scenario_title", j.cfg->title},
                      {"controller", std::string(controllers::to_string(j.spec->controller))},
                      {"dhat", std::string(controllers::to_string(j.spec->dhat))},
                      {"label", j.spec->label},
                      {"csv", csv},
                      {"full_csv", "full/" + csv},
                      {"u_max", {loop.plant.u_max[0], loop.plant.u_max[1], loop.plant.u_max[2]}},
                      {"horizon", sp.horizon},
                      {"output_dt", sp.output_dt},
                      {"plot_dt", sp.output_dt * static_cast<double>(stride_for(sp.output_dt))},
                      {"integrator", integrator_json(sp.integrator)},
                      {"sampled", loop.sampled.enabled},
                      {"simulation", reports::simulation_status_json(j.result)},
                      {"metrics", reports::metrics_json(j.metrics)}});
      files[csv] = j.csv;
    }
    files["fig3.csv"] = fig3_csv;
    json cert_summary = json::array();
    for (std::size_t i = 0; i < certificates.size(); ++i) {
      const std::string file = "certificate_" + cert_cfgs[i]->name + ".json";
      files[file] = certificates[i].dump(2) + "\n";
      json checks = json::array();
      int req = 0, req_fail = 0, vacuous = 0;
      for (const auto& k : certificates[i]["checks"]) {
        const bool vac = reports::check_is_vacuous(k);
        vacuous += vac;
        const bool required = k.value("required", false);
        req += required;
        req_fail += required && !k.value("holds", false);
        checks.push_back({{"id", k["id"]}, {"channel", k["channel"]}, {"form", k["form"]}, {"value", k["value"]},
                          {"margin", k["margin"]}, {"holds", k["holds"]}, {"required", required}, {"vacuous", vac}});
      }
      std::cerr << fmt::format("reproduce: {}: {} ({} of {} required checks fail, {} vacuous; {})\n", cert_cfgs[i]->name,
                               certificates[i].value("certified", false) ? "CERTIFIED" : "NOT CERTIFIED", req_fail, req,
                               vacuous, file);
      cert_summary.push_back({{"config", cert_cfgs[i]->name},
                              {"file", file},
                              {"certified", certificates[i].value("certified", false)},
                              {"checks_total", checks.size()},
                              {"required", req},
                              {"required_failing", req_fail},
                              {"vacuous", vacuous},
                              {"checks", checks}});
    }
    if (margins) {
      std::cerr << (*margins)["summary"].get<std::string>();
      std::cerr << fmt::format("reproduce: margins of {}: {} simulations in {:.1f} s (margins.json)\n", s2.name,
                               (*margins)["simulations"].get<int>(), (*margins)["wall_s"].get<double>());
      for (const auto& [name, text] : (*margins)["files"].items()) files[name] = text.get<std::string>();
    }
    if (roa) {
      const json& c = (*roa)["counts"];
      std::cerr << fmt::format("reproduce: region of attraction of {} ({}): box {} converged, {} diverged, {} singular, {} "
                               "undecided (sampled; roa.json)\n",
                               s2.name, o->roa, c[0].get<long>(), c[1].get<long>(), c[2].get<long>(), c[3].get<long>());
      for (const auto& [name, text] : (*roa)["files"].items()) files[name] = text.get<std::string>();
    }
    if (worst) {
      json w = (*worst)["json"];
      w["mode"] = o->worst_case;
      files["worst_case.json"] = w.dump(2) + "\n";
      files["worst_disturbance.csv"] = (*worst)["disturbance_csv"].get<std::string>();
      files["trajectory.csv"] = (*worst)["trajectory_csv"].get<std::string>();
      files["worst_progress.csv"] = (*worst)["progress_csv"].get<std::string>();
    }
    json summary = {
        {"command", "quadcert reproduce"},
        {"version", reports::version()},
        {"title", "Reproduction of the paper's Section 4: Scenario 1, Scenario 2 and Fig. 3"},
        {"configs", json::array({config_json(s1), config_json(s2), config_json(f3)})},
        {"settle_band", s2.metrics.settle_band},
        {"observer_after", s2.metrics.observer_after},
        {"runs", runs},
        {"s2_disturbance_steps", ci.s2_steps},
        {"fig3",
         {{"csv", "fig3.csv"},
          {"full_csv", "full/fig3.csv"},
          {"config", f3.name},
          {"output_dt", f3.fig3->output_dt},
          {"integrator", integrator_json(f3.fig3->integrator)},
          {"rhs_evals", fig3.stats.rhs_evals}}},
        {"claim_thresholds", th.to_json()},
        {"claims", reports::claims_json(claims)},
        {"certificates", cert_summary},
        {"worst_case",
         worst ? json{{"mode", o->worst_case},
                      {"file", "worst_case.json"},
                      {"objective_name", (*worst)["json"]["objective_name"]},
                      {"objective", (*worst)["json"]["objective"]},
                      {"objective_true", (*worst)["json"]["objective_true"]},
                      {"confirmed", (*worst)["json"]["confirmed"]},
                      {"verdict", (*worst)["json"]["verdict"]},
                      {"inconclusive_reason", (*worst)["json"]["inconclusive_reason"]},
                      {"random_search_best", (*worst)["json"]["random_search_best"]},
                      {"ipopt_vs_random_search", (*worst)["json"]["ipopt_vs_random_search"]}}
               : json(nullptr)},
    };
    files["summary.json"] = summary.dump(2) + "\n";

    // The page is made from exactly the texts written, as `quadcert report` would read them back.
    const std::string html = reports::render_report_html(reports::parse_run_inputs(files, o->out));

    reports::OutputDir out(o->out);
    for (const auto& [name, text] : files) out.write(name, text);
    for (const auto& j : jobs) out.write("full/" + j.role + ".csv", j.full_csv);
    out.write("full/fig3.csv", fig3_full);
    out.write("index.html", html);
    out.commit();

    int holds = 0;
    for (const auto& c : claims) holds += c.verdict == reports::Verdict::kHolds;
    std::cerr << fmt::format("reproduce: {} of {} claims of the paper hold; wrote {}/index.html ({:.1f} MiB) in {:.1f} s\n",
                             holds, claims.size(), o->out, static_cast<double>(html.size()) / (1 << 20),
                             std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count());
    result.code = kExitOk;
  });
}

}  // namespace quadcert::apps
