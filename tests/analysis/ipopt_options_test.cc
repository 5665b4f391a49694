// analysis/ipopt_options.h: user Ipopt options are checked against Ipopt's own registry as user
// input (every problem, field `<prefix>.ipopt.<name>`, nothing printed), and every return status
// has a name and a distinct sentence.
#include "analysis/ipopt_options.h"

#include <gtest/gtest.h>

#include <iterator>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace quadcert::analysis {
namespace {

// Every configured Ipopt option is user input, checked against Ipopt's own registry before any
// run, for both methods (slp used to ignore them: a misspelt option was accepted), and nothing is
// printed while checking (Ipopt's "Tried to set Option" went to stdout).
TEST(IpoptOptions, EachBadOptionIsOneProblemWithItsRuleAndNothingIsPrinted) {
  const std::vector<std::pair<std::string, std::pair<std::string, std::string>>> bad = {
      {"is not an Ipopt option", {"no_such_option", "3"}},
      {"must be a finite number", {"mu_init", "abc"}},
      {"must be a number in (0, +inf)", {"mu_init", "-1"}},
      {"must be one of: monotone, adaptive", {"mu_strategy", "fast"}},
      {"must be an integer", {"max_soc", "1.5"}},
      {"is an Ipopt output option", {"print_level", "5"}},
      {"is an Ipopt output option", {"output_file", "ipopt.log"}},
      {"is set by worst_case.max_iter", {"max_iter", "5"}},
      {"must be mumps", {"linear_solver", "ma27"}},
      {"must be limited-memory", {"hessian_approximation", "exact"}},
  };
  for (const auto& [rule, kv] : bad) {
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
    const Problems ps = validate_ipopt_options({kv});
    EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
    ASSERT_EQ(ps.size(), 1u) << kv.first;
    EXPECT_EQ(ps[0].field, "worst_case.ipopt." + kv.first);
    EXPECT_EQ(ps[0].value, kv.second);
    EXPECT_NE(ps[0].rule.find(rule), std::string::npos) << ps[0].rule;
  }
  // Accepted: each with the type Ipopt registered (an integer text for a numeric option is a number).
  EXPECT_TRUE(validate_ipopt_options({{"mu_init", "0.01"}, {"mu_strategy", "monotone"}, {"max_soc", "2"},
                                      {"max_cpu_time", "1"}, {"linear_solver", "mumps"}})
                  .empty());
}

TEST(IpoptOptions, EveryProblemAtOnceUnderTheCallersPrefix) {
  const Problems ps = validate_ipopt_options(
      {{"mu_init", "0.01"}, {"no_such_option", "1"}, {"mu_strategy", "fast"}, {"max_iter", "3"}}, "tune");
  ASSERT_EQ(ps.size(), 3u);  // the good mu_init is not among them
  EXPECT_EQ(ps[0].field, "tune.ipopt.no_such_option");
  EXPECT_EQ(ps[1].field, "tune.ipopt.mu_strategy");
  EXPECT_EQ(ps[2].field, "tune.ipopt.max_iter");
  EXPECT_TRUE(validate_ipopt_options({}).empty());
}

TEST(IpoptOptions, EveryIpoptReturnStatusHasADistinctSentence) {
  const int all[] = {0, 1, 2, 3, 4, 5, 6, -1, -2, -3, -4, -10, -11, -12, -13, -100, -101, -102, -199};
  std::set<std::string> names, sentences;
  for (int s : all) {
    const std::string n = ipopt_status_name(s), m = ipopt_status_message(s);
    EXPECT_EQ(n.find("Unknown"), std::string::npos) << s;
    EXPECT_EQ(m.find("undocumented"), std::string::npos) << s;
    EXPECT_EQ(m.back(), '.') << m;
    names.insert(n);
    sentences.insert(m);
  }
  EXPECT_EQ(names.size(), std::size(all));
  EXPECT_EQ(sentences.size(), std::size(all));
  EXPECT_TRUE(ipopt_status_succeeded(0));
  EXPECT_TRUE(ipopt_status_succeeded(1));
  EXPECT_FALSE(ipopt_status_succeeded(-1));
  EXPECT_FALSE(ipopt_status_succeeded(-4));
  EXPECT_EQ(ipopt_status_name(-4), "Maximum_CpuTime_Exceeded");
}

}  // namespace
}  // namespace quadcert::analysis
