// `quadcert init`'s starter files: complete (they load with every certified section), free of
// warnings, and their values are the airframe's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "configs/config.h"
#include "configs/starter.h"

namespace quadcert::config {
namespace {

TEST(Starter, EveryAirframeLoadsWithoutWarnings) {
  ASSERT_GE(starter_airframes().size(), 2u);
  for (const std::string& a : starter_airframes()) {
    Config c;
    ASSERT_NO_THROW(c = parse_config(starter_config(a), a + ".yaml")) << a;
    EXPECT_TRUE(c.warnings.empty()) << a << ": " << (c.warnings.empty() ? "" : c.warnings.front().str());
    EXPECT_EQ(c.runs.size(), 2u);
  }
}

TEST(Starter, AirframeValues) {
  const Config p = parse_config(starter_config("paper"), "p.yaml");
  EXPECT_DOUBLE_EQ(p.loop.plant.J[0], 0.004021);
  EXPECT_DOUBLE_EQ(p.loop.plant.u_max[0], 0.5);
  const Config cf = parse_config(starter_config("crazyflie21"), "c.yaml");
  EXPECT_DOUBLE_EQ(cf.loop.plant.J[0], 1.395e-5);
  // the disturbance is written as a torque (N·m) and stored as J⁻¹ τ (rad/s²): one division
  // (~14.3 rad/s², round-off ~1e-15), with the starter's printed digits parsed back
  constexpr double kTorqueToAccelTol = 1e-9;
  EXPECT_NEAR(cf.loop.disturbance.constant[0], 2.0e-4 / 1.395e-5, kTorqueToAccelTol);
}

TEST(Starter, UnknownAirframeNamesTheKnownOnes) {
  try {
    starter_config("dji");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("known: paper, crazyflie21"));
  }
}

}  // namespace
}  // namespace quadcert::config
