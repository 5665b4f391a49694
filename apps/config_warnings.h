// Printing a loaded parameter file's plausibility warnings (configs/plausibility.h) on stderr.
#pragma once

#include <ostream>

#include "configs/config.h"

namespace quadcert::apps {

/// One line per warning: "warning: field = value: rule (line L)".
void print_warnings(const config::Config& cfg, std::ostream& err);

}  // namespace quadcert::apps
