// common/process_pool.h: results in index order and identical for jobs 1, 2, 3 (and more jobs
// than tasks); a task that throws and a worker that crashes both surface as NumericalError
// naming the task index (the lowest failing one, whatever `jobs` is); no worker is left behind.
#include "common/process_pool.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cmath>
#include <stdexcept>

#include "common/wire.h"
#include "common/errors.h"
#include "common/interruption.h"

namespace quadcert::analysis {
namespace {

using ::testing::HasSubstr;

// A task whose result depends on its index only: a few doubles, a vector and a string, with
// values (sin of the index) whose every bit must survive the trip through the pipe.
std::string payload(int i) {
  wire::Writer w;
  w.l(i);
  w.d(std::sin(static_cast<double>(i)) * 1e-7);
  std::vector<double> v(static_cast<std::size_t>(i % 5), 1.0 / (i + 3));
  w.vec(v);
  w.s(std::string(static_cast<std::size_t>(i % 7), static_cast<char>('a' + i % 26)));
  return w.buf;
}

TEST(ProcessPool, ResultsInIndexOrderAndIdenticalForAnyJobs) {
  const int n = 23;
  const auto serial = process_map(n, 1, payload);
  ASSERT_EQ(serial.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    wire::Reader rd{serial[static_cast<std::size_t>(i)]};
    EXPECT_EQ(rd.l(), i);
    EXPECT_EQ(rd.d(), std::sin(static_cast<double>(i)) * 1e-7);  // bit-exact, not approximately
    EXPECT_EQ(rd.vec().size(), static_cast<std::size_t>(i % 5));
    EXPECT_EQ(rd.s().size(), static_cast<std::size_t>(i % 7));
    EXPECT_TRUE(rd.done());
  }
  for (int jobs : {2, 3, 64}) EXPECT_EQ(process_map(n, jobs, payload), serial) << "jobs " << jobs;
}

TEST(ProcessPool, LargeResultsDoNotDeadlock) {
  // 3 workers each writing ~1 MB, far more than a pipe buffer (64 kB): the parent must drain all
  // pipes as data arrives.
  auto big = [](int i) { return std::string(1 << 20, static_cast<char>('A' + i)); };
  const auto r = process_map(6, 3, big);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(r[static_cast<std::size_t>(i)], big(i));
}

TEST(ProcessPool, ZeroTasks) {
  EXPECT_TRUE(process_map(0, 4, payload).empty());
}

TEST(ProcessPool, ThrowingTaskIsANumericalErrorNamingItsIndex) {
  auto task = [](int i) -> std::string {
    if (i == 4 || i == 9) throw std::runtime_error("bad index " + std::to_string(i));
    return payload(i);
  };
  for (int jobs : {1, 2, 3}) {
    try {
      process_map(12, jobs, task);
      ADD_FAILURE() << "no exception with jobs " << jobs;
    } catch (const NumericalError& e) {
      EXPECT_THAT(e.what(), HasSubstr("task 4 failed: bad index 4")) << "jobs " << jobs;  // the lowest failing index
    }
  }
}

TEST(ProcessPool, CrashingWorkerIsANumericalErrorNamingTheTask) {
  const pid_t parent = ::getpid();
  auto task = [parent](int i) -> std::string {
    if (i == 5 && ::getpid() != parent) ::kill(::getpid(), SIGKILL);  // crash only inside a worker
    return payload(i);
  };
  for (int jobs : {2, 3}) {
    try {
      process_map(10, jobs, task);
      ADD_FAILURE() << "no exception with jobs " << jobs;
    } catch (const NumericalError& e) {
      EXPECT_THAT(e.what(), HasSubstr("task 5 failed")) << e.what();
      EXPECT_THAT(e.what(), HasSubstr("killed by signal " + std::to_string(SIGKILL))) << e.what();
    }
    // every worker was reaped: this process has no child left
    errno = 0;
    EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);
    EXPECT_EQ(errno, ECHILD);
  }
}

TEST(ProcessPool, ChunkBoundsCoverEveryItemOnce) {
  for (long n : {0L, 1L, 7L, 100L})
    for (int chunks : {1, 3, 8}) {
      long next = 0;
      for (int c = 0; c < chunks; ++c) {
        const auto [a, b] = chunk_bounds(n, chunks, c);
        EXPECT_EQ(a, next);
        EXPECT_LE(a, b);
        next = b;
      }
      EXPECT_EQ(next, n);
    }
}

TEST(Wire, TruncatedInputThrows) {
  wire::Writer w;
  w.vec(std::vector<double>{1.0, 2.0, 3.0});
  const std::string cut = w.buf.substr(0, w.buf.size() - 1);
  wire::Reader rd{cut};
  EXPECT_THROW(rd.vec(), NumericalError);
}

// common/interruption.h: under a scope that asks to stop, a parallel map whose tasks would run for
// ten minutes returns within seconds by throwing Interrupted, and leaves no worker behind; the
// serial path stops before the next task.
TEST(ProcessPool, AnInterruptionScopeStopsTheWaitAndReapsTheWorkers) {
  const auto t0 = std::chrono::steady_clock::now();
  bool stop = false;
  InterruptionScope scope([&] {
    stop = stop || std::chrono::steady_clock::now() - t0 > std::chrono::milliseconds(200);
    return stop;
  });
  auto sleepy = [](int) -> std::string {
    ::sleep(600);
    return "late";
  };
  EXPECT_THROW(process_map(4, 2, sleepy), Interrupted);
  // Bound far below the tasks' 600 s: the wait asks the scope every 50 ms.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0);
  errno = 0;
  EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
  int ran = 0;
  EXPECT_THROW(process_map(3, 1, [&](int) { return std::to_string(++ran); }), Interrupted);  // sticky request
  EXPECT_EQ(ran, 0);
}

TEST(ProcessPool, WorkersDoNotInheritTheParentsScope) {
  // The parent's check must never run in a worker: it would (in Python) take the parent's GIL.
  const pid_t parent = ::getpid();
  InterruptionScope scope([parent] {
    if (::getpid() != parent) ::_exit(42);  // a worker calling it dies, and the map fails
    return false;
  });
  auto busy = [](int i) {  // long enough (100 ms) for an inherited scope's check to fall due
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(100)) interruption_point();
    return std::to_string(i);
  };
  const auto r = process_map(4, 2, busy);
  EXPECT_EQ(r[3], "3");
}

}  // namespace
}  // namespace quadcert::analysis
