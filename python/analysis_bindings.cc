// The analyses of the Python module: quadcert.margins (analysis::compute_margins on
// the file's `margins:` section, as `quadcert margins` runs it), quadcert.roa
// (studies::run_roa, as `quadcert roa` runs it: the same study and the same roa.json) and
// quadcert.reproduce (studies::run_reproduce, the same files as `quadcert reproduce`).
// Nothing here computes: every number comes from the C++ library. Both release the GIL and stop
// midway on Ctrl-C (python/bindings.h, interruptible).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <unistd.h>

#include <optional>
#include <string>
#include <vector>

#include "analysis/margins.h"
#include "configs/config.h"
#include "analysis/margin_proof.h"
#include "configs/margins_section.h"
#include "configs/roa_section.h"
#include "python/bindings.h"
#include "studies/paper/data_dirs.h"
#include "reports/formats/output_dir.h"
#include "studies/reproduce.h"
#include "reports/formats/run_manifest.h"
#include "studies/sweep.h"
#include "configs/sweep_section.h"
#include "studies/roa.h"
#include "configs/tune_section.h"
#include "studies/tune.h"
#include "reports/formats/tune_json.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace quadcert::python {
namespace {

py::dict evaluation(const analysis::Evaluation& e) { return py::dict("pass"_a = e.pass, "metric"_a = e.metric, "why"_a = e.why); }

/// An (n, 3) array of (value, metric, pass) rows.
py::array_t<double> points(const std::vector<analysis::ScanPoint>& v) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size()), static_cast<py::ssize_t>(3)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto r = static_cast<py::ssize_t>(i);
    m(r, 0) = v[i].value;
    m(r, 1) = v[i].eval.metric;
    m(r, 2) = v[i].eval.pass ? 1.0 : 0.0;
  }
  return a;
}

/// The proved side of one margin (analysis/margin_proof.h), or None.
py::object proved_dict(const std::optional<analysis::ProvedEdge>& p) {
  if (!p) return py::none();
  py::list tubes;
  for (const analysis::MarginProof& q : p->proofs)
    tubes.append(py::dict("value"_a = q.value, "proved"_a = q.proved, "metric"_a = q.metric, "why"_a = q.why,
                          "wall_s"_a = q.seconds));
  const bool decided = analysis::decided(p->status);
  return py::dict("status"_a = std::string(analysis::to_string(p->status)), "message"_a = p->message, "edge"_a = p->edge, "not_proved"_a = p->not_proved,
                  "evidence"_a = decided ? "proved" : "undecided", "comparable"_a = p->comparable,
                  "class_note"_a = p->class_note, "tubes"_a = tubes, "wall_s"_a = p->seconds);
}

py::dict margins(const config::Config& cfg, const std::string& controller, std::optional<std::vector<std::string>> which,
                 std::optional<int> scan_points, std::optional<int> jobs, bool proved) {
  config::MarginsConfig mc = config::read_margins(cfg);
  if (proved) config::enable_proved_margins(cfg, mc, "proved");
  if (!controller.empty()) mc.controller = controller;
  if (which) {
    mc.params.margins.clear();
    for (const std::string& w : *which) mc.params.margins.push_back(analysis::parse_margin_kind(w, "margins"));
  }
  if (scan_points) mc.params.scan_points = *scan_points;
  if (jobs) mc.params.jobs = *jobs;
  throw_if_any(mc.params.validate());
  const config::RunSpec& run = cfg.run(mc.controller);
  const controllers::ClosedLoopParams loop = cfg.loop_for(run);
  const controllers::SimulationParams sim = cfg.simulation_for(run);
  // Ctrl-C stops it midway (at the next simulation step or worker wait)
  const analysis::MarginsResult r = interruptible([&] { return analysis::compute_margins(loop, sim, mc.params); });
  py::list rows;
  for (const auto& m : r.margins) {
    const auto& e = m.edge;
    rows.append(py::dict("id"_a = "M." + std::string(analysis::to_string(m.kind)),
                         "margin"_a = std::string(analysis::to_string(m.kind)),
                         "unit"_a = std::string(analysis::margin_unit(m.kind)),
                         "description"_a = std::string(analysis::margin_description(m.kind)),
                         "status"_a = std::string(analysis::to_string(e.status)), "message"_a = e.message,
                         "value"_a = e.value, "bracket"_a = py::make_tuple(e.passing, e.failing),
                         "tolerance"_a = e.tolerance, "simulations"_a = e.evaluations, "passes_again"_a = e.passes_again,
                         "scan"_a = points(e.scan), "refinement"_a = points(e.refinement),
                         "resolution"_a = e.resolution, "bisection"_a = points(e.bisection), "evidence"_a = "simulated",
                         "proved"_a = proved_dict(m.proved)));
  }
  return py::dict("run"_a = run.label, "nominal"_a = evaluation(r.nominal), "simulations"_a = r.simulations,
                  "margins"_a = rows, "evidence"_a = "simulated");
}

