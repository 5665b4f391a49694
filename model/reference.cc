#include "model/reference.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/validate.h"

namespace quadcert::model {

ReferenceKind parse_reference_kind(std::string_view s, std::string_view field) {
  if (s == "sinusoid") return ReferenceKind::kSinusoid;
  if (s == "constant") return ReferenceKind::kConstant;
  if (s == "smooth_step") return ReferenceKind::kSmoothStep;
  throw InputError(std::string(field), std::string(s), "must be one of sinusoid, constant, smooth_step");
}

std::string_view to_string(ReferenceKind k) {
  switch (k) {
    case ReferenceKind::kSinusoid: return "sinusoid";
    case ReferenceKind::kConstant: return "constant";
    case ReferenceKind::kSmoothStep: return "smooth_step";
  }
  return "?";
}

std::array<ReferenceChannel, 3> ReferenceParams::paper() {
  std::array<ReferenceChannel, 3> c{};
  c[0].kind = ReferenceKind::kSinusoid;  // φd = 0.32 sin(1.3t + 0.5π) + 0.3
  c[0].amplitude = 0.32;
  c[0].omega = 1.3;
  c[0].phase = 0.5 * std::numbers::pi;
  c[0].offset = 0.3;
  c[1].kind = ReferenceKind::kSinusoid;  // θd = 0.32 sin(1.3t) + 0.5
  c[1].amplitude = 0.32;
  c[1].omega = 1.3;
  c[1].offset = 0.5;
  c[2].kind = ReferenceKind::kConstant;  // ψd = 0
  return c;
}

Problems ReferenceParams::validate(std::string_view prefix) const {
  Problems out;
  check_range(out, join_field(prefix, "scale"), scale, 0.0, 1e3);
  if (sampled) {
    const Problems sp = sampled->params().validate(prefix);
    out.insert(out.end(), sp.begin(), sp.end());
    const double peak = peak_abs(*this, 1);
    if (std::isfinite(peak) && peak >= 0.5 * std::numbers::pi - 0.05)
      out.push_back({join_field(prefix, "file"), format_value(peak) + " rad peak pitch setpoint",
                     "the pitch reference must stay below pi/2 - 0.05 rad (Euler singularity)"});
    return out;
  }
  for (int j = 0; j < 3; ++j) {
    const std::string f = index_field(join_field(prefix, "channels"), j);
    const ReferenceChannel& c = channel[static_cast<std::size_t>(j)];
    check_finite(out, join_field(f, "amplitude"), c.amplitude);
    check_range(out, join_field(f, "omega"), c.omega, 0.0, 1e4);
    check_finite(out, join_field(f, "phase"), c.phase);
    check_finite(out, join_field(f, "offset"), c.offset);
    check_finite(out, join_field(f, "from"), c.from);
    check_finite(out, join_field(f, "to"), c.to);
    check_nonnegative(out, join_field(f, "start"), c.start);
    if (c.kind == ReferenceKind::kSmoothStep) check_positive(out, join_field(f, "duration"), c.duration);
    // A pitch reference must stay clear of the Euler singularity θ = ±π/2.
    if (j == 1) {
      const double peak = peak_abs(*this, j);
      if (std::isfinite(peak) && peak >= 0.5 * std::numbers::pi - 0.05)
        out.push_back({f, format_value(peak) + " rad peak",
                       "the pitch reference must stay below pi/2 - 0.05 rad (Euler singularity)"});
    }
  }
  return out;
}

double peak_abs(const ReferenceParams& p, int j) {
  if (p.sampled) {
    const auto& pts = p.sampled->params().points;
    double m = 0;
    for (const Vec3d& c : pts) m = std::max(m, std::abs(pts.front()[j] + p.scale * (c[j] - pts.front()[j])));
    return m * kHullRounding;  // the scaled signal is the same convex combination of the scaled points
  }
  const ReferenceChannel& c = p.channel[static_cast<std::size_t>(j)];
  switch (c.kind) {
    case ReferenceKind::kSinusoid: return std::abs(c.offset) + std::abs(p.scale * c.amplitude);
    case ReferenceKind::kConstant: return std::abs(c.offset);
    case ReferenceKind::kSmoothStep:  // the quintic ramp is monotone from v0 to v0 + scale·(v1 − v0)
      return std::max(std::abs(c.from), std::abs(c.from + p.scale * (c.to - c.from)));
  }
  return std::abs(c.offset);
}

ReferenceSample evaluate(const ReferenceParams& p, double t) {
  ReferenceSample s;
  if (p.sampled) {
    p.sampled->evaluate(t, s.x1d, s.x1d_d, s.x1d_dd);
    if (p.scale != 1.0) {
      const Vec3d& c0 = p.sampled->params().points.front();
      s.x1d = c0 + p.scale * (s.x1d - c0);
      s.x1d_d *= p.scale;
      s.x1d_dd *= p.scale;
    }
    return s;
  }
  for (int j = 0; j < 3; ++j) {
    const ReferenceChannel& c = p.channel[static_cast<std::size_t>(j)];
    switch (c.kind) {
      case ReferenceKind::kSinusoid: {
        const double a = p.scale * c.amplitude, arg = c.omega * t + c.phase;
        const double sn = std::sin(arg), cs = std::cos(arg);
        s.x1d[j] = a * sn + c.offset;
        s.x1d_d[j] = a * c.omega * cs;
        s.x1d_dd[j] = -a * c.omega * c.omega * sn;
        break;
      }
      case ReferenceKind::kConstant:
        s.x1d[j] = c.offset;
        s.x1d_d[j] = 0;
        s.x1d_dd[j] = 0;
        break;
      case ReferenceKind::kSmoothStep: {
        const double h = p.scale * (c.to - c.from);
        const double u = (t - c.start) / c.duration;
        if (u <= 0) {
          s.x1d[j] = c.from; s.x1d_d[j] = 0; s.x1d_dd[j] = 0;
        } else if (u >= 1) {
          s.x1d[j] = c.from + h; s.x1d_d[j] = 0; s.x1d_dd[j] = 0;
        } else {
          const double u2 = u * u, u3 = u2 * u;
          s.x1d[j] = c.from + h * (10 * u3 - 15 * u3 * u + 6 * u3 * u2);
          s.x1d_d[j] = h * (30 * u2 - 60 * u3 + 30 * u3 * u) / c.duration;
          s.x1d_dd[j] = h * (60 * u - 180 * u2 + 120 * u3) / (c.duration * c.duration);
        }
        break;
      }
    }
  }
  return s;
}

}  // namespace quadcert::model
