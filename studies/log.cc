#include "studies/log.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/class_from_file.h"
#include "configs/config.h"
#include "configs/log_section.h"
#include "configs/worst_case_section.h"
#include "configs/yaml_reader.h"
#include "model/disturbance.h"
#include "reports/formats/build_info.h"
#include "reports/formats/csv_number.h"

namespace quadcert::studies {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json vec(const Vec3d& v) { return json::array({num(v[0]), num(v[1]), num(v[2])}); }
double seconds(std::uint64_t t_us, const analysis::UlogFile& f) {  // µs → s, correctly rounded
  return (static_cast<double>(t_us) - static_cast<double>(f.start_timestamp)) / 1e6;
}

std::string read_text(const std::string& path, const std::string& field) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(field, path, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(field, path, "cannot be opened for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

json file_json(const analysis::UlogFile& f, const std::string& path) {
  json info = json::object();
  for (const auto& [k, v] : f.info) info[k] = v;
  json multi = json::object();
  for (const auto& [k, v] : f.info_multiple) multi[k] = {{"lists", v.size()}};
  json params = json::object();
  for (const auto& p : f.parameters) params[p.name] = p.is_integer ? json(static_cast<long long>(p.value)) : json(p.value);
  json changed = json::array();
  for (const auto& c : f.changed_parameters)
    changed.push_back({{"t", seconds(c.timestamp, f)}, {"name", c.parameter.name}, {"value", c.parameter.value}});
  json defaults = json::array();
  for (const auto& d : f.default_parameters)
    defaults.push_back({{"name", d.name}, {"default_types", d.default_types}, {"value", d.value}});
  auto messages = [&](const std::vector<analysis::UlogMessage>& ms) {
    json a = json::array();
    for (const auto& m : ms) {
      json e = {{"t", seconds(m.timestamp, f)}, {"level", m.level_name}, {"text", m.text}};
      if (m.tag >= 0) e["tag"] = m.tag;
      a.push_back(e);
    }
    return a;
  };
  json drop = json::array();
  for (const auto& d : f.dropouts) drop.push_back({{"t", seconds(d.timestamp, f)}, {"duration_ms", d.duration_ms}});
  json warn = json::array();
  for (const auto& w : f.warnings) warn.push_back({{"offset", w.offset}, {"text", w.text}});
  json flags = {{"compat", json::array()}, {"incompat", json::array()}, {"appended_offsets", json::array()}};
  for (int i = 0; i < 8; ++i) {
    flags["compat"].push_back(f.compat_flags[static_cast<std::size_t>(i)]);
    flags["incompat"].push_back(f.incompat_flags[static_cast<std::size_t>(i)]);
  }
  for (auto o : f.appended_offsets) flags["appended_offsets"].push_back(o);
  return {{"path", path},
          {"version", f.version},
          {"start_timestamp_us", f.start_timestamp},
          {"last_timestamp_us", f.last_timestamp},
          {"duration_s", seconds(f.last_timestamp, f)},
          {"flags", flags},
          {"corrupt", f.corrupt},
          {"sync_messages", f.sync_count},
          {"info", info},
          {"info_multiple", multi},
          {"parameters", params},
          {"changed_parameters", changed},
          {"default_parameters", defaults},
          {"messages", messages(f.messages)},
          {"events", messages(f.events)},
          {"dropouts", drop},
          {"warnings", warn}};
}

json class_json(const analysis::FlightClass& c, const analysis::FlightLogParams& p) {
  json q = json::array();
  for (std::size_t i = 0; i < p.quantiles.size() && i < c.d_quantile.size(); ++i)
    q.push_back({{"q", p.quantiles[i]},
                 {"abs_d", json::array({c.d_quantile[i][0], c.d_quantile[i][1], c.d_quantile[i][2]})},
                 {"abs_d_rate", json::array({c.rate_quantile[i][0], c.rate_quantile[i][1], c.rate_quantile[i][2]})}});
  json steps = json::array();
  for (const auto& s : c.steps) steps.push_back({{"time", s.time}, {"from", s.from}, {"to", s.to}, {"height", vec(s.height)}});
  return {{"D", vec(c.D)},
          {"D_time", vec(c.D_time)},
          {"rate", vec(c.rate)},
          {"rate_including_steps", vec(c.rate_all)},
          {"quantiles", q},
          {"step_threshold", vec(c.step_threshold)},
          {"steps", steps},
          {"step_height", vec(c.step_height)},
          {"units", {{"D", "rad/s²"}, {"rate", "rad/s³"}, {"time", "s since the window's start"}}}};
}

json identification_json(const analysis::FlightIdentification& id, const analysis::FlightLogParams& p) {
  const auto& s = id.sources;
  json seg = json::array();
  for (const auto& g : id.segments) seg.push_back({{"what", g.what}, {"from", g.from}, {"to", g.to}});
  return {{"window", {{"from", id.window.from}, {"to", id.window.to}, {"units", "s since the log's start"}}},
          {"grid", {{"rate_hz", p.rate_hz}, {"points", id.signals.size()}}},
          {"sources",
           {{"attitude", s.attitude},
            {"rates", s.rates},
            {"setpoint", s.setpoint},
            {"torque", s.torque},
            {"torque_model", s.torque_model},
            {"topic_rate_hz", {{"attitude", s.topic_rate_hz[0]}, {"rates", s.topic_rate_hz[1]}, {"setpoint", s.topic_rate_hz[2]}, {"torque", s.topic_rate_hz[3]}}}}},
          {"differentiator",
           {{"method", "centred Savitzky–Golay, quadratic"},
            {"points", 2 * s.differentiator_half_width + 1},
            {"bandwidth_hz", s.differentiator_bandwidth_hz},
            {"delay_s", 0.0},
            {"noise_gain_per_s", s.differentiator_noise_gain}}},
          {"d_noise_floor", vec(s.d_noise_floor)},
          {"torque_delay_s", p.torque_delay},
          {"notes", s.notes},
          {"segments", seg}};
}

json envelope_json(const analysis::EnvelopeCheck& e, const std::string& config) {
  json items = json::array();
  for (const auto& it : e.items)
    items.push_back({{"what", it.what},
                     {"axis", it.axis},
                     {"inside", it.inside},
                     {"flight", num(it.flight)},
                     {"bound", num(it.bound)},
                     {"first_time", num(it.first_time)},
                     {"fraction_outside", it.fraction},
                     {"note", it.note}});
  return {{"config", config}, {"inside", e.inside}, {"summary", e.summary}, {"items", items},
          {"evidence", "measured: the log's signals against the parameter file's assumptions (not a proof)"}};
}

std::string signals_csv(const analysis::FlightIdentification& id) {
  const auto& s = id.signals;
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b),
                 "t,t_log,phi,theta,psi,p,q,r,phi_d,theta_d,psi_d,omega_dot_p,omega_dot_q,omega_dot_r,tau_p,tau_q,tau_r,"
                 "d_p,d_q,d_r,d_rate_p,d_rate_q,d_rate_r,in_air,armed\n");
  for (std::size_t k = 0; k < s.size(); ++k) {
    auto put = [&](double v) {
      reports::append_csv_number(b, v);
      b.push_back(',');
    };
    put(s.t[k] - s.t0);
    put(s.t[k]);
    for (const auto* v : {&s.x1, &s.x2, &s.x1d, &s.omega_dot, &s.tau, &s.d, &s.d_rate})
      for (int j = 0; j < 3; ++j) put((*v)[k][j]);
    fmt::format_to(std::back_inserter(b), "{},{}\n", s.in_air.empty() ? -1 : s.in_air[k], s.armed.empty() ? -1 : s.armed[k]);
  }
  return fmt::to_string(b);
}

std::string yaml_list(const Vec3d& v) { return fmt::format("[{}, {}, {}]", reports::csv_number(v[0]), reports::csv_number(v[1]), reports::csv_number(v[2])); }

std::string class_yaml(const analysis::FlightIdentification& id, const std::string& log_path, const analysis::FlightLogParams& p) {
  const auto& c = id.cls;
  std::string steps = fmt::format("    steps: {}\n", c.steps.size());
  if (!c.steps.empty()) {
    std::string times;
    for (std::size_t i = 0; i < c.steps.size(); ++i) times += (i ? ", " : "") + reports::csv_number(c.steps[i].time);
    steps += fmt::format("    step_height: {}       # rad/s², the largest step found per axis\n    step_times: [{}]   # s after `from`\n",
                         yaml_list(c.step_height), times);
  }
  return fmt::format(
      "# The disturbance class that covers {} on [{}, {}] s (quadcert log; docs/log.md).\n"
      "# d̂ = ω̇ − B(ω) − J⁻¹τ (plant (8)) on a {} Hz grid; ω̇ and ḋ̂ by a {}-point Savitzky–Golay differentiator\n"
      "# (−3 dB at {:.3g} Hz); noise floor of d̂ ≈ [{:.2g}, {:.2g}, {:.2g}] rad/s². Quantiles of |d̂| and |ḋ̂| are in log.json.\n"
      "# Paste into a parameter file (or use `quadcert log … --emit FILE`).\n"
      "disturbance:                 # the flight's own d̂, replayed\n"
      "  kind: log\n"
      "  file: {}\n"
      "  from: {}\n"
      "  to: {}\n"
      "worst_case:\n"
      "  class:                     # Assumption 1 per axis p, q, r\n"
      "    D: {}          # rad/s², max |d̂_j| over the window\n"
      "    rate: {}       # rad/s³, max |ḋ̂_j| between the steps found\n"
      "{}",
      log_path, reports::csv_number(id.window.from), reports::csv_number(id.window.to), reports::csv_number(p.rate_hz), 2 * id.sources.differentiator_half_width + 1,
      id.sources.differentiator_bandwidth_hz, id.sources.d_noise_floor[0], id.sources.d_noise_floor[1], id.sources.d_noise_floor[2], log_path, reports::csv_number(id.window.from),
      reports::csv_number(id.window.to), yaml_list(c.D), yaml_list(c.rate), steps);
}

/// The envelope's bounds from a parameter file: the certified class (worst_case.class, or derived
/// from disturbance: over the horizon as the worst-case search derives it), θ̄, u_max, the start.
analysis::EnvelopeBounds bounds_of(const config::Config& cfg) {
  analysis::EnvelopeBounds b;
  const config::WorstCaseConfig wc = config::read_worst_case(cfg);
  const analysis::WorstCaseParams& p = wc.params;
  try {
    const analysis::ResolvedClass rc = p.class_from_file
                                           ? analysis::class_from_file(cfg.loop.disturbance, p.t0, p.horizon, p.disturbance_class, p.class_given)
                                           : analysis::class_as_given(p.disturbance_class);
    b.D = rc.params.bound;
    b.rate = rc.params.rate;
    b.class_source = rc.source.D == analysis::kDerivedFromDisturbance ? "disturbance: (derived over the horizon)" : "worst_case.class";
    if (rc.params.steps > 0) b.D += static_cast<double>(rc.params.steps) * rc.params.step_height;
  } catch (const InputError&) {
    // a class of zero or constant disturbances: what the file's own disturbance reaches
    const model::Disturbance d(cfg.loop.disturbance);
    b.D = d.magnitude_bound(p.t0, p.t0 + p.horizon);
    b.rate = d.rate_bound(p.t0, p.t0 + p.horizon);
    b.class_source = "disturbance: (the file's own d(t), which is not a class with free |d| and |ḋ|)";
  }
  b.theta_max = cfg.certify.theta_max;
  b.u_max = cfg.loop.plant.u_max;
  b.x1_start = cfg.loop.initial.x1;
  b.x2_start = cfg.loop.initial.x2;
  b.start_tolerance_x1 = cfg.log.start_tolerance_x1;
  b.start_tolerance_x2 = cfg.log.start_tolerance_x2;
  return b;
}

YAML::Node scalar(double v) { return YAML::Node(reports::csv_number(v)); }
YAML::Node seq3(const Vec3d& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (int j = 0; j < 3; ++j) n.push_back(scalar(v[j]));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

/// The parameter file `cfg` with the flight replayed: reference and disturbance of kind log, the
/// flight's start as initial.x1/x2, the horizon of the window, the identified class as
/// worst_case.class.
std::string emit_config(const config::Config& cfg, const analysis::FlightIdentification& id, const std::string& ulog,
                        const std::string& emit_path) {
  YAML::Node root = YAML::Load(cfg.text);
  std::error_code ec;
  const fs::path dir = fs::absolute(fs::path(emit_path), ec).parent_path();
  // relative to the emitted file when both live under one top-level directory (a project tree),
  // absolute otherwise (a relative path through / is correct but unreadable)
  const fs::path abs_log = fs::absolute(ulog, ec).lexically_normal();
  fs::path rel = fs::relative(abs_log, dir, ec);
  const auto top = [](const fs::path& p) { auto it = p.begin(); return it != p.end() && ++it != p.end() ? *it : fs::path(); };
  if (ec || rel.empty() || top(abs_log) != top(dir)) rel = abs_log;
  auto log_map = [&] {
    YAML::Node n(YAML::NodeType::Map);
    n["kind"] = "log";
    n["file"] = rel.generic_string();
    n["from"] = scalar(id.window.from);
    n["to"] = scalar(id.window.to);
    return n;
  };
  YAML::Node ref = log_map();
  if (root["reference"] && root["reference"]["scale"]) ref["scale"] = root["reference"]["scale"];
  root["reference"] = ref;
  root["disturbance"] = log_map();
  root["initial"]["x1"] = seq3(id.signals.x1.front());
  root["initial"]["x2"] = seq3(id.signals.x2.front());
  const double horizon = id.window.to - id.window.from;
  root["simulation"]["horizon"] = scalar(horizon);
  // Times measured from the start that a short flight ends before — worst_case.after (must lie
  // before the end of the horizon), the margins spec's error_after and settle_by (a spec that starts
  // after the horizon checks nothing) — move to half the horizon, and the header says so.
  std::string moved;
  auto move_inside = [&](const char* section, const char* sub, const char* key, double def) {
    const YAML::Node& sec = root[section];
    const YAML::Node& n = sub ? (sec ? sec[sub] : YAML::Node()) : sec;
    double v = def;
    std::string why;
    if (n && n[key]) (void)config::parse_number(n[key], v, why);
    if (v < horizon) return;
    const double to = std::floor(0.5 * horizon * 1e3) / 1e3;
    if (sub) root[section][sub][key] = scalar(to);
    else root[section][key] = scalar(to);
    moved += fmt::format("# {}{}{}.{} moved from {} s to {} s (half the replayed horizon of {} s).\n", section, sub ? "." : "", sub ? sub : "", key,
                         reports::csv_number(v), reports::csv_number(to), reports::csv_number(horizon));
  };
  move_inside("worst_case", nullptr, "after", 2.0);
  move_inside("margins", "spec", "error_after", 2.0);
  move_inside("margins", "spec", "settle_by", 5.0);
  YAML::Node cls = root["worst_case"]["class"];
  cls["D"] = seq3(id.cls.D);
  cls["rate"] = seq3(id.cls.rate);
  cls["steps"] = static_cast<int>(id.cls.steps.size());
  cls["step_height"] = seq3(id.cls.step_height);
  if (!id.cls.steps.empty()) {
    YAML::Node times(YAML::NodeType::Sequence);
    for (const auto& s : id.cls.steps) times.push_back(scalar(s.time));
    times.SetStyle(YAML::EmitterStyle::Flow);
    cls["step_times"] = times;
  } else {
    cls.remove("step_times");
  }
  root["name"] = cfg.name + "_flight";
  root["title"] = fmt::format("{} on the flight {} [{}, {}] s", cfg.title.empty() ? cfg.name : cfg.title, fs::path(ulog).filename().string(),
                              reports::csv_number(id.window.from), reports::csv_number(id.window.to));
  YAML::Emitter out;
  out << root;
  return fmt::format(
      "# Written by `quadcert log {} --config {} --emit` ({}): {} with the flight replayed —\n"
      "# reference and disturbance of kind log (the logged setpoint and the identified d̂), the flight's start as\n"
      "# initial.x1/x2, the window as the horizon, the identified class as worst_case.class (docs/log.md).\n"
      "# The original file's comments are not carried over.\n{}{}\n",
      fs::path(ulog).filename().string(), fs::path(cfg.path).filename().string(), reports::tool_version(), cfg.path, moved, out.c_str());
}

}  // namespace

json topics_json(const analysis::UlogFile& log) {
  json t = json::object();
  for (const auto& tp : log.topics) {
    const std::string key = tp.multi_id == 0 ? tp.name : fmt::format("{}/{}", tp.name, tp.multi_id);
    t[key] = {{"name", tp.name},
              {"multi_id", tp.multi_id},
              {"count", tp.size()},
              {"message_size", tp.message_size},
              {"fields", tp.field_names},
              {"types", tp.field_types},
              {"timestamps_monotone", tp.timestamps_monotone}};
  }
  return t;
}

LogResult run_log(const LogOptions& o) {
  LogResult out;
  out.log = analysis::read_ulog(o.ulog);
  out.log_json = {{"tool", {{"name", "quadcert"}, {"version", reports::tool_version()}, {"git", reports::git_revision()}}},
                  {"file", file_json(out.log, o.ulog)},
                  {"topics", topics_json(out.log)},
                  {"segments", json::array()}};
  for (const auto& g : analysis::flight_segments(out.log)) out.log_json["segments"].push_back({{"what", g.what}, {"from", g.from}, {"to", g.to}});
  out.log_json["identification"] = nullptr;
  out.log_json["class"] = nullptr;
  out.log_json["envelope"] = nullptr;
  if (o.config.empty()) {
    if (!o.emit.empty()) throw InputError("--emit", o.emit, "needs --config with the controller gains (the file to replay the flight with)");
    out.notes.push_back("no --config: the flight is not identified (the inertia J and the torque scale come from the airframe or parameter file)");
    out.log_json["notes"] = out.notes;
    return out;
  }
  const std::string text = read_text(o.config, "--config");
  bool has_gains = false;
  try {
    const YAML::Node doc = YAML::Load(text);
    has_gains = doc.IsMap() && doc["controller"].IsDefined();
  } catch (const YAML::Exception&) {
    has_gains = true;  // let the loader report the syntax error with its line
  }
  Vec3d J;
  analysis::FlightLogParams lp;
  std::optional<config::Config> cfg;
  if (has_gains) {
    cfg = config::parse_config(text, o.config);
    config::require_attitude_loop(*cfg, "log");
    J = cfg->loop.plant.J;
    lp = cfg->log.params;
  } else {
    const config::Airframe a = config::read_airframe(text, o.config);
    J = a.J;
    lp = a.log.params;
    if (!o.emit.empty())
      throw InputError("--emit", o.emit, "needs a parameter file with the controller gains; " + o.config + " is an airframe file");
  }
  out.id = analysis::identify_flight(out.log, J, lp, o.window);
  out.log_json["identification"] = identification_json(*out.id, lp);
  out.log_json["class"] = class_json(out.id->cls, lp);
  out.log_json["config"] = o.config;
  out.signals_csv = signals_csv(*out.id);
  out.class_yaml = class_yaml(*out.id, o.ulog, lp);
  if (cfg) {
    out.envelope = analysis::check_envelope(*out.id, bounds_of(*cfg));
    out.log_json["envelope"] = envelope_json(*out.envelope, o.config);
  } else {
    out.notes.push_back("airframe file: no envelope check (it needs the certified parameter file, with its class, attitude domain and start)");
  }
  if (!o.emit.empty()) {
    out.emitted = emit_config(*cfg, *out.id, o.ulog, o.emit);
    (void)config::parse_config(out.emitted, o.emit);  // the file written is a valid parameter file
  }
  out.log_json["notes"] = out.notes;
  return out;
}

}  // namespace quadcert::studies
