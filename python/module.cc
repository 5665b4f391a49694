// The Python extension `quadcert._quadcert`: pybind11 bindings of the library calls
// (config::load_config/parse_config, controllers::simulate, proofs::certify, analysis::worst_case).
// The pure-Python package python/quadcert/__init__.py re-exports them with the exception classes
// of python/quadcert/_errors.py. Nothing here computes: every number comes from the C++ library.
//
// Conventions:
//  - Parameters are attributes of the bound Params structs; an assignment copies the struct,
//    changes the field, runs that struct's validate() and only then stores it, so a bad value
//    raises quadcert.InputError at once and leaves the config unchanged.
//  - Vec3 fields read as read-only NumPy arrays (a copy; in-place edits would bypass validation,
//    so they are refused by NumPy) and accept anything NumPy/Eigen converts to a 3-vector.
//  - simulate/certify/worst_case release the GIL. simulate checks for Ctrl-C every
//    `check_signals_every` accepted steps (under the GIL) and stops the run with KeyboardInterrupt.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <unistd.h>

#include <memory>
#include <optional>
#include <type_traits>
#include <string>
#include <utility>
#include <vector>

#include "analysis/control_status.h"
#include "analysis/metrics.h"
#include "analysis/worst_case.h"
#include "configs/config.h"
#include "configs/fields.h"
#include "configs/plausibility.h"
#include "configs/worst_case_section.h"
#include "controllers/simulation.h"
#include "common/errors.h"
#include "studies/certify.h"
#include "proofs_numeric/certify.h"
#include "python/bindings.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace quadcert::python {
namespace {

// ---- errors -----------------------------------------------------------------------------------

py::object problem_object(const Problem& p) {
  return py::module_::import("quadcert._errors")
      .attr("Problem")(p.field, p.value, p.rule, p.line, p.column);
}

void translate_exceptions(std::exception_ptr ep) {
  try {
    if (ep) std::rethrow_exception(ep);
  } catch (const InputError& e) {
    py::list problems;
    for (const Problem& p : e.problems()) problems.append(problem_object(p));
    py::object exc = py::module_::import("quadcert._errors").attr("InputError")(problems);
    PyErr_SetObject(exc.get_type().ptr(), exc.ptr());
  } catch (const NumericalError& e) {
    py::object exc =
        py::module_::import("quadcert._errors").attr("NumericalError")(e.what(), e.time(), e.variable());
    PyErr_SetObject(exc.get_type().ptr(), exc.ptr());
  }
}

// ---- validated attributes ---------------------------------------------------------------------

/// A read-only NumPy copy of a 3-vector.
py::array_t<double> vec3_array(const Vec3d& v) {
  py::array_t<double> a(3);
  auto m = a.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < 3; ++i) m(i) = v[i];
  a.attr("flags").attr("writeable") = false;
  return a;
}

/// Assigns `value` to member `m` of `self` if `self`'s validate() accepts the result.
template <class T, class F, class V>
void assign_validated(T& self, F T::*m, V&& value) {
  T copy = self;
  copy.*m = std::forward<V>(value);
  throw_if_any(copy.validate());
  self = std::move(copy);
}

/// The parameter file's section a Params struct is read from (for the names in errors).
template <class T>
constexpr const char* section_of() {
  if constexpr (std::is_same_v<T, model::PlantParams>) return "plant";
  else if constexpr (std::is_same_v<T, controllers::FacmGains>) return "controller";
  else if constexpr (std::is_same_v<T, controllers::FdoParams>) return "observer";
  else if constexpr (std::is_same_v<T, controllers::InitialState>) return "initial";
  else if constexpr (std::is_same_v<T, model::DisturbanceParams>) return "disturbance";
  else return "";
}

