#include "analysis/flight_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "model/plant.h"
#include "common/validate.h"

namespace quadcert::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kUsPerS = 1e6;

const char* const kAxis[3] = {"p", "q", "r"};
const char* const kAngle[3] = {"phi", "theta", "psi"};

/// One signal of the log: times (s since the log's start) and 3 channels.
struct Series {
  std::vector<double> t;
  std::vector<Vec3d> v;
  std::string source;
};

double median_rate_hz(const std::vector<double>& t) {
  if (t.size() < 2) return 0.0;
  std::vector<double> dt;
  dt.reserve(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] > t[i - 1]) dt.push_back(t[i] - t[i - 1]);
  if (dt.empty()) return 0.0;
  std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
  return 1.0 / dt[dt.size() / 2];
}

/// Topic times in s since the log's start, dropping samples whose time goes backwards (they are
/// counted in a note): every later step needs increasing times.
std::vector<std::size_t> increasing_rows(const UlogTopic& tp, const UlogFile& log, std::vector<double>& t) {
  std::vector<std::size_t> rows;
  double last = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < tp.size(); ++k) {
    // µs → s by a correctly rounded division: a logged time prints as its decimal µs
    const double tk = (static_cast<double>(tp.timestamp[k]) - static_cast<double>(log.start_timestamp)) / kUsPerS;
    if (!(tk > last)) continue;
    last = tk;
    t.push_back(tk);
    rows.push_back(k);
  }
  return rows;
}

/// Series of three named columns of a topic, or nullopt when the topic or a column is missing.
std::optional<Series> columns3(const UlogFile& log, std::string_view topic, const std::array<std::string, 3>& names) {
  const UlogTopic* tp = log.topic(topic);
  if (!tp || tp->size() == 0) return std::nullopt;
  std::array<const std::vector<double>*, 3> c{};
  for (int j = 0; j < 3; ++j)
    if (!(c[static_cast<std::size_t>(j)] = tp->column(names[static_cast<std::size_t>(j)]))) return std::nullopt;
  Series s;
  for (std::size_t k : increasing_rows(*tp, log, s.t)) s.v.push_back(Vec3d((*c[0])[k], (*c[1])[k], (*c[2])[k]));
  s.source = fmt::format("{}.{{{}, {}, {}}}", topic, names[0], names[1], names[2]);
  return s;
}

/// Euler angles of a quaternion topic (q[0..3] or q_d[0..3]).
std::optional<Series> quaternion_series(const UlogFile& log, std::string_view topic, const std::string& q) {
  const UlogTopic* tp = log.topic(topic);
  if (!tp || tp->size() == 0) return std::nullopt;
  std::array<const std::vector<double>*, 4> c{};
  for (int i = 0; i < 4; ++i)
    if (!(c[static_cast<std::size_t>(i)] = tp->column(fmt::format("{}[{}]", q, i)))) return std::nullopt;
  Series s;
  for (std::size_t k : increasing_rows(*tp, log, s.t)) s.v.push_back(euler_zyx((*c[0])[k], (*c[1])[k], (*c[2])[k], (*c[3])[k]));
  s.source = fmt::format("{}.{}[0..3] (ZYX Euler angles)", topic, q);
  return s;
}

/// Removes the 2π jumps of channel j (ψ, and φ in inverted flight) so that the angle is continuous.
void unwrap(std::vector<Vec3d>& v, int j) {
  double offset = 0;
  for (std::size_t k = 1; k < v.size(); ++k) {
    const double raw_prev = v[k - 1][j] - offset;
    double dv = v[k][j] - raw_prev;
    if (dv > std::numbers::pi) offset -= 2 * std::numbers::pi;
    if (dv < -std::numbers::pi) offset += 2 * std::numbers::pi;
    v[k][j] += offset;
  }
}

/// Value of a series at t: linear interpolation, or the latest sample (hold); clamped at the ends.
Vec3d sample(const Series& s, double t, bool hold) {
  auto it = std::upper_bound(s.t.begin(), s.t.end(), t);
  if (it == s.t.begin()) return s.v.front();
  if (it == s.t.end()) return s.v.back();
  const std::size_t i = static_cast<std::size_t>(it - s.t.begin());
  if (hold) return s.v[i - 1];
  const double a = (t - s.t[i - 1]) / (s.t[i] - s.t[i - 1]);
  return (1 - a) * s.v[i - 1] + a * s.v[i];
}

