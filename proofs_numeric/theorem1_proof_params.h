// The settings of the interval proof of the sound Theorem-1 premise (proofs_numeric/theorem1_proof.h):
// the proof margin η and the budget. Data only, so that the config layer (`certify.t1_proof`) can
// carry them.
#pragma once

#include <string_view>

#include "common/errors.h"

namespace quadcert::proofs {

struct T1ProofParams {
  double eta = 0.01;              ///< proof margin η ∈ (0, 0.5): the proved premise has h1ᵖ = (1 − 1.5η)h1ˢ, 1
  long max_boxes = 4000000;        ///< budget per channel: boxes evaluated, 1
  int max_depth = 60;             ///< bisections of one box before it is left undecided, 1
  Problems validate(std::string_view prefix) const;
};

}  // namespace quadcert::proofs
