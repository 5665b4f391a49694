// A parallel map on threads of this process, for items whose results are whole structures that
// would be costly to send through process_for's wire format (the reachable tubes of proved
// margin edges and proved ROA cells: each item is seconds to minutes of interval arithmetic).
//
//   std::vector<R> out = thread_map(n, jobs, fn);   // out[i] = fn(i), R default-constructible
//
// With jobs <= 1 (or n <= 1) the items run in order on the calling thread. Otherwise min(jobs, n)
// threads take the next index from a shared counter. The result does not depend on `jobs` as long
// as fn(i) depends on i only (the tubes use no process-wide mutable state: outward rounding is by
// std::nextafter, not by the FPU's rounding mode).
//
// Errors: the exception of the lowest failing index is rethrown after every thread has joined.
// Interruption: each worker runs under an InterruptionScope that asks the caller's flag; the caller
// polls interruption_requested() while it waits (as process_map does), so Ctrl-C from Python stops
// every worker at its next interruption point and the caller throws Interrupted.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <future>
#include <type_traits>
#include <vector>

#include "common/interruption.h"

namespace quadcert {

template <class Fn>
auto thread_map(int n, int jobs, Fn&& fn) -> std::vector<std::invoke_result_t<Fn&, int>> {
  using R = std::invoke_result_t<Fn&, int>;
  std::vector<R> out(static_cast<std::size_t>(std::max(n, 0)));
  if (n <= 0) return out;
  if (jobs <= 1 || n == 1) {
    for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = fn(i);
    return out;
  }
  std::atomic<int> next{0};
  std::atomic<bool> stop{false};
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
  std::vector<std::future<void>> workers;
  const int threads = std::min(jobs, n);
  for (int w = 0; w < threads; ++w)
    workers.push_back(std::async(std::launch::async, [&] {
      const InterruptionScope scope([&stop] { return stop.load(); });
      for (int i = next++; i < n; i = next++) {
        if (stop) return;
        try {
          out[static_cast<std::size_t>(i)] = fn(i);
        } catch (...) {
          errors[static_cast<std::size_t>(i)] = std::current_exception();
        }
      }
    }));
  for (auto& w : workers)
    while (w.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready)
      if (interruption_requested()) stop = true;
  for (auto& w : workers) w.get();
  if (stop) throw Interrupted{};
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

}  // namespace quadcert
