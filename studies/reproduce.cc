#include "studies/reproduce.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <type_traits>

#include "analysis/metrics.h"
#include "common/process_pool.h"
#include "common/wire.h"
#include "studies/certify.h"
#include "configs/config.h"
#include "configs/margins_section.h"
#include "configs/roa_section.h"
#include "configs/worst_case_section.h"
#include "controllers/homogeneous_observer.h"
#include "model/disturbance.h"
#include "reports/formats/certificate_json.h"
#include "studies/paper/claims.h"
#include "studies/paper/fig3_csv.h"
#include "reports/html/page.h"
#include "studies/margins.h"
#include "reports/formats/output_dir.h"
#include "studies/roa.h"
#include "reports/formats/run_json.h"
#include "reports/formats/trajectory_csv.h"
#include "studies/worst_case.h"

namespace quadcert::studies {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

/// The plotted CSVs keep every 5th row of the 1 ms output (5 ms).
constexpr double kPlotDt = 5e-3;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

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

// ---- a simulation's result through the worker pipe (common/wire.h: doubles bit-exact) --------

void put(wire::Writer& w, const Vec3d& v) { w.raw(v.data(), 3 * sizeof(double)); }
Vec3d get3(wire::Reader& r) {
  Vec3d v;
  r.raw(v.data(), 3 * sizeof(double));
  return v;
}

// A new Record field must be added to both functions below; the size check catches a forgotten one.
static_assert(sizeof(controllers::Record) == 43 * sizeof(double), "controllers::Record changed: update encode/decode");
static_assert(std::is_trivially_copyable_v<analysis::RunMetrics>);

void encode_records(wire::Writer& w, const std::vector<controllers::Record>& rs) {
  w.l(static_cast<long>(rs.size()));
  for (const auto& r : rs) {
    w.d(r.t);
    for (const Vec3d* v : {&r.x1, &r.x2, &r.x1d, &r.e1, &r.e2, &r.lambda1, &r.lambda2, &r.x2d, &r.u, &r.u1, &r.d,
                           &r.dhat, &r.xhat2, &r.dhat_obs})
      put(w, *v);
  }
}

std::vector<controllers::Record> decode_records(wire::Reader& rd) {
  std::vector<controllers::Record> rs(static_cast<std::size_t>(rd.l()));
  for (auto& r : rs) {
    r.t = rd.d();
    for (Vec3d* v : {&r.x1, &r.x2, &r.x1d, &r.e1, &r.e2, &r.lambda1, &r.lambda2, &r.x2d, &r.u, &r.u1, &r.d, &r.dhat,
                     &r.xhat2, &r.dhat_obs})
      *v = get3(rd);
  }
  return rs;
}

/// One of the five attitude runs, as the parent needs it.
struct Run {
  std::string role;  ///< s1_facm, …
  const config::Config* cfg;
  const config::RunSpec* spec;
  controllers::SimulationResult result;
  analysis::RunMetrics metrics{};
  std::string csv, full_csv, line;
};

std::string simulate_run(const Run& j) {
  const auto t0 = Clock::now();
  const auto loop = j.cfg->loop_for(*j.spec);
  const auto sp = j.cfg->simulation_for(*j.spec);
  const analysis::MetricsRun mr = analysis::simulate_with_metrics(loop, sp, j.cfg->metrics);  // full-rate metrics
  const controllers::SimulationResult& r = mr.result;
  if (!r.ok) throw NumericalError(fmt::format("{} ({}): {}", j.role, j.spec->label, r.message), r.t_end, r.variable);
  wire::Writer w;
  encode_records(w, r.records);
  w.d(r.t_end);
  for (long v : {r.stats.rhs_evals, r.stats.steps, r.stats.segments}) w.l(v);
  w.raw(&mr.metrics, sizeof mr.metrics);
  w.s(reports::trajectory_csv(r.records, stride_for(sp.output_dt)));
  w.s(reports::trajectory_csv(r.records));
  w.s(fmt::format("{} ({}, {}) simulated in {:.2f} s, {} rhs evaluations", j.role, j.cfg->name, j.spec->label,
                  seconds_since(t0), r.stats.rhs_evals));
  return std::move(w.buf);
}

void decode_run(const std::string& blob, Run& j) {
  wire::Reader r{blob};
  j.result.records = decode_records(r);
  j.result.t_end = r.d();
  j.result.stats.rhs_evals = r.l();
  j.result.stats.steps = r.l();
  j.result.stats.segments = r.l();
  r.raw(&j.metrics, sizeof j.metrics);
  j.csv = r.s();
  j.full_csv = r.s();
  j.line = r.s();
}

struct Fig3Run {
  std::vector<controllers::ScalarRecord> records;
  long rhs_evals = 0;
  std::string csv, full_csv, line;
};

std::string simulate_fig3(const config::Config& f3) {
  const auto t0 = Clock::now();
  const controllers::ScalarResult r = controllers::simulate_fig3(*f3.fig3);
  if (!r.ok) throw NumericalError("fig3: " + r.message);
  wire::Writer w;
  w.l(static_cast<long>(r.records.size()));
  for (const auto& s : r.records)
    for (double v : {s.t, s.x, s.d, s.dhat_fdo, s.dhat_hom}) w.d(v);
  w.l(r.stats.rhs_evals);
  w.s(fig3_csv(r.records, stride_for(f3.fig3->output_dt)));
  w.s(fig3_csv(r.records));
  w.s(fmt::format("fig3 (FDO vs [31]) simulated in {:.2f} s", seconds_since(t0)));
  return std::move(w.buf);
}

Fig3Run decode_fig3(const std::string& blob) {
  wire::Reader r{blob};
  Fig3Run f;
  f.records.resize(static_cast<std::size_t>(r.l()));
  for (auto& s : f.records) {
    s.t = r.d();
    s.x = r.d();
    s.d = r.d();
    s.dhat_fdo = r.d();
    s.dhat_hom = r.d();
  }
  f.rhs_evals = r.l();
  f.csv = r.s();
  f.full_csv = r.s();
  f.line = r.s();
  return f;
}

/// summary.json's entry of one certificate (and a progress line).
json certificate_summary(const json& cert, const std::string& config_name, const std::string& file, std::string& line) {
  json checks = json::array();
  int req = 0, req_fail = 0, vacuous = 0;
  for (const auto& k : cert["checks"]) {
    const bool vac = reports::check_is_vacuous(k);
    vacuous += vac;
    const bool required = k.value("required", false);
    req += required;
    req_fail += required && !k.value("holds", false);
    checks.push_back({{"id", k["id"]}, {"channel", k["channel"]}, {"form", k["form"]}, {"value", k["value"]},
                      {"margin", k["margin"]}, {"holds", k["holds"]}, {"required", required}, {"vacuous", vac}});
  }
  const bool certified = cert.value("certified", false);
  line = fmt::format("{}: {} ({} of {} required checks fail, {} vacuous; {})", config_name,
                     certified ? "CERTIFIED" : "NOT CERTIFIED", req_fail, req, vacuous, file);
  return {{"config", config_name}, {"file", file},         {"certified", certified}, {"checks_total", checks.size()},
          {"required", req},       {"required_failing", req_fail}, {"vacuous", vacuous}, {"checks", checks}};
}

json worst_case_summary(const json& w, const std::string& mode) {
  return {{"mode", mode},
          {"file", "worst_case.json"},
          {"objective_name", w["objective_name"]},
          {"objective", w["objective"]},
          {"objective_true", w["objective_true"]},
          {"confirmed", w["confirmed"]},
          {"verdict", w["verdict"]},
          {"inconclusive_reason", w["inconclusive_reason"]},
          {"random_search_best", w["random_search_best"]},
          {"ipopt_vs_random_search", w["ipopt_vs_random_search"]}};
}

std::string worst_case_line(const json& w, const std::string& mode) {
  return fmt::format("worst case ({}): {} = {:.6g} {} (re-simulated {:.6g}), random search {:.6g} ({}), {}", mode,
                     w["objective_name"].get<std::string>(), w["objective"].get<double>(),
                     w["objective_unit"].get<std::string>(), w["objective_true"].get<double>(),
                     w["random_search_best"].is_number() ? w["random_search_best"].get<double>() : std::nan(""),
                     w["ipopt_vs_random_search"].is_string() ? w["ipopt_vs_random_search"].get<std::string>()
                                                             : "no comparison",
                     w["confirmed"].get<bool>() ? "confirmed"
                                                : "INCONCLUSIVE: " + w["inconclusive_reason"].get<std::string>());
}

}  // namespace