/// A 3-vector from Python as the parameter file reads it: a number (the same for p, q, r) or
/// three numbers; anything else is an InputError naming the field, like the loader's.
Vec3d vec3_from(const py::handle& v, const std::string& field) {
  if (py::isinstance<py::bool_>(v))
    throw InputError(field, py::str(py::repr(v)).cast<std::string>(), "must be a number or a list of 3 numbers");
  if (py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v)) return Vec3d::Constant(v.cast<double>());
  try {
    return v.cast<Vec3d>();
  } catch (const py::cast_error&) {
    std::string shown = py::str(py::repr(v)).cast<std::string>();
    if (shown.size() > 60) shown = shown.substr(0, 57) + "...";
    throw InputError(field, shown, "must be a number or a list of 3 numbers");
  }
}

template <class T, class Cls>
void def_vec3(Cls& cls, const char* name, Vec3d T::*m, const char* doc) {
  const std::string field = std::string(section_of<T>()) + (*section_of<T>() ? "." : "") + name;
  cls.def_property(
      name, [m](const T& self) { return vec3_array(self.*m); },
      [m, field](T& self, const py::object& v) { assign_validated(self, m, vec3_from(v, field)); }, doc);
}

template <class T, class F, class Cls>
void def_scalar(Cls& cls, const char* name, F T::*m, const char* doc) {
  cls.def_property(
      name, [m](const T& self) { return self.*m; }, [m](T& self, F v) { assign_validated(self, m, v); }, doc);
}

// ---- plausibility warnings --------------------------------------------------------------------

/// Python UserWarnings for the plausibility warnings of `cfg` as it is now (edits included) that
/// were not already among those of the file as loaded (`only_new`), or for all of them.
void emit_warnings(const config::Config& cfg, bool only_new) {
  const py::object warn = py::module_::import("warnings").attr("warn");
  for (const Problem& w : config::plausibility_warnings(cfg)) {
    const std::string text = w.str();
    if (only_new && std::any_of(cfg.warnings.begin(), cfg.warnings.end(), [&](const Problem& o) { return o.str() == text; }))
      continue;
    warn("quadcert: " + text, py::module_::import("builtins").attr("UserWarning"), 2);
  }
}

// ---- simulation -------------------------------------------------------------------------------

/// Checks for Ctrl-C every `every` accepted steps, under the GIL (the GIL is released around the
/// run). On a pending KeyboardInterrupt it stops the run; the exception stays set on this thread.
class SignalCheck final : public controllers::StepObserver {
 public:
  explicit SignalCheck(long every) : every_(every) {}
  bool on_step(const controllers::StepSample&) override {
    if (++count_ < every_) return true;
    count_ = 0;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      interrupted_ = true;
      return false;
    }
    return true;
  }
  bool interrupted() const { return interrupted_; }

 private:
  long every_, count_ = 0;
  bool interrupted_ = false;
};

/// Full-rate metrics (analysis::MetricsAccumulator, as `quadcert simulate` computes them) and the
/// Ctrl-C check on one simulation: both observers see every accepted step.
class SimulateObservers final : public controllers::StepObserver {
 public:
  SimulateObservers(analysis::MetricsAccumulator* metrics, SignalCheck* check) : metrics_(metrics), check_(check) {}
  bool on_step(const controllers::StepSample& s) override {
    if (metrics_ != nullptr) metrics_->on_step(s);
    return check_ == nullptr || check_->on_step(s);
  }

 private:
  analysis::MetricsAccumulator* metrics_;
  SignalCheck* check_;
};

/// The CSV name of each double of a Record, in memory order (reports/formats/trajectory_csv.cc).
std::vector<std::string> record_columns() {
  std::vector<std::string> names{"t"};
  auto add = [&](const std::string& base, bool angles) {
    static const char* const kAngles[] = {"phi", "theta", "psi"};
    static const char* const kRates[] = {"p", "q", "r"};
    for (const char* s : angles ? kAngles : kRates) names.push_back(base.empty() ? std::string(s) : base + "_" + s);
  };
  add("", true);           // x1
  add("", false);          // x2
  names.push_back("phi_d");
  names.push_back("theta_d");
  names.push_back("psi_d");  // x1d
  add("e1", true);
  add("e2", false);
  add("lambda1", true);
  add("lambda2", false);
  add("x2d", false);
  add("u", false);
  add("u1", false);
  add("d", false);
  add("dhat", false);
  add("xhat2", false);
  add("dhat_obs", false);
  return names;
}

