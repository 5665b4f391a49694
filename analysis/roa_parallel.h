// A small deterministic parallel-for over std::thread (ANALYSIS.md §D: samples "run on all cores").
//
// Task i writes only its own result slot, and each worker owns its scratch, so the results do not
// depend on the number of workers or on scheduling. Tasks must not call Ipopt (not thread-safe).
// The lead may later move callers onto analysis/process_pool.h (process_map); until then this is
// local to the ROA files.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace quadcert::analysis::roa {

/// Calls task(i, worker) for every i in [0, n) on `jobs` threads (jobs <= 1: on this thread);
/// `worker` ∈ [0, jobs) names the caller's scratch. Indices are handed out in chunks of `chunk`
/// from an atomic counter. The first exception thrown by a task is rethrown after all threads end.
template <class Task>
void parallel_for(int n, int jobs, Task&& task, int chunk = 64) {
  jobs = std::max(1, std::min(jobs, n));
  if (jobs == 1) {
    for (int i = 0; i < n; ++i) task(i, 0);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto body = [&](int worker) {
    try {
      for (;;) {
        const int start = next.fetch_add(chunk);
        if (start >= n) return;
        const int end = std::min(n, start + chunk);
        for (int i = start; i < end; ++i) task(i, worker);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next.store(n);
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(jobs - 1));
  for (int w = 1; w < jobs; ++w) threads.emplace_back(body, w);
  body(0);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace quadcert::analysis::roa
