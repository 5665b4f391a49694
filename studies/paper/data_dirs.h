// Where the installed data of quadcert is: the paper's parameter files, found relative to the
// executable so that `quadcert reproduce` works from any working directory and from the
// installed prefix.
#pragma once

#include <filesystem>
#include <vector>

namespace quadcert::studies {

/// The directories searched for the paper's configs, in order: <exe>/../share/quadcert/configs
/// (the installed layout, configs/CMakeLists.txt), the source tree's configs/ (a build tree's
/// binary, while that tree exists), ./configs (the working directory).
std::vector<std::filesystem::path> paper_config_candidates();
/// The first candidate holding paper_s1.yaml, paper_s2.yaml and paper_fig3.yaml. Throws
/// InputError("--configs", ...) naming every directory searched when none does.
std::filesystem::path paper_configs_dir();

}  // namespace quadcert::studies
