// analysis/worst_case_nlp.h: one Ipopt start of the worst-case search (run_ipopt_start). The start checks every
// Set*Value itself (belt and braces behind validate_ipopt_options) and ends with a clear status.
#include "analysis/worst_case_nlp.h"

#include <gtest/gtest.h>

#include "analysis/adjoint.h"
#include "analysis/worst_case.h"

namespace quadcert::analysis {
namespace {

controllers::ClosedLoopParams fdoacm() {
  controllers::ClosedLoopParams p;
  p.controller = controllers::ControllerKind::kFdoacm;
  p.dhat = controllers::DisturbanceEstimate::kObserver;
  return p;
}

// The start itself still checks every Set*Value (belt and braces) and says so in words.
TEST(WorstCaseNlp, ARejectedOptionEndsTheStartWithAClearStatus) {
  WorstCaseParams p;
  p.disturbance_class.knots = 8;
  p.horizon = 3.0;
  p.dt = 2e-3;
  p.objective.kind = ObjectiveKind::kIse;
  p.objective.after = 1.0;
  const long m = steps_per_interval(p.horizon, p.disturbance_class.knots, p.dt);
  const DisturbanceClass cls(p.disturbance_class, p.t0, p.horizon,
                             p.horizon / (p.disturbance_class.knots - 1.0) / static_cast<double>(m));
  Rk4Adjoint adj(fdoacm(), cls, p.objective);
  ::testing::internal::CaptureStdout();
  const StartResult r = run_ipopt_start(adj, Eigen::VectorXd::Zero(cls.size()), 2, 1e-6, 0, "test", {{"no_such_option", "3"}});
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, "Invalid_Option");
  EXPECT_NE(r.status_message.find("no_such_option=3 (is not an Ipopt option"), std::string::npos) << r.status_message;
}

}  // namespace
}  // namespace quadcert::analysis
