// The data of the proved side of a margin's bracket (analysis/margin_proof.h): the settings of
// the search and its result. Data only, so that analysis/margins_params.h and the config layer can
// carry them (proved_margin_unsupported too: the config layer refuses margins.evidence: proved for a
// margin the tube cannot carry).
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/reach_study_params.h"
#include "common/errors.h"

namespace quadcert::analysis {

enum class MarginKind;  // analysis/margins_params.h (which includes this header)

/// Whether the tube can carry margin k, and if not, why ("" when it can).
std::string proved_margin_unsupported(MarginKind k);

struct ProvedMarginParams {
  /// The tube's class, start box, step and settings (its band, settle_by, horizon, t0 and attack
  /// are replaced: the spec is the margins' spec, the horizon the simulation's).
  ReachStudyParams reach;
  double rtol = 1e-2;   ///< bisection stops when the bracket is within rtol·v, 1
  int max_proofs = 10;  ///< tubes per margin (the nominal one included)
  /// Threads over the margins' proved edges (common/thread_map.h); 0: MarginsParams::jobs. The
  /// result does not depend on it.
  int jobs = 0;
  /// Every problem; the search's fields as margins.proved_rtol, margins.proved_max_proofs.
  Problems validate(std::string_view prefix = "margins") const;
};

/// One tube of the search.
struct MarginProof {
  double value = 0.0;  ///< v
  bool proved = false;
  double metric = std::numeric_limits<double>::infinity();  ///< m̄(v) (inf: the tube stopped)
  std::string why;     ///< why not proved ("" when proved)
  double seconds = 0.0;
};

/// How the proved edge's search ended.
enum class ProvedEdgeStatus {
  kFound,             ///< bisected to within rtol (or max_proofs)
  kAtSimulated,       ///< proved at the simulated passing end
  kBeyondSimulated,   ///< proved at the simulated failure; the file's disturbance is outside the class
  kContradiction,     ///< the same with the file's disturbance inside the class: a bug
  kNominalNotProved,  ///< the file's own value is not proved
  kNotSupported,      ///< the tube cannot carry the margin
  kNoSimulatedEdge,   ///< the simulated side has no passing value to start from
};
/// "found", "at_simulated", "beyond_simulated", "contradiction", "nominal_not_proved",
/// "not_supported", "no_simulated_edge" (the names in margins.json).
std::string_view to_string(ProvedEdgeStatus s);
/// Whether the search ended with a proved edge a row may use as its value (evidence proved):
/// found, at_simulated, beyond_simulated, no_simulated_edge.
bool decided(ProvedEdgeStatus s);

struct ProvedEdge {
  ProvedEdgeStatus status = ProvedEdgeStatus::kNotSupported;
  std::string message;
  double edge = std::numeric_limits<double>::quiet_NaN();         ///< the proved v (NaN: none)
  double not_proved = std::numeric_limits<double>::quiet_NaN();   ///< nearest v beyond it not proved
  bool comparable = false;   ///< the file's (scaled) disturbance is a member of the class
  std::string class_note;    ///< why it is or is not a member
  std::vector<MarginProof> proofs;  ///< in the order run
  double seconds = 0.0;
};

}  // namespace quadcert::analysis
