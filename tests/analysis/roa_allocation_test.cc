// "No heap allocation per run beyond the first": operator new is counted around the
// second and later runs of one Workspace, on the cubic and on the 24-state quadrotor loop.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "analysis/roa_quadrotor.h"
#include "analysis/roa_trajectory.h"
#include "roa_test_systems.h"

// Under AddressSanitizer (scripts/sanitize.sh) operator new belongs to ASan: the counting
// replacement is left out and the tests skip.
#if defined(__SANITIZE_ADDRESS__)
#define QUADCERT_COUNT_NEW 0
#else
#define QUADCERT_COUNT_NEW 1
#endif

namespace {
std::atomic<long> g_news{0};
}

#if QUADCERT_COUNT_NEW
// GCC 12 at -O2 flags free() of a pointer from the (replaced, malloc-based) operator new once both
// are inlined (-Wmismatched-new-delete); the pair is consistent by construction.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
// Replaceable global allocation functions: count, then defer to malloc/free.
void* operator new(std::size_t n) {
  g_news.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace quadcert::analysis::roa {
namespace {

#define SKIP_UNDER_ASAN() \
  if (!QUADCERT_COUNT_NEW) GTEST_SKIP() << "AddressSanitizer owns operator new"

TEST(RoaAllocation, TheCounterCounts) {  // the replacement is in effect: the tests below are not vacuous
  SKIP_UNDER_ASAN();
  const long before = g_news.load();
  auto* v = new std::vector<double>(100);
  EXPECT_GE(g_news.load() - before, 2);  // the vector object and its buffer
  delete v;
}

TEST(RoaAllocation, CubicRunsAllocateNothingAfterTheFirst) {
  SKIP_UNDER_ASAN();
  const testing::Cubic sys;
  Workspace ws(sys);
  const TrajectoryParams p;
  double x0 = 0.5;
  ws.run(&x0, nullptr, p);  // the first run sizes the stepper's buffers
  const long before = g_news.load();
  for (double s : {0.9, -0.3, 1.5, 0.99}) {
    x0 = s;
    const TrajectoryResult r = ws.run(&x0, nullptr, p);
    ASSERT_GT(r.steps, 0);
  }
  EXPECT_EQ(g_news.load() - before, 0);
}

TEST(RoaAllocation, QuadrotorRunsAllocateNothingAfterTheFirst) {
  SKIP_UNDER_ASAN();
  controllers::ClosedLoopParams loop;
  loop.controller = controllers::ControllerKind::kFdoacm;
  loop.dhat = controllers::DisturbanceEstimate::kObserver;
  loop.disturbance.kind = model::DisturbanceKind::kTable1;
  QuadrotorRoaParams qp;
  qp.horizon = 3.0;
  const QuadrotorSystem sys(loop, false, qp);
  Workspace ws(sys);
  TrajectoryParams p;
  p.horizon = 3.0;
  p.dwell = 0.5;
  std::vector<double> s = sys.file_sample();
  ws.run(s.data(), nullptr, p);
  const long before = g_news.load();
  s[3] = 2.0;
  const TrajectoryResult a = ws.run(s.data(), nullptr, p);
  s[1] = -0.4;
  const TrajectoryResult b = ws.run(s.data(), nullptr, p);
  const long news = g_news.load() - before;
  EXPECT_GT(a.steps + b.steps, 100);  // real runs (3 s of the Table 1 disturbance each)
  EXPECT_EQ(news, 0);
}

}  // namespace
}  // namespace quadcert::analysis::roa
