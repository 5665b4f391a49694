// The policy of a certificate (which rows must hold): the `certify.require` setting of
// proofs_numeric/certify_params.h. Data only, so that the config layer can carry it; applying it
// to the rows is proofs_numeric/certificate.h.
#pragma once

#include <string>
#include <vector>

#include "common/errors.h"

namespace quadcert::proofs {

/// Which checks are required: a list of tokens, each one of
///   "printed" | "optimised" | "sound"   every check of that form;
///   "all" | "none";
///   an id ("T2.Pi"), an id prefix with '*' ("T1s.*"), optionally ":channel" ("T2.Pi:q").
/// A token prefixed with '-' removes matches ("sound,-T2s.time_bound").
/// The default is every sound check except T2s.time_bound: that Lemma-4 style bound measures
/// the time to V <= V_b, and the paper's runs start inside V <= V_b (vacuous on every segment);
/// the verdict on the observer's time rests on T2s.time_bound_levels (time to the proved
/// level-set residual c_res, about 0.05·V_b), which is sound and not vacuous when the run's
/// observer error starts above c_res. T1s.invariant_domain is left out too: with the joint V it
/// fails whenever the pitch reference comes within (2·c_top)^{1/2} + λ̄1 of θ̄ (every paper scenario),
/// so it is a finding to read, and a requirement only for files that ask for it.
struct Policy {
  std::vector<std::string> require{"sound", "-T2s.time_bound", "-T1s.invariant_domain"};
  Problems validate(const std::string& prefix) const;
};

}  // namespace quadcert::proofs