constexpr std::size_t kRecordDoubles = 43;
static_assert(sizeof(controllers::Record) == kRecordDoubles * sizeof(double),
              "Record must be 43 contiguous doubles for the zero-copy NumPy view");

/// Checks once that the members lie in the order record_columns() names them.
bool record_layout_ok() {
  controllers::Record r{};
  const double* base = &r.t;
  const Vec3d* v[] = {&r.x1, &r.x2, &r.x1d, &r.e1, &r.e2, &r.lambda1, &r.lambda2, &r.x2d,
                      &r.u,  &r.u1, &r.d,   &r.dhat, &r.xhat2, &r.dhat_obs};
  for (std::size_t i = 0; i < std::size(v); ++i)
    if (v[i]->data() != base + 1 + 3 * i) return false;
  return true;
}

py::dict channel_metrics_dict(const analysis::ChannelMetrics& c) {
  py::dict d;
  d["settling_time"] = c.settling_time;
  d["first_entry_time"] = c.first_entry_time;
  d["overshoot"] = c.overshoot;
  d["steady_peak_error"] = c.steady_peak_error;
  d["iae"] = c.iae;
  d["ise"] = c.ise;
  d["peak_u"] = c.peak_u;
  d["peak_u_ratio"] = c.peak_u_ratio;
  d["time_saturated"] = c.time_saturated;
  d["last_saturated"] = c.last_saturated;
  d["peak_lambda1"] = c.peak_lambda1;
  d["peak_lambda2"] = c.peak_lambda2;
  d["observer_peak_after"] = c.observer_peak_after;
  d["observer_rms_after"] = c.observer_rms_after;
  return d;
}

/// simulate(cfg, controller, output_dt, check_signals_every) -> dict consumed by quadcert.SimulationResult.
py::dict simulate(const config::Config& cfg, const std::string& controller, std::optional<double> output_dt,
                  long check_signals_every, bool metrics) {
  emit_warnings(cfg, true);  // what an edit made implausible (the file's own were shown by load)
  const controllers::RunSpec& run = cfg.run(controller);
  controllers::SimulationParams sp = cfg.simulation_for(run);
  if (output_dt) {
    if (!(*output_dt > 0) || *output_dt > sp.horizon)
      throw InputError("output_dt", format_value(*output_dt), "must be > 0 and <= the horizon");
    sp.output_dt = *output_dt;
  }
  const controllers::ClosedLoopParams loop = cfg.loop_for(run);
  auto res = std::make_unique<controllers::SimulationResult>();
  std::unique_ptr<SignalCheck> check;
  if (check_signals_every > 0) check = std::make_unique<SignalCheck>(check_signals_every);
  analysis::RunMetrics m{};
  {
    py::gil_scoped_release release;
    std::optional<analysis::MetricsAccumulator> acc;
    if (metrics) acc.emplace(loop, cfg.metrics);
    SimulateObservers observers(acc ? &*acc : nullptr, check.get());
    *res = controllers::simulate(loop, sp, &observers);
    if (acc && res->ok) m = acc->metrics();
  }
  if (check && check->interrupted()) throw py::error_already_set();  // the pending KeyboardInterrupt

  py::dict out;
  out["ok"] = res->ok;
  out["message"] = res->message;
  out["variable"] = res->variable;
  out["t_end"] = res->t_end;
  out["rhs_evals"] = res->stats.rhs_evals;
  out["steps"] = res->stats.steps;
  out["segments"] = res->stats.segments;
  out["controller"] = std::string(controllers::to_string(run.controller));
  out["label"] = run.label;
  out["dhat"] = std::string(controllers::to_string(run.dhat));
  if (metrics && res->ok) {
    py::dict md;
    const char* ch[] = {"p", "q", "r"};
    for (std::size_t j = 0; j < 3; ++j) md[ch[j]] = channel_metrics_dict(m.channel[j]);
    out["metrics"] = md;
  } else {
    out["metrics"] = py::none();
  }
  if (metrics && res->ok) {  // as summary.json's "control" of `quadcert simulate`
    const analysis::ControlStatus cs = analysis::control_status(res->records, m, cfg.metrics.settle_band);
    out["control"] = py::dict("status"_a = analysis::to_string(cs.kind), "final_error"_a = vec3_array(cs.final_error),
                              "first_lost"_a = cs.first_lost < 0 ? py::object(py::none()) : py::object(py::float_(cs.first_lost)),
                              "message"_a = cs.message);
  } else {
    out["control"] = py::none();
  }
  // Zero copy: the NumPy array views the records vector, which the capsule owns.
  const auto n = static_cast<py::ssize_t>(res->records.size());
  const double* data = n ? &res->records.front().t : nullptr;
  auto* owner = res.release();
  py::capsule keep(owner, [](void* p) { delete static_cast<controllers::SimulationResult*>(p); });
  py::array_t<double> arr({n, static_cast<py::ssize_t>(kRecordDoubles)},
                          {static_cast<py::ssize_t>(sizeof(controllers::Record)), static_cast<py::ssize_t>(sizeof(double))},
                          data, keep);
  out["data"] = arr;
  return out;
}

