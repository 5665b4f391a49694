// A pool of forked worker processes that maps a task over 0..n−1 (the one parallel
// component every analysis uses — worst case, ROA, margins, sweeps).
//
// Why processes, not threads: Ipopt 3.11's MUMPS (Debian 12) is not thread-safe; forked
// processes are. Each task returns its result as a byte string (common/wire.h encodes numbers
// bit-exactly), so the parent sees exactly what the worker computed.
//
// Contract:
//  - results come back in index order, and each depends only on its index (the task must not
//    depend on which process runs it or on the tasks run before it in that process), so the
//    output is identical for every `jobs`;
//  - with jobs ≤ 1 (or n ≤ 1) the tasks run in the calling process, in order; with jobs > 1 in
//    min(jobs, n) forked workers, worker w taking tasks w, w + W, w + 2W, … (W workers);
//  - a task that throws, or a worker that dies (crash, kill), makes process_map throw
//    NumericalError naming the lowest such task index; with jobs > 1 every worker is reaped
//    first, so no zombie and no orphan is left behind;
//  - workers die with their parent (PR_SET_PDEATHSIG = SIGKILL) and inherit its signal mask: under
//    the `quadcert` command SIGINT/SIGTERM stay blocked in them and are handled by the parent's
//    watcher thread (apps/interrupt.h), which exits and so takes the workers down with it;
//  - call it while no other thread of the process runs work that the child would need (fork()
//    copies only the calling thread).
//  - interruption (common/interruption.h): with an InterruptionScope on the calling thread, the
//    serial path calls interruption_point() before each task and the parallel wait asks the scope
//    every 50 ms; on a request the workers are killed and reaped and Interrupted is thrown. The
//    workers run without the parent's scope.
// Give each worker several cheap tasks by chunking: chunk_bounds() splits n items into `chunks`
// contiguous ranges, one task per range.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace quadcert {

/// Runs task(0..n−1) and returns the results in index order (see the contract above).
std::vector<std::string> process_map(int n, int jobs, const std::function<std::string(int)>& task);

/// The half-open range [a, b) of chunk c of n items split into `chunks` near-equal contiguous
/// chunks: a = ⌊n c / chunks⌋, b = ⌊n (c+1) / chunks⌋.
inline std::pair<long, long> chunk_bounds(long n, int chunks, int c) {
  return {n * c / chunks, n * (c + 1) / chunks};
}

}  // namespace quadcert
