// Certification of a scenario's gains (`quadcert certify`, `quadcert reproduce`, the Python
// module): runs every check of proofs_numeric/ on the configured gains and returns the
// certificate rows. configs/certify_section.h reads these settings from a parameter file;
// reports/formats/certificate_json.h writes the rows as certificate.json:
//   {"config", "config_sha256", "version", "certified", "policy": [...],
//    "checks": [{"id", "channel", "form", "value", "margin", "holds", "required", "ref", "note",
//                "latex", "vacuous", "evidence", "ratio_to_simulation"}, ...],
//    "series": [{"check_id", "channel", "title", "y_label", "premise", "evidence",
//                "bound": {"t": [...], "v": [...]}, "simulated": {"t": [...], "v": [...]}}, ...]}
// `value`/`margin` are null when not computable (the note says why). channel "all" marks the
// channel-coupled sound forms of Theorem 1 (one Lyapunov function for all three channels).
// "series" (CertifyResult::series, bound_series.h): the time-bound rows as curves for the report's
// plots — "bound" is the guaranteed staircase envelope (V(t) <= v[k] for t >= t[k], valid under
// the row's premise, with the row's evidence), "simulated" one simulated trajectory's V(t)
// (max-keeping decimation): T1s.settling_comparison (channel "all") and, per channel,
// T2s.time_bound_levels (the run's segment with the largest start) and T2s.time_bound_levels_z0
// (the constant-ḋ run with the latest entry). Older certificates have no "series".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "controllers/scenario.h"
#include "proofs_numeric/bound_series.h"
#include "proofs_numeric/certificate.h"
#include "proofs_numeric/certify_params.h"
#include "proofs_numeric/direct_check.h"
#include "proofs_numeric/theorem1.h"
#include "proofs_numeric/theorem1_proof.h"

namespace quadcert::proofs {

struct CertifyOptions {
  /// --require: replaces the policy of the file when set.
  std::optional<std::vector<std::string>> require;
  /// Overrides the number of direct-check samples (tests use fewer); <= 0: the file's.
  int samples = 0;
};

struct CertifyResult {
  std::vector<Check> checks;
  bool certified = false;
  std::string failed_summary;  ///< "T2s.direct[p] …" of the required checks that fail
  Policy policy;               ///< the policy applied (the file's or --require)
  /// Which runs the theorems were checked on, and whether one was added because the file has
  /// none of the controller the theorem is about (e.g. an NDI-only file).
  std::string runs_note;
  /// The time bounds of T1s.settling_comparison and T2s.time_bound_levels(_z0) as envelope vs
  /// simulated V(t) (bound_series.h), for the report's plots; a row that is not applicable (or
  /// has nothing to converge to) has no series. Each series' evidence is its row's.
  std::vector<BoundSeries> series;
};

/// Runs every check on the scenario's gains. Throws InputError (invalid params, a policy token
/// naming no check, an empty --require list, certify.run naming no run) and NumericalError (a simulation failed, Ipopt could
/// not run).
CertifyResult certify(const controllers::Scenario& scenario, const CertifyParams& params,
                      const CertifyOptions& opts = {});

/// Every check id certify can emit (a --require token must match one of them).
std::vector<std::string> known_check_ids();

}  // namespace quadcert::proofs