Problems ReproduceOptions::validate() const {
  Problems ps;
  auto member = [&](const char* field, const std::string& v, std::initializer_list<std::string_view> ok) {
    for (std::string_view o : ok)
      if (v == o) return;
    std::string list;
    for (std::string_view o : ok) list += (list.empty() ? "" : ", ") + std::string(o);
    ps.push_back({field, v, "must be one of " + list});
  };
  if (configs_dir.empty()) ps.push_back({"configs_dir", "", "must name the directory holding paper_s1.yaml, paper_s2.yaml, paper_fig3.yaml"});
  member("worst_case", worst_case, {"config", "quick", "none"});
  member("margins", margins, {"config", "none"});
  member("roa", roa, {"quick", "config", "none"});
  if (jobs < 1 || jobs > 64) ps.push_back({"jobs", std::to_string(jobs), "must be in [1, 64]"});
  return ps;
}

namespace {

// The analyses reproduce runs beside the simulations, read (and bad settings refused) before any
// work, as set by the options.
struct Analyses {
  std::optional<config::WorstCaseConfig> wc;
  std::optional<config::MarginsConfig> mc;
  std::optional<config::RoaConfig> rc;
};

Analyses read_analyses(const ReproduceOptions& o, const config::Config& s2) {
  Analyses a;
  std::optional<config::WorstCaseConfig>& wc = a.wc;
  std::optional<config::MarginsConfig>& mc = a.mc;
  std::optional<config::RoaConfig>& rc = a.rc;
  if (o.worst_case != "none") {
    wc = config::read_worst_case(s2);
    if (o.worst_case == "quick") {  // the report shows these settings next to the result
      wc->params.starts = 2;
      wc->params.max_iter = 15;
      wc->params.screen = 32;
    }
    wc->params.jobs = 1;  // inside one worker process
  }
  if (o.margins != "none") {
    mc = config::read_margins(s2);
    mc->params.jobs = 1;  // inside one worker process (the result does not depend on it)
    if (mc->params.proved) mc->params.proved->jobs = o.jobs;  // its tubes on threads, once the short tasks are done
    (void)s2.run(mc->controller);
  }
  if (o.roa != "none") {
    rc = config::read_roa(s2);
    rc->controller = "fdoacm";
    if (o.roa == "quick") {
      rc->box_params.samples = std::min(rc->box_params.samples, 2048);
      rc->slice_samples = std::min(rc->slice_samples, 512);
      rc->cells.nx = std::min(rc->cells.nx, 100);
      rc->cells.ny = std::min(rc->cells.ny, 100);
    }
    rc->box_params.jobs = rc->cells.jobs = 1;  // inside one worker process
    if (rc->proved) rc->proved->jobs = o.jobs;  // the cells' tubes on threads
    (void)s2.run(rc->controller);
  }
  return a;
}

// The tasks, slowest first: process_map gives worker w the tasks w, w + W, …, so the long
// analyses spread over the workers and the short simulations fill in behind them.
enum class Kind { kRoa, kMargins, kCertificate, kWorstCase, kRun, kFig3 };
struct Task {
  Kind kind;
  std::size_t index = 0;  ///< certificate or run index
};

std::vector<Task> plan_tasks(const Analyses& a) {
  std::vector<Task> tasks;
  if (a.rc) tasks.push_back({Kind::kRoa});
  if (a.mc) tasks.push_back({Kind::kMargins});
  tasks.push_back({Kind::kCertificate, 1});
  tasks.push_back({Kind::kCertificate, 0});
  if (a.wc) tasks.push_back({Kind::kWorstCase});
  for (std::size_t k : {4, 0, 1, 2, 3}) tasks.push_back({Kind::kRun, k});  // CCFNTSM (RK4 at 1e-5 s) first
  tasks.push_back({Kind::kFig3});
  return tasks;
}

// The scenario files and the runs of the paper's Section 4.
struct Scenarios {
  const config::Config& s2;
  const config::Config& f3;
  const std::vector<const config::Config*>& cert_cfgs;
};

// One task, in a worker process: its result as a blob for the parent.
std::string run_task(const Task& t, const Scenarios& sc, const std::vector<Run>& runs, const Analyses& a) {
  const config::Config& s2 = sc.s2;
  switch (t.kind) {
    case Kind::kRun: return simulate_run(runs[t.index]);
    case Kind::kFig3: return simulate_fig3(sc.f3);
    case Kind::kCertificate: {
      // as `quadcert certify`: the theorems plus the margin rows of margins.thresholds
      const config::Config& c = *sc.cert_cfgs[t.index];
      const proofs::CertifyResult r = run_certify(c).result;
      return reports::certificate_json(c, r.checks, r.policy, "", r.series).dump();
    }
    case Kind::kRoa: {
      const RoaResult r = run_roa(s2, *a.rc);
      json files = {{"roa.json", r.json.dump(2) + "\n"}, {"roa_samples.csv", r.samples_csv}};
      for (const auto& [name, text] : r.cell_csvs) files[name] = text;
      for (const auto& [name, text] : r.slice_csvs) files[name] = text;
      const auto& c = r.study.box.counts;
      return json{{"files", files}, {"counts", {c[0], c[1], c[2], c[3]}}}.dump();
    }
    case Kind::kMargins: {
      const MarginsResult m = run_margins(s2, *a.mc);
      return json{{"files", m.files}, {"summary", m.summary}, {"simulations", m.result.simulations},
                  {"wall_s", m.wall_s}}.dump();
    }
    case Kind::kWorstCase: {
      const WorstCaseResult f = run_worst_case(s2, *a.wc, {});
      return json{{"json", f.json}, {"disturbance_csv", f.disturbance_csv}, {"trajectory_csv", f.trajectory_csv},
                  {"progress_csv", f.progress_csv}}.dump();
    }
  }
  return {};
}

// What the parent gathers from the workers' blobs (the runs are decoded in place).
struct Collected {
  Fig3Run fig3;
  json cert_summary = json::array(), worst_summary = nullptr;
};

Collected collect(const ReproduceOptions& o, const Scenarios& sc, const std::vector<Task>& tasks,
                  const std::vector<std::string>& blobs, std::vector<Run>& runs, reports::FileTexts& files,
                  const std::function<void(const std::string&)>& progress) {
  const config::Config& s2 = sc.s2;
  Collected out;
  Fig3Run& fig3 = out.fig3;
  std::vector<json> certificates(sc.cert_cfgs.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const Task& t = tasks[i];
    const std::string& blob = blobs[i];
    if (t.kind == Kind::kRun) {
      decode_run(blob, runs[t.index]);
      progress(runs[t.index].line);
    } else if (t.kind == Kind::kFig3) {
      fig3 = decode_fig3(blob);
      progress(fig3.line);
    } else if (t.kind == Kind::kCertificate) {
      certificates[t.index] = json::parse(blob);
    } else if (t.kind == Kind::kRoa) {
      const json r = json::parse(blob);
      const json& c = r["counts"];
      progress(fmt::format("region of attraction of {} ({}): box {} converged, {} diverged, {} singular, {} undecided "
                           "(sampled; roa.json)",
                           s2.name, o.roa, c[0].get<long>(), c[1].get<long>(), c[2].get<long>(), c[3].get<long>()));
      for (const auto& [name, text] : r["files"].items()) files[name] = text.get<std::string>();
    } else if (t.kind == Kind::kMargins) {
      const json m = json::parse(blob);
      const std::string table = m["summary"].get<std::string>();  // one line per margin
      for (std::size_t a = 0, b; a < table.size(); a = b + 1) {
        b = table.find('\n', a);
        if (b == std::string::npos) b = table.size();
        if (b > a) progress(table.substr(a, b - a));
      }
      progress(fmt::format("margins of {}: {} simulations in {:.1f} s (margins.json)", s2.name,
                           m["simulations"].get<int>(), m["wall_s"].get<double>()));
      for (const auto& [name, text] : m["files"].items()) files[name] = text.get<std::string>();
    } else if (t.kind == Kind::kWorstCase) {
      const json w = json::parse(blob);
      json wj = w["json"];
      progress(worst_case_line(wj, o.worst_case));
      wj["mode"] = o.worst_case;
      files["worst_case.json"] = wj.dump(2) + "\n";
      files["worst_disturbance.csv"] = w["disturbance_csv"].get<std::string>();
      files["trajectory.csv"] = w["trajectory_csv"].get<std::string>();
      files["worst_progress.csv"] = w["progress_csv"].get<std::string>();
      out.worst_summary = worst_case_summary(wj, o.worst_case);
    }
  }
  for (std::size_t i = 0; i < certificates.size(); ++i) {
    const std::string file = "certificate_" + sc.cert_cfgs[i]->name + ".json";
    files[file] = certificates[i].dump(2) + "\n";
    std::string line;
    out.cert_summary.push_back(certificate_summary(certificates[i], sc.cert_cfgs[i]->name, file, line));
    progress(line);
  }
  return out;
}

// The claims of MODEL.md §7, from the full-rate signals.
ClaimInputs claim_inputs(const config::Config& s2, const std::vector<Run>& runs, const Fig3Run& fig3) {
  ClaimInputs ci;
  auto sig = [&](std::size_t k) { return run_signals(runs[k].role, runs[k].spec->label, runs[k].result.records, runs[k].metrics); };
  ci.s1_facm = sig(0);
  ci.s1_ndi = sig(1);
  ci.s2_fdoacm = sig(2);
  ci.s2_facm = sig(3);
  ci.s2_ccfntsm = sig(4);
  const auto s2_sim = s2.simulation_for(*runs[2].spec);
  for (const auto& jump :
       model::Disturbance(s2.loop_for(*runs[2].spec).disturbance).jumps(s2_sim.t0, s2_sim.t0 + s2_sim.horizon))
    ci.s2_steps.push_back(jump.time);
  ci.fig3 = fig3_signals(fig3.records);
  ci.settle_band = s2.metrics.settle_band;
  ci.observer_after = s2.metrics.observer_after;
  return ci;
}

// summary.json's "runs": one entry per run; each run's plotted CSV goes into `files`.
json runs_json(const std::vector<Run>& runs, reports::FileTexts& files) {
  json out = json::array();
  for (const Run& j : runs) {
    const auto loop = j.cfg->loop_for(*j.spec);
    const auto sp = j.cfg->simulation_for(*j.spec);
    const std::string csv = j.role + ".csv";
    out.push_back({{"role", j.role},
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
  return out;
}

}  // namespace

ReproduceResult run_reproduce(const ReproduceOptions& o, const ReproduceProgress& progress_fn) {
  const auto t_start = Clock::now();
  const std::function<void(const std::string&)> progress = [&](const std::string& line) {
    if (progress_fn) progress_fn(line);
  };
  throw_if_any(o.validate());
  const config::Config s1 = config::load_config(o.configs_dir + "/paper_s1.yaml");
  const config::Config s2 = config::load_config(o.configs_dir + "/paper_s2.yaml");
  const config::Config f3 = config::load_config(o.configs_dir + "/paper_fig3.yaml");
  if (!f3.fig3) throw InputError(f3.path + ": fig3", "", "missing: the Fig. 3 comparison needs a `fig3:` section");

  // Scenario 2's FACM is the run without observer; each run is found by its controller.
  std::vector<Run> runs = {{"s1_facm", &s1, &s1.run("facm"), {}, {}, {}, {}, {}},
                           {"s1_ndi", &s1, &s1.run("ndi"), {}, {}, {}, {}, {}},
                           {"s2_fdoacm", &s2, &s2.run("fdoacm"), {}, {}, {}, {}, {}},
                           {"s2_facm", &s2, &s2.run("facm"), {}, {}, {}, {}, {}},
                           {"s2_ccfntsm", &s2, &s2.run("ccfntsm"), {}, {}, {}, {}, {}}};
  const std::vector<const config::Config*> cert_cfgs = {&s1, &s2};
  const Scenarios sc{s2, f3, cert_cfgs};
  const Analyses a = read_analyses(o, s2);
  const std::vector<Task> tasks = plan_tasks(a);
  progress(fmt::format("{} tasks (6 simulations, 2 certificates{}{}{}) on {} process(es)", tasks.size(),
                       a.wc ? ", worst case (" + o.worst_case + ")" : "", a.mc ? ", margins" : "",
                       a.rc ? ", region of attraction (" + o.roa + ")" : "", std::min<std::size_t>(o.jobs, tasks.size())));
  const std::vector<std::string> blobs = process_map(static_cast<int>(tasks.size()), o.jobs, [&](int i) -> std::string {
    return run_task(tasks[static_cast<std::size_t>(i)], sc, runs, a);
  });

  ReproduceResult out;
  reports::FileTexts& files = out.files;
  const Collected got = collect(o, sc, tasks, blobs, runs, files, progress);
  const Fig3Run& fig3 = got.fig3;
  const ClaimInputs ci = claim_inputs(s2, runs, fig3);
  const ClaimThresholds th;
  const auto claims = evaluate_claims(ci, th);
  const json runs_entries = runs_json(runs, files);
  files["fig3.csv"] = fig3.csv;
  out.summary = {
      {"command", "quadcert reproduce"},
      {"version", reports::version()},
      {"title", "Reproduction of the paper's Section 4: Scenario 1, Scenario 2 and Fig. 3"},
      {"configs", json::array({config_json(s1), config_json(s2), config_json(f3)})},
      {"settle_band", s2.metrics.settle_band},
      {"observer_after", s2.metrics.observer_after},
      {"runs", runs_entries},
      {"s2_disturbance_steps", ci.s2_steps},
      {"fig3",
       {{"csv", "fig3.csv"},
        {"full_csv", "full/fig3.csv"},
        {"config", f3.name},
        {"output_dt", f3.fig3->output_dt},
        {"integrator", integrator_json(f3.fig3->integrator)},
        {"rhs_evals", fig3.rhs_evals}}},
      {"claim_thresholds", th.to_json()},
      {"claims", claims_json(claims)},
      {"certificates", got.cert_summary},
      {"worst_case", got.worst_summary},
  };
  files["summary.json"] = out.summary.dump(2) + "\n";

  // The page is made from exactly the texts written, as `quadcert report` would read them back.
  const std::string html = reports::render_report_html(reports::parse_run_inputs(files, o.out_label));
  for (const Run& j : runs) files["full/" + j.role + ".csv"] = j.full_csv;
  files["full/fig3.csv"] = fig3.full_csv;
  files["index.html"] = html;

  for (const auto& c : claims) out.claims_hold += c.verdict == Verdict::kHolds;
  out.claims_total = static_cast<int>(claims.size());
  out.wall_s = seconds_since(t_start);
  progress(fmt::format("{} of {} claims of the paper hold; index.html {:.1f} MiB; {:.1f} s", out.claims_hold,
                       out.claims_total, static_cast<double>(html.size()) / (1 << 20), out.wall_s));
  return out;
}

void write_reproduce(const ReproduceResult& r, reports::OutputDir& out) {
  for (const auto& [name, text] : r.files) out.write(name, text);
  out.commit();
}

}  // namespace quadcert::studies
