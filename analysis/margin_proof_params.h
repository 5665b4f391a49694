// The data of the proved side of a margin's bracket (analysis/margin_proof.h): the settings of
// the search and its result. Data only, so that analysis/margins.h can carry them.
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/reach_study.h"

namespace quadcert::analysis {

struct ProvedMarginParams {
  /// The tube's class, start box, step and settings (its band, settle_by, horizon, t0 and attack
  /// are replaced: the spec is the margins' spec, the horizon the simulation's).
  ReachStudyParams reach;
  double rtol = 1e-2;   ///< bisection stops when the bracket is within rtol·v, 1
  int max_proofs = 10;  ///< tubes per margin (the nominal one included)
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

struct ProvedEdge {
  /// "found" (bisected), "at_simulated" (proved at the simulated passing end), "beyond_simulated"
  /// (proved at the simulated failure; the file's disturbance is outside the class),
  /// "contradiction" (the same, with the file's disturbance inside the class: a bug),
  /// "nominal_not_proved", "not_supported" (the tube cannot carry the margin), "no_simulated_edge"
  /// (the simulated side has no passing value to start from).
  std::string status;
  std::string message;
  double edge = std::numeric_limits<double>::quiet_NaN();         ///< the proved v (NaN: none)
  double not_proved = std::numeric_limits<double>::quiet_NaN();   ///< nearest v beyond it not proved
  bool comparable = false;   ///< the file's (scaled) disturbance is a member of the class
  std::string class_note;    ///< why it is or is not a member
  std::vector<MarginProof> proofs;  ///< in the order run
  double seconds = 0.0;
};

}  // namespace quadcert::analysis