/// The torque command in N·m, with the model that made it.
Series torque_series(const UlogFile& log, const FlightLogParams& p, std::string& model) {
  const bool scale_given = p.torque_scale.allFinite();
  auto scaled = [&](std::optional<Series> s, std::string_view what) {
    for (Vec3d& v : s->v) v = v.cwiseProduct(p.torque_scale);
    model = fmt::format("{} × log.torque_scale [{}, {}, {}] N·m per unit", what, p.torque_scale[0], p.torque_scale[1],
                        p.torque_scale[2]);
    return *s;
  };
  auto from_setpoint = [&]() -> std::optional<Series> {
    auto s = columns3(log, "vehicle_torque_setpoint", {"xyz[0]", "xyz[1]", "xyz[2]"});
    if (!s) return std::nullopt;
    return scaled(s, "vehicle_torque_setpoint.xyz (normalized)");
  };
  auto from_controls = [&]() -> std::optional<Series> {
    auto s = columns3(log, "actuator_controls_0", {"control[0]", "control[1]", "control[2]"});
    if (!s) return std::nullopt;
    return scaled(s, "actuator_controls_0.control[0..2] (normalized)");
  };
  // actuator_motors: u_i ∈ [0, 1] normalized thrust of rotor i; PX4's rotor geometry (CA_ROTORi_PX,
  // PY in m, FRD; KM in m) from the log's parameters; T_i = u_i·thrust_max and, as PX4's
  // ActuatorEffectivenessRotors, τ = Σ_i T_i (−py_i, px_i, km_i) (thrust along −z body).
  auto from_motors = [&]() -> std::optional<Series> {
    const UlogTopic* tp = log.topic("actuator_motors");
    if (!tp || tp->size() == 0) return std::nullopt;
    const std::optional<double> count = log.parameter("CA_ROTOR_COUNT");
    if (!count || *count < 1 || *count > 12) return std::nullopt;
    const int n = static_cast<int>(*count);
    std::vector<Vec3d> arm;
    std::vector<const std::vector<double>*> col;
    for (int i = 0; i < n; ++i) {
      const auto px = log.parameter(fmt::format("CA_ROTOR{}_PX", i)), py = log.parameter(fmt::format("CA_ROTOR{}_PY", i));
      const auto km = log.parameter(fmt::format("CA_ROTOR{}_KM", i));
      const std::vector<double>* c = tp->column(fmt::format("control[{}]", i));
      if (!px || !py || !km || !c) return std::nullopt;
      arm.push_back(Vec3d(-*py, *px, *km));
      col.push_back(c);
    }
    Series s;
    for (std::size_t k : increasing_rows(*tp, log, s.t)) {
      Vec3d tau = Vec3d::Zero();
      for (int i = 0; i < n; ++i) {
        const double u = (*col[static_cast<std::size_t>(i)])[k];
        if (std::isfinite(u)) tau += p.thrust_max * u * arm[static_cast<std::size_t>(i)];  // NaN = motor off
      }
      s.v.push_back(tau);
    }
    s.source = fmt::format("actuator_motors.control[0..{}]", n - 1);
    model = fmt::format("{} rotors at the log's CA_ROTORi_PX/PY/KM, thrust = control × thrust_max ({} N), "
                        "τ = Σ T_i (−py_i, px_i, km_i) (PX4's rotor effectiveness)", n, p.thrust_max);
    return s;
  };
  std::optional<Series> s;
  switch (p.torque_source) {
    case TorqueSource::kActuatorMotors:
      if (!std::isfinite(p.thrust_max))
        throw InputError("log.thrust_max", "", "required for torque_source actuator_motors (or motors.thrust_max)");
      s = from_motors();
      if (!s) throw InputError("log.torque_source", "actuator_motors", "the log has no actuator_motors topic with CA_ROTOR_COUNT and CA_ROTORi_PX/PY/KM parameters");
      break;
    case TorqueSource::kVehicleTorqueSetpoint:
      if (!scale_given) throw InputError("log.torque_scale", "", "required for torque_source vehicle_torque_setpoint (N·m per unit)");
      s = from_setpoint();
      if (!s) throw InputError("log.torque_source", "vehicle_torque_setpoint", "the log has no vehicle_torque_setpoint topic");
      break;
    case TorqueSource::kActuatorControls0:
      if (!scale_given) throw InputError("log.torque_scale", "", "required for torque_source actuator_controls_0 (N·m per unit)");
      s = from_controls();
      if (!s) throw InputError("log.torque_source", "actuator_controls_0", "the log has no actuator_controls_0 topic");
      break;
    case TorqueSource::kAuto:
      if (std::isfinite(p.thrust_max)) s = from_motors();
      if (!s && scale_given) s = from_setpoint();
      if (!s && scale_given) s = from_controls();
      if (!s)
        throw InputError("log.torque_source", "auto",
                         std::string("no torque source usable: ") +
                             (log.topic("actuator_motors") ? "actuator_motors needs log.thrust_max (or motors.thrust_max); " : "") +
                             (log.topic("vehicle_torque_setpoint") ? "vehicle_torque_setpoint needs log.torque_scale; " : "") +
                             (log.topic("actuator_controls_0") ? "actuator_controls_0 needs log.torque_scale; " : "") +
                             "the log must have one of actuator_motors, vehicle_torque_setpoint, actuator_controls_0");
      break;
  }
  return *s;
}

