// The Theorem-2 rows of the certificate for one channel (docs/proofs/theorem2.md), one family of
// proofs_numeric/certify.cc: A1.rate_bound; the printed form's gain rows, T2.time_bound,
// T2.time_bound_printed_eq and T2.direct; the sound form's gain rows, T2s.time_bound,
// T2s.time_bound_z0 and T2s.direct (falsifier + interval proof); the level-set rows
// T2s.residual_levels, T2s.time_bound_levels and T2s.time_bound_levels_z0 with their plots.
// t2_channel_rows() appends them in the certificate's order; its steps are public so that each is
// tested on its own (tests/proofs_numeric/certify_t2_test.cc).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "controllers/closed_loop.h"
#include "controllers/simulation.h"
#include "model/disturbance.h"
#include "proofs_numeric/bound_series.h"
#include "proofs_numeric/certificate.h"
#include "proofs_numeric/certify.h"
#include "proofs_numeric/theorem2.h"

namespace quadcert::proofs {

/// What the Theorem-2 rows of channel j take from certify(): its resolved settings and the run
/// with the observer. Non-owning: every reference outlives the call.
struct T2ChannelInputs {
  const CertifyParams& s;                            ///< certify's resolved settings
  const controllers::ClosedLoopParams& loop;         ///< the run's loop (its observer gains A1, A2, k)
  const std::vector<controllers::Record>& records;   ///< the simulated run
  const std::vector<model::DisturbanceJump>& jumps;  ///< the disturbance's jumps in the run
  /// t0, the jump times, t0 + horizon + 1: Assumption 1 holds inside each segment, s
  const std::vector<double>& cuts;
  double vartheta = 0;          ///< ϑ_j = sup |ḋ_j| between the jumps, rad/s³
  std::string disturbance_kind; ///< the file's disturbance kind (for A1.rate_bound's note)
  std::string run_note;         ///< " (trajectory: <label>)"
  int j = 0;                    ///< the channel, 0..2 (p, q, r)
};

/// One segment of the run between jumps of d: V_FDO at its start, its span, and the time (from
/// t_start) after which V_FDO <= the level to the segment's end (NaN: never), s.
struct T2Segment {
  double V0, t_start, t_end, t_in;
};
/// The segments of channel in.j with V_FDO = t2_V(a1, P11, z1, z2), z = (x2 − x̂2, d − d̂) (35).
/// A segment with fewer than two records is skipped.
std::vector<T2Segment> t2_segments(const T2ChannelInputs& in, double a1, double P11, double level);

/// A Theorem-2 time row: the bound `bound(V0)` of each segment against its simulated entry into
/// V_FDO <= level, worst over the segments. Value and margin are over the segments that start
/// outside the level (those whose convergence it certifies); a segment that takes longer than its
/// bound refutes it; every segment starting inside makes it vacuous (holds trivially); without
/// the premise (`premise` false: `premise_note` says why) or a finite level it is not applicable.
Check t2_time_row(const T2ChannelInputs& in, const std::string& id, CheckForm form, const std::string& ref,
                  bool premise, const std::string& premise_note, double a1, double P11, double level,
                  const std::function<double(double)>& bound, const std::string& latex, CheckEvidence evidence);

/// The error system (32)–(33) from z1 = 0, z2 = z2_0 simulated (t2_simulate, RK4 step 1e-5 s, up
/// to t_max) with each constant ḋ ∈ {0, ±ϑ}: the worst time after which V_FDO <= level for good.
/// The z0 time rows compare their bounds with it.
struct T2ConstantRateEntries {
  double worst = -1;            ///< s, the latest entry among the runs that entered (−1: none entered)
  bool entered_all = true;      ///< every run entered {V_FDO <= level} within t_max
  std::string per_rate;         ///< "ḋ = 0: 0.01 s, ḋ = 5: 0.02 s, …", for the row's note
  T2SimulatedRun latest;        ///< the run that never entered, else the one with the latest entry
  double latest_rate = 0;       ///< rad/s³, ḋ of `latest`
  bool latest_never_entered = false;  ///< `latest` never entered {V_FDO <= level}
};
/// `max_points` > 0 records `latest` for a plot (t2_simulate's buckets); 0 records nothing.
T2ConstantRateEntries t2_constant_rate_entries(const T2Channel& c, double P11, double z2_0, double level,
                                               double t_max, std::size_t max_points);

/// T2s.time_bound_z0: the sound bound from V0 = f·V_b (z1 = 0) against the error system (32)–(33)
/// simulated with constant ḋ ∈ {0, ±ϑ}.
Check t2s_time_bound_z0_row(const T2ChannelInputs& in, const T2Channel& c, const T2Sound& so);

/// T2.direct: the falsifier of (44) with the printed constant (derived form).
Check t2_direct_row(const T2ChannelInputs& in, const T2Channel& c, const T2Printed& pr);

/// T2s.direct: the falsifier of the sound decrease inequality on {V >= V_b}, then the interval
/// branch-and-bound on the same set; this channel's rows already in `checks` whose id is in
/// `inheritor_ids` (T2s.residual, T2s.time_bound, T2s.time_bound_z0) inherit its evidence.
/// Appends the row.
void t2s_direct_rows(const T2ChannelInputs& in, const T2Channel& c, const T2Sound& so,
                     const std::vector<std::string>& inheritor_ids, std::vector<Check>& checks);

/// The level-set rows T2s.residual_levels, T2s.time_bound_levels and T2s.time_bound_levels_z0
/// (theorem2_proof.h, theorem2.md §9), with their plots when proved.
void t2_level_rows(const T2ChannelInputs& in, const T2Channel& c, const T2Sound& so, std::vector<Check>& checks,
                   std::vector<BoundSeries>& series);

/// Every Theorem-2 row of channel in.j, appended in the certificate's order.
void t2_channel_rows(const T2ChannelInputs& in, std::vector<Check>& checks, std::vector<BoundSeries>& series);

}  // namespace quadcert::proofs
