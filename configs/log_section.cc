#include "configs/log_section.h"

#include <cmath>
#include <filesystem>

#include "analysis/ulog.h"
#include "common/validate.h"
#include "configs/margins_section.h"

namespace quadcert::config {

namespace {

const std::string kPos = "finite, > 0";
const std::string kV3 = " (a list of 3 numbers [p, q, r], or one number for all three)";

/// A key read with YamlMap::get into the member `member` of LogSection::params.
template <class T>
Field<LogSection> param_field(T analysis::FlightLogParams::*member, KeyDoc doc) {
  Field<LogSection> f = documented_field<LogSection>(std::move(doc));
  const std::string key = f.doc.key;
  f.read = [key, member](YamlMap& m, LogSection& s) { return m.get(key, s.params.*member); };
  f.show = [member](const LogSection& s) { return show_value(s.params.*member); };
  return f;
}

}  // namespace

const std::vector<Field<LogSection>>& log_fields() {
  using P = analysis::FlightLogParams;
  Field<LogSection> src = documented_field<LogSection>(
      {"torque_source", "", "", "", "auto | vehicle_torque_setpoint | actuator_controls_0 | actuator_motors",
       "where the torque command comes from (auto: actuator_motors with thrust_max, else the setpoints with torque_scale)"});
  src.read = [](YamlMap& m, LogSection& s) {
    std::string v(analysis::to_string(s.params.torque_source));
    if (!m.get_choice("torque_source", v, {"auto", "vehicle_torque_setpoint", "actuator_controls_0", "actuator_motors"})) return false;
    s.params.torque_source = analysis::parse_torque_source(v, "log.torque_source");
    return true;
  };
  src.show = [](const LogSection& s) { return std::string(analysis::to_string(s.params.torque_source)); };
  // read by read_log_section (its rule needs the reader); printed here
  Field<LogSection> tol = documented_field<LogSection>({"start_tolerance", "rad, rad/s", "", "", "2 numbers ≥ 0",
                                                        "envelope check: a flight start this close to initial.x1, x2 is the certified start"});
  tol.show = [](const LogSection& s) { return "[" + show_value(s.start_tolerance_x1) + ", " + show_value(s.start_tolerance_x2) + "]"; };
  static const std::vector<Field<LogSection>> f = {
      src,
      // not given: NaN (the text says so)
      param_field(&P::torque_scale, {"torque_scale", "N·m", "", "none", kPos + kV3,
                                     "N·m per unit of the normalized torque setpoint (vehicle_torque_setpoint, actuator_controls_0)"}),
      param_field(&P::thrust_max, {"thrust_max", "N", "T_max", "motors.thrust_max", kPos,
                                   "thrust of one rotor at actuator_motors = 1 (rotor geometry from the log's CA_ROTORi_PX/PY/KM)"}),
      param_field(&P::rate_hz, {"rate_hz", "Hz", "", "", "in [1, 1e4]", "rate of the uniform grid every signal is resampled on"}),
      param_field(&P::window, {"window", "s", "", "", "in [2/rate_hz, 1]", "Savitzky–Golay window of the differentiator for ω̇ and ḋ"}),
      param_field(&P::torque_delay, {"torque_delay", "s", "", "", "in [0, 0.5]", "delay of the applied torque behind the logged command"}),
      param_field(&P::reference_dt, {"reference_dt", "s", "h", "", "in [1e-4, 1]", "spacing of the replayed setpoint's B-spline control points"}),
      param_field(&P::quantiles, {"quantiles", "1", "", "", "each in (0, 1)", "quantiles of |d̂| and |ḋ̂| reported"}),
      param_field(&P::step_factor, {"step_factor", "1", "", "", "in [1, 1e6]", "a step: |ḋ̂_j| above this × its median"}),
      tol,
  };
  return f;
}

void add_log_schema(std::vector<SectionDoc>& s) {
  s.push_back({"log", "identification of a PX4 flight log (`quadcert log`, reference/disturbance kind log; docs/log.md)", "optional",
               key_docs(log_fields()), {}});
  s.push_back(motors_schema());
}

LogSection read_log_section(YamlReader& r, YamlMap m, double motors_thrust_max) {
  LogSection out;
  out.present = m.present();
  analysis::FlightLogParams& p = out.params;
  p.thrust_max = motors_thrust_max;
  read_fields(log_fields(), m, out);
  std::vector<double> tol;
  if (m.get("start_tolerance", tol)) {
    if (tol.size() != 2 || !(tol[0] >= 0) || !(tol[1] >= 0)) {
      r.add(Problem{"log.start_tolerance", "a list of " + std::to_string(tol.size()), "must be 2 numbers >= 0 [rad, rad/s]"});
    } else {
      out.start_tolerance_x1 = tol[0];
      out.start_tolerance_x2 = tol[1];
    }
  }
  m.finish();
  Problems ps = p.validate("log");
  r.locate(ps);
  append_new_fields(r.problems(), ps);
  return out;
}

std::string LogCache::resolve(const std::string& file) const {
  const std::filesystem::path f(file);
  if (f.is_absolute()) return f.lexically_normal().string();
  return (std::filesystem::path(config_path_).parent_path() / f).lexically_normal().string();
}

std::shared_ptr<const analysis::UlogFile> LogCache::get(const std::string& file, const std::string& field) {
  if (file.empty()) throw InputError(field, "", "must name a ULog file");
  const std::string path = resolve(file);
  if (auto it = logs_.find(path); it != logs_.end()) return it->second;
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(field, file, "must be a regular file (a ULog file), not a directory, device or pipe");
  std::shared_ptr<const analysis::UlogFile> log;
  try {
    log = std::make_shared<const analysis::UlogFile>(analysis::read_ulog(path));
  } catch (const InputError& e) {
    // the reader names the path or the offset; the parameter file's key is what the user edits
    throw InputError(field, file, std::string("cannot be read as a ULog file: ") + e.what());
  }
  logs_.emplace(path, log);
  return log;
}

}  // namespace quadcert::config

