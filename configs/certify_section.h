// The `certify:` section of a parameter file (configs/paper_s2.yaml shows every key), read into
// proofs::CertifyParams.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "proofs_numeric/certify.h"

namespace quadcert::config {

/// Reads `node` (the raw `certify:` section; null: every default). Throws InputError with every
/// problem (unknown keys with suggestions, types, ranges).
proofs::CertifyParams read_certify(const YAML::Node& node, const std::string& source);

}  // namespace quadcert::config
