#include "configs/config.h"

#include <openssl/evp.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "analysis/flight_log.h"
#include "configs/certify_section.h"
#include "configs/fields.h"
#include "configs/margins_section.h"
#include "configs/reach_section.h"
#include "configs/roa_section.h"
#include "configs/sweep_section.h"
#include "configs/tune_section.h"
#include "configs/plausibility.h"
#include "configs/schema.h"
#include "configs/worst_case_section.h"
#include "common/validate.h"

namespace quadcert::config {
namespace {

using controllers::ClosedLoopParams;

void read_plant(YamlMap m, model::PlantParams& p) { read_fields(plant_fields(), m, p); }

// What reading a `kind: log` reference or disturbance needs: the logs (read once), the `log:`
// section's settings and the plant's inertia.
struct LogReplay {
  LogCache& cache;
  const LogSection& section;
  const Vec3d& J;
};

// `file`, `from`, `to` of a `kind: log` section; false when one of them is missing or bad (reported).
bool read_log_window(YamlMap& m, std::string& file, analysis::FlightWindow& w) {
  bool ok = m.get("file", file, true);
  ok = m.get("from", w.from, true) && ok;
  ok = m.get("to", w.to, true) && ok;
  return ok;
}

void read_reference(YamlReader& r, YamlMap m, model::ReferenceParams& p, LogReplay& lr, std::string& log_path) {
  std::string kind = "channels";
  if (m.get_choice("kind", kind, {"channels", "log"})) check_kind_keys(r, m, "reference", kind);
  m.get("scale", p.scale);
  if (kind == "log") {
    std::string file;
    analysis::FlightWindow w;
    if (!read_log_window(m, file, w)) return;
    try {
      const auto log = lr.cache.get(file, join_field(m.path(), "file"));
      p.sampled = std::make_shared<const model::SampledReference>(
          analysis::flight_reference(*log, w, lr.section.params.reference_dt, join_field(m.path(), "from"), join_field(m.path(), "to")));
      log_path = lr.cache.resolve(file);
    } catch (const InputError& e) {
      for (const Problem& pr : e.problems()) r.add(pr);
    }
    return;
  }
  const YAML::Node raw = m.has("channels") ? m.raw("channels") : YAML::Node();
  auto chans = m.list("channels");
  if (raw.IsDefined() && raw.IsSequence() && chans.size() != 3)
    r.add(raw, join_field(m.path(), "channels"), "a list of " + std::to_string(chans.size()),
          "must list exactly 3 channels (phi_d, theta_d, psi_d)");
  // every channel given is read (so that its own problems are reported too); extra ones into a scratch copy
  model::ReferenceChannel scratch;
  for (std::size_t j = 0; j < chans.size(); ++j) {
    auto& c = j < 3 ? p.channel[j] : scratch;
    std::string kind = std::string(model::to_string(c.kind));
    if (chans[j].get_choice("kind", kind, {"sinusoid", "constant", "smooth_step"}, true)) {
      c.kind = model::parse_reference_kind(kind, "kind");
      check_kind_keys(r, chans[j], "reference.channels[]", kind);
    }
    chans[j].get("amplitude", c.amplitude);
    chans[j].get("omega", c.omega);
    chans[j].get("phase", c.phase);
    chans[j].get("offset", c.offset);
    chans[j].get("from", c.from);
    chans[j].get("to", c.to);
    chans[j].get("start", c.start);
    chans[j].get("duration", c.duration);
  }
}

// Returns true when the file gives the disturbance as torques (`units: torque`, N·m).
bool read_disturbance(YamlReader& r, YamlMap m, model::DisturbanceParams& p, LogReplay& lr, std::string& log_path) {
  std::string kind = std::string(model::to_string(p.kind));
  if (m.get_choice("kind", kind, {"zero", "constant", "table1", "knots", "sines", "log"}, m.present())) {
    check_kind_keys(r, m, "disturbance", kind);
    if (kind == "log") {
      // d̂ of the flight (analysis/flight_log.h) as knots on the identification grid, t = 0 at `from`
      // (the kind stays zero until it is identified: a failed identification is one problem, not two)
      p.kind = model::DisturbanceKind::kZero;
      std::string file;
      analysis::FlightWindow w;
      if (read_log_window(m, file, w) && lr.J.allFinite() && (lr.J.array() > 0).all()) {  // (plant.J's own problem is reported)
        try {
          const auto log = lr.cache.get(file, join_field(m.path(), "file"));
          const analysis::FlightIdentification id =
              analysis::identify_flight(*log, lr.J, lr.section.params, w, join_field(m.path(), "from"), join_field(m.path(), "to"));
          p.kind = model::DisturbanceKind::kKnots;
          p.knot_times.clear();
          p.knot_values.clear();
          for (std::size_t k = 0; k < id.signals.size(); ++k) {
            p.knot_times.push_back(id.signals.t[k] - id.signals.t0);
            p.knot_values.push_back(id.signals.d[k]);
          }
          log_path = lr.cache.resolve(file);
        } catch (const InputError& e) {
          for (const Problem& pr : e.problems()) r.add(pr);
        }
      }
      std::string units = "acceleration";
      if (m.get_choice("units", units, {"acceleration", "torque"}) && units == "torque")
        r.add(Problem{join_field(m.path(), "units"), units, "kind log is identified in rad/s² (d̂ of the plant (8)); leave units out"});
      m.get("scale", p.scale);
      auto steps = m.list("steps");
      for (auto& st : steps) {
        model::DisturbanceStep ds;
        st.get("time", ds.time, true);
        st.get("height", ds.height, true);
        p.steps.push_back(ds);
      }
      return false;
    }
    p.kind = model::parse_disturbance_kind(kind, "disturbance.kind");
  }
  std::string units = "acceleration";
  m.get_choice("units", units, {"acceleration", "torque"});
  m.get("scale", p.scale);
  m.get("constant", p.constant);
  m.get("table1_sign", p.table1_sign);
  m.get("knot_times", p.knot_times);
  if (YAML::Node kv = m.raw("knot_values"); kv.IsDefined() && !kv.IsNull()) {
    const std::string f = join_field(m.path(), "knot_values");
    if (!kv.IsSequence()) {
      r.add(kv, f, describe(kv), "must be a list of [d_p, d_q, d_r] rows");
    } else {
      p.knot_values.clear();
      for (std::size_t i = 0; i < kv.size(); ++i) {
        YAML::Node row = kv[i];
        Vec3d v = Vec3d::Zero();
        if (!row.IsSequence() || row.size() != 3) {
          r.add(row, index_field(f, static_cast<int>(i)), describe(row), "must be a list of 3 numbers [d_p, d_q, d_r]");
          continue;
        }
        bool ok = true;
        for (int j = 0; j < 3; ++j) {
          const YAML::Node cell = row[static_cast<std::size_t>(j)];
          std::string why;
          if (!parse_number(cell, v[j], why)) {
            r.add(cell, index_field(index_field(f, static_cast<int>(i)), j), describe(cell), why);
            ok = false;
          }
        }
        if (ok) p.knot_values.push_back(v);
      }
    }
  }
  m.get("sine_offset", p.sine_offset);
  auto sines = m.list("sines");
  if (!sines.empty()) p.sines.clear();
  for (auto& s : sines) {
    model::SineTerm t;
    std::string ch = "p";
    if (s.get_choice("channel", ch, {"p", "q", "r"}, true)) t.channel = ch == "p" ? 0 : (ch == "q" ? 1 : 2);
    s.get("amplitude", t.amplitude, true);
    s.get("omega", t.omega, true);
    s.get("phase", t.phase);
    p.sines.push_back(t);
  }
  auto steps = m.list("steps");
  if (!steps.empty()) p.steps.clear();
  for (auto& s : steps) {
    model::DisturbanceStep st;
    s.get("time", st.time, true);
    s.get("height", st.height, true);
    p.steps.push_back(st);
  }
  return units == "torque";
}

// d given as a torque τ_d (N·m) is the acceleration d = J⁻¹ τ_d of (2) (MODEL.md §2: the
// disturbance enters ẋ2 = ... + d per unit inertia), channel by channel since J is diagonal.
void torque_to_acceleration(model::DisturbanceParams& p, const Vec3d& J) {
  const Vec3d inv = J.cwiseInverse();
  p.constant = p.constant.cwiseProduct(inv);
  for (Vec3d& v : p.knot_values) v = v.cwiseProduct(inv);
  p.sine_offset = p.sine_offset.cwiseProduct(inv);
  for (model::SineTerm& t : p.sines) t.amplitude /= J[t.channel];
  for (model::DisturbanceStep& st : p.steps) st.height = st.height.cwiseProduct(inv);
}

// The gains are what is certified: every one must be in the file (no paper defaults).
void read_gains(YamlMap m, ClosedLoopParams& p) {
  read_fields(controller_fields(), m, p.gains);
  auto f = m.map("command_filter");
  read_fields(command_filter_fields(), f, p.command_filter);
}

void read_fdo(YamlMap m, controllers::FdoParams& p) { read_fields(observer_fields(), m, p); }

void read_ccfntsm(YamlMap m, controllers::CcfntsmParams& p) { read_fields(ccfntsm_fields(), m, p); }

void read_initial(YamlMap m, controllers::InitialState& p) { read_fields(initial_fields(), m, p); }

void read_integrator(YamlReader& r, YamlMap m, model::IntegratorParams& p) {
  const std::vector<Field<model::IntegratorParams>>& fields = integrator_fields();
  fields.front().read(m, p);  // `kind` first: the other keys are checked against it
  check_kind_keys(r, m, "simulation.integrator", std::string(model::to_string(p.kind)));
  for (std::size_t i = 1; i < fields.size(); ++i) fields[i].read(m, p);
}

void read_simulation(YamlReader& r, YamlMap m, controllers::SimulationParams& s, controllers::SampledParams& sp) {
  read_fields(simulation_fields(), m, s);
  read_integrator(r, m.map("integrator"), s.integrator);
  auto smp = m.map("sampled");
  read_fields(sampled_fields(), smp, sp);
}

void read_fig3(YamlReader& r, YamlMap m, controllers::ScalarExampleParams& p) {
  m.get("x_coeff", p.x_coeff);
  m.get("x0", p.x0);
  m.get("d_sin", p.d_sin); m.get("d_sin_omega", p.d_sin_omega);
  m.get("d_cos", p.d_cos); m.get("d_cos_omega", p.d_cos_omega);
  m.get("a1", p.a1); m.get("a2", p.a2); m.get("k", p.k);
  m.get("sqrt_in_dhat", p.sqrt_in_dhat);
  m.get("tau", p.tau);
  std::vector<double> c;
  const YAML::Node cn = m.has("c") ? m.raw("c") : YAML::Node();
  if (m.get("c", c)) {
    if (c.size() == 4) std::copy(c.begin(), c.end(), p.c.begin());
    else r.add(cn, join_field(m.path(), "c"), "a list of " + std::to_string(c.size()), "must list 4 numbers c1..c4");
  }
  m.get("L", p.L);
  m.get("B", p.B);
  m.get("horizon", p.horizon);
  m.get("output_dt", p.output_dt);
  read_integrator(r, m.map("integrator"), p.integrator);
}

}  // namespace

std::string sha256_hex(const std::string& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < len; ++i) {
    out += hex[md[i] >> 4];
    out += hex[md[i] & 15];
  }
  return out;
}

