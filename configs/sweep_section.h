// The settings of a sweep and the `sweep:` section of a parameter file that holds them
// (every key optional; the flags of `quadcert sweep` override it, and --param replaces params):
//   sweep:
//     params:                       # PATH=SPEC, as --param (analysis/sweep_design.h)
//       - controller.C1[0]=2:8:7
//       - plant.J[2]=rel(±10%)
//     samples: 100                  # draws per grid point for the distributions
//     seed: 1
//     sampler: sobol                # sobol | random
//     what: [metrics, spec]         # metrics, spec, certificate, certificate_all, margins, worst_case
//     run: fdoacm                   # the run evaluated ("" : the first)
//     chunk: 0                      # points per chunk (0: automatic)
//     time_limit: 0                 # s per point (0: none)
//     jobs: 1                       # local worker processes
// Validated when the file is loaded (every command), like every other section: a misspelt key,
// a SPEC that does not parse or a bad value is an error of the file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/sweep_design_params.h"
#include "analysis/sweep_runner_params.h"
#include "configs/config.h"
#include "configs/fields.h"
#include "configs/schema.h"

namespace quadcert::config {

struct SweepSettings {
  /// "PATH=SPEC" per parameter (analysis/sweep_design.h).
  std::vector<std::string> params;
  long samples = 0;                 ///< draws per grid point (distributions)
  std::uint64_t seed = 1;
  analysis::sweep::Sampler sampler = analysis::sweep::Sampler::kSobol;
  /// Quantities: metrics, spec, certificate, certificate_all, margins, worst_case (studies/sweep.h).
  std::vector<std::string> what = {"metrics"};
  std::string run;                  ///< controller of the run ("": the first run)
  double time_limit = 0;            ///< per point, s (0: none)
  analysis::sweep::RunnerParams runner;  ///< chunk, jobs, checkpoint dir, resume
  /// Every problem (option names as the flags: --param, --what, --time-limit, …).
  Problems validate() const;
};

/// The quantity names `what` accepts.
const std::vector<std::string>& sweep_quantities();

/// The keys of sweep:, in the schema's order, each read into SweepSettings by the table
/// (time_limit in s; chunk and jobs into runner).
const std::vector<Field<SweepSettings>>& sweep_fields();

/// Appends the schema's section sweep (docs/CONFIG.md's order).
void add_sweep_schema(std::vector<SectionDoc>& s);

/// The `sweep:` section as settings (absent: the defaults). Throws InputError with every
/// problem, with line and column.
SweepSettings read_sweep(const Config& cfg);

}  // namespace quadcert::config
