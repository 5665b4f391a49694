#include "configs/plausibility.h"

#include <cmath>
#include <numbers>
#include <string>

#include "model/disturbance.h"
#include "model/reference.h"
#include "model/validate.h"

namespace quadcert::config {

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
  const double t0 = s.simulation.t0, T = s.simulation.horizon;
  if (!(std::isfinite(T) && T > 0 && std::isfinite(t0))) return w;
  const model::Disturbance d(s.loop.disturbance);
  Vec3d dmax = Vec3d::Zero();
  double th = 0, th_t = t0;
  for (int i = 0; i < r.samples; ++i) {
    const double t = t0 + T * i / (r.samples - 1);
    dmax = dmax.cwiseMax(d.value(t).cwiseAbs());
    const double a = std::abs(model::evaluate(s.loop.reference, t).x1d[1]);
    if (a > th) th = a, th_t = t;
  }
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
