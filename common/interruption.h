// Cooperative interruption of long computations (Ctrl-C from Python stops certify,
// margins and reproduce midway, with nothing half-written).
//
// A caller that can be interrupted (the Python module; the command line does not need it: its
// signal watcher exits the process, apps/interrupt.h) installs an InterruptionScope on its
// thread with a `should_stop` check. Long computations call interruption_point() at safe points
// — after every accepted integrator step of controllers::simulate and of the worst case's RK4
// adjoint, between the boxes of the interval prover, between the samples of the direct checks —
// and process_map asks interruption_requested() before each task and while it waits
// for its worker processes. Without a scope on the
// thread interruption_point() is one thread-local load and a branch.
//
// From interruption_point() the check is called at most once per `kCallsPerCheck` calls and
// once per `kCheckPeriod` of wall time, so an expensive check (taking the GIL) costs nothing measurable.
// Once it has returned true the request is sticky: every later interruption point on the thread
// throws at once, so a computation that swallowed the first Interrupted (a library that catches
// every exception in its callbacks, as Ipopt does) stops at the next point outside it.
//
// Interrupted is deliberately not a std::exception: no `catch (const std::exception&)` of the
// libraries turns it into a result, a failed run or an error message; it reaches the scope's
// owner, which catches it by type.
//
// Forked worker processes (common/process_pool.h) clear the scope of the thread they copied
// (clear_interruption_scope_in_child), so a worker never calls its parent's check.
#pragma once

#include <chrono>
#include <functional>

namespace quadcert {

/// Thrown by interruption_point() when the scope's check asked to stop (not a std::exception).
struct Interrupted {};

class InterruptionScope {
 public:
  /// Calls at most one check per this many interruption points…
  static constexpr unsigned kCallsPerCheck = 64;
  /// …and per this much wall time.
  static constexpr std::chrono::milliseconds kCheckPeriod{20};

  /// Installs `should_stop` for the calling thread until destruction (scopes nest: the inner one
  /// is active, the outer one is restored).
  explicit InterruptionScope(std::function<bool()> should_stop);
  ~InterruptionScope();
  InterruptionScope(const InterruptionScope&) = delete;
  InterruptionScope& operator=(const InterruptionScope&) = delete;

  /// True once the check has returned true (sticky).
  bool requested() const { return requested_; }

 private:
  friend void interruption_point();
  friend bool interruption_requested();
  /// Calls the check when due (counted: also only every kCallsPerCheck calls); returns requested_.
  bool poll(bool counted);

  std::function<bool()> should_stop_;
  InterruptionScope* outer_;
  unsigned calls_ = 0;
  std::chrono::steady_clock::time_point last_check_;
  bool requested_ = false;
};

namespace detail {
extern thread_local InterruptionScope* current_interruption_scope;
}

/// True when the calling thread has a scope whose check asks to stop (called now unless it was
/// called less than kCheckPeriod ago; for waiting loops, which call it rarely).
bool interruption_requested();

/// Throws Interrupted when interruption_requested(); otherwise returns. Cheap without a scope.
inline void interruption_point() {
  if (detail::current_interruption_scope == nullptr) return;
  if (detail::current_interruption_scope->poll(true)) throw Interrupted{};
}

/// In a freshly forked child: forget the parent's scope on this thread (its check belongs to the
/// parent, e.g. it takes the parent's Python GIL).
void clear_interruption_scope_in_child();

}  // namespace quadcert
