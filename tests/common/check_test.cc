// common/check.h: QUADCERT_DEMAND is armed in every build type (this suite runs in Release, with
// -DNDEBUG, where `assert` would be compiled out), throws InternalError naming the condition, the
// reason and the place, and evaluates its condition exactly once.
#include "common/check.h"

#include <gtest/gtest.h>

#include <string>

#include "common/errors.h"

namespace quadcert {
namespace {

int demand_positive(int x) {
  QUADCERT_DEMAND(x > 0, "x is positive");
  return x;
}

TEST(Check, AHoldingConditionPassesItsValueThrough) { EXPECT_EQ(demand_positive(3), 3); }

TEST(Check, ABrokenConditionThrowsInternalErrorWithTheConditionReasonAndPlace) {
  try {
    demand_positive(-1);
    FAIL() << "QUADCERT_DEMAND did not fire";
  } catch (const InternalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("x > 0"), std::string::npos) << what;
    EXPECT_NE(what.find("(x is positive)"), std::string::npos) << what;
    EXPECT_NE(what.find("check_test.cc:16"), std::string::npos) << what;
  }
}

TEST(Check, TheConditionIsEvaluatedOnce) {
  int calls = 0;
  auto counted = [&calls] {
    ++calls;
    return true;
  };
  QUADCERT_DEMAND(counted(), "counted");
  EXPECT_EQ(calls, 1);
}

TEST(Check, ItIsNotAnInputError) {
  // A broken invariant is a bug, reported as "internal" (exit code 3), never as bad input (2).
  EXPECT_THROW(demand_positive(0), InternalError);
  try {
    demand_positive(0);
  } catch (const InputError&) {
    FAIL() << "an invariant is not user input";
  } catch (const std::logic_error&) {
  }
}

}  // namespace
}  // namespace quadcert
