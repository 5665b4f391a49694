#include "model/disturbance.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <cmath>
#include <numbers>

#include "common/validate.h"

namespace quadcert::model {
namespace {
constexpr double kPi = std::numbers::pi;

// Table 1 (MODEL.md §7), rad/s². Piece 0: 0 <= t <= 2, piece 1: 2 < t <= 6, piece 2: t > 6.
int table1_piece(double hint) { return hint <= 2.0 ? 0 : (hint <= 6.0 ? 1 : 2); }

Vec3d table1_value(double t, int piece, double s) {
  switch (piece) {
    case 0: return {-3.0, 5.0, -3.0};
    case 1: return {-8.0, 6.0, -6.0};
    default:
      return {6.0 + s * 2.0 * std::sin(0.1 * kPi * t), 2.0 + 10.0 * std::sin(0.2 * kPi * t),
              6.0 + s * 2.4 * std::sin(0.25 * kPi * t)};
  }
}

Vec3d table1_rate(double t, int piece, double s) {
  if (piece < 2) return Vec3d::Zero();
  return {s * 2.0 * 0.1 * kPi * std::cos(0.1 * kPi * t), 10.0 * 0.2 * kPi * std::cos(0.2 * kPi * t),
          s * 2.4 * 0.25 * kPi * std::cos(0.25 * kPi * t)};
}

// sup over [t0, t1] of |a sin(ω t + φ)| (or of |a cos(ω t + φ)| with shift = π/2), exact.
double sup_abs_sine(double a, double omega, double phase, double t0, double t1) {
  if (t1 < t0) return 0.0;
  a = std::abs(a);
  if (omega == 0.0) return a * std::abs(std::sin(phase));
  // critical points ω t + φ = π/2 + kπ
  const double lo = std::min(omega * t0 + phase, omega * t1 + phase);
  const double hi = std::max(omega * t0 + phase, omega * t1 + phase);
  const double k = std::ceil((lo - kPi / 2) / kPi);
  if (kPi / 2 + k * kPi <= hi) return a;
  return a * std::max(std::abs(std::sin(lo)), std::abs(std::sin(hi)));
}

// Index i of the knot interval [t_i, t_{i+1}] that contains `hint` (clamped to the ends).
std::size_t knot_interval(const std::vector<double>& t, double hint) {
  auto it = std::upper_bound(t.begin(), t.end(), hint);
  std::size_t i = it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin()) - 1;
  return std::min(i, t.size() >= 2 ? t.size() - 2 : 0);
}
}  // namespace

DisturbanceKind parse_disturbance_kind(std::string_view s, std::string_view field) {
  if (s == "zero") return DisturbanceKind::kZero;
  if (s == "constant") return DisturbanceKind::kConstant;
  if (s == "table1") return DisturbanceKind::kTable1;
  if (s == "knots") return DisturbanceKind::kKnots;
  if (s == "sines") return DisturbanceKind::kSines;
  throw InputError(std::string(field), std::string(s),
                   "must be one of zero, constant, table1, knots, sines");
}

std::string_view to_string(DisturbanceKind k) {
  switch (k) {
    case DisturbanceKind::kZero: return "zero";
    case DisturbanceKind::kConstant: return "constant";
    case DisturbanceKind::kTable1: return "table1";
    case DisturbanceKind::kKnots: return "knots";
    case DisturbanceKind::kSines: return "sines";
  }
  return "?";
}

Problems DisturbanceParams::validate(std::string_view prefix) const {
  Problems out;
  check_range(out, join_field(prefix, "scale"), scale, 0.0, 1e6);
  check_finite(out, join_field(prefix, "constant"), constant);
  if (table1_sign != 1.0 && table1_sign != -1.0)
    out.push_back({join_field(prefix, "table1_sign"), format_value(table1_sign), "must be -1 or +1"});
  if (kind == DisturbanceKind::kKnots) {
    const std::string ft = join_field(prefix, "knot_times");
    if (knot_times.size() < 2) out.push_back({ft, std::to_string(knot_times.size()) + " knots", "needs at least 2 knots"});
    if (knot_values.size() != knot_times.size())
      out.push_back({join_field(prefix, "knot_values"), std::to_string(knot_values.size()) + " rows",
                     "must have one row per knot time (" + std::to_string(knot_times.size()) + ")"});
    for (std::size_t i = 0; i < knot_times.size(); ++i) {
      check_finite(out, index_field(ft, static_cast<int>(i)), knot_times[i]);
      if (i > 0 && !(knot_times[i] > knot_times[i - 1]))
        out.push_back({index_field(ft, static_cast<int>(i)), format_value(knot_times[i]),
                       "knot times must increase strictly"});
    }
    for (std::size_t i = 0; i < knot_values.size(); ++i)
      check_finite(out, index_field(join_field(prefix, "knot_values"), static_cast<int>(i)), knot_values[i]);
  }
  for (std::size_t i = 0; i < sines.size(); ++i) {
    const std::string f = index_field(join_field(prefix, "sines"), static_cast<int>(i));
    if (sines[i].channel < 0 || sines[i].channel > 2)
      out.push_back({join_field(f, "channel"), std::to_string(sines[i].channel), "must be 0, 1 or 2 (p, q, r)"});
    check_finite(out, join_field(f, "amplitude"), sines[i].amplitude);
    check_range(out, join_field(f, "omega"), sines[i].omega, 0.0, 1e6);
    check_finite(out, join_field(f, "phase"), sines[i].phase);
  }
  check_finite(out, join_field(prefix, "sine_offset"), sine_offset);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string f = index_field(join_field(prefix, "steps"), static_cast<int>(i));
    check_nonnegative(out, join_field(f, "time"), steps[i].time);
    check_finite(out, join_field(f, "height"), steps[i].height);
  }
  return out;
}

