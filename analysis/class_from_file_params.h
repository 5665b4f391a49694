// Where each field of the worst-case class comes from (analysis/class_from_file.h): given by a key
// of the parameter file, or derived from its disturbance. Data only, so that the config layer can
// carry it.
#pragma once

#include <string>

namespace quadcert::analysis {

/// Where each field of the class searched comes from: "derived from disturbance", the key that set
/// it (e.g. "worst_case.class.D", "--knots") or "default". As input (WorstCaseParams::class_given):
/// "" = not given (derive D, rate and the step group; knots keeps its default).
struct ClassSources {
  std::string knots, D, rate, steps, step_height, step_times;
  bool any_step_key() const { return !steps.empty() || !step_height.empty() || !step_times.empty(); }
};

}  // namespace quadcert::analysis
