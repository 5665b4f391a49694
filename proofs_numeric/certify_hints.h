// Hints for failing certificate rows: which parameter of the parameter file moves a
// failing row's margin m, in which direction and by how much. The derivative is computed, not
// written by hand: central differences of the row's own computation with respect to the
// parameters that enter its formula,
//   \frac{\partial m}{\partial p} \approx \frac{m(p+h)-m(p-h)}{2h},\qquad h = \epsilon\,\max(|p|, p_{ref}),
// repeated with the step 2h as a check that the difference is resolved. Where the margin is a
// minimum of tied terms (h1 over three equal channels) the one-sided slopes differ and "raising p"
// is given by the forward difference (m(p+h) − m(p))/h instead, the text says so. Only the row's
// computation is re-evaluated (not the whole certify run): what it takes from the simulated runs
// (the largest |ẍ1d|, |B(x2)| along them, the sound Theorem-1 constants ω found for the run) is
// held fixed, and the hint says so.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "controllers/scenario.h"
#include "proofs_numeric/certificate.h"
#include "proofs_numeric/theorem1.h"

namespace quadcert::proofs {

/// One parameter of a row's formula and the row's margin as a function of it.
struct HintParameter {
  std::string name;   ///< the parameter file's key, e.g. "observer.k[p]"
  std::string unit;   ///< its unit
  double value = 0;   ///< its value in the certified scenario
  std::function<double(double)> margin;  ///< the row's margin with the parameter set to the argument
};

/// The relative step eps of the central differences, 1e-4: round-off in a margin computed to
/// relative precision u ~ 1e-15 costs ~u/eps = 1e-11 of the derivative (relative to m/p); the
/// truncation error of the central difference is ~eps^2/6 ~ 2e-9 for a margin smooth on the
/// scale of p. kHintStepFloor = 1e-3 is the step's scale for a parameter that is 0.
inline constexpr double kHintRelativeStep = 1e-4;
inline constexpr double kHintStepFloor = 1e-3;

/// The derivative of each parameter's margin at its value (steps h and 2h); the hint names the
/// (up to) two parameters of largest effect relative to their size, |∂m/∂p|·|p|, whose
/// derivative is nonzero. `what` says what the margin is and what is held fixed.
Hint compute_hint(const Check& row, const std::string& margin_unit, const std::string& what,
                  const std::vector<HintParameter>& params, double rel_step = kHintRelativeStep);

/// What a row's computation takes from the certify run and holds fixed for the hint.
struct HintContext {
  const controllers::Scenario* scenario = nullptr;
  const controllers::ClosedLoopParams* loop1 = nullptr;  ///< the Theorem-1 run's loop
  const controllers::ClosedLoopParams* loop2 = nullptr;  ///< the Theorem-2 run's loop
  double t0 = 0, horizon = 0;
  double p11_min = 0, p11_max_factor = 100, z2_target = 0;
  Vec3d xdd_max = Vec3d::Zero();   ///< S.authority: max |ẍ1d| along the runs, rad/s²
  Vec3d b_max = Vec3d::Zero();     ///< S.authority: max |B(x2)| along the runs, rad/s²
  T1Constants t1s_constants;       ///< the sound Theorem-1 constants found for the run
  double t1s_a = 1;                ///< ‖A(x1)‖ bound of the sound form
  bool t1s_with_z = false;
};

/// The hint of one failing row (S.authority, T1s.h1, T1s.h2, T2s.P, T2s.Pi, T2s.residual
/// computed by differences). A hint only ever proposes a change that makes the system better (a
/// gain, a limit, the class), never a worse initial condition (such as "start the
/// observer wrong"); any other failing row gets a text that says no gain hint is computed for it
/// and what its note means.
Hint hint_for(const Check& row, const HintContext& ctx);

}  // namespace quadcert::proofs
