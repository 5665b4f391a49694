// The `certify:` section of a parameter file (configs/paper_s2.yaml shows every key), read into
// proofs::CertifyParams. Each key is stated once, in the field tables below (configs/fields.h):
// they drive read_certify and the schema of the section (add_certify_schema, docs/CONFIG.md).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "configs/fields.h"
#include "configs/schema.h"
#include "proofs_numeric/certify_params.h"

namespace quadcert::config {

/// certify: the policy, Δ's run, the Theorem-1/2 constants (d31, d32 of Lemma 3, θ of Lemma 4,
/// θ̄, the P11 search of (35), the T2s targets); `box`, `direct`, `t1_proof` are sub-sections
/// (documented here, read by read_certify from their own tables).
const std::vector<Field<proofs::CertifyParams>>& certify_fields();
/// certify.t1_proof: margin η (1), box budget and bisection depth of the interval proof of the
/// sound Theorem-1 premise (proofs_numeric/theorem1_proof.h).
const std::vector<Field<proofs::T1ProofParams>>& certify_t1_proof_fields();
/// certify.box: the half-widths of the sets the direct checks search — φ, θ, ψ (rad), e2 (11)
/// (rad/s), λ1 (13) (rad), λ2 (15) (rad/s), z1 (32) (rad/s), z2 (33) (rad/s²).
const std::vector<Field<proofs::CertifyParams>>& certify_box_fields();
/// certify.direct: the falsifier's budget — samples, Ipopt starts and iterations, seed, tolerance
/// (all dimensionless).
const std::vector<Field<proofs::DirectCheckParams>>& certify_direct_fields();

/// Reads `node` (the raw `certify:` section; null: every default). Throws InputError with every
/// problem (unknown keys with suggestions, types, ranges).
proofs::CertifyParams read_certify(const YAML::Node& node, const std::string& source);

/// Appends the sections certify, certify.t1_proof, certify.box and certify.direct of the schema
/// (docs/CONFIG.md), their keys from the tables above.
void add_certify_schema(std::vector<SectionDoc>& s);

}  // namespace quadcert::config
