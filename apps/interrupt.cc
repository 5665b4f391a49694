#include "apps/interrupt.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>

#include "apps/exit_codes.h"
#include "reports/formats/output_dir.h"

namespace quadcert::apps::interrupt {
namespace {

struct State {
  std::mutex mu;
  std::string command;  // "quadcert simulate configs/paper_s2.yaml"
  std::string stage;    // what it is doing now ("" : not said)
};
State& state() {
  static State* s = new State;  // never destroyed: the watcher may use it until _exit
  return *s;
}

// The self-pipe of the handler: whichever thread the kernel picks for a process-directed signal —
// also a thread a library started before main() with SIGINT/SIGTERM unblocked (OpenBLAS's pthread
// build starts its pool from a shared-library constructor) — runs handle(), which only write(2)s
// the signal number into the pipe (async-signal-safe); the watcher thread reads it.
int g_pipe[2] = {-1, -1};

extern "C" void handle(int sig) {
  const int saved = errno;
  const unsigned char b = static_cast<unsigned char>(sig);
  [[maybe_unused]] const ssize_t n = ::write(g_pipe[1], &b, 1);
  errno = saved;
}

void watch() {
  // the one thread of quadcert's own that takes SIGINT/SIGTERM (every other inherits them blocked)
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  unsigned char b = 0;
  for (;;) {
    const ssize_t n = ::read(g_pipe[0], &b, 1);
    if (n == 1) break;
    if (n < 0 && errno == EINTR) continue;  // the handler ran on this thread
    if (n <= 0) return;                      // the pipe is gone: keep running without the watcher
  }
  const int sig = b;
  const reports::AbandonReport rep = reports::abandon_all_staged();
  const std::string text = message(sig, rep.removed, rep.committed);
  // write(2) directly: stderr's FILE lock may be held by the interrupted thread
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(STDERR_FILENO, p, left);
    if (n <= 0) break;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ::_exit(kExitInterrupted);
}

// Forked worker processes (the worst-case search's pool, analysis/worst_case.cc) inherit the
// blocked SIGINT/SIGTERM but not the watcher thread, so a signal would never end them. They
// write only to pipes, never to files, and they must not outlive the command: each one is
// killed as soon as its parent dies (PR_SET_PDEATHSIG), and keeps SIGINT/SIGTERM blocked, so
// that a Ctrl-C to the whole process group ends the parent through its watcher (exit 130 and
// the message) rather than the workers first (which the parent would report as a failure).
pid_t g_forking_parent = 0;
void before_fork() { g_forking_parent = ::getpid(); }
void in_forked_child() {
  // async-signal-safe calls only: the parent may be multithreaded
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != g_forking_parent) ::_exit(kExitInterrupted);  // the parent is already gone
}

}  // namespace

std::string message(int signal, const std::vector<std::string>& removed, const std::vector<std::string>& committed) {
  std::string command, stage;
  {
    std::lock_guard<std::mutex> lock(state().mu);
    command = state().command;
    stage = state().stage;
  }
  std::string out = "\nquadcert: interrupted by ";
  out += signal == SIGINT ? "SIGINT" : (signal == SIGTERM ? "SIGTERM" : "signal " + std::to_string(signal));
  out += ": did not finish `" + (command.empty() ? std::string("quadcert") : command) + "`";
  if (!stage.empty()) out += " (while " + stage + ")";
  out += "\n";
  if (removed.empty()) {
    out += "quadcert: no partial output file was left behind\n";
  } else {
    out += "quadcert: removed " + std::to_string(removed.size()) + " partial output file(s):";
    for (std::size_t i = 0; i < removed.size() && i < 10; ++i) out += " " + removed[i];
    if (removed.size() > 10) out += " ...";
    out += "\n";
  }
  if (committed.empty()) {
    out += "quadcert: no output of this run was completed\n";
  } else {
    out += "quadcert: " + std::to_string(committed.size()) + " output file(s) completed before the interrupt are kept:";
    for (std::size_t i = 0; i < committed.size() && i < 10; ++i) out += " " + committed[i];
    if (committed.size() > 10) out += " ...";
    out += "\n";
  }
  return out;
}

void install(int argc, char** argv) {
  {
    std::lock_guard<std::mutex> lock(state().mu);
    std::string cmd = "quadcert";
    for (int i = 1; i < argc; ++i) {
      cmd += " ";
      cmd += argv[i];
      if (cmd.size() > 300) { cmd += " ..."; break; }
    }
    state().command = cmd;
  }
  if (::pipe2(g_pipe, O_CLOEXEC) != 0) return;  // keep the default behaviour
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  // blocked in this thread and so in every thread quadcert starts; the watcher unblocks them
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) return;
  struct sigaction sa {};
  sa.sa_handler = handle;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  ::pthread_atfork(before_fork, nullptr, in_forked_child);
  std::thread(watch).detach();
}

void set_stage(std::string_view what) {
  std::lock_guard<std::mutex> lock(state().mu);
  state().stage = std::string(what);
}

Stage::Stage(std::string_view what) {
  std::lock_guard<std::mutex> lock(state().mu);
  previous_ = state().stage;
  state().stage = std::string(what);
}

Stage::~Stage() {
  std::lock_guard<std::mutex> lock(state().mu);
  state().stage = previous_;
}

}  // namespace quadcert::apps::interrupt
