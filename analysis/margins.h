// Scale margins of a closed loop by scan + bisection (ANALYSIS.md §E).
//
// Each margin moves one parameter v of the loop away from the file's value and finds where the
// performance spec first fails (analysis/bisection.h). The spec, on the tracking error
// ε_j(t) = x_{1,j}(t) − x_{1d,j}(t) at every accepted integrator step:
//   error bound:  \max_j \max_{t \ge t_e} |ε_j(t)| \le E                  (if error_enabled)
//   settling:     \max_j \max_{t \ge t_s} |ε_j(t)| \le b                  (if settle_enabled)
//   no divergence: the run reaches the horizon (no non-finite state, no Euler singularity, no
//                  step budget exhausted) and \max_{j,t} |ε_j(t)| \le ε_div (the run stops there).
// Its metric (what the scans plot) is m = max(peak_after_te / E, peak_after_ts / b) (<= 1: met).
// Evidence of every margin: `simulated` (a finite scan and bisection of simulations); with
// MarginsParams::proved, also a `proved` edge from the reachable tube (analysis/margin_proof.h).
//
// Margins (v = 1 is the file's loop unless said otherwise):
//   disturbance       d(t) → v·d(t)                    largest v         (upward)
//   manoeuvre         reference amplitudes → v·a       largest v         (upward)
//   torque_limit      u_max → v·u_max                  smallest v        (downward)
//   effectiveness_lo  plant applies v·u1               smallest v        (downward)
//   effectiveness_hi  plant applies v·u1               largest v         (upward)
//   input_delay       plant applies u1(t − v), v in s  largest v (from 0)
//   sampling_period   ZOH controller at period v, s    longest v (from the file's mode)
//   inertia_{x,y,z,joint}_{lo,hi}  J_plant = v·J (1 + δ = v) on one axis / all    both ends
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/bisection.h"
#include "analysis/margin_proof_params.h"
#include "controllers/simulation.h"

namespace quadcert::analysis {

/// The performance spec the margins bisect against (a `margins.spec` section).
struct MarginSpec {
  bool error_enabled = true;     ///< check the error bound
  double error_bound = 0.05;     ///< E: bound on |x1 − x1d| for t >= error_after, rad
  double error_after = 2.0;      ///< t_e, s
  bool settle_enabled = false;   ///< check settling
  double settle_band = 0.01;     ///< b: settling band on |x1 − x1d|, rad
  double settle_by = 5.0;        ///< t_s: the error stays in the band from this time on, s
  /// ε_div: |x1 − x1d| beyond this anywhere (t0 included) = diverged, rad (default π/2)
  double divergence_bound = 1.5707963267948966;
  long max_steps = 500'000;      ///< step budget per simulation (exhausted = fails, "budget")
  Problems validate(std::string_view prefix = "margins.spec") const;
};

enum class MarginKind {
  kDisturbance, kManoeuvre, kTorqueLimit, kEffectivenessLo, kEffectivenessHi, kInputDelay, kSamplingPeriod,
  kInertiaXLo, kInertiaXHi, kInertiaYLo, kInertiaYHi, kInertiaZLo, kInertiaZHi, kInertiaJointLo, kInertiaJointHi,
};
inline constexpr int kMarginKinds = 15;
std::string_view to_string(MarginKind k);
MarginKind parse_margin_kind(std::string_view s, std::string_view field);
/// The unit of v ("1" or "s") and a one-line description.
std::string_view margin_unit(MarginKind k);
std::string_view margin_description(MarginKind k);

/// The default scan of a margin (start, first, limit, spacing).
BisectionParams default_scan(MarginKind k);

/// The default first-failure resolution h of a margin (bisection.h step 3), units of v: 50 µs for
/// the input delay (Scenario 2's delay metric spikes every ~0.5 ms, ~0.1 ms wide), 1 µs for the
/// ZOH period (its metric flips between pass and fail on the µs scale near the edge), 0 (none)
/// for the scale margins (an independent converged check reproduced them to <= 0.2 %).
double default_resolution(MarginKind k);

/// default_resolution(k) for every k, indexed by MarginKind.
std::array<double, kMarginKinds> default_resolutions();

struct MarginsParams {
  MarginSpec spec;
  std::vector<MarginKind> margins;  ///< which margins (empty: all 15)
  int scan_points = 16;             ///< N of every scan
  double rtol = 2e-3;               ///< bisection tolerance, relative to v
  /// h per margin (MarginKind index): the first-failure refinement's grid step, units of v (0: none)
  std::array<double, kMarginKinds> resolution = default_resolutions();
  double refine_near = 0.35;        ///< refine where the metric comes within this of the spec, 1
  int jobs = 1;                     ///< forked worker processes over margins (common/process_for.h), threads over the proved edges (common/thread_map.h); the result does not depend on it
  /// Per-margin scan replacing default_scan(k) (start, first, limit, spacing; its scan_points and
  /// rtol are used as given), indexed by MarginKind.
  std::array<std::optional<BisectionParams>, kMarginKinds> scan{};
  /// The proved side of every bracket (analysis/margin_proof.h): set, each margin also gets the
  /// tube's proved edge for the class in proved->reach (absent: simulated only).
  std::optional<ProvedMarginParams> proved;
  Problems validate(std::string_view prefix = "margins") const;
};

/// `base` with the parameter of margin `k` set to v (the loop a margin evaluates; use it to re-run
/// the edge: simulate(apply_margin(base, k, r.passing), sim)).
controllers::ClosedLoopParams apply_margin(const controllers::ClosedLoopParams& base, MarginKind k, double v);

/// The spec evaluated on one loop. (compute_margins turns an InputError of a scaled loop, e.g. a
/// pitch reference scaled past the Euler chart, into a failing evaluation that says so.)
Evaluation evaluate_spec(const controllers::ClosedLoopParams& p, const controllers::SimulationParams& s,
                         const MarginSpec& spec);

struct MarginResult {
  MarginKind kind;
  EdgeResult edge;   ///< value, bracket, tolerance, evaluations (= simulations), scan, status, message
  /// The loops at both ends of the bracket (re-run them for the trajectory at the edge).
  controllers::ClosedLoopParams at_passing, at_failing;
  /// The proved side (with MarginsParams::proved; status not_supported for the margins the tube
  /// cannot carry).
  std::optional<ProvedEdge> proved;
};

struct MarginsResult {
  MarginSpec spec;
  Evaluation nominal;                 ///< the spec on the file's loop
  std::vector<MarginResult> margins;  ///< in the order of MarginsParams::margins
  int simulations = 0;                ///< total
};

/// Every margin of `base` simulated with `sim` (its output_dt is ignored: nothing is recorded).
/// Throws InputError when an input is invalid.
MarginsResult compute_margins(const controllers::ClosedLoopParams& base, const controllers::SimulationParams& sim,
                              const MarginsParams& mp);

}  // namespace quadcert::analysis
