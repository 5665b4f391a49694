// Runs the points of a sweep in chunks, on the local cores (common/process_pool.h)
// or on MPI ranks, with checkpointing, so that the rows come out identical — byte for byte, in
// point order — whatever the number of workers or ranks, and a killed run can be resumed.
//
// Points: a PointFn turns point i into its CSV row (no newline); it must depend on i only and
// must not throw for a point that fails (the caller turns failures into rows). Points are split
// into contiguous chunks of `chunk_size`.
//
// Checkpointing: with a checkpoint directory, every finished chunk is written there atomically
// (a temporary file renamed into place) as chunk_<k>.csv — first line
//   # quadcert sweep chunk <k> points <a> <b> key <key>
// then its rows, then "# end". `resume` reuses every chunk file whose header matches (same key,
// same range) and whose end line is present, and computes only the others; a file that does not
// match is an InputError (another sweep's checkpoint), never silently mixed in.
//
// Local: the pending chunks are mapped over `jobs` forked workers (process_map), each writing its
// chunk file when it finishes it. MPI (run under mpirun with more than one rank): rank 0 hands out
// chunks dynamically — every worker rank keeps two chunks assigned so that it never waits for
// the next — computes chunks itself between servicing the others (checking for messages between
// its points) and writes the chunk files as results arrive; the other ranks only compute.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "common/errors.h"
#include "analysis/sweep_runner_params.h"

namespace quadcert::analysis::sweep {

using PointFn = std::function<std::string(long i)>;

struct RunnerResult {
  std::vector<std::string> rows;  ///< one per point, in point order (on rank 0; empty on the others)
  long chunks = 0;                ///< chunks of the design
  long resumed_chunks = 0;        ///< of which read back from the checkpoint
  long computed_points = 0;       ///< points computed by this run (all ranks)
  int ranks = 1;                  ///< MPI ranks (1: local)
  bool root = true;               ///< this process writes the results (rank 0, or local)
};

/// The chunk size run_points uses for n points on `workers` workers.
long auto_chunk_size(long n, int workers);

/// Runs every point, locally or — when mpi_world_size() > 1 — on the MPI ranks.
RunnerResult run_points(long n, const PointFn& fn, const RunnerParams& p);

/// The number of MPI ranks this process was started with (1 without mpirun or without MPI
/// support in the build). Initialises MPI on first call when started by mpirun.
int mpi_world_size();
/// This process's MPI rank (0 without mpirun).
int mpi_rank();
/// Whether this build has MPI support.
bool mpi_available();

// ---- shared by the local and the MPI runner ----------------------------------------------------
namespace detail {
std::string chunk_file_name(long k);
/// The text of chunk k (header, rows, end line).
std::string chunk_text(long k, long a, long b, const std::string& key, const std::vector<std::string>& rows);
/// Writes chunk k atomically into dir.
void write_chunk(const std::string& dir, long k, const std::string& text);
/// Reads chunk k of dir if present and matching; throws InputError for a foreign or corrupt file.
bool read_chunk(const std::string& dir, long k, long a, long b, const std::string& key, std::vector<std::string>& rows);
/// The rows of points [a, b).
std::vector<std::string> compute_chunk(long a, long b, const PointFn& fn);
/// MPI implementation (sweep_mpi.cc); only called when mpi_world_size() > 1.
RunnerResult run_points_mpi(long n, const PointFn& fn, const RunnerParams& p);
}  // namespace detail

}  // namespace quadcert::analysis::sweep
