// common/thread_map.h: the same results in index order for every `jobs`, the exception of the
// lowest failing index after every thread has joined, and Interrupted from the caller's scope.
#include "common/thread_map.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>

namespace quadcert::analysis {
namespace {

TEST(ThreadMap, ResultsAreInIndexOrderForEveryJobs) {
  const auto square = [](int i) { return static_cast<long>(i) * i; };
  const std::vector<long> one = thread_map(100, 1, square);
  for (int jobs : {2, 3, 8, 200}) {
    EXPECT_EQ(thread_map(100, jobs, square), one) << jobs;
  }
  EXPECT_TRUE(thread_map(0, 4, square).empty());
  EXPECT_EQ(one[99], 99L * 99L);
}

TEST(ThreadMap, EveryItemRunsOnceAndOnSeveralThreads) {
  std::atomic<int> calls{0};
  const auto ids = thread_map(16, 4, [&](int) {
    ++calls;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // long enough for the others to start
    return std::hash<std::thread::id>{}(std::this_thread::get_id());
  });
  EXPECT_EQ(calls.load(), 16);
  std::size_t distinct = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    bool seen = false;
    for (std::size_t k = 0; k < i; ++k) seen |= ids[k] == ids[i];
    distinct += !seen;
  }
  EXPECT_GT(distinct, 1u);
}

TEST(ThreadMap, TheLowestFailingIndexIsRethrownAfterAllJoin) {
  std::atomic<int> done{0};
  try {
    thread_map(20, 3, [&](int i) {
      if (i == 7 || i == 13) throw std::runtime_error("item " + std::to_string(i));
      ++done;
      return i;
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "item 7");
  }
  EXPECT_EQ(done.load(), 18);  // the other items all ran
}

TEST(ThreadMap, AnInterruptionOfTheCallerStopsTheWorkers) {
  std::atomic<bool> stop{false};
  const InterruptionScope scope([&stop] { return stop.load(); });
  std::atomic<int> started{0};
  EXPECT_THROW(thread_map(1000, 2,
                          [&](int) {
                            if (++started == 4) stop = true;  // the caller's check now asks to stop
                            for (int k = 0; k < 200; ++k) {
                              interruption_point();
                              std::this_thread::sleep_for(std::chrono::microseconds(200));
                            }
                            return 0;
                          }),
               Interrupted);
  EXPECT_LT(started.load(), 1000);
}

}  // namespace
}  // namespace quadcert::analysis
