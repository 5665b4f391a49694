// The settings of a margin's scan and bisection (analysis/bisection.h): start, scan, tolerance,
// first-failure refinement. Data only, so that the config layer (`margins.scan`) can carry them.
#pragma once

#include <string_view>

#include "common/errors.h"

namespace quadcert::analysis {

enum class ScanSpacing { kGeometric, kLinear };

struct BisectionParams {
  double start = 1.0;      ///< v_0: the nominal value (expected to pass)
  double first = 0.0;      ///< first scan point after start (0: the first step of the grid from start)
  double limit = 10.0;     ///< far end of the scan (direction: sign(limit − start))
  int scan_points = 16;    ///< N, points of the coarse scan after start
  ScanSpacing spacing = ScanSpacing::kGeometric;  ///< geometric needs first (or start) and limit > 0
  double rtol = 2e-3;      ///< bisection stops at |v_fail − v_pass| <= rtol·|v_pass| + atol, 1
  double atol = 0.0;       ///< absolute part of the stopping rule, units of v
  int max_bisections = 60; ///< guard on the number of bisection steps
  double resolution = 0.0; ///< h: step of the first-failure refinement grid, units of v (0: none)
  double near = 0.35;      ///< an interval is refined when an end's metric is >= 1 − near, 1
  int max_refinement = 20000;  ///< guard on the refinement's evaluations (past it: not refined, said)
  int after_failure = 100;     ///< grid points evaluated past the first failure (to see passes again)
  Problems validate(std::string_view prefix = "bisection") const;
};

}  // namespace quadcert::analysis
