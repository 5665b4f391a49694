// A parallel for-loop on common/process_pool.h's forked workers, for analyses whose items write
// their results into arrays the caller owns (ROA samples, cell maps, margin edges): the
// one reusable component that every parallel analysis uses.
//
//   process_for(n, jobs, run, encode, decode)
//
// runs run(i) for every i in [0, n). With jobs <= 1 (or n <= 1) it runs them in order in this
// process and never calls encode/decode. Otherwise the items are split into contiguous chunks
// (chunk_bounds), the chunks are mapped over min(jobs, chunks) forked workers by process_map, and
// in the worker each run(i) is followed by encode(i, writer), which writes item i's results (from
// the worker's copy of the caller's arrays) to the byte string that travels back; the parent then
// calls decode(i, reader) for every i in index order to store them in its own arrays. Doubles
// travel as their 8 bytes (common/wire.h), so the arrays end up bit-identical for every `jobs`
// as long as run(i) depends on i only (not on the items run before it in the same process).
//
// Errors: with jobs <= 1 an exception of run(i) propagates unchanged; with jobs > 1 a throwing
// item or a dying worker makes process_map throw NumericalError naming the chunk. Callers that
// must turn per-item failures into results catch them inside run(i).
#pragma once

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "common/process_pool.h"
#include "common/wire.h"
#include "common/errors.h"

namespace quadcert {

/// Chunks handed to each worker by default: enough for the slow items (a diverging ROA sample
/// runs to its horizon) to even out under process_map's static interleaved assignment.
inline constexpr int kChunksPerWorker = 16;

/// `max_chunks` caps the number of chunks (0: jobs · kChunksPerWorker; n: one item per task, for
/// items that are whole simulations).
template <class Run, class Encode, class Decode>
void process_for(long n, int jobs, Run&& run, Encode&& encode, Decode&& decode, long max_chunks = 0) {
  if (n <= 0) return;
  if (jobs <= 1 || n == 1) {
    for (long i = 0; i < n; ++i) run(i);
    return;
  }
  if (max_chunks <= 0) max_chunks = static_cast<long>(jobs) * kChunksPerWorker;
  const int chunks = static_cast<int>(std::min(n, max_chunks));
  const std::vector<std::string> out = process_map(chunks, jobs, [&](int c) {
    const auto [a, b] = chunk_bounds(n, chunks, c);
    wire::Writer w;
    for (long i = a; i < b; ++i) {
      run(i);
      encode(i, w);
    }
    return std::move(w.buf);
  });
  for (int c = 0; c < chunks; ++c) {
    const auto [a, b] = chunk_bounds(n, chunks, c);
    wire::Reader r{out[static_cast<std::size_t>(c)]};
    for (long i = a; i < b; ++i) decode(i, r);
    if (!r.done()) throw NumericalError("a worker process returned more data than its chunk's items (a bug)");
  }
}

}  // namespace quadcert
