// The reachable-tube study of one closed loop: the tube of analysis/reach_quadrotor.h
// from a box of starts around the loop's initial state, for every disturbance of a class, and the
// rows it proves — the attitude error after the spec time against the band, the settling time into
// the band, the Euler domain, the torque, the observer's error (docs/proofs/reach.md).
//
// Evidence: a row is `proved` only when the tube reached the horizon and the bound meets the rule;
// a tube that stopped early makes every row that needs the missing time `undecided`, never proved.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "analysis/reach_engine.h"
#include "analysis/reach_quadrotor.h"
#include "analysis/reach_study_params.h"
#include "analysis/reach_verdict.h"
#include "controllers/closed_loop.h"
#include "controllers/simulation.h"

namespace quadcert::analysis {

/// One proved (or not) statement of the study.
struct ReachRow {
  std::string id;        ///< "R.peak_error[0]", …
  std::string claim;     ///< what it states, in words
  ReachVerdict evidence = ReachVerdict::kUndecided;  ///< refuted: the attack, a member of the class, breaks the rule
  bool holds = false;    ///< the rule is met on the whole tube (only with evidence proved)
  double value = 0.0;    ///< the proved bound (NaN when the tube did not reach the time the row needs)
  double limit = 0.0;    ///< the rule's limit
  std::string note;
  /// The same quantity on the best attack's trajectory (a lower bound on the truth; NaN: no attack).
  double attack = std::numeric_limits<double>::quiet_NaN();
  /// value / attack: the two bracket the true worst case (NaN: no attack or attack = 0).
  double ratio_to_attack = std::numeric_limits<double>::quiet_NaN();
};

/// The derived bands of one recorded step.
struct ReachBand {
  double t_lo = 0.0, t_hi = 0.0;
  std::array<Interval, 3> attitude_error;  ///< x1 − x1d, rad
  std::array<Interval, 3> torque_ratio;    ///< u_j / u_max_j
  std::array<Interval, 3> observer_error;  ///< d − d̂ (0 for d̂ known), rad/s²
  Interval pitch;                          ///< θ, rad
};

/// The loop's own run checked against the tube (ReachStudyParams::own_run).
struct ReachOwnRun {
  bool simulated = false;   ///< own_run was set and the run was simulated
  bool ok = false;          ///< the simulation reached the horizon
  bool member = false;      ///< its disturbance is a member of the class (disturbance_in_class)
  std::string member_note;  ///< why or why not, in words
  bool checked = false;     ///< its records were checked against the band
  std::string not_checked;  ///< why they were not, in words ("" when checked)
  /// rad: what is allowed beyond the band for the simulator's own error (a tolerance, not a bound:
  /// 100 (atol + rtol π), at least 1e-6, for DoPri5 with rtol <= 1e-6; other settings are not checked).
  double allowance = 0.0;
  long outside = 0;         ///< records outside the band by more than the allowance
  double first_outside = std::numeric_limits<double>::quiet_NaN();  ///< the first one's time, s
  std::vector<controllers::Record> records;  ///< the run (empty when not simulated)
};

struct ReachStudyResult {
  ReachVerdict status = ReachVerdict::kUndecided;  ///< refuted: a required row refuted by the confirmed attack
  std::string message;  ///< why not proved (the first row that fails or the tube's own stop)
  ReachResult tube;     ///< the attitude loop's tube (tube states, analysis/reach_quadrotor.h)
  /// fdoacm: the bound on d − d̂ the tube used (ObserverTubeBound or ObserverLevelBound), else null.
  std::shared_ptr<const ObserverErrorBound> observer;
  bool has_observer = false;
  std::vector<ReachBand> bands;
  std::vector<ReachRow> rows;
  std::vector<std::string> state_names;
  double seconds = 0.0;  ///< wall time, s
  std::string attack_message;     ///< the worst-case search's outcome ("" when not run)
  /// The attack's trajectory, or the loop's own run (a member of the class), left the tube: a bug;
  /// the status is then undecided and `message` says which.
  bool contradiction = false;
  std::vector<std::string> refuted;  ///< required rows the confirmed attack breaks (status refuted)
  std::vector<controllers::Record> attack_run;  ///< the attack's confirmed trajectory (empty: no attack)
  double attack_objective = std::numeric_limits<double>::quiet_NaN();  ///< its peak error after settle_by, rad
  ReachOwnRun own_run;  ///< the loop's own run against the tube (ReachStudyParams::own_run)
};

/// Runs the study on `loop` (its controller, d̂, gains, reference and initial state). Throws
/// InputError for what the tube does not support (reach_quadrotor.h) or invalid `p`; every
/// numerical outcome is in the result. `observer`: a bound on d − d̂ computed before by
/// reach_observer_bound(loop', p) for a loop' with the same observer, initial state and class (it
/// depends on nothing else: the observer sees the applied torque, reach_observer.h) — reused, not
/// recomputed; null: computed here.
ReachStudyResult reach_study(const controllers::ClosedLoopParams& loop, const ReachStudyParams& p,
                             std::shared_ptr<const ObserverErrorBound> observer = nullptr);

/// Is the disturbance `file` a member of `cls` on [t0, t1]: every jump in (t0, t1] at a declared
/// step time and no higher than the step height, sup |d_j| <= D_j and sup |ḋ_j| <= L_j between
/// the jumps (model::Disturbance's analytic bounds, exact for every kind but sums of several
/// sines)? `note` says why or why not, in words. Scaling d, D, L and the step height by one
/// factor keeps the answer.
bool disturbance_in_class(const model::DisturbanceParams& file, const ReachDisturbanceClass& cls, double t0, double t1,
                          std::string& note);

/// Records whose attitude error x1 − x1d lies outside the band of their time by more than
/// `allowance` (rad): how many, and the first one's time (NaN: none). A record at a time between
/// two bands is judged against the later one; records after the last band are not judged.
struct BandExcursion {
  long outside = 0;
  double first = std::numeric_limits<double>::quiet_NaN();
};
BandExcursion outside_band(const std::vector<controllers::Record>& records, const std::vector<ReachBand>& bands,
                           double allowance);

/// The bound on d − d̂ the study of `loop` under `p` uses (null when the loop has no observer).
std::shared_ptr<const ObserverErrorBound> reach_observer_bound(const controllers::ClosedLoopParams& loop,
                                                               const ReachStudyParams& p);

}  // namespace quadcert::analysis