/// Linear-interpolation quantile (type 7) of sorted values.
double quantile_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return kNaN;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= sorted.size()) return sorted.back();
  const double a = pos - static_cast<double>(i);
  return (1 - a) * sorted[i] + a * sorted[i + 1];
}

std::array<double, 3> quantile3(const std::vector<Vec3d>& v, double q) {
  std::array<double, 3> out{};
  for (int j = 0; j < 3; ++j) {
    std::vector<double> a(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) a[k] = std::abs(v[k][j]);
    std::sort(a.begin(), a.end());
    out[static_cast<std::size_t>(j)] = quantile_sorted(a, q);
  }
  return out;
}

FlightClass identify_class(const FlightSignals& s, const FlightLogParams& p, int k) {
  FlightClass c;
  const std::size_t n = s.size();
  for (double q : p.quantiles) {
    c.d_quantile.push_back(quantile3(s.d, q));
    c.rate_quantile.push_back(quantile3(s.d_rate, q));
  }
  // the threshold scales with the axis' typical rate (its median): robust against the steps
  // themselves, which a high quantile is not once they fill more than 1 % of the window
  const std::array<double, 3> q50 = quantile3(s.d_rate, 0.5);
  std::vector<char> in_step(n, 0);
  for (int j = 0; j < 3; ++j) {
    double typical = q50[static_cast<std::size_t>(j)];
    if (!(typical > 0)) {  // a rate that is zero half the time: its mean instead
      for (std::size_t i = 0; i < n; ++i) typical += std::abs(s.d_rate[i][j]) / static_cast<double>(n);
    }
    c.step_threshold[j] = p.step_factor * typical;
    for (std::size_t i = 0; i < n; ++i) {
      const double a = std::abs(s.d[i][j]);
      if (a > c.D[j]) c.D[j] = a, c.D_time[j] = s.t[i] - s.t.front();
      c.rate_all[j] = std::max(c.rate_all[j], std::abs(s.d_rate[i][j]));
    }
  }
  // step episodes: runs of samples where some axis exceeds its threshold, merged across axes and
  // widened by the differentiator's half-width (the filter spreads a jump over 2k + 1 points)
  std::size_t i = 0;
  while (i < n) {
    bool over = false;
    for (int j = 0; j < 3; ++j) over = over || (c.step_threshold[j] > 0 && std::abs(s.d_rate[i][j]) > c.step_threshold[j]);
    if (!over) { ++i; continue; }
    std::size_t e = i;
    for (;;) {
      bool any = false;
      for (std::size_t m = e + 1; m < std::min(n, e + 1 + static_cast<std::size_t>(2 * k + 1)) && !any; ++m)
        for (int j = 0; j < 3; ++j)
          if (c.step_threshold[j] > 0 && std::abs(s.d_rate[m][j]) > c.step_threshold[j]) { e = m; any = true; break; }
      if (!any) break;
    }
    const std::size_t a = i >= static_cast<std::size_t>(k) ? i - static_cast<std::size_t>(k) : 0;
    const std::size_t b = std::min(n - 1, e + static_cast<std::size_t>(k));
    for (std::size_t m = a; m <= b; ++m) in_step[m] = 1;
    FlightStep st;
    st.time = s.t[(i + e) / 2] - s.t.front();
    st.from = s.t[a] - s.t.front();
    st.to = s.t[b] - s.t.front();
    st.height = s.d[b] - s.d[a];
    c.steps.push_back(st);
    c.step_height = c.step_height.cwiseMax(st.height.cwiseAbs());
    i = b + 1;
  }
  for (std::size_t m = 0; m < n; ++m)
    if (!in_step[m]) c.rate = c.rate.cwiseMax(s.d_rate[m].cwiseAbs());
  return c;
}

double resolve_end(const std::vector<FlightSegment>& seg, bool first, double fallback) {
  double v = kNaN;
  for (const FlightSegment& s : seg)
    if (s.what == "in_air") v = std::isnan(v) ? (first ? s.from : s.to) : (first ? std::min(v, s.from) : std::max(v, s.to));
  return std::isnan(v) ? fallback : v;
}

