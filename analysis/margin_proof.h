// The proved side of a margin's bracket: the largest (for torque_limit the smallest)
// factor v at which the reachable tube (analysis/reach_study.h, docs/proofs/reach.md) proves the
// margins' spec for EVERY disturbance of the class and every start of the box — found by bisection
// over proofs, beside the simulated edge of analysis/margins.h.
//
// The spec proved at v, on the tube's enclosure E_j(t) ⊇ {x_{1,j}(t) − x_{1d,j}(t)} of every
// solution (each recorded step encloses the whole time span [t_lo, t_hi]):
//   \sup_{t \ge t_e} |E_j(t)| \le E,   \sup_{t \ge t_s} |E_j(t)| \le b  (if enabled),
//   \sup_t |E_j(t)| \le ε_div,  \sup_t |θ(t)| \le θ̄ < π/2,  the tube reaches the horizon;
// its proved metric m̄(v) = max(sup_{t≥t_e}|E|/E, sup_{t≥t_s}|E|/b) is an upper bound on the
// simulated metric of every loop of the class (m̄ <= 1: proved).
//
// What v scales (the same loop as apply_margin(base, k, v)):
//   disturbance   the class:  D → v·D, L → v·L (the file's d(t) → v·d(t) is in it iff d is in (D, L))
//   manoeuvre     the reference amplitudes (the class unchanged)
//   torque_limit  u_max → v·u_max (the class unchanged)
// The other margins are `not_supported`, with the reason: the tube covers the nominal plant only
// (effectiveness, inertia), has no delayed input, and no sampled-data step (reach.md §5).
//
// Search (each step one tube): prove at the file's value v0 = 1 (not proved: `nominal_not_proved`);
// prove at the simulated edge's passing end v_s (or the scan's limit when the simulation found no
// edge); proved there: the proved edge is v_s and the tube is tried once more at the simulated
// failing end v_f; otherwise bisect [v0, v_s] (geometric midpoints) until the bracket is within
// rtol·v or max_proofs. For the disturbance margin the classes are nested (v' <= v: class(v') ⊆
// class(v)), so the proof at the edge covers every smaller scale; for manoeuvre and torque_limit
// the proofs at two values are not nested, and the edge states what its own tube proves (and that
// every value tried on the nominal side of it was proved too).
//
// Consistency (a test forbids its failure on the shipped configs): when the file's disturbance
// (scaled by v for the disturbance margin) is a member of the class, the simulated run at v is one
// solution the tube covers, so a proof at the simulated failure is a bug (`contradiction`). When it
// is not a member (a jump, a bound or a rate outside the class), both sides are still stated but
// bracket different perturbations: `comparable` is false and the reason is given.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "analysis/bisection.h"
#include "analysis/margins.h"
#include "analysis/margin_proof_params.h"
#include "analysis/reach_study.h"

namespace quadcert::analysis {

/// The tube's proved metric m̄ of loop `p` (the loop apply_margin gives) against `spec` on
/// [sim.t0, sim.t0 + sim.horizon], with `cls` the disturbance class. Never throws for a numerical
/// outcome; an input the tube refuses (e.g. a scaled pitch reference outside θ̄) is "not proved"
/// with the reason. `observer`: the bound on d − d̂ to reuse (reach_study.h; null: computed).
MarginProof prove_margin_at(const controllers::ClosedLoopParams& p, const ReachDisturbanceClass& cls,
                            const controllers::SimulationParams& sim, const MarginSpec& spec,
                            const ProvedMarginParams& pp, double v,
                            std::shared_ptr<const ObserverErrorBound> observer = nullptr);

/// The proved edge of margin k of `base` (see the file comment); `simulated` is the margin's
/// simulated edge (its passing and failing ends start the search). Throws InputError for invalid
/// `pp` only.
ProvedEdge proved_edge(const controllers::ClosedLoopParams& base, const controllers::SimulationParams& sim,
                       const MarginSpec& spec, MarginKind k, const EdgeResult& simulated, const ProvedMarginParams& pp);

/// One line: the bracket [proved, simulated] (for torque_limit [simulated, proved]) with the
/// proved side's status, e.g. "bracket [1.31 proved, 1.502 simulated]" or "proved: not_supported".
std::string bracket_text(MarginKind k, const EdgeResult& simulated, const ProvedEdge& proved);

}  // namespace quadcert::analysis