namespace {

// Is `f` the field `g`, a part of it ("g.x", "g[0]") or a field containing it?
bool related(const std::string& f, const std::string& g) {
  auto within = [](const std::string& a, const std::string& b) {
    return a.size() > b.size() && a.compare(0, b.size(), b) == 0 && (a[b.size()] == '.' || a[b.size()] == '[');
  };
  return f == g || within(f, g) || within(g, f);
}

// A short identifier: it names output files and report sections.
void check_name(YamlReader& r, const std::string& name) {
  const bool ok = !name.empty() && name.size() <= 64 &&
                  std::all_of(name.begin(), name.end(), [](char ch) {
                    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
                  }) &&
                  name != "." && name != "..";
  if (!ok) {
    Problem p{"name", name, "must be 1 to 64 characters from A-Z a-z 0-9 _ - . (it names output files)"};
    r.add(p);
  }
}

// Resource limits that span several fields: a run must not need more steps than its
// integrator allows, nor more memory than the caps (checked before anything runs).
void check_resources(const Config& c, Problems& ps) {
  const controllers::SimulationParams& s = c.simulation;
  auto steps_needed = [](double horizon, const model::IntegratorParams& ip) {
    if (ip.kind == model::IntegratorKind::kRk4) return horizon / ip.dt;
    return ip.max_step > 0 ? horizon / ip.max_step : 0.0;
  };
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const bool own = c.runs[i].integrator.has_value();
    const model::IntegratorParams& ip = own ? *c.runs[i].integrator : s.integrator;
    const std::string pre = own ? "runs[" + std::to_string(i) + "].integrator" : "simulation.integrator";
    if (!(std::isfinite(s.horizon) && s.horizon > 0 && ip.dt > 0 && std::isfinite(ip.dt))) continue;
    const double need = steps_needed(s.horizon, ip);
    if (need > static_cast<double>(ip.max_steps)) {
      const bool rk4 = ip.kind == model::IntegratorKind::kRk4;
      ps.push_back({join_field(pre, rk4 ? "dt" : "max_step"), format_value(rk4 ? ip.dt : ip.max_step),
                    "simulation.horizon / " + std::string(rk4 ? "dt" : "max_step") + " = " +
                        format_value(std::ceil(need)) + " steps exceeds " + pre + ".max_steps = " +
                        std::to_string(ip.max_steps)});
      if (!own) break;  // the same shared integrator: report once
    }
  }
  constexpr double kMaxSamples = 1e7;
  if (c.loop.sampled.enabled && std::isfinite(s.horizon) && s.horizon * c.loop.sampled.rate_hz > kMaxSamples)
    ps.push_back({"simulation.sampled.rate_hz", format_value(c.loop.sampled.rate_hz),
                  "simulation.horizon x rate_hz = " + format_value(std::ceil(s.horizon * c.loop.sampled.rate_hz)) +
                      " sample instants exceeds the cap of 1e7"});
  if (c.fig3) {
    const auto& f = *c.fig3;
    if (f.output_dt > 0 && std::isfinite(f.horizon) && f.horizon / f.output_dt > static_cast<double>(s.max_rows))
      ps.push_back({"fig3.output_dt", format_value(f.output_dt),
                    "fig3.horizon / output_dt = " + format_value(std::floor(f.horizon / f.output_dt)) +
                        " rows exceeds the cap of " + std::to_string(s.max_rows)});
    if (f.integrator.dt > 0 && std::isfinite(f.horizon)) {
      const double need = steps_needed(f.horizon, f.integrator);
      if (need > static_cast<double>(f.integrator.max_steps))
        ps.push_back({f.integrator.kind == model::IntegratorKind::kRk4 ? "fig3.integrator.dt" : "fig3.integrator.max_step",
                      format_value(f.integrator.kind == model::IntegratorKind::kRk4 ? f.integrator.dt : f.integrator.max_step),
                      "fig3.horizon / step = " + format_value(std::ceil(need)) + " steps exceeds fig3.integrator.max_steps = " +
                          std::to_string(f.integrator.max_steps)});
    }
  }
}

