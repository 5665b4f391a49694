// `quadcert tune` as a library call: a parameter file and its `tune:` settings in, a
// TuneResult (analysis/tune.h) and the before/after trajectories out. The method — Ipopt on the
// certificate's smooth rows (analysis/tune_problem.h), random search on the same budget, then the
// outer acceptance loop that re-certifies each candidate with proofs::certify — is stated in
// analysis/tune.h. It lives here, beside run_sweep, because it parses candidate files.
#pragma once

#include <string>

#include "analysis/tune.h"
#include "configs/config.h"
#include "reports/html/tune_html.h"

namespace quadcert::studies {

struct TuneResult {
  analysis::TuneResult result;
  reports::TuneTrajectories trajectories;  ///< the file's first run, before and after
};

/// Tunes `cfg`'s gains with `params` (validated; configs/tune_section.h read_tune). Throws
/// InputError for bad input (a free path that is not in the file); numerical trouble of one
/// start or candidate is a row of the result. The accepted tuned.yaml text is certified by
/// proofs::certify, the same call `quadcert certify` makes.
TuneResult run_tune(const config::Config& cfg, const analysis::TuneParams& params);

}  // namespace quadcert::studies
