// A certificate row's time bound as a curve, for the report's plot of the bound against the
// simulation: the guaranteed envelope of the Lyapunov function next to the
// simulated one.
//
// The envelope is a staircase of pairs (t_k, c_k), t_k increasing, c_k decreasing:
//   V(t) \le c_k \quad \text{for all}\ t \ge t_k,
// so V(t) <= E(t) := min{c_k : t_k <= t} (envelope_at). It is an upper bound of the TRUE V of
// every trajectory that satisfies the row's premise and starts at V(0) <= V0 — not a fit to the
// simulation:
//  - Theorem 1 (T1s.settling_comparison, comparison_bound.h): t_k is the validated upper bound of
//    the time the comparison solution of \dot v = −h_1 v − h_2 v^{ν} + Δ needs from V0 to c_k
//    (comparison lemma; the levels are reached in order and {V <= c_k} is invariant after t_k).
//    Valid when \dot V \le −h_1V − h_2V^{ν} + Δ holds along the run (premise (27)-sound, sampled
//    by T1s.direct; Δ from the run): the envelope's evidence is the row's (sampled).
//  - Theorem 2 (T2s.time_bound_levels*, theorem2_proof.h): t_k = t2_level_time(r, V0, c_k) for
//    the proved slab boundaries c_k, from \dot V_{FDO} \le −w_k proved on each slab (evidence
//    proved, on the box of the level-set proof).
// The simulated curve is ONE trajectory (the row's run), sampled, not a bound: a simulated point
// above the envelope would contradict the bound (the row then fails as refuted).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "controllers/simulation.h"
#include "proofs_numeric/certificate.h"
#include "proofs_numeric/comparison_bound.h"
#include "proofs_numeric/theorem2_proof.h"

namespace quadcert::proofs {

/// At most this many simulated samples are kept per series (decimate_max).
inline constexpr std::size_t kSeriesMaxPoints = 400;
/// Levels of the Theorem-1 envelope, geometric between V0 and the row's target.
inline constexpr int kT1EnvelopeLevels = 40;

struct BoundSeries {
  std::string check_id;  ///< the certificate row the bound belongs to (e.g. T1s.settling_comparison)
  std::string channel;   ///< the row's channel ("all", "p", "q", "r")
  std::string title;     ///< what is plotted (the run, the start)
  std::string y_label;   ///< the plotted function (V, V_FDO)
  std::string premise;   ///< what the envelope's validity rests on (the legend names it)
  /// Guaranteed envelope: V(t) <= bound_v[k] for every t >= bound_t[k] (t in s, from the run's
  /// start; bound_t increasing, bound_v decreasing; bound_v[0] = V0 at bound_t[0] = t_start).
  std::vector<double> bound_t, bound_v;
  /// The simulated V(t) of one trajectory, decimated to <= kSeriesMaxPoints samples keeping the
  /// largest V of each bucket (decimate_max), over the plotted window (series_window).
  std::vector<double> sim_t, sim_v;
  CheckEvidence evidence = CheckEvidence::kComputed;  ///< the envelope's evidence: its row's
};

/// Samples (t, v).
struct Samples {
  std::vector<double> t, v;
};

/// Max-keeping decimation: the samples (t increasing) are split into at most `max_points`
/// buckets of consecutive samples of equal count, and each bucket keeps its sample with the
/// largest v (its own t). max(v) over any bucket is kept, so no peak is lost; the result is a
/// subsequence of the input (at most max_points samples). max_points = 0: no samples.
Samples decimate_max(const std::vector<double>& t, const std::vector<double>& v, std::size_t max_points);

/// The envelope's value at t: min{bound_v[k] : bound_t[k] <= t}, +inf before bound_t[0].
double envelope_at(const BoundSeries& s, double t);

/// The window of the plot, from t_start: up to max(2·(bound_t.back() − t_start), 1.25·(the last
/// simulated time above the envelope's final level − t_start)), and at most the simulated span
/// (a contradicted bound stays visible). Returns the window's end time.
double series_window(const std::vector<double>& bound_t, const std::vector<double>& bound_v,
                     const std::vector<double>& sim_t, const std::vector<double>& sim_v, double t_start);

/// Fills bound_t/bound_v from `env` (shifted by t_start) and sim_t/sim_v from the samples in
/// [t_start, series_window(...)], decimated by decimate_max. `env` pairs are (t from the start, level).
void set_series_curves(BoundSeries& s, const std::vector<std::pair<double, double>>& env, double t_start,
                       const std::vector<double>& sim_t, const std::vector<double>& sim_v);

/// n levels geometric from hi down to lo (both included; n >= 2, 0 < lo < hi).
std::vector<double> geometric_levels(double hi, double lo, int n);

/// Theorem 1: the comparison envelope (comparison_envelope) from V0 through the geometric levels
/// V0 → target, against the simulated samples (t, V), the run starting at t_start. Empty bound when
/// V0 <= target (nothing to converge to) or the comparison is not applicable.
BoundSeries comparison_series(const ComparisonOde& ode, double V0, double target, double t_start,
                              const std::vector<double>& sim_t, const std::vector<double>& sim_v,
                              int n_levels = kT1EnvelopeLevels, const ComparisonParams& params = {});
/// The same against a closed-loop run: V = Σ_j(½e1_j² + ½e2_j²) at each record (v1_of), V0 the
/// first record's, t_start its time.
BoundSeries comparison_series(const ComparisonOde& ode, double target, const std::vector<controllers::Record>& records,
                              int n_levels = kT1EnvelopeLevels, const ComparisonParams& params = {});

/// Theorem 2: the proved level-set envelope (t2_level_envelope(r, V0)) against the simulated
/// V_FDO samples, the trajectory starting at t_start with V_FDO = V0. Empty bound when r has no
/// slabs or V0 > r.c_max.
BoundSeries t2_level_series(const T2LevelResult& r, double V0, double t_start, const std::vector<double>& sim_t,
                            const std::vector<double>& sim_v);

}  // namespace quadcert::proofs