py::dict roa(const config::Config& cfg, const std::string& controller, std::optional<int> samples, std::optional<int> jobs,
             std::optional<std::uint64_t> seed) {
  config::RoaConfig rc = config::read_roa(cfg);
  if (!controller.empty()) rc.controller = controller;
  if (samples) rc.box_params.samples = *samples;
  if (jobs) rc.box_params.jobs = rc.cells.jobs = *jobs;
  if (seed) rc.box_params.seed = rc.cells.seed = *seed;
  // Ctrl-C stops the study at its next interruption point (python/bindings.h)
  const studies::RoaResult out = interruptible([&] { return studies::run_roa(cfg, rc); });
  const auto& box = out.study.box;
  const auto n = static_cast<py::ssize_t>(box.outcome.size());
  py::array_t<double> pts({n, static_cast<py::ssize_t>(6)});
  std::copy(box.points.begin(), box.points.end(), pts.mutable_data());
  py::array_t<double> tconv(n);
  std::copy(box.t_converge.begin(), box.t_converge.end(), tconv.mutable_data());
  py::list classes;
  for (auto o : box.outcome) classes.append(std::string(analysis::roa::to_string(o)));
  py::object json = py::module_::import("json").attr("loads")(out.json.dump());
  return py::dict("json"_a = json, "points"_a = pts, "classes"_a = classes, "t_converge"_a = tconv);
}

/// quadcert.reproduce: studies::run_reproduce, as `quadcert reproduce` runs it (the same files, byte
/// for byte); with `out` they are written there, all or nothing. Progress lines go to the
/// optional callable, under the GIL.
py::dict reproduce(std::optional<std::string> out, std::optional<std::string> configs, int jobs,
                   const std::string& worst_case, const std::string& margins, const std::string& roa, bool force,
                   py::object progress) {
  studies::ReproduceOptions o;
  o.configs_dir = configs ? *configs : studies::paper_configs_dir().string();
  o.jobs = jobs;
  o.worst_case = worst_case;
  o.margins = margins;
  o.roa = roa;
  if (out) o.out_label = *out;
  throw_if_any(o.validate());
  // With `out`, the directory gets the command's manifest run.json (reports/formats/run_manifest.h), so
  // that `quadcert report` reads it and another command's results are not replaced unless `force`.
  // The context is the directory's own: a second thread running another call sees none of it.
  std::optional<reports::OutputDir> dir;
  if (out) dir.emplace(*out, reports::RunContext{"reproduce", force, "", ""});  // refused before the work
  const pid_t parent = getpid();
  const studies::ReproduceProgress fn = [&progress, parent](const std::string& line) {
    if (getpid() != parent || progress.is_none()) return;
    py::gil_scoped_acquire gil;
    try {
      progress(line);
    } catch (py::error_already_set& e) {
      e.restore();  // keep it pending: interruptible raises it
      throw Interrupted{};
    }
  };
  const studies::ReproduceResult r = interruptible([&] { return studies::run_reproduce(o, fn); });
  if (dir) studies::write_reproduce(r, *dir);
  py::list files;
  for (const auto& [name, text] : r.files) files.append(name);
  py::object summary = py::module_::import("json").attr("loads")(r.summary.dump());
  return py::dict("summary"_a = summary, "files"_a = files, "claims_hold"_a = r.claims_hold,
                  "claims_total"_a = r.claims_total, "wall_s"_a = r.wall_s, "out"_a = out ? py::cast(*out) : py::none());
}