Disturbance::Disturbance(DisturbanceParams params) : p_(std::move(params)) {
  // internal invariants (user input is validated by the loader before any Disturbance is built):
  // the evaluators index knot_values by knot_times and Vec3d by a sine's channel. Checked in every
  // build, not only with assertions on: a caller that skips validation (the fuzzer found one) gets
  // a logic_error, never an out-of-bounds read in a Release binary.
  if (p_.kind == DisturbanceKind::kKnots && p_.knot_values.size() != p_.knot_times.size())
    throw std::logic_error("Disturbance: knot_values has " + std::to_string(p_.knot_values.size()) +
                           " rows for " + std::to_string(p_.knot_times.size()) + " knot times (unvalidated params)");
  if (!std::all_of(p_.sines.begin(), p_.sines.end(), [](const SineTerm& s) { return s.channel >= 0 && s.channel <= 2; }))
    throw std::logic_error("Disturbance: a sine term's channel is outside 0..2 (unvalidated params)");
  std::sort(p_.steps.begin(), p_.steps.end(),
            [](const DisturbanceStep& a, const DisturbanceStep& b) { return a.time < b.time; });
}

Vec3d Disturbance::value(double t, double hint) const {
  Vec3d d = Vec3d::Zero();
  switch (p_.kind) {
    case DisturbanceKind::kZero: break;
    case DisturbanceKind::kConstant: d = p_.constant; break;
    case DisturbanceKind::kTable1: d = table1_value(t, table1_piece(hint), p_.table1_sign); break;
    case DisturbanceKind::kKnots: {
      const auto& kt = p_.knot_times;
      if (t <= kt.front() && hint <= kt.front()) { d = p_.knot_values.front(); break; }
      if (t >= kt.back() && hint >= kt.back()) { d = p_.knot_values.back(); break; }
      const std::size_t i = knot_interval(kt, hint);
      const double w = (t - kt[i]) / (kt[i + 1] - kt[i]);
      d = (1.0 - w) * p_.knot_values[i] + w * p_.knot_values[i + 1];
      break;
    }
    case DisturbanceKind::kSines:
      d = p_.sine_offset;
      for (const SineTerm& s : p_.sines) d[s.channel] += s.amplitude * std::sin(s.omega * t + s.phase);
      break;
  }
  for (const DisturbanceStep& s : p_.steps) {
    if (s.time < hint) d += s.height;
    else break;
  }
  return p_.scale * d;
}

Vec3d Disturbance::rate(double t, double hint) const {
  Vec3d r = Vec3d::Zero();
  switch (p_.kind) {
    case DisturbanceKind::kZero:
    case DisturbanceKind::kConstant: break;
    case DisturbanceKind::kTable1: r = table1_rate(t, table1_piece(hint), p_.table1_sign); break;
    case DisturbanceKind::kKnots: {
      const auto& kt = p_.knot_times;
      if (hint < kt.front() || hint > kt.back()) break;
      const std::size_t i = knot_interval(kt, hint);
      r = (p_.knot_values[i + 1] - p_.knot_values[i]) / (kt[i + 1] - kt[i]);
      break;
    }
    case DisturbanceKind::kSines:
      for (const SineTerm& s : p_.sines) r[s.channel] += s.amplitude * s.omega * std::cos(s.omega * t + s.phase);
      break;
  }
  return p_.scale * r;
}

