// User Ipopt options as data (analysis/ipopt_options.h checks them against Ipopt's registry).
// Data only, so that the config layer (`worst_case.ipopt`) can carry them.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace quadcert::analysis {

/// User Ipopt options, name → value text, in the order given.
using IpoptOptions = std::vector<std::pair<std::string, std::string>>;

}  // namespace quadcert::analysis