/// quadcert.sweep: studies::run_sweep on the local cores (the file's sweep: section, these
/// overrides), as `quadcert sweep` computes it: the same sweep.csv text and sweep.json.
py::dict sweep(const config::Config& cfg, std::optional<std::vector<std::string>> params, std::optional<long> samples,
               std::optional<std::vector<std::string>> what, std::optional<std::string> run, std::optional<std::uint64_t> seed,
               std::optional<std::string> sampler, std::optional<int> jobs, std::optional<double> time_limit) {
  studies::SweepOptions o = config::read_sweep(cfg);
  if (params) o.params = *params;
  if (samples) o.samples = *samples;
  if (what) o.what = *what;
  if (run) o.run = *run;
  if (seed) o.seed = *seed;
  if (sampler) {
    if (*sampler != "sobol" && *sampler != "random") throw InputError("sampler", *sampler, "must be sobol or random");
    o.sampler = *sampler == "random" ? analysis::sweep::Sampler::kRandom : analysis::sweep::Sampler::kSobol;
  }
  if (jobs) o.runner.jobs = *jobs;
  if (time_limit) o.time_limit = *time_limit;
  const studies::SweepResult r = interruptible([&] { return studies::run_sweep(cfg, o); });
  py::object json = py::module_::import("json").attr("loads")(r.json.dump());
  return py::dict("csv"_a = r.csv, "json"_a = json);
}

/// quadcert.tune: studies::run_tune with the file's tune: section and these overrides (the keys
/// of `quadcert tune`'s flags): tune.json as a dict and tuned.yaml's text (None when not tuned).
py::dict tune(const config::Config& cfg, std::optional<std::string> objective, std::optional<std::vector<std::string>> free,
              std::optional<int> jobs) {
  const analysis::TuneParams p = config::read_tune(cfg, config::TuneOverrides{objective, free, jobs});
  const studies::TuneResult r = interruptible([&] { return studies::run_tune(cfg, p); });
  py::object json = py::module_::import("json").attr("loads")(reports::tune_json(r.result).dump());
  const bool tuned = r.result.status == analysis::TuneResult::Status::kTuned;
  return py::dict("json"_a = json, "tuned"_a = tuned, "tuned_yaml"_a = tuned ? py::cast(r.result.tuned_yaml) : py::none());
}

}  // namespace

void bind_analyses(py::module_& mod) {
  mod.def("tune", &tune, "cfg"_a, "objective"_a = py::none(), "free"_a = py::none(), "jobs"_a = py::none());
  mod.def("sweep", &sweep, "cfg"_a, "params"_a = py::none(), "samples"_a = py::none(), "what"_a = py::none(),
          "run"_a = py::none(), "seed"_a = py::none(), "sampler"_a = py::none(), "jobs"_a = py::none(),
          "time_limit"_a = py::none());
  mod.def("reproduce", &reproduce, "out"_a = py::none(), "configs"_a = py::none(), "jobs"_a = 1, "worst_case"_a = "config",
          "margins"_a = "config", "roa"_a = "quick", "force"_a = false, "progress"_a = py::none());
  mod.def("margins", &margins, "cfg"_a, "controller"_a = "", "margins"_a = py::none(), "scan_points"_a = py::none(),
          "jobs"_a = py::none(), "proved"_a = false);
  mod.def("roa", &roa, "cfg"_a, "controller"_a = "", "samples"_a = py::none(), "jobs"_a = py::none(), "seed"_a = py::none());
}

}  // namespace quadcert::python
