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
#include "analysis/margins_params.h"
#include "controllers/simulation.h"

namespace quadcert::analysis {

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
