// What was flown, from a PX4 flight log (analysis/ulog.h): the attitude, rates, setpoint and torque
// command on one uniform grid, the disturbance they imply, the class that covers it, and the
// flight's segments (docs/log.md).
//
// The disturbance estimate is the plant (8) solved for d (MODEL.md §2, G = J⁻¹, J diagonal):
//
//   \hat d(t) = \dot\omega(t) - B(\omega(t)) - J^{-1} \tau(t),
//   B(\omega) = [ (J_y - J_z)/J_x\, q r,\ (J_z - J_x)/J_y\, p r,\ (J_x - J_y)/J_z\, p q ]^T,
//
// with ω the logged body rates, τ the logged torque command in N·m (TorqueSource) and \dot\omega from
// a centred Savitzky–Golay differentiator (local quadratic least squares over 2k + 1 grid points:
// exact for quadratics, no delay since the log is processed offline, gain −3 dB at
// `differentiator_bandwidth_hz`). \dot{\hat d} comes from the same differentiator applied to \hat d.
//
// What the estimate is NOT: τ is the commanded torque, not the applied one (motor lag and
// saturation in the allocator show up in \hat d; `torque_delay` shifts the command), J is the file's
// nominal inertia, and the differentiator's noise floor (stated per axis) is part of every bound.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/ulog.h"
#include "common/errors.h"
#include "model/math.h"
#include "model/sampled_reference.h"
#include "analysis/flight_log_params.h"

