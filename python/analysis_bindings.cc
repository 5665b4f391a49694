// The analyses of the Python module (issue 10): quadcert.margins (analysis::compute_margins on
// the file's `margins:` section, as `quadcert margins` runs it) and quadcert.roa
// (reports::roa_outputs, as `quadcert roa` runs it: the same study and the same roa.json).
// Nothing here computes: every number comes from the C++ library. Both release the GIL; roa
// checks for Ctrl-C between its stages (before the box and before each slice), margins cannot
// stop midway (compute_margins has no cancellation hook) and raises a pending KeyboardInterrupt
// when it returns.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <unistd.h>

#include <optional>
#include <string>
#include <vector>

#include "analysis/margins.h"
#include "configs/config.h"
#include "configs/margins_section.h"
#include "configs/roa_section.h"
#include "python/bindings.h"
#include "reports/roa_outputs.h"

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

py::dict margins(const config::Config& cfg, const std::string& controller, std::optional<std::vector<std::string>> which,
                 std::optional<int> scan_points, std::optional<int> jobs) {
  config::MarginsConfig mc = config::read_margins(cfg);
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
  analysis::MarginsResult r;
  {
    py::gil_scoped_release release;
    r = analysis::compute_margins(loop, sim, mc.params);
  }
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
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
                         "scan"_a = points(e.scan), "bisection"_a = points(e.bisection), "evidence"_a = "simulated"));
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
  // Between stages: under the GIL, pending signals are checked; a KeyboardInterrupt stops the
  // study there (thrown through it as Interrupted). Forked workers never call it.
  struct Interrupted {};
  const pid_t parent = getpid();
  const analysis::roa::RoaProgressFn progress = [parent](const std::string&) {
    if (getpid() != parent) return;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw Interrupted{};
  };
  std::optional<reports::RoaOutputs> out;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    try {
      out = reports::roa_outputs(cfg, rc, progress);
    } catch (const Interrupted&) {
      interrupted = true;
    }
  }
  if (interrupted) throw py::error_already_set();
  const auto& box = out->study.box;
  const auto n = static_cast<py::ssize_t>(box.outcome.size());
  py::array_t<double> pts({n, static_cast<py::ssize_t>(6)});
  std::copy(box.points.begin(), box.points.end(), pts.mutable_data());
  py::array_t<double> tconv(n);
  std::copy(box.t_converge.begin(), box.t_converge.end(), tconv.mutable_data());
  py::list classes;
  for (auto o : box.outcome) classes.append(std::string(analysis::roa::to_string(o)));
  py::object json = py::module_::import("json").attr("loads")(out->json.dump());
  return py::dict("json"_a = json, "points"_a = pts, "classes"_a = classes, "t_converge"_a = tconv);
}

}  // namespace

void bind_analyses(py::module_& mod) {
  mod.def("margins", &margins, "cfg"_a, "controller"_a = "", "margins"_a = py::none(), "scan_points"_a = py::none(),
          "jobs"_a = py::none());
  mod.def("roa", &roa, "cfg"_a, "controller"_a = "", "samples"_a = py::none(), "jobs"_a = py::none(), "seed"_a = py::none());
}

}  // namespace quadcert::python
