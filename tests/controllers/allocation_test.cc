// The rule "no allocation inside the right-hand side or the step loop" is checked: every heap
// allocation of this test executable is counted (a replaced global operator new); a run that records nothing
// must allocate the same number of times whatever its length, i.e. nothing per step.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "controllers/simulation.h"
#include "test_loops.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// GCC 12 with -fsanitize=address (scripts/sanitize.sh) inlines these and then reports the free()
// of memory from operator new as mismatched, although this operator new does allocate it with
// malloc(): a false positive of -Wmismatched-new-delete, silenced for these definitions only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace quadcert::controllers {
namespace {

long allocations_of_run(const ClosedLoopParams& p, SimulationParams s, double horizon, long& steps) {
  s.horizon = horizon;
  s.output_dt = 0.0;  // record nothing: what remains is the integrator and the right-hand side
  const long before = g_allocations.load();
  const SimulationResult r = simulate(p, s);
  const long after = g_allocations.load();
  EXPECT_TRUE(r.ok) << r.message;
  steps = r.stats.rhs_evals;
  return after - before;
}

// A 7-s and a 10-s run (both past the disturbance switches at 2 s and 6 s, where the stepper restarts)
// differ by thousands of steps (checked) but not in their allocation count:
// the allocations are set-up (breakpoint lists, result strings), none per step or per RHS call.
TEST(Allocation, NoneInTheStepLoopOrTheRightHandSide) {
  for (const auto kind : {model::IntegratorKind::kDopri5, model::IntegratorKind::kRk4}) {
    const ClosedLoopParams p = testing::scenario2(ControllerKind::kFdoacm, DisturbanceEstimate::kObserver);
    SimulationParams s;
    s.integrator.kind = kind;
    s.integrator.dt = 1e-4;
    long evals_short = 0, evals_long = 0;
    const long a_short = allocations_of_run(p, s, 7.0, evals_short);
    const long a_long = allocations_of_run(p, s, 10.0, evals_long);
    EXPECT_GT(evals_long, evals_short + 1000) << "the runs must differ in length for the test to mean anything";
    EXPECT_EQ(a_long, a_short) << "allocations grow with the number of steps (" << evals_short << " vs "
                               << evals_long << " RHS evaluations)";
  }
}

}  // namespace
}  // namespace quadcert::controllers