// ---- certification ----------------------------------------------------------------------------

py::dict certify(const config::Config& cfg, int samples, std::optional<std::vector<std::string>> require) {
  config::require_attitude_loop(cfg, "certify");
  emit_warnings(cfg, true);
  proofs::CertifyOptions opts;
  opts.samples = samples;
  opts.require = std::move(require);
  // the theorems plus margin rows M.* (margins.thresholds); Ctrl-C stops it midway
  const proofs::CertifyResult r = interruptible([&] { return studies::run_certify(cfg, opts).result; });
  py::list rows;
  for (const proofs::Check& c : r.checks) {
    py::dict d;
    d["id"] = c.id;
    d["channel"] = c.channel;
    d["form"] = std::string(proofs::to_string(c.form));
    d["value"] = c.value;
    d["margin"] = c.margin;
    d["holds"] = c.holds;
    d["required"] = c.required;
    d["vacuous"] = c.vacuous;
    d["ref"] = c.ref;
    d["note"] = c.note;
    d["latex"] = c.latex;
    d["evidence"] = std::string(proofs::to_string(c.evidence));
    d["ratio_to_simulation"] = c.ratio_to_simulation;  // NaN: no simulated counterpart
    d["hint"] = c.hint.text.empty() ? py::object(py::none()) : py::object(py::str(c.hint.text));
    rows.append(d);
  }
  return py::dict("checks"_a = rows, "certified"_a = r.certified, "failed_summary"_a = r.failed_summary,
                  "policy"_a = r.policy.require);
}

// ---- worst case -------------------------------------------------------------------------------

