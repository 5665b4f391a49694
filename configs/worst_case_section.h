// The `worst_case:` section of a parameter file (configs/paper_s2.yaml shows every key).
#pragma once

#include <string>

#include "analysis/worst_case.h"
#include "configs/config.h"

namespace quadcert::config {

struct WorstCaseConfig {
  /// The run (controller) searched: "" = the first run of the file.
  std::string controller;
  /// Every setting of the search (horizon defaults to simulation.horizon).
  analysis::WorstCaseParams params;
};

/// Reads and validates cfg.worst_case (absent: all defaults). Throws InputError with every
/// problem, with line and column.
WorstCaseConfig read_worst_case(const Config& cfg);

}  // namespace quadcert::config