// The value the loaded config holds for `section`.`key`, for the sections with a field table
// (configs/fields.h); "" for the others.
std::string value_used(const Config& c, const std::string& section, const std::string& key) {
  if (section == "plant") return field_value(plant_fields(), key, c.loop.plant);
  if (section == "controller") return field_value(controller_fields(), key, c.loop.gains);
  if (section == "controller.command_filter") return field_value(command_filter_fields(), key, c.loop.command_filter);
  if (section == "observer") return field_value(observer_fields(), key, c.loop.fdo);
  if (section == "ccfntsm") return field_value(ccfntsm_fields(), key, c.loop.ccfntsm);
  if (section == "initial") return field_value(initial_fields(), key, c.loop.initial);
  if (section == "simulation") return field_value(simulation_fields(), key, c.simulation);
  if (section == "simulation.integrator") return field_value(integrator_fields(), key, c.simulation.integrator);
  if (section == "simulation.sampled") return field_value(sampled_fields(), key, c.loop.sampled);
  if (section == "metrics") return field_value(metrics_fields(), key, c.metrics);
  return {};
}

// Lists in c.defaults_applied every key of the schema (configs/schema.cc) that the file leaves
// out and that has a default: the numerical settings, and the optional parts of what is
// certified (e.g. λ(0) = 0). Sections that are absent and required are errors, not defaults.
void record_defaults(Config& c, const YAML::Node& root) {
  auto at = [&](const std::string& path) {
    YAML::Node n = root;  // rebound with reset() (operator= would assign into the document)
    std::size_t b = 0;
    while (b <= path.size()) {
      if (!n.IsDefined() || !n.IsMap()) return YAML::Node();
      const std::size_t e = std::min(path.find('.', b), path.size());
      const YAML::Node& cn = n;
      const YAML::Node next = cn[path.substr(b, e - b)];
      if (!next.IsDefined()) return YAML::Node();
      n.reset(next);
      b = e + 1;
    }
    return n;
  };
  const bool ccf = std::any_of(c.runs.begin(), c.runs.end(), [](const RunSpec& r) { return r.controller == controllers::ControllerKind::kCcfntsm; });
  for (const SectionDoc& sd : schema()) {
    if (sd.path.find("[]") != std::string::npos || sd.keys.empty()) continue;
    if (c.fig3) continue;  // a Fig.-3 file runs its own fig3: section (not in the schema)
    // the analysis sections' keys are documented in the schema (docs/CONFIG.md) but their defaults
    // belong to the command that reads them (certify, worst-case, margins, roa), not to every run of
    // the file: not listed here (as before they had key tables)
    if (sd.path.rfind("certify", 0) == 0 || sd.path.rfind("worst_case", 0) == 0 || sd.path.rfind("margins", 0) == 0 ||
        sd.path.rfind("roa", 0) == 0 || sd.path.rfind("sweep", 0) == 0 || sd.path.rfind("tune", 0) == 0 ||
        sd.path.rfind("reach", 0) == 0 || sd.path == "motors" ||
        sd.path == "fig3" || sd.path == "log")
      continue;
    const YAML::Node n = at(sd.path);
    const bool present = n.IsDefined() && n.IsMap();
    if (!present && (sd.presence.rfind("required", 0) == 0 || sd.path == "observer")) continue;
    if (sd.path == "ccfntsm" && !ccf) continue;
    std::vector<const KeyDoc*> keys;
    for (const KeyDoc& k : sd.keys) keys.push_back(&k);
    std::string kind;
    if (!sd.kinds.empty()) {
      kind = present && n["kind"].IsDefined() && n["kind"].IsScalar() ? n["kind"].as<std::string>() : sd.keys.front().def;
      for (const KindDoc& kd : sd.kinds)
        if (kd.name == kind)
          for (const KeyDoc& k : kd.keys) keys.push_back(&k);
    }
    for (const KeyDoc* k : keys) {
      if (k->def == "required" || k->def == "none" || (present && n[k->key].IsDefined())) continue;
      if (sd.path == "reference" && k->key == "kind") continue;  // the form of the section, not a setting
      // sub-sections are listed on their own (controller.command_filter, simulation.integrator, ...)
      if (k->rule.rfind("see ", 0) == 0 || k->rule.front() == '{') continue;
      const std::string used = value_used(c, sd.path, k->key);  // the value, not the schema's text
      c.defaults_applied.push_back(sd.path + "." + k->key + " = " + (used.empty() ? k->def : used));
    }
  }
  const YAML::Node runs = root["runs"];
  for (std::size_t i = 0; runs.IsSequence() && i < runs.size(); ++i)
    if (!runs[i]["dhat"].IsDefined())
      c.defaults_applied.push_back(index_field("runs", static_cast<int>(i)) + ".dhat = " +
                                   std::string(controllers::to_string(c.runs[i].dhat)));
}

}  // namespace