namespace quadcert::config {

Airframe read_airframe(const std::string& text, const std::string& path) {
  Airframe a;
  a.name = std::filesystem::path(path).stem().string();
  YamlReader r(text, path);
  if (!r.ok_syntax()) throw InputError(r.problems());
  try {
    YamlMap root = r.root();
    root.get("name", a.name);
    std::string title;
    root.get("title", title);
    root.allow("description");
    {
      YamlMap p = root.map("plant", true);
      p.get("J", a.J, true);
      p.get("u_max", a.u_max);
      double c = 0;
      p.get("cos_theta_min", c);
      p.finish();
      Problems ps;
      check_positive(ps, "plant.J", a.J);
      if (!std::isnan(a.u_max[0])) check_positive(ps, "plant.u_max", a.u_max);
      r.locate(ps);
      append_new_fields(r.problems(), ps);
    }
    double thrust_max = std::numeric_limits<double>::quiet_NaN();
    {
      YamlMap m = root.map("motors");
      if (m.present()) {
        for (const Field<analysis::MotorsParams>& f : motors_fields())
          if (f.doc.key != "thrust_max") m.allow(f.doc.key);
        m.get("thrust_max", thrust_max);
      }
      m.finish();
    }
    a.log = read_log_section(r, root.map("log"), thrust_max);
    const YAML::Node doc = YAML::Load(text);
    for (const auto& kv : doc.IsMap() ? doc : YAML::Node()) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
      if (k == "name" || k == "title" || k == "description" || k == "plant" || k == "motors" || k == "log") continue;
      r.add(kv.first, k, describe(kv.second),
            "is not read from an airframe file (a file without controller: is read as an airframe: name, title, plant, "
            "motors, log); give the whole parameter file to replay and check the flight");
      root.allow(k);
    }
    root.finish();
  } catch (const InputError& e) {
    for (const Problem& p : e.problems()) r.add(p);
  } catch (const YAML::Exception& e) {
    r.add(Problem{"(file)", "", std::string("YAML error: ") + e.what()});
  }
  throw_if_any(r.problems());
  return a;
}

}  // namespace quadcert::config
