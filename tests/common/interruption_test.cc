// common/interruption.h: the check is asked only under a scope, at most every kCallsPerCheck
// points; a request is sticky; scopes nest and restore; without a scope nothing throws.
#include "common/interruption.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace quadcert {
namespace {

// Calls interruption_point() until it throws or `limit` calls; returns the number of calls made.
long points_until_interrupted(long limit) {
  for (long i = 0; i < limit; ++i) {
    try {
      interruption_point();
    } catch (const Interrupted&) {
      return i + 1;
    }
  }
  return -1;
}

TEST(Interruption, WithoutAScopeNothingThrows) {
  EXPECT_EQ(points_until_interrupted(100000), -1);
  EXPECT_FALSE(interruption_requested());
}

TEST(Interruption, TheCheckIsAskedRarelyAndItsAnswerIsSticky) {
  int asked = 0;
  InterruptionScope scope([&] { return ++asked >= 2; });
  // The first kCallsPerCheck points are free; the check is then asked once per kCheckPeriod at most.
  EXPECT_EQ(points_until_interrupted(InterruptionScope::kCallsPerCheck - 1), -1);
  EXPECT_EQ(asked, 0);
  std::this_thread::sleep_for(InterruptionScope::kCheckPeriod + std::chrono::milliseconds(5));
  EXPECT_EQ(points_until_interrupted(InterruptionScope::kCallsPerCheck), -1);  // asked once: false
  EXPECT_EQ(asked, 1);
  std::this_thread::sleep_for(InterruptionScope::kCheckPeriod + std::chrono::milliseconds(5));
  // the 63 points after the last check brought the count to kCallsPerCheck − 1: the first point
  // now asks (the period has passed) and stops
  EXPECT_EQ(points_until_interrupted(10 * InterruptionScope::kCallsPerCheck), 1);
  EXPECT_EQ(asked, 2);
  EXPECT_TRUE(scope.requested());
  // sticky: the very next point throws without asking again
  EXPECT_EQ(points_until_interrupted(1), 1);
  EXPECT_TRUE(interruption_requested());
  EXPECT_EQ(asked, 2);
}

TEST(Interruption, ScopesNestAndTheOuterOneIsRestored) {
  InterruptionScope outer([] { return true; });
  {
    InterruptionScope inner([] { return false; });
    std::this_thread::sleep_for(InterruptionScope::kCheckPeriod + std::chrono::milliseconds(5));
    EXPECT_FALSE(interruption_requested());
  }
  std::this_thread::sleep_for(InterruptionScope::kCheckPeriod + std::chrono::milliseconds(5));
  EXPECT_TRUE(interruption_requested());
}

TEST(Interruption, AScopeBelongsToItsThread) {
  InterruptionScope scope([] { return true; });
  std::this_thread::sleep_for(InterruptionScope::kCheckPeriod + std::chrono::milliseconds(5));
  bool other_thread_sees_it = true;
  std::thread([&] { other_thread_sees_it = interruption_requested(); }).join();
  EXPECT_FALSE(other_thread_sees_it);
  EXPECT_TRUE(interruption_requested());
}

}  // namespace
}  // namespace quadcert