void check_window_in(double from, double to, double lo, double hi, std::string_view from_field, std::string_view to_field,
                     std::string_view what) {
  if (!(to > from))
    throw InputError(std::string(to_field), format_value(to), "must be > " + std::string(from_field) + " = " + format_value(from) + " s");
  if (from < lo - 1e-9 || to > hi + 1e-9) {
    const bool f = from < lo - 1e-9;
    throw InputError(std::string(f ? from_field : to_field), format_value(f ? from : to),
                     fmt::format("must lie in [{}, {}] s (s since the log's start), where {} are all logged", format_value(lo),
                                 format_value(hi), what));
  }
}

}  // namespace

TorqueSource parse_torque_source(std::string_view s, std::string_view field) {
  if (s == "auto") return TorqueSource::kAuto;
  if (s == "vehicle_torque_setpoint") return TorqueSource::kVehicleTorqueSetpoint;
  if (s == "actuator_controls_0") return TorqueSource::kActuatorControls0;
  if (s == "actuator_motors") return TorqueSource::kActuatorMotors;
  throw InputError(std::string(field), std::string(s), "must be one of auto, vehicle_torque_setpoint, actuator_controls_0, actuator_motors");
}

std::string_view to_string(TorqueSource s) {
  switch (s) {
    case TorqueSource::kAuto: return "auto";
    case TorqueSource::kVehicleTorqueSetpoint: return "vehicle_torque_setpoint";
    case TorqueSource::kActuatorControls0: return "actuator_controls_0";
    case TorqueSource::kActuatorMotors: return "actuator_motors";
  }
  return "?";
}

Problems FlightLogParams::validate(std::string_view prefix) const {
  Problems out;
  for (int j = 0; j < 3; ++j)
    if (!std::isnan(torque_scale[j]) && !(std::isfinite(torque_scale[j]) && torque_scale[j] > 0))
      out.push_back({index_field(join_field(prefix, "torque_scale"), j), format_value(torque_scale[j]), "must be finite, > 0"});
  if (!std::isnan(thrust_max) && !(std::isfinite(thrust_max) && thrust_max > 0))
    out.push_back({join_field(prefix, "thrust_max"), format_value(thrust_max), "must be finite, > 0"});
  check_range(out, join_field(prefix, "rate_hz"), rate_hz, 1.0, 1e4);
  check_range(out, join_field(prefix, "window"), window, 0.0, 1.0);
  if (std::isfinite(window) && std::isfinite(rate_hz) && rate_hz > 0 && window * rate_hz < 2)
    out.push_back({join_field(prefix, "window"), format_value(window),
                   "must span at least 3 grid points: window >= 2 / rate_hz = " + format_value(2 / rate_hz) + " s"});
  check_range(out, join_field(prefix, "torque_delay"), torque_delay, 0.0, 0.5);
  check_range(out, join_field(prefix, "reference_dt"), reference_dt, 1e-4, 1.0);
  if (quantiles.empty()) out.push_back({join_field(prefix, "quantiles"), "[]", "must list at least one quantile"});
  for (std::size_t i = 0; i < quantiles.size(); ++i)
    if (!(quantiles[i] > 0 && quantiles[i] < 1))
      out.push_back({index_field(join_field(prefix, "quantiles"), static_cast<int>(i)), format_value(quantiles[i]), "must be in (0, 1)"});
  check_range(out, join_field(prefix, "step_factor"), step_factor, 1.0, 1e6);
  return out;
}

Vec3d euler_zyx(double w, double x, double y, double z) {
  const double phi = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const double theta = std::asin(std::clamp(2 * (w * y - x * z), -1.0, 1.0));
  const double psi = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return {phi, theta, psi};
}

std::vector<Vec3d> savitzky_golay_derivative(const std::vector<Vec3d>& y, double dt, int k) {
  const std::size_t n = y.size();
  std::vector<Vec3d> out(n, Vec3d::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    // the largest symmetric window that fits (the quadratic fit's slope at the centre is the
    // linear fit's: Σ m y_{i+m} / (dt Σ m²))
    const int w = static_cast<int>(std::min<std::size_t>({static_cast<std::size_t>(k), i, n - 1 - i}));
    if (w == 0) {
      if (n >= 2) out[i] = i == 0 ? (y[1] - y[0]) / dt : (y[n - 1] - y[n - 2]) / dt;
      continue;
    }
    Vec3d acc = Vec3d::Zero();
    for (int m = 1; m <= w; ++m) acc += m * (y[i + static_cast<std::size_t>(m)] - y[i - static_cast<std::size_t>(m)]);
    const double S = static_cast<double>(w) * (w + 1) * (2 * w + 1) / 3.0;
    out[i] = acc / (S * dt);
  }
  return out;
}

