#include "common/process_pool.h"

#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>

#include "common/errors.h"
#include "common/interruption.h"

namespace quadcert {
namespace {

/// How often a wait for the workers asks an interruption scope, ms.
constexpr int kInterruptPollMs = 50;

bool write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// The worker's life: tasks k, k + w, …; each framed as tag (1 ok, 0 threw) + length + bytes.
[[noreturn]] void run_worker(int k, int w, int n, int fd, pid_t parent, const std::function<std::string(int)>& task) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);  // the parent died before prctl: nobody to report to
  clear_interruption_scope_in_child();    // the parent's check (e.g. Python's GIL) is not ours
  for (int i = k; i < n; i += w) {
    std::string r;
    char tag = 1;
    try {
      r = task(i);
    } catch (const std::exception& e) {
      tag = 0;
      r = e.what();
    } catch (...) {
      tag = 0;
      r = "a non-standard exception";
    }
    const std::uint64_t len = r.size();
    if (!write_all(fd, &tag, 1) || !write_all(fd, reinterpret_cast<const char*>(&len), sizeof len) ||
        !write_all(fd, r.data(), r.size()))
      ::_exit(2);
  }
  ::close(fd);
  ::_exit(0);
}

std::string exit_text(int wstatus) {
  if (WIFSIGNALED(wstatus)) {
    const int s = WTERMSIG(wstatus);
    const char* name = ::strsignal(s);
    return "was killed by signal " + std::to_string(s) + (name ? std::string(" (") + name + ")" : std::string());
  }
  if (WIFEXITED(wstatus)) return "exited with status " + std::to_string(WEXITSTATUS(wstatus));
  return "stopped abnormally";
}

}  // namespace

std::vector<std::string> process_map(int n, int jobs, const std::function<std::string(int)>& task) {
  std::vector<std::string> out(static_cast<std::size_t>(std::max(n, 0)));
  const int w = std::min(jobs, n);
  if (w <= 1) {
    for (int i = 0; i < n; ++i) {
      if (interruption_requested()) throw Interrupted{};  // not interruption_point(): tasks are few, each is asked
      try {
        out[static_cast<std::size_t>(i)] = task(i);
      } catch (const std::exception& e) {
        throw NumericalError("task " + std::to_string(i) + " failed: " + e.what());
      }
    }
    return out;
  }
  std::fflush(nullptr);  // nothing buffered is written twice by the children
  const pid_t parent = ::getpid();
  std::vector<int> fds;
  std::vector<pid_t> pids;
  std::string spawn_failure;
  for (int k = 0; k < w; ++k) {
    int p[2];
    if (::pipe(p) != 0) {
      spawn_failure = std::string("pipe() failed: ") + std::strerror(errno);
      break;
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
      spawn_failure = std::string("fork() failed: ") + std::strerror(errno);
      ::close(p[0]);
      ::close(p[1]);
      break;
    }
    if (pid == 0) {
      ::close(p[0]);
      for (int fd : fds) ::close(fd);  // the earlier workers' read ends
      run_worker(k, w, n, p[1], parent, task);
    }
    ::close(p[1]);
    fds.push_back(p[0]);
    pids.push_back(pid);
  }
  if (!spawn_failure.empty()) {  // kill the workers already started, reap them, report
    for (std::size_t k = 0; k < pids.size(); ++k) {
      ::kill(pids[k], SIGKILL);
      ::close(fds[k]);
      int st = 0;
      while (::waitpid(pids[k], &st, 0) < 0 && errno == EINTR) {
      }
    }
    throw NumericalError(spawn_failure);
  }
  // Read every worker's pipe as data arrives (poll), so that no worker blocks on a full pipe
  // while the parent waits on another.
  const int started = static_cast<int>(fds.size());
  std::vector<std::string> data(static_cast<std::size_t>(started));
  std::vector<pollfd> pfd(static_cast<std::size_t>(started));
  for (int k = 0; k < started; ++k) pfd[static_cast<std::size_t>(k)] = {fds[static_cast<std::size_t>(k)], POLLIN, 0};
  int open = started;
  std::string poll_failure;
  char buf[65536];
  // With an interruption scope on this thread (common/interruption.h) the wait wakes every
  // kInterruptPollMs to ask it; on a request every worker is killed and reaped, and Interrupted
  // is thrown (nothing of the tasks is returned).
  const bool interruptible = detail::current_interruption_scope != nullptr;
  bool interrupted = false;
  while (open > 0) {
    const int r = ::poll(pfd.data(), pfd.size(), interruptible ? kInterruptPollMs : -1);
    if (interruptible && interruption_requested()) {
      interrupted = true;
      break;
    }
    if (r < 0) {
      if (errno == EINTR) continue;
      poll_failure = std::string("poll() failed: ") + std::strerror(errno);
      break;
    }
    for (int k = 0; k < started; ++k) {
      pollfd& q = pfd[static_cast<std::size_t>(k)];
      if (q.fd < 0 || q.revents == 0) continue;
      const ssize_t got = ::read(q.fd, buf, sizeof buf);
      if (got < 0 && errno == EINTR) continue;
      if (got > 0) {
        data[static_cast<std::size_t>(k)].append(buf, static_cast<std::size_t>(got));
      } else {
        ::close(q.fd);
        q.fd = -1;
        --open;
      }
    }
  }
  for (const pollfd& q : pfd)
    if (q.fd >= 0) ::close(q.fd);
  std::vector<int> wstatus(static_cast<std::size_t>(started), 0);
  for (int k = 0; k < started; ++k) {
    if (!poll_failure.empty() || interrupted) ::kill(pids[static_cast<std::size_t>(k)], SIGKILL);
    while (::waitpid(pids[static_cast<std::size_t>(k)], &wstatus[static_cast<std::size_t>(k)], 0) < 0 && errno == EINTR) {
    }
  }
  if (interrupted) throw Interrupted{};
  if (!poll_failure.empty()) throw NumericalError(poll_failure);
  // Decode; report the lowest failed task index (the same one the serial path stops at).
  int failed = std::numeric_limits<int>::max();
  std::string failure;
  auto fail = [&](int i, std::string why) {
    if (i < failed) {
      failed = i;
      failure = std::move(why);
    }
  };
  for (int k = 0; k < w; ++k) {
    const std::string& d = data[static_cast<std::size_t>(k)];
    std::size_t pos = 0;
    for (int i = k; i < n; i += w) {
      std::uint64_t len = 0;
      if (pos + 1 + sizeof len > d.size()) {
        fail(i, "task " + std::to_string(i) + " failed: worker process " + std::to_string(k) + " " +
                    exit_text(wstatus[static_cast<std::size_t>(k)]) + " before finishing it");
        break;
      }
      const char tag = d[pos];
      std::memcpy(&len, d.data() + pos + 1, sizeof len);
      pos += 1 + sizeof len;
      if (len > d.size() - pos) {
        fail(i, "task " + std::to_string(i) + " failed: truncated output from worker process " + std::to_string(k) + " (" +
                    exit_text(wstatus[static_cast<std::size_t>(k)]) + ")");
        break;
      }
      std::string r = d.substr(pos, len);
      pos += len;
      if (tag == 0) fail(i, "task " + std::to_string(i) + " failed: " + r);
      out[static_cast<std::size_t>(i)] = std::move(r);
    }
  }
  if (!failure.empty()) throw NumericalError(failure);
  return out;
}

}  // namespace quadcert