std::vector<double> Disturbance::breakpoints(double t0, double t1) const {
  std::vector<double> out;
  auto add = [&](double t) {
    if (t > t0 && t < t1) out.push_back(t);
  };
  if (p_.kind == DisturbanceKind::kTable1) {
    add(2.0);
    add(6.0);
  }
  if (p_.kind == DisturbanceKind::kKnots)
    for (double t : p_.knot_times) add(t);
  for (const DisturbanceStep& s : p_.steps) add(s.time);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<DisturbanceJump> Disturbance::jumps(double t0, double t1) const {
  std::vector<DisturbanceJump> out;
  for (double tb : breakpoints(t0 - 1e-300, t1 + 1e-300)) {
    if (tb <= t0 || tb > t1) continue;
    // left and right limits via the piece hint just either side of the switch
    const double eps = 1e-9 * std::max(1.0, std::abs(tb));
    const Vec3d left = value(tb, tb - eps);
    const Vec3d right = value(tb, tb + eps);
    const Vec3d jump = right - left;
    if (jump.cwiseAbs().maxCoeff() > 1e-12) out.push_back({tb, jump});
  }
  return out;
}

Vec3d Disturbance::magnitude_bound(double t0, double t1) const {
  Vec3d b = Vec3d::Zero();
  switch (p_.kind) {
    case DisturbanceKind::kZero: break;
    case DisturbanceKind::kConstant: b = p_.constant.cwiseAbs(); break;
    case DisturbanceKind::kTable1: {
      if (t0 <= 2.0) b = b.cwiseMax(Vec3d(3, 5, 3));
      if (t1 > 2.0 && t0 <= 6.0) b = b.cwiseMax(Vec3d(8, 6, 6));
      if (t1 > 6.0) {
        const double a = std::max(t0, 6.0);
        // d_p = 6 + s 2 sin(.): |d_p| = 6 + s·2 sin, extremes where sin is extreme on the window
        auto range_sin = [&](double omega, double& lo, double& hi) {
          lo = 1e300; hi = -1e300;
          // evaluate at ends and at interior critical points
          auto upd = [&](double t) { const double v = std::sin(omega * t); lo = std::min(lo, v); hi = std::max(hi, v); };
          upd(a); upd(t1);
          for (double k = std::ceil((omega * a - kPi / 2) / kPi); kPi / 2 + k * kPi <= omega * t1; k += 1.0)
            upd((kPi / 2 + k * kPi) / omega);
        };
        double lo, hi;
        range_sin(0.1 * kPi, lo, hi);
        b[0] = std::max(b[0], std::max(std::abs(6 + p_.table1_sign * 2 * lo), std::abs(6 + p_.table1_sign * 2 * hi)));
        range_sin(0.2 * kPi, lo, hi);
        b[1] = std::max(b[1], std::max(std::abs(2 + 10 * lo), std::abs(2 + 10 * hi)));
        range_sin(0.25 * kPi, lo, hi);
        b[2] = std::max(b[2], std::max(std::abs(6 + p_.table1_sign * 2.4 * lo), std::abs(6 + p_.table1_sign * 2.4 * hi)));
      }
      break;
    }
    case DisturbanceKind::kKnots:
      for (const Vec3d& v : p_.knot_values) b = b.cwiseMax(v.cwiseAbs());
      break;
    case DisturbanceKind::kSines: {
      b = p_.sine_offset.cwiseAbs();
      for (const SineTerm& s : p_.sines) b[s.channel] += std::abs(s.amplitude);
      break;
    }
  }
  if (!p_.steps.empty()) {
    Vec3d acc = Vec3d::Zero();
    for (const DisturbanceStep& s : p_.steps) acc += s.height.cwiseAbs();
    b += acc;  // triangle-inequality bound
  }
  return std::abs(p_.scale) * b;
}

Vec3d Disturbance::rate_bound(double t0, double t1) const {
  Vec3d b = Vec3d::Zero();
  switch (p_.kind) {
    case DisturbanceKind::kZero:
    case DisturbanceKind::kConstant: break;
    case DisturbanceKind::kTable1:
      if (t1 > 6.0) {
        const double a = std::max(t0, 6.0);
        b[0] = sup_abs_sine(2.0 * 0.1 * kPi, 0.1 * kPi, kPi / 2, a, t1);
        b[1] = sup_abs_sine(10.0 * 0.2 * kPi, 0.2 * kPi, kPi / 2, a, t1);
        b[2] = sup_abs_sine(2.4 * 0.25 * kPi, 0.25 * kPi, kPi / 2, a, t1);
      }
      break;
    case DisturbanceKind::kKnots: {
      const auto& kt = p_.knot_times;
      for (std::size_t i = 0; i + 1 < kt.size(); ++i) {
        if (kt[i + 1] <= t0 || kt[i] >= t1) continue;
        b = b.cwiseMax(((p_.knot_values[i + 1] - p_.knot_values[i]) / (kt[i + 1] - kt[i])).cwiseAbs());
      }
      break;
    }
    case DisturbanceKind::kSines: {
      int count[3] = {0, 0, 0};
      for (const SineTerm& s : p_.sines) ++count[s.channel];
      for (const SineTerm& s : p_.sines) {
        const double amp = s.amplitude * s.omega;
        b[s.channel] += count[s.channel] == 1 ? sup_abs_sine(amp, s.omega, s.phase + kPi / 2, t0, t1) : std::abs(amp);
      }
      break;
    }
  }
  return std::abs(p_.scale) * b;
}

}  // namespace quadcert::model
