// A shared library for LD_PRELOAD that does what OpenBLAS's pthread build does when it is loaded:
// it starts a thread from a constructor — before main() — with SIGINT and SIGTERM unblocked, so
// that the kernel may deliver a process-directed signal to it (docs/ROBUSTNESS.md, "Interrupts").
// Used by tests/apps/cli_test.cc (Cli.SigtermWithAThreadStartedBeforeMain).
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

namespace {

void* idle(void*) {
  for (;;) ::pause();  // an idle pool thread (woken only by signals)
  return nullptr;
}

__attribute__((constructor)) void start_thread_before_main() {
  sigset_t none;
  sigemptyset(&none);
  pthread_sigmask(SIG_SETMASK, &none, nullptr);
  for (int i = 0; i < 4; ++i) {  // OpenBLAS starts one per core; several make the unlucky delivery likely
    pthread_t t;
    if (pthread_create(&t, nullptr, idle, nullptr) == 0) pthread_detach(t);
  }
}

}  // namespace
