// Control status of a run (analysis/control_status.h) on known records. A loop that loses control
// (a disturbance torque above u_max tumbles the vehicle) is simulated end to end in
// tests/apps/cli_test.cc (Cli.SimulateStatesALostControlAndExits1UnlessAllowed) and python/tests.
#include "analysis/control_status.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>


namespace quadcert::analysis {
namespace {

using ::testing::HasSubstr;

controllers::Record at(double t, const Vec3d& x1, const Vec3d& x1d) {
  controllers::Record r{};
  r.t = t;
  r.x1 = x1;
  r.x1d = x1d;
  return r;
}

TEST(ControlStatus, TheLastRecordDecidesAndTheFirstLossIsDated) {
  const RunMetrics m{};
  const double band = 0.01;
  std::vector<controllers::Record> rec{at(0, Vec3d(0.3, 0, 0), Vec3d::Zero()), at(1, Vec3d(0.005, 0, 0), Vec3d::Zero())};
  EXPECT_EQ(control_status(rec, m, band).kind, ControlStatus::Kind::kTracking);
  EXPECT_EQ(control_status(rec, m, band).message, "");
  rec.push_back(at(2, Vec3d(0, 0, 1.0), Vec3d(0, 0, 0.2)));  // yaw 0.8 rad off: outside the band, not lost
  ControlStatus s = control_status(rec, m, band);
  EXPECT_EQ(s.kind, ControlStatus::Kind::kNotSettled);
  EXPECT_THAT(s.message, HasSubstr("the yaw error is 0.8 rad at t = 2 s"));
  EXPECT_LT(s.first_lost, 0);
  rec.push_back(at(3, Vec3d(-2.0, 0, 0.2), Vec3d::Zero()));  // roll 2 rad off: beyond π/2
  rec.push_back(at(4, Vec3d(29.0, 0, 0.2), Vec3d::Zero()));
  s = control_status(rec, m, band);
  EXPECT_EQ(s.kind, ControlStatus::Kind::kLostControl);
  EXPECT_DOUBLE_EQ(s.first_lost, 3.0);
  EXPECT_DOUBLE_EQ(s.final_error[0], 29.0);
  EXPECT_THAT(s.message, HasSubstr("lost control: the roll error is 29 rad at t = 4 s"));
  // π/2 itself is not beyond π/2
  rec = {at(0, Vec3d(kLostControlError, 0, 0), Vec3d::Zero())};
  EXPECT_EQ(control_status(rec, m, band).kind, ControlStatus::Kind::kNotSettled);
  EXPECT_EQ(control_status({}, m, band).kind, ControlStatus::Kind::kTracking);
}

}  // namespace
}  // namespace quadcert::analysis