double savitzky_golay_bandwidth_hz(double dt, int k) {
  // |H(f)| / (2πf) = |Σ_{m=1..k} 2 m sin(2π f m dt)| / (S · 2π f dt); the first f where it is 1/√2
  const double S = static_cast<double>(k) * (k + 1) * (2 * k + 1) / 3.0;
  const double nyquist = 0.5 / dt;
  const int steps = 20000;
  for (int i = 1; i <= steps; ++i) {
    const double f = nyquist * i / steps, w = 2 * std::numbers::pi * f * dt;
    double sum = 0;
    for (int m = 1; m <= k; ++m) sum += 2.0 * m * std::sin(w * m);
    if (std::abs(sum) / (S * w) < 1 / std::numbers::sqrt2) return f;
  }
  return nyquist;
}

std::vector<FlightSegment> flight_segments(const UlogFile& log) {
  std::vector<FlightSegment> out;
  auto runs = [&](std::string_view topic, std::string_view field, auto pred, std::string what) {
    const UlogTopic* tp = log.topic(topic);
    if (!tp || tp->size() == 0) return;
    const std::vector<double>* c = tp->column(field);
    if (!c) return;
    std::vector<double> t;
    const std::vector<std::size_t> rows = increasing_rows(*tp, log, t);
    const double end = (static_cast<double>(log.last_timestamp) - static_cast<double>(log.start_timestamp)) / kUsPerS;
    bool on = false;
    double from = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const bool v = pred((*c)[rows[i]]);
      if (v && !on) on = true, from = t[i];
      if (!v && on) on = false, out.push_back({what, from, t[i]});
    }
    if (on) out.push_back({what, from, std::max(from, end)});
  };
  runs("vehicle_status", "arming_state", [](double v) { return v == 2; }, "armed");
  runs("vehicle_land_detected", "landed", [](double v) { return v == 0; }, "in_air");
  return out;
}


model::SampledReferenceParams flight_reference(const UlogFile& log, const FlightWindow& window, double h,
                                               std::string_view from_field, std::string_view to_field) {
  std::optional<Series> att = quaternion_series(log, "vehicle_attitude", "q");
  if (!att) throw InputError("log", "vehicle_attitude", "the log has no vehicle_attitude topic with q[0..3]");
  std::optional<Series> sp = quaternion_series(log, "vehicle_attitude_setpoint", "q_d");
  if (!sp) sp = columns3(log, "vehicle_attitude_setpoint", {"roll_body", "pitch_body", "yaw_body"});
  if (!sp || sp->t.size() < 2)
    throw InputError("log", "vehicle_attitude_setpoint", "the log has no vehicle_attitude_setpoint topic (q_d[0..3] or roll_body/pitch_body/yaw_body)");
  if (!(std::isfinite(window.from) && std::isfinite(window.to)))
    throw InputError(std::string(from_field), "", "the replayed window needs both from and to");
  if (!(h > 0 && std::isfinite(h))) throw InputError("log.reference_dt", format_value(h), "must be finite, > 0");
  check_window_in(window.from, window.to, std::max(att->t.front(), sp->t.front()), std::min(att->t.back(), sp->t.back()),
                  from_field, to_field, "attitude and setpoint");
  unwrap(att->v, 0), unwrap(att->v, 2), unwrap(sp->v, 0), unwrap(sp->v, 2);
  model::SampledReferenceParams r;
  r.t0 = 0.0;
  r.h = h;
  const std::size_t n = static_cast<std::size_t>(std::floor((window.to - window.from) / h + 1e-9)) + 1;
  if (n > 10'000'000) throw InputError("log.reference_dt", format_value(h), "the window holds more than 1e7 control points");
  for (std::size_t k = 0; k < n; ++k) r.points.push_back(sample(*sp, window.from + static_cast<double>(k) * h, true));
  const Vec3d x1 = sample(*att, window.from, false);
  for (int j : {0, 2}) {
    const double shift = 2 * std::numbers::pi * std::round((x1[j] - r.points.front()[j]) / (2 * std::numbers::pi));
    for (Vec3d& v : r.points) v[j] += shift;
  }
  r.source = fmt::format("{} on [{}, {}] s", sp->source, format_value(window.from), format_value(window.to));
  return r;
}