py::dict worst_case(const config::Config& cfg, const std::string& controller, std::optional<int> starts,
                    std::optional<int> screen, std::optional<int> max_iter, std::optional<int> jobs,
                    std::optional<double> horizon, std::optional<std::uint64_t> seed, py::object progress) {
  config::require_attitude_loop(cfg, "worst_case");
  config::WorstCaseConfig wc = config::read_worst_case(cfg);
  analysis::WorstCaseParams p = wc.params;
  if (starts) p.starts = *starts;
  if (screen) p.screen = *screen;
  if (max_iter) p.max_iter = *max_iter;
  if (jobs) p.jobs = *jobs;
  if (horizon) p.horizon = *horizon;
  if (seed) p.seed = *seed;
  throw_if_any(p.validate());
  const controllers::RunSpec& run = cfg.run(controller.empty() ? wc.controller : controller);
  const controllers::ClosedLoopParams loop = cfg.loop_for(run);
  // Every progress line (after the screening, after each start, ...) calls the user's callback
  // under the GIL; an exception of the callback stops the search (thrown through it as
  // Interrupted). Ctrl-C stops it at any interruption point (interruptible, python/bindings.h).
  // A forked worker (jobs > 1) never touches the interpreter: its lines are dropped.
  const pid_t parent = getpid();
  const analysis::ProgressFn fn = [&progress, parent](const std::string& line) {
    if (getpid() != parent || progress.is_none()) return;
    py::gil_scoped_acquire gil;
    try {
      progress(line);
    } catch (py::error_already_set& e) {
      e.restore();  // keep it pending on this thread
      throw Interrupted{};
    }
  };
  const analysis::WorstCaseResult r = interruptible([&] { return analysis::worst_case(loop, p, fn); });
  auto vec = [](const Eigen::VectorXd& z) { return std::vector<double>(z.data(), z.data() + z.size()); };
  py::dict d;
  d["controller"] = std::string(controllers::to_string(run.controller));
  d["ok"] = r.ok;
  d["confirmed"] = r.confirmed;
  d["resim_agrees"] = r.resim_agrees;
  d["any_succeeded"] = r.any_succeeded;
  d["inconclusive_reason"] = r.inconclusive_reason;
  d["message"] = r.message;
  d["objective"] = r.objective;
  d["objective_smooth"] = r.objective_smooth;
  d["objective_true"] = r.objective_true;
  d["start_objective"] = r.start_objective;
  d["z"] = vec(r.z);
  d["winner"] = r.winner;
  d["ipopt_status"] = r.ipopt_status;
  d["iterations"] = r.iterations;
  d["iterations_total"] = r.iterations_total;
  d["simulations"] = r.simulations;
  d["random_search_best"] = r.random_search_best;
  d["random_search_simulations"] = r.random_search_simulations;
  d["breaks_assumption1"] = r.breaks_assumption1;
  d["wall_s"] = r.wall_s;
  return d;
}

}  // namespace

