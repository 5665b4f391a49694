// SIGINT/SIGTERM handling for the `quadcert` command (docs/ROBUSTNESS.md, "Interrupts").
//
// install() blocks SIGINT and SIGTERM in the calling thread (call it first thing in main(), so
// every thread quadcert starts inherits the mask), installs a handler that writes the signal's
// number to a pipe, and starts one watcher thread — the only one of quadcert's own with the two
// signals unblocked — that reads the pipe. The handler, not sigwait(), is what makes this work on
// every machine: a library may start threads before main() (OpenBLAS's pthread build does, from
// its shared-library constructor) with the signals unblocked, and the kernel may deliver a
// process-directed SIGTERM to one of them; the handler runs there and the pipe still reaches the
// watcher. On a signal the watcher — an ordinary thread, so it is
// not limited to async-signal-safe calls — removes every staged output temporary
// (reports::abandon_all_staged(), which also stops any later write or commit), prints what the
// run did not finish on stderr, and ends the process with exit code 130.
//
// Child processes inherit a blocked signal mask across exec: a command that starts one must
// unblock SIGINT/SIGTERM in the child (posix_spawnattr_setsigmask). A forked worker (no exec)
// keeps them blocked and is killed when its parent exits (pthread_atfork + PR_SET_PDEATHSIG),
// so no worker outlives an interrupted command.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace quadcert::apps::interrupt {

/// Installs the handling. `argc/argv` describe the task in the message ("quadcert simulate …").
void install(int argc, char** argv);

/// Sets what the run is doing now (e.g. "worst-case search, run fdoacm, restart 3/8"); shown
/// as the unfinished work when interrupted. Thread-safe.
void set_stage(std::string_view what);

/// RAII: set_stage(what) for a scope, restoring the previous stage at its end.
class Stage {
 public:
  explicit Stage(std::string_view what);
  ~Stage();
  Stage(const Stage&) = delete;
  Stage& operator=(const Stage&) = delete;

 private:
  std::string previous_;
};

/// The message the watcher prints for `signal` (for tests; no side effects besides reading).
std::string message(int signal, const std::vector<std::string>& removed, const std::vector<std::string>& committed);

}  // namespace quadcert::apps::interrupt