FlightIdentification identify_flight(const UlogFile& log, const Vec3d& J, const FlightLogParams& p, const FlightWindow& window,
                                     std::string_view from_field, std::string_view to_field) {
  throw_if_any(p.validate());
  if (!(J.allFinite() && (J.array() > 0).all())) throw InputError("plant.J", "", "the identification needs a positive inertia");
  FlightIdentification id;
  id.segments = flight_segments(log);
  // the signals
  std::optional<Series> att = quaternion_series(log, "vehicle_attitude", "q");
  if (!att) throw InputError("log", "vehicle_attitude", "the log has no vehicle_attitude topic with q[0..3]");
  std::optional<Series> sp = quaternion_series(log, "vehicle_attitude_setpoint", "q_d");
  if (!sp) sp = columns3(log, "vehicle_attitude_setpoint", {"roll_body", "pitch_body", "yaw_body"});
  if (!sp) throw InputError("log", "vehicle_attitude_setpoint", "the log has no vehicle_attitude_setpoint topic (q_d[0..3] or roll_body/pitch_body/yaw_body)");
  std::optional<Series> rates = columns3(log, "vehicle_angular_velocity", {"xyz[0]", "xyz[1]", "xyz[2]"});
  if (!rates) rates = columns3(log, "vehicle_attitude", {"rollspeed", "pitchspeed", "yawspeed"});
  if (!rates) rates = columns3(log, "sensor_combined", {"gyro_rad[0]", "gyro_rad[1]", "gyro_rad[2]"});
  if (!rates) throw InputError("log", "vehicle_angular_velocity", "the log has no body rates (vehicle_angular_velocity.xyz, vehicle_attitude.rollspeed…, sensor_combined.gyro_rad)");
  FlightSources& src = id.sources;
  Series tau = torque_series(log, p, src.torque_model);
  for (const Series* s : {&*att, &*sp, &*rates, &tau})
    if (s->t.size() < 2) throw InputError("log", s->source, "needs at least 2 samples with increasing timestamps");
  unwrap(att->v, 0);
  unwrap(att->v, 2);
  unwrap(sp->v, 0);
  unwrap(sp->v, 2);
  src.attitude = att->source, src.rates = rates->source, src.setpoint = sp->source, src.torque = tau.source;
  src.topic_rate_hz = {median_rate_hz(att->t), median_rate_hz(rates->t), median_rate_hz(sp->t), median_rate_hz(tau.t)};

  // the window: within the span every signal covers
  const double lo = std::max({att->t.front(), sp->t.front(), rates->t.front(), tau.t.front() + p.torque_delay});
  const double hi = std::min({att->t.back(), sp->t.back(), rates->t.back(), tau.t.back() + p.torque_delay});
  id.window.from = std::isnan(window.from) ? resolve_end(id.segments, true, lo) : window.from;
  id.window.to = std::isnan(window.to) ? resolve_end(id.segments, false, hi) : window.to;
  check_window_in(id.window.from, id.window.to, lo, hi, std::isnan(window.from) ? "log" : from_field,
                  std::isnan(window.to) ? "log" : to_field, "attitude, rates, setpoint and torque");

  FlightSignals& s = id.signals;
  s.dt = 1.0 / p.rate_hz;
  s.t0 = id.window.from;
  const std::size_t n = static_cast<std::size_t>(std::floor((id.window.to - id.window.from) / s.dt + 1e-9)) + 1;
  if (n < 8) throw InputError(std::string(to_field), format_value(id.window.to), "the window holds fewer than 8 grid points at log.rate_hz");
  if (n > 50'000'000) throw InputError("log.rate_hz", format_value(p.rate_hz), "the window holds more than 5e7 grid points");
  s.t.resize(n);
  for (std::size_t k = 0; k < n; ++k) s.t[k] = s.t0 + static_cast<double>(k) * s.dt;
  s.x1.resize(n), s.x2.resize(n), s.x1d.resize(n), s.tau.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    s.x1[k] = sample(*att, s.t[k], false);
    s.x2[k] = sample(*rates, s.t[k], false);
    s.x1d[k] = sample(*sp, s.t[k], true);
    s.tau[k] = sample(tau, s.t[k] - p.torque_delay, true);
  }
  // the setpoint's ψ on the attitude's branch (both were unwrapped on their own)
  for (int j : {0, 2}) {
    const double shift = 2 * std::numbers::pi * std::round((s.x1[0][j] - s.x1d[0][j]) / (2 * std::numbers::pi));
    for (Vec3d& v : s.x1d) v[j] += shift;
  }
  const int k = std::max(1, static_cast<int>(std::lround(p.window * p.rate_hz / 2)));
  src.differentiator_half_width = k;
  src.differentiator_bandwidth_hz = savitzky_golay_bandwidth_hz(s.dt, k);
  const double S = static_cast<double>(k) * (k + 1) * (2 * k + 1) / 3.0;
  src.differentiator_noise_gain = 1.0 / (std::sqrt(S) * s.dt);
  s.omega_dot = savitzky_golay_derivative(s.x2, s.dt, k);
  s.d.resize(n);
  const Vec3d Jinv = J.cwiseInverse();
  for (std::size_t i = 0; i < n; ++i) {
    s.d[i] = s.omega_dot[i] - model::B(J, s.x2[i]) - Jinv.cwiseProduct(s.tau[i]);  // (8) solved for d
  }
  s.d_rate = savitzky_golay_derivative(s.d, s.dt, k);
  // noise of ω from its second differences (white noise σ: var(Δ²ω) = 6σ², a smooth signal adds
  // little at these rates), carried through the differentiator's gain
  if (n >= 3)
    for (int j = 0; j < 3; ++j) {
      std::vector<double> d2;
      for (std::size_t i = 1; i + 1 < n; ++i) d2.push_back(std::abs(s.x2[i + 1][j] - 2 * s.x2[i][j] + s.x2[i - 1][j]));
      std::sort(d2.begin(), d2.end());
      // robust σ: the median absolute value of a normal variable is 0.6745σ
      const double sigma_d2 = quantile_sorted(d2, 0.5) / 0.6745;
      src.d_noise_floor[j] = sigma_d2 / std::sqrt(6.0) * src.differentiator_noise_gain;
    }
  auto flag = [&](std::string_view topic, std::string_view field, auto pred, std::vector<char>& dst) {
    const UlogTopic* tp = log.topic(topic);
    const std::vector<double>* c = tp ? tp->column(field) : nullptr;
    if (!c || tp->size() == 0) return;
    Series f;
    for (std::size_t r : increasing_rows(*tp, log, f.t)) f.v.push_back(Vec3d::Constant(pred((*c)[r]) ? 1.0 : 0.0));
    if (f.t.empty()) return;
    dst.resize(n);
    for (std::size_t i = 0; i < n; ++i) dst[i] = sample(f, s.t[i], true)[0] > 0.5 ? 1 : 0;
  };
  flag("vehicle_land_detected", "landed", [](double v) { return v == 0; }, s.in_air);
  flag("vehicle_status", "arming_state", [](double v) { return v == 2; }, s.armed);

  id.cls = identify_class(s, p, k);
  src.notes.push_back(fmt::format(
      "ω̇ and ḋ: centred Savitzky–Golay (quadratic) over {} points ({} s) at {} Hz: no delay (offline), "
      "−3 dB at {:.3g} Hz; white noise σ in ω gives {:.3g}·σ in ω̇",
      2 * k + 1, format_value((2 * k) * s.dt), format_value(p.rate_hz), src.differentiator_bandwidth_hz, src.differentiator_noise_gain));
  src.notes.push_back(fmt::format("estimated noise floor of d̂: [{:.3g}, {:.3g}, {:.3g}] rad/s² (from the second differences of ω)",
                                  src.d_noise_floor[0], src.d_noise_floor[1], src.d_noise_floor[2]));
  src.notes.push_back(fmt::format("logged rates: attitude {:.4g} Hz, body rates {:.4g} Hz, setpoint {:.4g} Hz, torque {:.4g} Hz; "
                                  "attitude and rates are interpolated linearly, setpoint and torque held",
                                  src.topic_rate_hz[0], src.topic_rate_hz[1], src.topic_rate_hz[2], src.topic_rate_hz[3]));
  src.notes.push_back(fmt::format("τ is the commanded torque delayed by log.torque_delay = {} s; motor lag and the allocator's "
                                  "saturation appear in d̂, and J is the file's nominal inertia", format_value(p.torque_delay)));
  return id;
}

