#include "configs/plausibility.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "model/disturbance.h"
#include "model/reference.h"
#include "common/validate.h"

namespace quadcert::config {
namespace {
std::string five_digits(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.5g", x);
  return b;
}
}  // namespace

Problems plausibility_warnings(const controllers::Scenario& s, const PlausibilityRanges& r) {
  Problems w;
  const auto& pl = s.loop.plant;
  const char* ch = "pqr";
  for (int j = 0; j < 3; ++j) {
    if (pl.J[j] < r.J_min || pl.J[j] > r.J_max)
      w.push_back({"plant.J[" + std::to_string(j) + "]", format_value(pl.J[j]),
                   "outside " + format_value(r.J_min) + " … " + format_value(r.J_max) +
                       " kg·m², the range of real multirotors (Crazyflie 2.1 ≈ 1.4e-5 [Förster 2015] to heavy-lift octocopters ≈ 1)"});
    if (pl.u_max[j] < r.u_max_min || pl.u_max[j] > r.u_max_max)
      w.push_back({"plant.u_max[" + std::to_string(j) + "]", format_value(pl.u_max[j]),
                   "outside " + format_value(r.u_max_min) + " … " + format_value(r.u_max_max) +
                       " N·m, the range of real multirotors (Crazyflie 2.1 yaw ≈ 1.6e-3 to heavy-lift frames ≈ 50)"});
  }
  // J in the order [Jx, Jy, Jz]: a planar multirotor's mass lies near the rotor plane, so
  // Jz ≈ Jx + Jy is the largest moment (perpendicular-axis theorem); Jz below Jx or Jy means the
  // entries are swapped (or the frame is not a planar multirotor)
  if (pl.J[2] < std::max(pl.J[0], pl.J[1]))
    w.push_back({"plant.J", "[" + format_value(pl.J[0]) + ", " + format_value(pl.J[1]) + ", " + format_value(pl.J[2]) + "]",
                 "J[2] (yaw, Jz) is not the largest moment: for a planar multirotor Jz ≈ Jx + Jy (perpendicular-axis "
                 "theorem); is the order [Jx, Jy, Jz]?"});
  // angles that read like degrees: a roll beyond π/2 is a flip, a yaw beyond 2π more than a turn
  const Vec3d limit(r.roll_limit, std::numbers::pi / 2, r.yaw_limit);
  const char* angle[] = {"φ", "θ", "ψ"};
  for (const int j : {0, 2}) {
    const double a = std::abs(s.loop.initial.x1[j]);
    if (a > limit[j])
      w.push_back({"initial.x1[" + std::to_string(j) + "]", format_value(s.loop.initial.x1[j]) + " rad",
                   std::string("|") + angle[j] + "(0)| above " + five_digits(limit[j]) +
                       " rad: attitudes are in radians (degrees given by mistake?)"});
  }
  const double t0 = s.simulation.t0, T = s.simulation.horizon;
  if (!(std::isfinite(T) && T > 0 && std::isfinite(t0))) return w;
  const model::Disturbance d(s.loop.disturbance);
  Vec3d dmax = Vec3d::Zero();
  double th = 0, th_t = t0;
  Vec3d amax = Vec3d::Zero(), amax_t = Vec3d::Constant(t0);  // max |x1d_j| and where
  for (int i = 0; i < r.samples; ++i) {
    const double t = t0 + T * i / (r.samples - 1);
    dmax = dmax.cwiseMax(d.value(t).cwiseAbs());
    const Vec3d x1d = model::evaluate(s.loop.reference, t).x1d;
    const double a = std::abs(x1d[1]);
    if (a > th) th = a, th_t = t;
    for (int j = 0; j < 3; ++j)
      if (std::abs(x1d[j]) > amax[j]) amax[j] = std::abs(x1d[j]), amax_t[j] = t;
  }
  for (const int j : {0, 2})
    if (amax[j] > limit[j])
      w.push_back({"reference.channels[" + std::to_string(j) + "]",
                   std::string("max |") + angle[j] + "d| = " + format_value(amax[j]) + " rad at t = " + format_value(amax_t[j]) + " s",
                   "above " + five_digits(limit[j]) + " rad: attitudes are in radians (degrees given by mistake?)"});
  for (int j = 0; j < 3; ++j) {
    const double tau = pl.J[j] * dmax[j];
    if (tau > pl.u_max[j])
      w.push_back({std::string("disturbance (channel ") + ch[j] + ")", "J·max|d| = " + format_value(tau) + " N·m",
                   "exceeds plant.u_max[" + std::to_string(j) + "] = " + format_value(pl.u_max[j]) +
                       " N·m: no controller can reject it (max |d| sampled on " + std::to_string(r.samples) + " points)"});
  }
  const double lim = std::numbers::pi / 2 - r.pitch_margin;
  if (th > lim)
    w.push_back({"reference.channels[1]", "max |θd| = " + format_value(th) + " rad at t = " + format_value(th_t) + " s",
                 "within " + format_value(r.pitch_margin) + " rad of the Euler singularity θ = π/2 (A(x1) of (2) is singular there)"});
  return w;
}

}  // namespace quadcert::config