// runs: each controller at most once, with its d̂ (default per controller, MODEL.md §4), label
// and own integrator; then the rules between a run and the other sections. `run_ok[i]`: run i's
// controller was read (only those are validated further).
void read_runs(YamlReader& r, YamlMap& root, Config& c, std::vector<bool>& run_ok, bool has_observer, bool attitude) {
  auto runs = root.list("runs", true);
  for (auto& rm : runs) {
    RunSpec rs;
    std::string ctrl = "fdoacm";
    const bool ok = rm.get_choice("controller", ctrl, {"ndi", "facm", "fdoacm", "ccfntsm"}, true);
    if (ok) rs.controller = controllers::parse_controller_kind(ctrl, "controller");
    // default d̂ per controller (MODEL.md §4): observer for fdoacm/ccfntsm, known otherwise
    std::string dh = (rs.controller == controllers::ControllerKind::kFdoacm ||
                      rs.controller == controllers::ControllerKind::kCcfntsm)
                         ? "observer"
                         : "known";
    rm.get_choice("dhat", dh, {"known", "zero", "observer"});
    rs.dhat = controllers::parse_disturbance_estimate(dh, "dhat");
    rs.label = std::string(controllers::to_string(rs.controller));
    rm.get("label", rs.label);
    if (rm.has("integrator")) {
      model::IntegratorParams ip = c.simulation.integrator;
      read_integrator(r, rm.map("integrator"), ip);
      rs.integrator = ip;
    }
    for (std::size_t k = 0; k < c.runs.size(); ++k)
      if (ok && run_ok[k] && c.runs[k].controller == rs.controller)
        r.add(Problem{join_field(rm.path(), "controller"), ctrl,
                      "each controller may appear in runs only once (also in " + index_field("runs", static_cast<int>(k)) + ")"});
    c.runs.push_back(rs);
    run_ok.push_back(ok);
  }
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const RunSpec& rs = c.runs[i];
    if (!run_ok[i]) continue;
    const std::string pre = index_field("runs", static_cast<int>(i));
    // the FDO (30)-(31) is used by every observer run except ccfntsm (its own super-twisting observer)
    if (rs.dhat == controllers::DisturbanceEstimate::kObserver && rs.controller != controllers::ControllerKind::kCcfntsm &&
        !has_observer && attitude)
      r.add(Problem{"observer", "",
                    "required key is missing: " + pre + " (" + std::string(controllers::to_string(rs.controller)) +
                        ", dhat: observer) uses the FDO (30)-(31), whose gains A1, A2, k must be in the file"});
    const model::IntegratorParams& ip = rs.integrator ? *rs.integrator : c.simulation.integrator;
    if (rs.controller == controllers::ControllerKind::kCcfntsm && ip.kind == model::IntegratorKind::kDopri5 && attitude)
      r.add(Problem{rs.integrator ? join_field(pre, "integrator.kind") : join_field(pre, "controller"), rs.integrator ? "dopri5" : "ccfntsm",
                    "a ccfntsm run cannot use the adaptive dopri5 integrator: its super-twisting observer's sign() "
                    "chatters, so an error-controlled method needs vanishing steps and runs into max_steps; fix: " +
                        pre + ".integrator: {kind: rk4, dt: 1e-5}"});
  }
}

