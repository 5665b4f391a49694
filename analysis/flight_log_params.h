// The settings of the flight identification (analysis/flight_log.h): the `log:` section of a
// parameter file (configs/log_section.h) and the window of the log analysed. Data only, so that the
// config layer can carry them.
#pragma once

#include <limits>
#include <string_view>
#include <vector>

#include "common/errors.h"
#include "model/math.h"

namespace quadcert::analysis {

enum class TorqueSource { kAuto, kVehicleTorqueSetpoint, kActuatorControls0, kActuatorMotors };
TorqueSource parse_torque_source(std::string_view s, std::string_view field);
std::string_view to_string(TorqueSource s);

/// The identification's settings (the `log:` section of a parameter file, configs/log_section.h).
struct FlightLogParams {
  /// Where τ comes from: auto picks the first of actuator_motors (needs thrust_max),
  /// vehicle_torque_setpoint, actuator_controls_0 (both need torque_scale) that the log has.
  TorqueSource torque_source = TorqueSource::kAuto;
  /// N·m per unit of the normalized torque setpoint (vehicle_torque_setpoint.xyz,
  /// actuator_controls_0.control[0..2]) per axis; NaN = not given.
  Vec3d torque_scale = Vec3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// Thrust of one rotor at actuator_motors.control = 1, N (motors.thrust_max); NaN = not given.
  double thrust_max = std::numeric_limits<double>::quiet_NaN();
  /// Rate of the uniform grid every signal is resampled on, Hz.
  double rate_hz = 250.0;
  /// Duration of the Savitzky–Golay window (2k + 1 points, k = round(window·rate/2) >= 1), s.
  double window = 0.02;
  /// Delay of the applied torque behind the logged command, s (τ(t) = command(t − delay)).
  double torque_delay = 0.0;
  /// Spacing h of the replayed reference's B-spline control points, s (model/sampled_reference.h).
  double reference_dt = 0.02;
  /// Quantiles of |d_j| and |ḋ_j| reported (each in (0, 1)).
  std::vector<double> quantiles{0.5, 0.9, 0.99};
  /// A step of d_j: |ḋ_j| above step_factor × the median of |ḋ_j| (its mean when the median is 0), 1.
  double step_factor = 20.0;

  Problems validate(std::string_view prefix = "log") const;
};

/// The part of the log analysed, s since the log's start (header timestamp). NaN: from the first
/// take-off (resp. to the last landing) when the log has vehicle_land_detected, else its ends.
struct FlightWindow {
  double from = std::numeric_limits<double>::quiet_NaN();
  double to = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace quadcert::analysis
