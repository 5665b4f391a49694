#include "analysis/flight_log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "model/plant.h"

namespace quadcert::analysis {
namespace {

// ---- a synthetic log: the plant (7)–(8) flown with a known torque and a known disturbance ----

struct Truth {
  Vec3d J{0.02, 0.025, 0.04};
  Vec3d scale{0.5, 0.5, 0.2};  // N·m per unit of the normalized torque setpoint
  // zero-mean, so that the open-loop plant stays in the Euler chart (|φ|, |θ| < 1 rad over 4 s)
  Vec3d d(double t) const { return {0.8 * std::sin(1.3 * t), -0.5 * std::cos(0.9 * t), 0.4 * std::cos(0.7 * t)}; }  // rad/s²
  Vec3d tau(double t) const {  // N·m
    return {0.03 * std::sin(2 * std::numbers::pi * 1.5 * t), 0.04 * std::sin(2 * std::numbers::pi * 0.8 * t + 1),
            0.01 * std::cos(2 * std::numbers::pi * 0.5 * t)};
  }
};

std::array<double, 4> quaternion(const Vec3d& e) {  // ZYX Euler → [w, x, y, z]
  const double cr = std::cos(e[0] / 2), sr = std::sin(e[0] / 2), cp = std::cos(e[1] / 2), sp = std::sin(e[1] / 2),
               cy = std::cos(e[2] / 2), sy = std::sin(e[2] / 2);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy};
}

UlogTopic topic(std::string name, std::vector<std::string> fields) {
  UlogTopic t;
  t.name = std::move(name);
  t.field_names.push_back("timestamp");
  t.field_types.push_back("uint64_t");
  t.columns.emplace_back();
  for (auto& f : fields) {
    t.field_names.push_back(std::move(f));
    t.field_types.push_back("float");
    t.columns.emplace_back();
  }
  return t;
}

void push(UlogTopic& t, std::uint64_t us, const std::vector<double>& v) {
  t.timestamp.push_back(us);
  t.columns[0].push_back(static_cast<double>(us));
  for (std::size_t i = 0; i < v.size(); ++i) t.columns[i + 1].push_back(v[i]);
}

/// 4 s flown with RK4 at 0.1 ms; attitude logged at 250 Hz, rates and torque setpoint at 1 kHz,
/// the attitude setpoint at 50 Hz; header timestamp 1 s before the first sample.
UlogFile synthetic_log(const Truth& tr, const std::function<Vec3d(double)>& dist = {}) {
  const auto d_of = [&](double t) { return dist ? dist(t) : tr.d(t); };
  UlogFile f;
  f.start_timestamp = 5'000'000;
  UlogTopic att = topic("vehicle_attitude", {"q[0]", "q[1]", "q[2]", "q[3]"});
  UlogTopic rates = topic("vehicle_angular_velocity", {"xyz[0]", "xyz[1]", "xyz[2]"});
  UlogTopic tq = topic("vehicle_torque_setpoint", {"xyz[0]", "xyz[1]", "xyz[2]"});
  UlogTopic sp = topic("vehicle_attitude_setpoint", {"q_d[0]", "q_d[1]", "q_d[2]", "q_d[3]"});
  model::PlantParams pp;
  pp.J = tr.J;
  Vec3d x1(0.05, -0.02, 3.0), x2(-0.4, 0.3, 0.3);  // yaw crosses π: the unwrapping is exercised
  const double h = 1e-4;
  for (int i = 0; i <= 40000; ++i) {
    const double t = i * h;
    const std::uint64_t us = f.start_timestamp + 1'000'000 + static_cast<std::uint64_t>(i) * 100;
    if (i % 40 == 0) {
      const auto q = quaternion(x1);
      push(att, us, {q[0], q[1], q[2], q[3]});
    }
    if (i % 10 == 0) {
      push(rates, us, {x2[0], x2[1], x2[2]});
      const Vec3d n = tr.tau(t).cwiseQuotient(tr.scale);
      push(tq, us, {n[0], n[1], n[2]});
    }
    if (i % 200 == 0) {
      const auto q = quaternion(Vec3d(0.1 * std::sin(t), 0.05, 3.1));
      push(sp, us, {q[0], q[1], q[2], q[3]});
    }
    // RK4 of (7)–(8) with the torque held over the 1-ms logging period, as the log says
    const Vec3d u = tr.tau(std::floor(t / 1e-3 + 1e-9) * 1e-3);
    auto f8 = [&](double s, const Vec3d& a, const Vec3d& b, Vec3d& da, Vec3d& db) { model::plant_rhs(pp, a, b, u, d_of(s), da, db); };
    Vec3d k1a, k1b, k2a, k2b, k3a, k3b, k4a, k4b;
    f8(t, x1, x2, k1a, k1b);
    f8(t + h / 2, x1 + h / 2 * k1a, x2 + h / 2 * k1b, k2a, k2b);
    f8(t + h / 2, x1 + h / 2 * k2a, x2 + h / 2 * k2b, k3a, k3b);
    f8(t + h, x1 + h * k3a, x2 + h * k3b, k4a, k4b);
    x1 += h / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
    x2 += h / 6 * (k1b + 2 * k2b + 2 * k3b + k4b);
  }
  f.topics = {att, sp, rates, tq};
  std::sort(f.topics.begin(), f.topics.end(), [](const UlogTopic& a, const UlogTopic& b) { return a.name < b.name; });
  f.last_timestamp = f.start_timestamp + 5'000'000;
  return f;
}

FlightLogParams params_for(const Truth& tr) {
  FlightLogParams p;
  p.torque_scale = tr.scale;
  return p;
}

// Consistency of modules: the identification inverts the plant the simulator integrates. The
// error budget at 250 Hz with a 7-point Savitzky–Golay window (±12 ms): its truncation error on ω̇
// is (k dt)²|ω'''|/6 with |ω'''| ≲ (2π·1.5)²·τ/J ≈ 130 rad/s⁴ → 3e-3 rad/s², and the 1-ms hold of
// the torque (|τ̇|/J·0.5 ms ≈ 0.01 rad/s²) enters once more through the window's average; 0.05 rad/s²
// leaves a factor of ~4 (against |d| up to 2 rad/s²).
constexpr double kIdentificationTolerance = 0.05;  // rad/s²
// An angle through the log's quaternion (float fields in a real log: ~7 digits, 3.1 to ~2e-7).
constexpr double kLoggedAngleTol = 1e-6;  // rad

TEST(FlightLog, IdentifiesTheDisturbanceThePlantWasFlownWith) {
  const Truth tr;
  const UlogFile f = synthetic_log(tr);
  FlightWindow w{1.5, 4.5};
  const FlightIdentification id = identify_flight(f, tr.J, params_for(tr), w);
  ASSERT_GT(id.signals.size(), 700u);
  double worst = 0;
  for (std::size_t k = 0; k < id.signals.size(); ++k) {
    const double t = id.signals.t[k] - 1.0;  // simulation time (the log starts 1 s after its header)
    worst = std::max(worst, (id.signals.d[k] - tr.d(t)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, kIdentificationTolerance);
  // the class: D_j = max |d_j| over the window, to the same tolerance
  double maxd[3] = {0, 0, 0};
  for (double t = 0.5; t <= 3.5; t += 1e-3)
    for (int j = 0; j < 3; ++j) maxd[j] = std::max(maxd[j], std::abs(tr.d(t)[j]));
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(id.cls.D[j], maxd[j], kIdentificationTolerance);
  EXPECT_TRUE(id.cls.steps.empty()) << "a smooth disturbance has no steps";
  // ψ is continuous although it crosses π
  for (std::size_t k = 1; k < id.signals.size(); ++k) EXPECT_LT(std::abs(id.signals.x1[k][2] - id.signals.x1[k - 1][2]), 0.05);
  // the setpoint's ψ sits on the attitude's branch (3.1 rad, not 3.1 − 2π)
  EXPECT_NEAR(id.signals.x1d.front()[2], 3.1, kLoggedAngleTol);
}

// A pulse of 3 rad/s² in d_p on [2, 2.5) s of simulation time (window time 1.5 s to 2.0 s): two
// steps, at their times to within the differentiator's half-width (3 grid points = 12 ms), with
// their heights to twice the identification tolerance; the rate bound between the steps stays
// that of the smooth part.
TEST(FlightLog, StepsInTheDisturbanceAreFoundWithTheirTimesAndHeights) {
  const Truth tr;
  const UlogFile f = synthetic_log(tr, [&](double t) {
    return Vec3d((t >= 2.0 && t < 2.5 ? 3.0 : 0.0), -0.5 * std::cos(0.9 * t), 0.4 * std::cos(0.7 * t));
  });
  constexpr double kStepTimeTol = 0.012;  // s: the differentiator's half-width, 3 grid points of 4 ms
  const FlightIdentification id = identify_flight(f, tr.J, params_for(tr), FlightWindow{1.5, 4.5});
  ASSERT_EQ(id.cls.steps.size(), 2u);
  EXPECT_NEAR(id.cls.steps[0].time, 1.5, kStepTimeTol);
  EXPECT_NEAR(id.cls.steps[1].time, 2.0, kStepTimeTol);
  EXPECT_NEAR(id.cls.steps[0].height[0], 3.0, 2 * kIdentificationTolerance);
  EXPECT_NEAR(id.cls.steps[1].height[0], -3.0, 2 * kIdentificationTolerance);
  EXPECT_NEAR(id.cls.step_height[0], 3.0, 2 * kIdentificationTolerance);
  EXPECT_GT(id.cls.rate_all[0], 50.0);  // a step as a rate: d̂ ramps by 3 over ~7 grid points (28 ms)
  EXPECT_LT(id.cls.rate[0], 5.0);       // between the steps: the smooth part's (d_p piecewise constant)
}

TEST(FlightLog, SavitzkyGolayIsExactOnQuadratics) {
  constexpr double kExactFitTol = 1e-9;  // exact on quadratics: only round-off of Σ y/dt (~1e-13) remains
  std::vector<Vec3d> y;
  const double dt = 0.004;
  for (int i = 0; i < 50; ++i) {
    const double t = i * dt;
    y.push_back(Vec3d(3 * t * t - t + 1, 2 * t, -5 * t * t));
  }
  const auto d = savitzky_golay_derivative(y, dt, 3);
  for (int i = 3; i < 47; ++i) {
    const double t = i * dt;
    EXPECT_NEAR(d[static_cast<std::size_t>(i)][0], 6 * t - 1, kExactFitTol);
    EXPECT_NEAR(d[static_cast<std::size_t>(i)][1], 2.0, kExactFitTol);
    EXPECT_NEAR(d[static_cast<std::size_t>(i)][2], -10 * t, kExactFitTol);
  }
  // a wider window has a lower bandwidth
  EXPECT_GT(savitzky_golay_bandwidth_hz(dt, 2), savitzky_golay_bandwidth_hz(dt, 6));
  // the 3-point central difference (k = 1): sin(2πf dt)/(2πf dt) = 1/√2 at f dt ≈ 0.2215
  constexpr double kBandwidthTol = 0.03;  // a loose band around 0.2 of the sample rate
  EXPECT_NEAR(savitzky_golay_bandwidth_hz(dt, 1) * dt, 0.2, kBandwidthTol);
}

TEST(FlightLog, EulerAnglesOfKnownQuaternions) {
  const Vec3d id = euler_zyx(1, 0, 0, 0);
  EXPECT_EQ(id, Vec3d::Zero());
  constexpr double kAtan2UlpsTol = 1e-15;  // π/2 from atan2 of rounded cos/sin products: a few ulps
  const double c = std::cos(std::numbers::pi / 4), s = std::sin(std::numbers::pi / 4);
  EXPECT_NEAR(euler_zyx(c, 0, 0, s)[2], std::numbers::pi / 2, kAtan2UlpsTol);  // 90° yaw
  EXPECT_NEAR(euler_zyx(c, s, 0, 0)[0], std::numbers::pi / 2, kAtan2UlpsTol);  // 90° roll
  const Vec3d e(0.3, -0.4, 2.0);
  const auto q = quaternion(e);
  EXPECT_TRUE(euler_zyx(q[0], q[1], q[2], q[3]).isApprox(e, 1e-14));
}

TEST(FlightLog, EnvelopeSaysWhereAndWhenTheFlightLeftTheClass) {
  const Truth tr;
  const UlogFile f = synthetic_log(tr);
  const FlightIdentification id = identify_flight(f, tr.J, params_for(tr), FlightWindow{1.5, 4.5});
  EnvelopeBounds b;
  b.D = Vec3d(10, 10, 10);
  b.rate = Vec3d(100, 100, 100);
  b.class_source = "test";
  b.theta_max = 1.0;
  b.u_max = Vec3d(1, 1, 1);
  b.x1_start = id.signals.x1.front();
  b.x2_start = id.signals.x2.front();
  EnvelopeCheck e = check_envelope(id, b);
  EXPECT_TRUE(e.inside) << e.summary;
  // d_p = 0.8 sin(1.3 t) reaches 0.8 rad/s²: a class with D_p = 0.6 is left first where
  // sin(1.3 t) = 0.75, t = asin(0.75)/1.3 = 0.6523 s of simulation time = 0.1523 s into the window
  b.D[0] = 0.6;
  e = check_envelope(id, b);
  EXPECT_FALSE(e.inside);
  const auto it = std::find_if(e.items.begin(), e.items.end(), [](const EnvelopeItem& i) { return i.what == "disturbance" && i.axis == 0; });
  ASSERT_NE(it, e.items.end());
  EXPECT_FALSE(it->inside);
  EXPECT_NEAR(it->flight, 0.8, kIdentificationTolerance);
  // the crossing moves by at most d̂'s error over the slope ḋ_p = 0.8·1.3·cos(0.848) = 0.69 rad/s³
  // there, plus one 4-ms grid step
  EXPECT_NEAR(it->first_time, std::asin(0.75) / 1.3 - 0.5, kIdentificationTolerance / 0.69 + 0.004);
  EXPECT_NE(e.summary.find("disturbance[p]"), std::string::npos) << e.summary;
  // another start than the certificate's
  b.D[0] = 10;
  b.x1_start[0] += 0.2;
  e = check_envelope(id, b);
  EXPECT_FALSE(e.inside);
  EXPECT_NE(e.summary.find("initial_state"), std::string::npos);
}

TEST(FlightLog, MissingTopicsAndSettingsNameWhatIsNeeded) {
  const Truth tr;
  UlogFile f = synthetic_log(tr);
  FlightLogParams p;  // no torque_scale
  try {
    (void)identify_flight(f, tr.J, p, FlightWindow{1.5, 4.5});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().front().field, "log.torque_source");
    EXPECT_NE(std::string(e.what()).find("vehicle_torque_setpoint needs log.torque_scale"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)identify_flight(f, tr.J, params_for(tr), FlightWindow{1.5, 9.0}), InputError);  // beyond the log
  try {
    (void)identify_flight(f, tr.J, params_for(tr), FlightWindow{3.0, 2.0});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().front().field, "--to");
  }
  f.topics.erase(std::remove_if(f.topics.begin(), f.topics.end(), [](const UlogTopic& t) { return t.name == "vehicle_attitude"; }), f.topics.end());
  EXPECT_THROW((void)identify_flight(f, tr.J, params_for(tr), FlightWindow{1.5, 4.5}), InputError);
  FlightLogParams bad = params_for(tr);
  bad.rate_hz = 0;
  bad.quantiles = {1.5};
  const Problems ps = bad.validate();  // every problem (the window's rule needs a valid rate: not repeated)
  ASSERT_EQ(ps.size(), 2u);
  EXPECT_EQ(ps[0].field, "log.rate_hz");
  EXPECT_EQ(ps[1].field, "log.quantiles[0]");
  bad = params_for(tr);
  bad.window = 0.005;  // 1.25 grid points at 250 Hz
  ASSERT_EQ(bad.validate().size(), 1u);
  EXPECT_EQ(bad.validate()[0].field, "log.window");
}

TEST(FlightLog, ReferenceFromTheSetpointIsHeldAndOnTheAttitudesBranch) {
  const Truth tr;
  const UlogFile f = synthetic_log(tr);
  const model::SampledReferenceParams r = flight_reference(f, FlightWindow{1.5, 3.5}, 0.02);
  EXPECT_EQ(r.points.size(), 101u);
  EXPECT_EQ(r.t0, 0.0);
  EXPECT_NEAR(r.points.front()[2], 3.1, kLoggedAngleTol);
  EXPECT_NEAR(r.points.front()[1], 0.05, kLoggedAngleTol);
  EXPECT_THROW((void)flight_reference(f, FlightWindow{1.5, std::nan("")}, 0.02), InputError);
}

}  // namespace
}  // namespace quadcert::analysis