// Every analysis section is validated by every command, also the ones this command does not use
// (their problems join the file's).
void validate_analysis_sections(const Config& c, YamlReader& r) {
  if (c.worst_case.IsDefined() && !c.worst_case.IsNull()) {
    try {
      (void)read_worst_case(c);
    } catch (const InputError& e) {
      for (const Problem& p : e.problems()) r.add(p);
    }
  }
  if (((c.margins.IsDefined() && !c.margins.IsNull()) || (c.motors.IsDefined() && !c.motors.IsNull()))) {
    try {
      (void)read_margins(c);
    } catch (const InputError& e) {
      for (const Problem& p : e.problems()) r.add(p);
    }
  }
  if (c.roa.IsDefined() && !c.roa.IsNull()) {
    try {
      (void)read_roa(c);
    } catch (const InputError& e) {
      for (const Problem& p : e.problems()) r.add(p);
    }
  }
  if (c.sweep.IsDefined() && !c.sweep.IsNull()) {
    try {
      (void)read_sweep(c);
    } catch (const InputError& e) {
      for (const Problem& p : e.problems()) r.add(p);
    }
  }
  if (c.reach.IsDefined() && !c.reach.IsNull() && !c.runs.empty() && !c.fig3) {
    try {
      (void)read_reach(c);
    } catch (const InputError& e) {
      for (const Problem& p : e.problems()) r.add(p);
    }
  }
  if (c.tune.IsDefined() && !c.tune.IsNull() && !c.runs.empty()) {
    try {
      (void)read_tune(c, "");  // the default free list follows the first run (`quadcert tune` names its run)
    } catch (const InputError& e) {
      for (const Problem& p : e.problems()) r.add(p);
    }
  }
}

