// The direct-check maximiser on functions with known maxima, including a planted violation.
#include "proofs_numeric/direct_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace quadcert::proofs {
namespace {

Box unit(int n) {
  Box b;
  for (int i = 0; i < n; ++i) {
    b.names.push_back("y" + std::to_string(i));
    b.lo.push_back(-1);
    b.hi.push_back(1);
  }
  return b;
}

TEST(DirectCheck, FindsAPlantedViolation) {
  // f = 1e-3 − Σ(y_i − 0.3)²: positive only in a ball of radius 0.032 around (0.3, 0.3, 0.3),
  // which 200 random samples of [−1, 1]³ almost never hit; Ipopt must climb to it.
  // Ipopt stops at a KKT error of 1e-10 (direct_check.cc): f is then within ~1e-10 of its maximum
  constexpr double kIpoptMaximumTol = 1e-8;
  // f >= 1e-3 − 1e-8 already puts each coordinate within sqrt(1e-8) = 1e-4 of 0.3
  constexpr double kArgmaxTol = 1e-3;
  const auto f = [](const std::vector<double>& y) {
    double s = 0;
    for (double v : y) s += (v - 0.3) * (v - 0.3);
    return 1e-3 - s;
  };
  DirectCheckParams p;
  p.samples = 200;
  p.starts = 3;
  const DirectCheckResult r = maximise_violation(f, unit(3), p);
  EXPECT_EQ(r.status, DirectStatus::kViolated) << r.message;
  EXPECT_NEAR(r.worst, 1e-3, kIpoptMaximumTol);
  ASSERT_EQ(r.argmax.size(), 3u);  // a point of [−1, 1]³, so the loop below checks something
  for (double v : r.argmax) EXPECT_NEAR(v, 0.3, kArgmaxTol);
  EXPECT_LT(r.worst_sampled, r.worst);
}

// Ipopt's Initialize() reads ./ipopt.opt when there is one: a file left in the user's working
// directory must not change a certificate. With the file's max_iter 0 obeyed, no start would
// climb to the planted violation (the samples almost never hit it).
TEST(DirectCheck, AnIpoptOptFileInTheWorkingDirectoryIsIgnored) {
  namespace fs = std::filesystem;
  const auto f = [](const std::vector<double>& y) {
    double s = 0;
    for (double v : y) s += (v - 0.3) * (v - 0.3);
    return 1e-3 - s;
  };
  DirectCheckParams p;
  p.samples = 200;
  p.starts = 3;
  const DirectCheckResult clean = maximise_violation(f, unit(3), p);
  const fs::path here = fs::current_path();
  const fs::path dir = fs::temp_directory_path() / ("quadcert_ipopt_opt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "ipopt.opt") << "max_iter 0\nprint_level 12\n";
  fs::current_path(dir);
  const DirectCheckResult with_file = maximise_violation(f, unit(3), p);
  fs::current_path(here);
  fs::remove_all(dir);
  EXPECT_EQ(with_file.status, DirectStatus::kViolated) << with_file.message;
  EXPECT_EQ(with_file.worst, clean.worst);
  EXPECT_EQ(with_file.argmax, clean.argmax);
  EXPECT_EQ(with_file.message, clean.message);
}

TEST(DirectCheck, ConvergedMaximumIsConfirmedByARestart) {
  // The planted case above: Ipopt converges, and a restart from its maximum stays there.
  const auto f = [](const std::vector<double>& y) {
    double s = 0;
    for (double v : y) s += (v - 0.3) * (v - 0.3);
    return 1e-3 - s;
  };
  DirectCheckParams p;
  p.samples = 200;
  p.starts = 2;
  const DirectCheckResult r = maximise_violation(f, unit(3), p);
  EXPECT_TRUE(r.agreed) << r.message;
  EXPECT_GT(r.ipopt_runs, p.starts) << "the confirming restart counts as a run";
  EXPECT_NE(r.message.find("two runs agree"), std::string::npos) << r.message;
}

TEST(DirectCheck, StoppedStartsAreReportedAndRestartsGetCloser) {
  // Rosenbrock's valley, shifted: max f = −0.01 at (1, 1) (a known maximum). Two Ipopt iterations
  // per run cannot reach it: with no restarts the maximum must be reported NOT CONFIRMED with the
  // count of unconverged runs (as when every start of a falsifier stops at the iteration limit);
  // restarting from the best point gets strictly closer to the true maximum.
  const auto f = [](const std::vector<double>& y) {
    return -0.01 - (1 - y[0]) * (1 - y[0]) - 100 * (y[1] - y[0] * y[0]) * (y[1] - y[0] * y[0]);
  };
  Box b = unit(2);
  b.lo = {-2, -2};
  b.hi = {2, 2};
  DirectCheckParams p;
  p.samples = 300;
  p.starts = 3;
  p.max_iter = 2;
  p.restarts = 0;
  const DirectCheckResult r0 = maximise_violation(f, b, p);
  EXPECT_FALSE(r0.agreed);
  EXPECT_EQ(r0.ipopt_unconverged, 3) << r0.message;
  EXPECT_NE(r0.message.find("NOT CONFIRMED"), std::string::npos) << r0.message;
  EXPECT_NE(r0.message.find("3 of 3 runs stopped unconverged"), std::string::npos) << r0.message;
  p.restarts = 40;
  const DirectCheckResult r1 = maximise_violation(f, b, p);
  EXPECT_GT(r1.worst, r0.worst) << r1.message;
  EXPECT_LE(r1.worst, -0.01 + 1e-12) << "never above the true maximum";
  EXPECT_EQ(r1.status, DirectStatus::kHolds);
}

TEST(DirectCheck, HoldsWhenTheMaximumIsZero) {
  const auto f = [](const std::vector<double>& y) { return -(y[0] * y[0]) - std::abs(y[1]); };
  DirectCheckParams p;
  p.samples = 500;
  p.starts = 2;
  const DirectCheckResult r = maximise_violation(f, unit(2), p);
  EXPECT_EQ(r.status, DirectStatus::kHolds);
  EXPECT_LE(r.worst, 0.0);
}

TEST(DirectCheck, RespectsTheConstraintAndBounds) {
  // max y0 + y1 on [−1, 1]² with y0² + y1² <= 0.5: at (0.5, 0.5), value 1.
  const auto f = [](const std::vector<double>& y) { return y[0] + y[1]; };
  const auto g = [](const std::vector<double>& y) { return 0.5 - y[0] * y[0] - y[1] * y[1]; };
  DirectCheckParams p;
  p.samples = 300;
  p.starts = 2;
  const DirectCheckResult r = maximise_violation(f, unit(2), p, g);
  // Ipopt's tol 1e-10 on an interior-point iterate kept just inside g >= 0: the maximum's shortfall
  // is far below this
  constexpr double kIpoptConstrainedTol = 1e-6;
  EXPECT_NEAR(r.worst, 1.0, kIpoptConstrainedTol);
  EXPECT_GE(g(r.argmax), -1e-9);
}

TEST(DirectCheck, NonFiniteIsANumericalFailureAndEmptyConstraintIsVacuous) {
  DirectCheckParams p;
  p.samples = 50;
  p.starts = 1;
  const auto nan = [](const std::vector<double>&) { return std::nan(""); };
  EXPECT_EQ(maximise_violation(nan, unit(1), p).status, DirectStatus::kNumericalFailure);
  const auto f = [](const std::vector<double>& y) { return y[0]; };
  const auto never = [](const std::vector<double>&) { return -1.0; };
  EXPECT_EQ(maximise_violation(f, unit(1), p, never).status, DirectStatus::kVacuous);
}

TEST(DirectCheck, EveryIpoptStartFailingIsANumericalFailure) {
  // Finite at the random samples, NaN everywhere Ipopt evaluates afterwards: every start ends in
  // an error status, so the check is a numerical failure (certify exits 3), not "holds".
  int calls = 0;
  const auto f = [&calls](const std::vector<double>& y) { return ++calls <= 100 ? -y[0] * y[0] : std::nan(""); };
  DirectCheckParams p;
  p.samples = 100;
  p.starts = 2;
  const DirectCheckResult r = maximise_violation(f, unit(2), p);
  EXPECT_EQ(r.status, DirectStatus::kNumericalFailure) << r.message;
  EXPECT_EQ(r.ipopt_failures, r.ipopt_runs);
  EXPECT_NE(r.message.find("every Ipopt start failed"), std::string::npos) << r.message;
}

TEST(DirectCheck, BadBoxIsAnInputError) {
  Box b = unit(1);
  b.lo[0] = 2;
  DirectCheckParams p;
  EXPECT_THROW(maximise_violation([](const std::vector<double>&) { return 0.0; }, b, p), InputError);
  EXPECT_EQ(ipopt_status_text(-13), "invalid number (NaN/Inf) detected");
}

}  // namespace
}  // namespace quadcert::proofs