PYBIND11_MODULE(_quadcert, mod) {
  mod.doc() = "quadcert C++ core (use the `quadcert` package, not this module)";
  py::register_exception_translator(&translate_exceptions);
  if (!record_layout_ok()) throw std::runtime_error("quadcert: unexpected controllers::Record layout");

  using model::PlantParams;
  py::class_<PlantParams> plant(mod, "PlantParams", "plant: inertia and torque limits (validated on assignment)");
  def_vec3<PlantParams>(plant, "J", &PlantParams::J, config::field_docstring(config::plant_fields(), "J"));
  def_vec3<PlantParams>(plant, "u_max", &PlantParams::u_max, config::field_docstring(config::plant_fields(), "u_max"));
  def_scalar<PlantParams>(plant, "cos_theta_min", &PlantParams::cos_theta_min, config::field_docstring(config::plant_fields(), "cos_theta_min"));

  using controllers::FacmGains;
  py::class_<FacmGains> gains(mod, "FacmGains", "controller gains of (12)-(16) (validated on assignment)");
  def_vec3<FacmGains>(gains, "C1", &FacmGains::C1, config::field_docstring(config::controller_fields(), "C1"));
  def_vec3<FacmGains>(gains, "C2", &FacmGains::C2, config::field_docstring(config::controller_fields(), "C2"));
  def_vec3<FacmGains>(gains, "C3", &FacmGains::C3, config::field_docstring(config::controller_fields(), "C3"));
  def_vec3<FacmGains>(gains, "C4", &FacmGains::C4, config::field_docstring(config::controller_fields(), "C4"));
  def_vec3<FacmGains>(gains, "K1", &FacmGains::K1, config::field_docstring(config::controller_fields(), "K1"));
  def_vec3<FacmGains>(gains, "K2", &FacmGains::K2, config::field_docstring(config::controller_fields(), "K2"));
  def_vec3<FacmGains>(gains, "K3", &FacmGains::K3, config::field_docstring(config::controller_fields(), "K3"));
  def_vec3<FacmGains>(gains, "K4", &FacmGains::K4, config::field_docstring(config::controller_fields(), "K4"));
  def_vec3<FacmGains>(gains, "b1", &FacmGains::b1, config::field_docstring(config::controller_fields(), "b1"));
  def_scalar<FacmGains>(gains, "m", &FacmGains::m, config::field_docstring(config::controller_fields(), "m"));
  def_scalar<FacmGains>(gains, "n", &FacmGains::n, config::field_docstring(config::controller_fields(), "n"));

  using controllers::FdoParams;
  py::class_<FdoParams> fdo(mod, "FdoParams", "finite-time disturbance observer (30)-(31)");
  def_vec3<FdoParams>(fdo, "A1", &FdoParams::A1, config::field_docstring(config::observer_fields(), "A1"));
  def_vec3<FdoParams>(fdo, "A2", &FdoParams::A2, config::field_docstring(config::observer_fields(), "A2"));
  def_vec3<FdoParams>(fdo, "k", &FdoParams::k, config::field_docstring(config::observer_fields(), "k"));

  using controllers::InitialState;
  py::class_<InitialState> init(mod, "InitialState", "initial state of the loop");
  def_vec3<InitialState>(init, "x1", &InitialState::x1, config::field_docstring(config::initial_fields(), "x1"));
  def_vec3<InitialState>(init, "x2", &InitialState::x2, config::field_docstring(config::initial_fields(), "x2"));
  def_vec3<InitialState>(init, "lambda1", &InitialState::lambda1, config::field_docstring(config::initial_fields(), "lambda1"));
  def_vec3<InitialState>(init, "lambda2", &InitialState::lambda2, config::field_docstring(config::initial_fields(), "lambda2"));
  def_vec3<InitialState>(init, "dhat", &InitialState::dhat, config::field_docstring(config::initial_fields(), "dhat"));

  using model::IntegratorParams;
  py::class_<IntegratorParams> integ(mod, "IntegratorParams", "integrator settings");
  integ.def_property(
      "kind", [](const IntegratorParams& s) { return std::string(model::to_string(s.kind)); },
      [](IntegratorParams& s, const std::string& v) {
        assign_validated(s, &IntegratorParams::kind, model::parse_integrator_kind(v, "simulation.integrator.kind"));
      },
      "dopri5 or rk4");
  def_scalar<IntegratorParams>(integ, "rtol", &IntegratorParams::rtol, config::field_docstring(config::integrator_fields(), "rtol"));
  def_scalar<IntegratorParams>(integ, "atol", &IntegratorParams::atol, config::field_docstring(config::integrator_fields(), "atol"));
  def_scalar<IntegratorParams>(integ, "dt", &IntegratorParams::dt, config::field_docstring(config::integrator_fields(), "dt"));
  def_scalar<IntegratorParams>(integ, "max_step", &IntegratorParams::max_step, config::field_docstring(config::integrator_fields(), "max_step"));

  using controllers::SimulationParams;
  py::class_<SimulationParams> sim(mod, "SimulationParams", "simulation settings");
  def_scalar<SimulationParams>(sim, "t0", &SimulationParams::t0, config::field_docstring(config::simulation_fields(), "t0"));
  def_scalar<SimulationParams>(sim, "horizon", &SimulationParams::horizon, config::field_docstring(config::simulation_fields(), "horizon"));
  def_scalar<SimulationParams>(sim, "output_dt", &SimulationParams::output_dt, config::field_docstring(config::simulation_fields(), "output_dt"));
  def_scalar<SimulationParams>(sim, "max_rows", &SimulationParams::max_rows, "recorded-row cap");
  sim.def_property_readonly(
      "integrator", [](SimulationParams& s) -> IntegratorParams& { return s.integrator; },
      py::return_value_policy::reference_internal);

  using model::DisturbanceParams;
  py::class_<DisturbanceParams> dist(mod, "DisturbanceParams", "the disturbance d(t) (kind and scale bound)");
  dist.def_property(
      "kind", [](const DisturbanceParams& d) { return std::string(model::to_string(d.kind)); },
      [](DisturbanceParams& d, const std::string& v) {
        assign_validated(d, &DisturbanceParams::kind, model::parse_disturbance_kind(v, "disturbance.kind"));
      },
      "zero, constant, table1, knots or sines");
  def_scalar<DisturbanceParams>(dist, "scale", &DisturbanceParams::scale, "factor on the whole d(t), 1");
  def_vec3<DisturbanceParams>(dist, "constant", &DisturbanceParams::constant, "constant value (kind constant), rad/s^2");

  using config::Config;
  py::class_<Config> cfg(mod, "Config", "a loaded, validated parameter file");
  auto ref = py::return_value_policy::reference_internal;
  cfg.def_property_readonly("plant", [](Config& c) -> PlantParams& { return c.loop.plant; }, ref);
  cfg.def_property_readonly("controller", [](Config& c) -> FacmGains& { return c.loop.gains; }, ref);
  cfg.def_property_readonly("observer", [](Config& c) -> FdoParams& { return c.loop.fdo; }, ref);
  cfg.def_property_readonly("initial", [](Config& c) -> InitialState& { return c.loop.initial; }, ref);
  cfg.def_property_readonly("simulation", [](Config& c) -> SimulationParams& { return c.simulation; }, ref);
  cfg.def_property_readonly("disturbance", [](Config& c) -> DisturbanceParams& { return c.loop.disturbance; }, ref);
  cfg.def_readonly("path", &Config::path);
  cfg.def_readonly("sha256", &Config::sha256, "SHA-256 of the text as loaded (not of later edits)");
  cfg.def_readonly("name", &Config::name);
  cfg.def_readonly("title", &Config::title);
  cfg.def_readonly("text", &Config::text);
  cfg.def_property_readonly("runs", [](const Config& c) {
    std::vector<std::string> out;
    for (const auto& r : c.runs) out.emplace_back(controllers::to_string(r.controller));
    return out;
  });
  cfg.def("validate", [](const Config& c) { throw_if_any(c.loop.validate()); },
          "runs the whole loop's validate() (cross-field rules); raises InputError");
  cfg.def_property_readonly(
      "warnings",
      [](const Config& c) {
        std::vector<std::string> out;
        for (const Problem& w : config::plausibility_warnings(c)) out.push_back(w.str());
        return out;
      },
      "plausibility warnings of the config as it is now (edits included): values valid but unlike a real multirotor");
  cfg.def("copy", [](const Config& c) { return Config(c); });
  cfg.def("__copy__", [](const Config& c) { return Config(c); });
  cfg.def("__deepcopy__", [](const Config& c, py::dict) { return Config(c); });

  mod.def(
      "load",
      [](const std::string& path) {
        config::Config c = config::load_config(path);
        emit_warnings(c, false);
        return c;
      },
      "path"_a, "reads and validates a parameter file (its plausibility warnings as UserWarning)");
  mod.def(
      "loads",
      [](const std::string& text, const std::string& source) {
        config::Config c = config::parse_config(text, source);
        emit_warnings(c, false);
        return c;
      },
      "text"_a, "source"_a = "<string>", "parses a parameter file's text (its plausibility warnings as UserWarning)");
  mod.def("simulate", &simulate, "cfg"_a, "controller"_a = "", "output_dt"_a = py::none(), "check_signals_every"_a = 100,
          "metrics"_a = true);
  mod.def("certify", &certify, "cfg"_a, "samples"_a = 0, "require"_a = py::none());
  mod.def("worst_case", &worst_case, "cfg"_a, "controller"_a = "", "starts"_a = py::none(), "screen"_a = py::none(),
          "max_iter"_a = py::none(), "jobs"_a = py::none(), "horizon"_a = py::none(), "seed"_a = py::none(),
          "progress"_a = py::none());
  mod.attr("columns") = record_columns();
  bind_analyses(mod);
  bind_ulog(mod);
}

}  // namespace quadcert::python
