// The `log:` section (analysis/flight_log.h, FlightLogParams) and the flight logs a parameter file
// replays (`reference: {kind: log}`, `disturbance: {kind: log}`; docs/log.md).
#pragma once

#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "analysis/flight_log_params.h"
#include "configs/fields.h"
#include "configs/schema.h"
#include "configs/yaml_reader.h"

namespace quadcert::analysis {
struct UlogFile;  // analysis/ulog.h
}  // namespace quadcert::analysis

namespace quadcert::config {

struct LogSection {
  analysis::FlightLogParams params;
  double start_tolerance_x1 = 0.01;  ///< rad: envelope check, a start this close to initial.x1 is the certified one
  double start_tolerance_x2 = 0.05;  ///< rad/s
  bool present = false;              ///< the file has a `log:` section
};

/// `log:`: torque_source, torque_scale (N·m), thrust_max (T_max, N), rate_hz (Hz), window (s),
/// torque_delay (s), reference_dt (h, s), quantiles (1), step_factor (1) into LogSection::params;
/// start_tolerance (rad, rad/s) into start_tolerance_x1, _x2 (documented and printed here, read by
/// read_log_section, which reports its rule itself).
const std::vector<Field<LogSection>>& log_fields();

/// Pushes the schema's sections log and motors (motors_schema(), configs/margins_section.h), in
/// that order, their keys from the field tables.
void add_log_schema(std::vector<SectionDoc>& s);

/// Reads `log:` into a LogSection (absent: the defaults, present = false); `motors_thrust_max`
/// (NaN when the file has no motors.thrust_max) is the default of log.thrust_max. Problems go to `r`.
LogSection read_log_section(YamlReader& r, YamlMap m, double motors_thrust_max);

/// Flight logs read while loading one parameter file, by resolved path (each is parsed once).
class LogCache {
 public:
  /// `config_path`: the parameter file (relative log paths are resolved against its directory).
  explicit LogCache(std::string config_path) : config_path_(std::move(config_path)) {}
  /// The log `file` (throws InputError naming `field` when it cannot be read or parsed).
  std::shared_ptr<const analysis::UlogFile> get(const std::string& file, const std::string& field);
  /// `file` resolved against the parameter file's directory.
  std::string resolve(const std::string& file) const;

 private:
  std::string config_path_;
  std::map<std::string, std::shared_ptr<const analysis::UlogFile>> logs_;
};

}  // namespace quadcert::config

namespace quadcert::config {

/// An airframe file for `quadcert log` (a file without `controller:`): what the identification needs.
struct Airframe {
  std::string name;                  ///< `name:`, else the file's stem
  Vec3d J = Vec3d::Zero();           ///< plant.J, kg·m² (required)
  Vec3d u_max = Vec3d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< plant.u_max, N·m (optional)
  LogSection log;
};

/// Reads an airframe file: name, title, description, plant (J required; u_max, cos_theta_min
/// optional), motors (its thrust_max is log.thrust_max's default), log. Any other section is refused
/// (it would be silently unused). Throws InputError with every problem.
Airframe read_airframe(const std::string& text, const std::string& path);

}  // namespace quadcert::config
