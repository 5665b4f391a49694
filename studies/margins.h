// The files of a margins run, as `quadcert margins --out DIR` and `quadcert reproduce`
// write them: margins.json (the saturation profile, every margin with value, bracket, tolerance,
// simulations, status, the spec, provenance; with motors the attainable moment set),
// scans/<margin>.csv (every evaluation: value, metric, pass, phase), edges/<margin>.csv (the
// trajectory at the passing end of each bracket, every 10th output row) and, with motors,
// torque_distance.csv.
#pragma once

#include <map>
#include <string>

#include "analysis/margins.h"
#include "configs/config.h"
#include "configs/margins_section.h"

namespace quadcert::studies {

struct MarginsResult {
  std::map<std::string, std::string> files;  ///< relative name → text
  analysis::MarginsResult result;
  double wall_s = 0;        ///< saturation profile + margins, measured (also margins.json's wall_s)
  std::string summary;      ///< one line per margin (name, status, value, unit) for stderr
};

/// Runs the saturation profile, the margins of `mc` (mc.controller: "" = the first run) and, with
/// mc.motors, the attainable moment set on the file's loop, and renders every file. Throws
/// InputError / NumericalError as analysis::compute_margins does.
MarginsResult run_margins(const config::Config& cfg, const config::MarginsConfig& mc);

}  // namespace quadcert::studies
