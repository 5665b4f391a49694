// Plausibility warnings: implausible airframe inputs warn, the paper's scenarios do not.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "configs/config.h"
#include "configs/plausibility.h"

namespace quadcert::config {
namespace {

using ::testing::HasSubstr;

std::string all_of(const Problems& ps) {
  std::string s;
  for (const Problem& p : ps) s += p.str() + "\n";
  return s;
}

Config paper_s2() { return load_config(std::string(QUADCERT_SOURCE_DIR) + "/configs/paper_s2.yaml"); }

TEST(Plausibility, PaperScenariosHaveNoWarnings) {
  EXPECT_TRUE(paper_s2().warnings.empty()) << all_of(paper_s2().warnings);
  const Config s1 = load_config(std::string(QUADCERT_SOURCE_DIR) + "/configs/paper_s1.yaml");
  EXPECT_TRUE(s1.warnings.empty()) << all_of(s1.warnings);
}

TEST(Plausibility, InertiaAndLimitsOutsideRealMultirotors) {
  Config c = paper_s2();
  c.loop.plant.J = Vec3d(11, 11, 21);  // J = [11, 11, 21] kg·m², a user's airframe (peak |u|/u_max = 95,682)
  c.loop.plant.u_max = Vec3d(0.5, 0.5, 1e-4);
  const std::string s = all_of(plausibility_warnings(c));
  EXPECT_THAT(s, HasSubstr("plant.J[0] = 11: outside 1e-05 … 1 kg·m²"));
  EXPECT_THAT(s, HasSubstr("plant.J[2] = 21"));
  EXPECT_THAT(s, HasSubstr("plant.u_max[2] = 1e-04: outside 0.001 … 50 N·m"));
  for (const Problem& p : plausibility_warnings(c)) EXPECT_NE(p.field, "plant.u_max[0]") << p.str();  // 0.5 is plausible
}

TEST(Plausibility, DisturbanceTorqueAboveTheLimit) {
  Config c = paper_s2();  // Table 1: |d_p| reaches 8 rad/s² (6 + 2), J_x·8 = 0.032 N·m
  c.loop.plant.u_max = Vec3d(0.03, 0.5, 0.5);
  const std::string s = all_of(plausibility_warnings(c));
  EXPECT_THAT(s, HasSubstr("disturbance (channel p) = J·max|d| = 0.0321"));
  EXPECT_THAT(s, HasSubstr("exceeds plant.u_max[0] = 0.03 N·m: no controller can reject it"));
  c.loop.plant.u_max = Vec3d(0.033, 0.5, 0.5);  // just above 0.004021·8 = 0.032168
  EXPECT_TRUE(plausibility_warnings(c).empty()) << all_of(plausibility_warnings(c));
}

TEST(Plausibility, ReferenceNearTheEulerSingularity) {
  Config c = paper_s2();  // θd = 0.32 sin(1.3t) + 0.5: max 0.82 rad, far from π/2
  c.loop.reference.channel[1].offset = 1.0;  // max 1.32 > π/2 − 0.3 = 1.2708
  const std::string s = all_of(plausibility_warnings(c));
  EXPECT_THAT(s, HasSubstr("reference.channels[1] = max |θd| = 1.3199"));
  EXPECT_THAT(s, HasSubstr("within 0.3 rad of the Euler singularity"));
}

// Input mistakes that would pass silently: a roll step to 20 rad (degrees by mistake), an
// initial roll of 10 rad and J given as [Jz, Jx, Jy] for a quad-X each warn; in range they do not.
TEST(Plausibility, AnglesThatReadLikeDegrees) {
  Config c = paper_s2();
  c.loop.reference.channel[0].offset = 20.0;  // φd ≈ 20 rad
  c.loop.initial.x1 = Vec3d(10.0, 0.0, 0.3);
  std::string s = all_of(plausibility_warnings(c));
  EXPECT_THAT(s, HasSubstr("reference.channels[0] = max |φd| = "));
  EXPECT_THAT(s, HasSubstr("above 1.5708 rad: attitudes are in radians (degrees given by mistake?)"));
  EXPECT_THAT(s, HasSubstr("initial.x1[0] = 10 rad: |φ(0)| above 1.5708 rad"));
  c = paper_s2();
  c.loop.reference.channel[2].offset = 7.0;  // ψd beyond one turn
  s = all_of(plausibility_warnings(c));
  EXPECT_THAT(s, HasSubstr("reference.channels[2] = max |ψd| = "));
  EXPECT_THAT(s, HasSubstr("above 6.2832 rad"));
  c.loop.reference.channel[2].offset = 6.0 - std::abs(c.loop.reference.channel[2].amplitude);  // max |ψd| = 6 < 2π
  c.loop.initial.x1 = Vec3d(1.5, 0.0, -6.0);
  EXPECT_TRUE(plausibility_warnings(c).empty()) << all_of(plausibility_warnings(c));
}

TEST(Plausibility, YawInertiaBelowRollOrPitchIsAskedAbout) {
  Config c = paper_s2();
  c.loop.plant.J = Vec3d(0.029, 0.0155, 0.0155);  // an F450 with J given as [Jz, Jx, Jy]
  const std::string s = all_of(plausibility_warnings(c));
  EXPECT_THAT(s, HasSubstr("plant.J = [0.029, 0.0155, 0.0155]: J[2] (yaw, Jz) is not the largest moment"));
  c.loop.plant.J = Vec3d(0.0155, 0.0155, 0.029);  // the right order
  EXPECT_TRUE(plausibility_warnings(c).empty()) << all_of(plausibility_warnings(c));
}

}  // namespace
}  // namespace quadcert::config
