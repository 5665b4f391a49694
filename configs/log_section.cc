#include "configs/log_section.h"

#include <cmath>
#include <filesystem>

#include "common/validate.h"

namespace quadcert::config {

LogSection read_log_section(YamlReader& r, YamlMap m, double motors_thrust_max) {
  LogSection out;
  out.present = m.present();
  analysis::FlightLogParams& p = out.params;
  p.thrust_max = motors_thrust_max;
  std::string src = std::string(analysis::to_string(p.torque_source));
  if (m.get_choice("torque_source", src, {"auto", "vehicle_torque_setpoint", "actuator_controls_0", "actuator_motors"}))
    p.torque_source = analysis::parse_torque_source(src, "log.torque_source");
  m.get("torque_scale", p.torque_scale);
  m.get("thrust_max", p.thrust_max);
  m.get("rate_hz", p.rate_hz);
  m.get("window", p.window);
  m.get("torque_delay", p.torque_delay);
  m.get("reference_dt", p.reference_dt);
  m.get("quantiles", p.quantiles);
  m.get("step_factor", p.step_factor);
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
        for (const char* k : {"mixer", "arm_length", "yaw_coefficient", "thrust_min", "mass", "gravity", "source"}) m.allow(k);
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