EnvelopeCheck check_envelope(const FlightIdentification& id, const EnvelopeBounds& b) {
  EnvelopeCheck out;
  const FlightSignals& s = id.signals;
  const std::size_t n = s.size();
  auto per_axis = [&](const std::string& what, const std::vector<Vec3d>& v, const Vec3d& bound, const char* const names[3],
                      const std::string& note, const std::vector<char>* mask) {
    for (int j = 0; j < 3; ++j) {
      EnvelopeItem it{what, j, true, 0.0, bound[j], kNaN, 0.0, note};
      std::size_t outside = 0, counted = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (mask && !mask->empty() && (*mask)[i]) continue;
        ++counted;
        const double a = std::abs(v[i][j]);
        it.flight = std::max(it.flight, a);
        if (a > bound[j]) {
          ++outside;
          if (std::isnan(it.first_time)) it.first_time = s.t[i] - s.t.front();
        }
      }
      it.inside = outside == 0;
      it.fraction = counted ? static_cast<double>(outside) / static_cast<double>(counted) : 0.0;
      it.note = fmt::format("{} ({})", note, names[j]);
      out.items.push_back(it);
    }
  };
  per_axis("disturbance", s.d, b.D, kAxis, "|d̂_j| <= D_j of " + b.class_source, nullptr);
  // the rate bound of Assumption 1 holds between jumps: samples inside a detected step are left out
  std::vector<char> in_step(n, 0);
  for (const FlightStep& st : id.cls.steps)
    for (std::size_t i = 0; i < n; ++i) {
      const double ti = s.t[i] - s.t.front();
      if (ti >= st.from - 1e-12 && ti <= st.to + 1e-12) in_step[i] = 1;
    }
  per_axis("disturbance_rate", s.d_rate, b.rate,
           kAxis, "|ḋ̂_j| <= ϑ_j of " + b.class_source + " between the steps found", &in_step);
  {
    EnvelopeItem it{"attitude_domain", 1, true, 0.0, b.theta_max, kNaN, 0.0, "|θ| <= θ̄ (certify.theta_max)"};
    std::size_t outside = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double a = std::abs(s.x1[i][1]);
      it.flight = std::max(it.flight, a);
      if (a > b.theta_max && ++outside == 1) it.first_time = s.t[i] - s.t.front();
    }
    it.inside = outside == 0;
    it.fraction = n ? static_cast<double>(outside) / static_cast<double>(n) : 0.0;
    out.items.push_back(it);
  }
  {
    // the certificate covers the file's own start; the flight's start is covered when it is that start
    const double dx1 = n ? (s.x1[0] - b.x1_start).cwiseAbs().maxCoeff() : 0.0;
    const double dx2 = n ? (s.x2[0] - b.x2_start).cwiseAbs().maxCoeff() : 0.0;
    EnvelopeItem it{"initial_state", -1, dx1 <= b.start_tolerance_x1 && dx2 <= b.start_tolerance_x2, dx1, b.start_tolerance_x1,
                    kNaN, 0.0,
                    fmt::format("the certificate is about the start initial.x1 = [{:.4g}, {:.4g}, {:.4g}] rad, x2 = [{:.4g}, {:.4g}, {:.4g}] rad/s; "
                                "the flight starts at x1 = [{:.4g}, {:.4g}, {:.4g}], x2 = [{:.4g}, {:.4g}, {:.4g}] "
                                "(max |Δx1| = {:.3g} rad, max |Δx2| = {:.3g} rad/s; tolerance {} rad, {} rad/s)",
                                b.x1_start[0], b.x1_start[1], b.x1_start[2], b.x2_start[0], b.x2_start[1], b.x2_start[2],
                                n ? s.x1[0][0] : 0.0, n ? s.x1[0][1] : 0.0, n ? s.x1[0][2] : 0.0, n ? s.x2[0][0] : 0.0,
                                n ? s.x2[0][1] : 0.0, n ? s.x2[0][2] : 0.0, dx1, dx2, format_value(b.start_tolerance_x1),
                                format_value(b.start_tolerance_x2))};
    if (!it.inside) it.first_time = 0.0;
    out.items.push_back(it);
  }
  per_axis("torque", s.tau, b.u_max, kAxis, "|τ_j| <= u_max,j (commanded torque; a value above u_max saturates)", nullptr);
  std::vector<std::string> bad;
  for (const EnvelopeItem& it : out.items)
    if (!it.inside) {
      out.inside = false;
      bad.push_back(it.axis >= 0 ? fmt::format("{}[{}] from t = {:.3f} s ({:.4g} vs {:.4g})", it.what,
                                               it.what == "attitude_domain" ? kAngle[it.axis] : kAxis[it.axis], it.first_time,
                                               it.flight, it.bound)
                                 : fmt::format("{} ({:.4g} vs {:.4g})", it.what, it.flight, it.bound));
    }
  if (out.inside) {
    out.summary = "inside: the flight stayed within what was certified (class, attitude domain, start, torque)";
  } else {
    out.summary = "outside: ";
    for (std::size_t i = 0; i < bad.size(); ++i) out.summary += (i ? "; " : "") + bad[i];
  }
  return out;
}

}  // namespace quadcert::analysis
