// `quadcert log`'s target (docs/PERFORMANCE.md): a 4-MB log parsed and identified in under 1 s.
// The log is written here: a ULog file (PX4's format) of a synthetic 70-s flight with the topics the
// identification reads at PX4's usual rates — attitude 250 Hz, body rates and torque setpoint
// 1 kHz, attitude setpoint 100 Hz, land detector 1 Hz — about 4.1 MB.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "analysis/flight_log.h"
#include "analysis/ulog.h"

namespace {

using namespace quadcert;

void put_u16(std::string& s, std::uint16_t v) { s.append(reinterpret_cast<const char*>(&v), 2); }
void put_u64(std::string& s, std::uint64_t v) { s.append(reinterpret_cast<const char*>(&v), 8); }
void put_f32(std::string& s, float v) { s.append(reinterpret_cast<const char*>(&v), 4); }
void message(std::string& out, char type, const std::string& payload) {
  put_u16(out, static_cast<std::uint16_t>(payload.size()));
  out.push_back(type);
  out += payload;
}

std::string synthetic_ulog(double seconds) {
  std::string f = std::string("ULog\x01\x12\x35", 7);
  f.push_back(1);
  put_u64(f, 0);
  message(f, 'F', "vehicle_attitude:uint64_t timestamp;float[4] q;");
  message(f, 'F', "vehicle_angular_velocity:uint64_t timestamp;float[3] xyz;");
  message(f, 'F', "vehicle_torque_setpoint:uint64_t timestamp;float[3] xyz;");
  message(f, 'F', "vehicle_attitude_setpoint:uint64_t timestamp;float[4] q_d;");
  message(f, 'F', "vehicle_land_detected:uint64_t timestamp;bool landed;");
  const char* names[5] = {"vehicle_attitude", "vehicle_angular_velocity", "vehicle_torque_setpoint", "vehicle_attitude_setpoint",
                          "vehicle_land_detected"};
  for (std::uint16_t i = 0; i < 5; ++i) {
    std::string p(1, '\0');
    put_u16(p, i);
    message(f, 'A', p + names[i]);
  }
  auto data = [&](std::uint16_t id, std::uint64_t t, std::initializer_list<float> v) {
    std::string p;
    put_u16(p, id);
    put_u64(p, t);
    for (float x : v) put_f32(p, x);
    message(f, 'D', p);
  };
  const std::uint64_t n = static_cast<std::uint64_t>(seconds * 1000);
  for (std::uint64_t i = 0; i < n; ++i) {
    const std::uint64_t t = 1'000'000 + i * 1000;
    const double s = static_cast<double>(i) * 1e-3;
    const float roll = static_cast<float>(0.1 * std::sin(2 * s)), yaw = static_cast<float>(0.3 * s);
    if (i % 4 == 0) data(0, t, {std::cos(yaw / 2) * std::cos(roll / 2), std::sin(roll / 2) * std::cos(yaw / 2), -std::sin(roll / 2) * std::sin(yaw / 2), std::cos(roll / 2) * std::sin(yaw / 2)});
    data(1, t, {static_cast<float>(0.2 * std::cos(2 * s)), 0.01f * static_cast<float>(std::sin(17 * s)), 0.3f});
    data(2, t, {static_cast<float>(0.05 * std::sin(3 * s)), static_cast<float>(0.02 * std::cos(5 * s)), 0.01f});
    if (i % 10 == 0) data(3, t, {1, 0, 0, 0});
    if (i % 1000 == 0) {
      std::string p;
      put_u16(p, 4);
      put_u64(p, t);
      p.push_back(i == 0 || i + 1000 >= n ? 1 : 0);
      message(f, 'D', p);
    }
  }
  return f;
}

const std::string& log_bytes() {
  static const std::string b = synthetic_ulog(70.0);
  return b;
}

void BM_UlogParse4MB(benchmark::State& st) {
  const std::string& b = log_bytes();
  for (auto _ : st) benchmark::DoNotOptimize(analysis::parse_ulog(b));
  st.counters["MB"] = static_cast<double>(b.size()) / 1e6;
}
BENCHMARK(BM_UlogParse4MB)->Unit(benchmark::kMillisecond);

void BM_UlogParseAndIdentify4MB(benchmark::State& st) {
  const std::string& b = log_bytes();
  analysis::FlightLogParams p;
  p.torque_scale = Vec3d(1, 1, 0.3);
  for (auto _ : st) {
    const analysis::UlogFile f = analysis::parse_ulog(b);
    benchmark::DoNotOptimize(analysis::identify_flight(f, Vec3d(0.03, 0.03, 0.05), p, analysis::FlightWindow{}));
  }
  st.counters["MB"] = static_cast<double>(b.size()) / 1e6;
}
BENCHMARK(BM_UlogParseAndIdentify4MB)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
