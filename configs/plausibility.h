// Plausibility warnings on a loaded parameter file: values that are valid but unlike any real
// multirotor, or that make the task impossible. Warnings, not errors: the file still runs.
#pragma once

#include "controllers/scenario.h"
#include "common/errors.h"

namespace quadcert::config {

/// The ranges the warnings use (sources in plausibility.cc).
struct PlausibilityRanges {
  double J_min = 1e-5;      ///< kg·m²: Crazyflie 2.1 Jx ≈ 1.4e-5 (Förster 2015) is about the smallest quad flown
  double J_max = 1.0;       ///< kg·m²: heavy-lift octocopters (~25 kg, 1 m) reach ~1
  double u_max_min = 1e-3;  ///< N·m: Crazyflie 2.1 yaw authority at hover ≈ 1.6e-3
  double u_max_max = 50.0;  ///< N·m: ~30 kg-thrust heavy-lift frames with 1 m arms
  double pitch_margin = 0.3;  ///< rad: warn when max |θd| > π/2 − this (A(x1) of (2) is singular at π/2)
  double roll_limit = 1.5707963267948966;  ///< rad: warn when |φ(0)| or max |φd| exceeds π/2 (a flip; degrees by mistake?)
  double yaw_limit = 6.283185307179586;    ///< rad: warn when |ψ(0)| or max |ψd| exceeds 2π (more than a turn)
  int samples = 10001;      ///< grid over [t0, t0 + horizon] on which |d| and |θd| are sampled
};

/// Every warning for `s`: J or u_max outside the ranges, J_j·max_t |d_j(t)| > u_j,max (sampled on
/// the grid: no controller can reject a disturbance torque above the limit), max_t |θd(t)| within
/// pitch_margin of π/2 (sampled), |φ(0)| or max |φd| above roll_limit and |ψ(0)| or max |ψd| above
/// yaw_limit (sampled; radians that read like degrees), Jz not the largest moment (swapped order).
Problems plausibility_warnings(const controllers::Scenario& s, const PlausibilityRanges& r = {});

}  // namespace quadcert::config