namespace quadcert::analysis {

/// The signals on the uniform grid t_k = t0 + k dt.
struct FlightSignals {
  double t0 = 0.0;                ///< s since the log's start
  double dt = 0.004;              ///< s
  std::vector<double> t;          ///< s since the log's start
  std::vector<Vec3d> x1;          ///< attitude [φ, θ, ψ] (ZYX Euler of vehicle_attitude.q, ψ unwrapped), rad
  std::vector<Vec3d> x2;          ///< body rates [p, q, r], rad/s
  std::vector<Vec3d> x1d;         ///< attitude setpoint (ZYX Euler, ψ on ψ's branch), rad (held between samples)
  std::vector<Vec3d> omega_dot;   ///< ω̇ (Savitzky–Golay), rad/s²
  std::vector<Vec3d> tau;         ///< torque command, N·m (held between samples)
  std::vector<Vec3d> d;           ///< \hat d, rad/s²
  std::vector<Vec3d> d_rate;      ///< d/dt \hat d (Savitzky–Golay), rad/s³
  std::vector<char> in_air;       ///< 1 in the air (vehicle_land_detected.landed == 0), 0 else; empty: unknown
  std::vector<char> armed;        ///< 1 armed (vehicle_status), 0 else; empty: unknown
  std::size_t size() const { return t.size(); }
};

/// Where each signal came from and how it was processed: the choices, stated.
struct FlightSources {
  std::string attitude, rates, setpoint, torque;  ///< "topic.field…" of each
  std::string torque_model;                        ///< how the command became N·m
  std::array<double, 4> topic_rate_hz{};           ///< median sample rates: attitude, rates, setpoint, torque
  int differentiator_half_width = 0;               ///< k (2k + 1 points)
  double differentiator_bandwidth_hz = 0;          ///< −3 dB of |H(f)| / (2πf)
  double differentiator_noise_gain = 0;            ///< 1/(√S·dt): white noise σ in ω gives this·σ in ω̇, 1/s
  Vec3d d_noise_floor = Vec3d::Zero();             ///< estimated noise of \hat d per axis, rad/s²
  std::vector<std::string> notes;
};

/// One step (jump) of \hat d found: an episode where |ḋ_j| exceeds the step threshold on an axis.
struct FlightStep {
  double time = 0.0;                 ///< s since the window's start (the episode's middle)
  double from = 0.0, to = 0.0;       ///< the episode, widened by the differentiator's half-width, s since the window's start
  Vec3d height = Vec3d::Zero();      ///< d after − d before, rad/s²
};

/// The class that covers the flight (the worst-case class of Assumption 1, ANALYSIS.md §C).
struct FlightClass {
  Vec3d D = Vec3d::Zero();            ///< max_t |\hat d_j|, rad/s²
  Vec3d D_time = Vec3d::Zero();       ///< where it is attained, s since the window's start
  Vec3d rate = Vec3d::Zero();         ///< max |ḋ_j| outside the steps, rad/s³
  Vec3d rate_all = Vec3d::Zero();     ///< max |ḋ_j| including the steps, rad/s³
  std::vector<std::array<double, 3>> d_quantile, rate_quantile;  ///< per FlightLogParams::quantiles
  Vec3d step_threshold = Vec3d::Zero();  ///< rad/s³
  std::vector<FlightStep> steps;
  Vec3d step_height = Vec3d::Zero();  ///< max |height_j| over the steps, rad/s²
};

/// A segment of the flight (armed, in air), s since the log's start.
struct FlightSegment {
  std::string what;
  double from = 0.0, to = 0.0;
};

struct FlightIdentification {
  FlightWindow window;            ///< the window analysed, resolved (s since the log's start)
  FlightSignals signals;
  FlightSources sources;
  FlightClass cls;
  std::vector<FlightSegment> segments;  ///< over the whole log
};

/// Identifies the flight in `window` with the inertia J (kg·m², diagonal). Throws InputError when a
/// needed topic or setting is missing (field "log" or the setting's key, the rule says what is needed)
/// or the window holds fewer than 8 grid points.
/// `from_field`/`to_field` name the window's bounds in errors (flags, or a config's keys).
FlightIdentification identify_flight(const UlogFile& log, const Vec3d& J, const FlightLogParams& params,
                                     const FlightWindow& window, std::string_view from_field = "--from",
                                     std::string_view to_field = "--to");

/// The logged attitude setpoint on [window.from, window.to] (both finite) as the control points of a
/// replayed reference (model/sampled_reference.h): t = 0 at window.from, a point every h seconds
/// (the setpoint held between its samples), φd and ψd unwrapped and on the attitude's branch.
model::SampledReferenceParams flight_reference(const UlogFile& log, const FlightWindow& window, double h,
                                               std::string_view from_field = "--from", std::string_view to_field = "--to");

/// The segments of the whole log: "armed" (vehicle_status.arming_state == 2), "in_air"
/// (vehicle_land_detected.landed == 0).
std::vector<FlightSegment> flight_segments(const UlogFile& log);

/// ZYX Euler angles [φ, θ, ψ] of a PX4 quaternion [w, x, y, z] (body FRD to NED).
Vec3d euler_zyx(double w, double x, double y, double z);

/// Centred Savitzky–Golay first derivative (quadratic, half-width k, shrunk at the ends) of
/// uniformly sampled `y` with spacing dt.
std::vector<Vec3d> savitzky_golay_derivative(const std::vector<Vec3d>& y, double dt, int k);
/// −3 dB frequency of the differentiator above relative to the ideal jω, Hz.
double savitzky_golay_bandwidth_hz(double dt, int k);

/// The flight against what a certificate assumed (docs/log.md, "Envelope check").
struct EnvelopeBounds {
  Vec3d D = Vec3d::Zero();         ///< the certified class: |d_j| <= D_j, rad/s²
  Vec3d rate = Vec3d::Zero();      ///< |ḋ_j| <= ϑ_j, rad/s³
  std::string class_source;        ///< where D and ϑ come from (worst_case.class or derived from disturbance:)
  double theta_max = 1.0;          ///< the attitude domain |θ| <= θ̄, rad (certify.theta_max)
  Vec3d u_max = Vec3d::Ones();     ///< torque limits, N·m
  Vec3d x1_start = Vec3d::Zero();  ///< the certificate's initial attitude (initial.x1), rad
  Vec3d x2_start = Vec3d::Zero();  ///< the certificate's initial rates (initial.x2), rad/s
  double start_tolerance_x1 = 0.01; ///< rad: a start within this of x1_start counts as covered
  double start_tolerance_x2 = 0.05; ///< rad/s
};

/// One line of the envelope check.
struct EnvelopeItem {
  std::string what;      ///< "disturbance", "disturbance_rate", "attitude_domain", "initial_state", "torque"
  int axis = -1;         ///< 0, 1, 2 (p/q/r or φ/θ/ψ); -1: not per axis
  bool inside = true;
  double flight = 0.0;   ///< the flight's value (max over the window, or the start's distance)
  double bound = 0.0;    ///< what was certified
  double first_time = std::numeric_limits<double>::quiet_NaN();  ///< first violation, s since the window's start
  double fraction = 0.0; ///< fraction of the window outside
  std::string note;
};

struct EnvelopeCheck {
  bool inside = true;
  std::vector<EnvelopeItem> items;
  std::string summary;  ///< "inside" or "outside: … (time, axis)"
};

EnvelopeCheck check_envelope(const FlightIdentification& id, const EnvelopeBounds& bounds);

}  // namespace quadcert::analysis
