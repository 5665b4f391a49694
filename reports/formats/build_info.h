// What build wrote an output: the tool's version and the git revision it was built from.
#pragma once

#include <string>

namespace quadcert::reports {

/// The project version (CMake's PROJECT_VERSION), e.g. "0.1.0".
std::string tool_version();
/// `git rev-parse --short HEAD` of the source tree at configure time ("unknown" outside a git
/// tree; a commit after the last configure is not seen until CMake runs again).
std::string git_revision();

}  // namespace quadcert::reports