Config parse_config(const std::string& text, const std::string& source) {
  Config c;
  c.path = source;
  c.text = text;
  c.sha256 = sha256_hex(text);
  YamlReader r(text, source);
  if (!r.ok_syntax()) throw InputError(r.problems());
  std::vector<bool> run_ok;  // runs whose controller was read (only those are validated further)
  try {
    YamlMap root = r.root();
    if (root.get("name", c.name, true)) check_name(r, c.name);
    root.get("title", c.title);
    root.allow("description");
    const bool attitude = !root.has("fig3");  // a Fig.-3 file does not use the attitude sections
    read_plant(root.map("plant", true), c.loop.plant);
    {
      double thrust_max = std::numeric_limits<double>::quiet_NaN();
      // (read through a const node: operator[] on a mutable one would add the key to the document)
      if (const YAML::Node mt = root.has("motors") ? root.raw("motors") : YAML::Node(); mt.IsMap()) {
        const YAML::Node& cm = mt;
        std::string why;
        if (double v = 0; cm["thrust_max"] && cm["thrust_max"].IsScalar() && parse_number(cm["thrust_max"], v, why)) thrust_max = v;
      }
      c.log = read_log_section(r, root.map("log"), thrust_max);
    }
    LogCache logs(source);
    LogReplay replay{logs, c.log, c.loop.plant.J};
    read_reference(r, root.map("reference", attitude), c.loop.reference, replay, c.reference_log);
    const bool torque = read_disturbance(r, root.map("disturbance", attitude), c.loop.disturbance, replay, c.disturbance_log);
    read_gains(root.map("controller", attitude), c.loop);
    const bool has_observer = root.has("observer");
    read_fdo(root.map("observer"), c.loop.fdo);
    read_ccfntsm(root.map("ccfntsm"), c.loop.ccfntsm);
    read_initial(root.map("initial", attitude), c.loop.initial);
    read_simulation(r, root.map("simulation"), c.simulation, c.loop.sampled);
    {
      auto m = root.map("metrics");
      read_fields(metrics_fields(), m, c.metrics);
    }
    const YAML::Node runs_node = root.has("runs") ? root.raw("runs") : YAML::Node();
    read_runs(r, root, c, run_ok, has_observer, attitude);
    if (torque && c.loop.plant.J.allFinite() && (c.loop.plant.J.array() > 0).all())
      torque_to_acceleration(c.loop.disturbance, c.loop.plant.J);
    if (runs_node.IsDefined() && runs_node.IsSequence() && c.runs.empty())
      r.add(runs_node, "runs", "[]", "must list at least one run");
    if (root.has("fig3")) {
      controllers::ScalarExampleParams f;
      read_fig3(r, root.map("fig3"), f);
      c.fig3 = f;
    } else {
      root.allow("fig3");
    }
    if (const YAML::Node cn = root.raw("certify"); cn.IsDefined() && !cn.IsNull()) {
      try {
        c.certify = read_certify(cn, source);
      } catch (const InputError& e) {
        for (const Problem& p : e.problems()) r.add(p);
      }
    }
    c.worst_case = root.raw("worst_case");
    c.margins = root.raw("margins");  // read (and validated) by read_margins (configs/margins_section.h)
    c.motors = root.raw("motors");
    c.roa = root.raw("roa");
    c.sweep = root.raw("sweep");
    c.tune = root.raw("tune");
    c.reach = root.raw("reach");
    root.allow("report");
    root.finish();
  } catch (const InputError& e) {
    for (const Problem& p : e.problems()) r.add(p);
  } catch (const YAML::Exception& e) {
    r.add(Problem{"(file)", "", std::string("YAML error: ") + e.what()});
  }

  // The rules on values (ranges, cross-field rules) run even when the file has schema problems,
  // so that every problem is reported at once; a rule about a field that could not be read (it
  // kept its default) is left out, since it would be about a value the file does not contain.
  Problems schema = r.problems();
  Problems ps;
  auto add_unique = [&](Problem p) {
    for (const Problem& q : ps)
      if (q.field == p.field && q.rule == p.rule) return;
    ps.push_back(std::move(p));
  };
  bool any_run = false;
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    if (!run_ok[i]) continue;
    any_run = true;
    for (Problem& p : c.loop_for(c.runs[i]).validate()) {
      if (p.field == "dhat") p.field = join_field(index_field("runs", static_cast<int>(i)), "dhat");
      add_unique(std::move(p));
    }
    if (c.runs[i].integrator)
      for (Problem& p : c.runs[i].integrator->validate(index_field("runs", static_cast<int>(i)) + ".integrator"))
        add_unique(std::move(p));
  }
  if (!any_run) {  // still check every section's values (with a loop that has no run-specific rules)
    RunSpec neutral;
    neutral.controller = controllers::ControllerKind::kNdi;
    neutral.dhat = controllers::DisturbanceEstimate::kKnown;
    for (Problem& p : c.loop_for(neutral).validate()) add_unique(std::move(p));
  }
  for (Problem& p : c.simulation.validate("simulation")) add_unique(std::move(p));
  for (Problem& p : c.metrics.validate("metrics")) add_unique(std::move(p));
  if (c.fig3)
    for (Problem& p : c.fig3->validate("fig3")) add_unique(std::move(p));
  check_resources(c, ps);
  validate_analysis_sections(c, r);
  r.locate(ps);
  for (Problem& p : ps) {
    const bool shadowed = std::any_of(schema.begin(), schema.end(), [&](const Problem& q) {
      return q.rule.rfind("unknown key", 0) != 0 && related(p.field, q.field);
    });
    if (!shadowed) r.add(p);
  }
  r.locate(r.problems());
  throw_if_any(r.problems());
  record_defaults(c, YAML::Load(text));
  if (!c.fig3) c.warnings = plausibility_warnings(c);
  c.loop.controller = c.runs.front().controller;
  c.loop.dhat = c.runs.front().dhat;
  return c;
}

void require_attitude_loop(const Config& cfg, const std::string& command) {
  if (cfg.fig3)
    throw InputError("fig3", cfg.name,
                     command + " works on the attitude loop; this file configures the Fig. 3 scalar "
                     "observer comparison (its attitude sections are not used): use paper_s1.yaml or "
                     "paper_s2.yaml");
}

Config load_config(const std::string& path) {
  constexpr std::size_t kMaxBytes = 16u << 20;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError("CONFIG", path, "is a directory, not a parameter file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("CONFIG", path, "cannot be opened for reading");
  // bounded read: a device or a huge file must not exhaust memory
  std::string text;
  char buf[65536];
  while (in && text.size() <= kMaxBytes) {
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<std::size_t>(in.gcount()));
  }
  if (text.size() > kMaxBytes) throw InputError("CONFIG", path, "is larger than 16 MiB");
  if (in.bad()) throw InputError("CONFIG", path, "could not be read");
  return parse_config(text, path);
}

}  // namespace quadcert::config
