// The settings of the sweep runner (analysis/sweep_runner.h): chunks, workers, checkpointing.
// Data only, so that the config layer (`sweep.chunk`, `sweep.jobs`) can carry them.
#pragma once

#include <string>

#include "common/errors.h"

namespace quadcert::analysis::sweep {

struct RunnerParams {
  /// Points per chunk (0: automatic — about 16 chunks per worker, at most 64 points, so that the last
  /// chunks of a run, when some workers are already idle, are short).
  long chunk_size = 0;
  /// Local worker processes (ignored under MPI: one process per rank).
  int jobs = 1;
  /// Directory of the chunk files ("" : no checkpointing).
  std::string checkpoint_dir;
  /// Identifies the sweep (a hash of the file, design and quantities) in every chunk file.
  std::string key;
  /// Reuse the matching chunk files of `checkpoint_dir`.
  bool resume = false;
  Problems validate() const;
};

}  // namespace quadcert::analysis::sweep
