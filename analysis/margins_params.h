// The settings of the scale margins (analysis/margins.h): the spec, the margin kinds with their
// names, units and default scans, and the `margins:` section of a parameter file. Data only, so
// that the config layer can carry them.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "analysis/bisection_params.h"
#include "analysis/margin_proof_params.h"
#include "common/errors.h"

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

}  // namespace quadcert::analysis
