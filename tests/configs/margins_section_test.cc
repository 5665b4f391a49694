// configs/margins_section.h: the margins: and motors: sections read into MarginsParams, with the
// first-failure refinement per margin (margins.resolution, margins.refine_near) and
// every problem of both sections at once.
#include "configs/margins_section.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "configs/config.h"

namespace quadcert::config {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kFile =
    "name: t\n"
    "plant: {J: [0.004, 0.004, 0.006], u_max: 0.5}\n"
    "runs: [{controller: fdoacm}]\n"
    "disturbance: {kind: zero}\n"
    "controller: {C1: 3.75, C2: 1, C3: 15, C4: 1, K1: 5, K2: 1, K3: 2, K4: 0.1, b1: 0.05, m: 99, n: 103}\n"
    "observer: {A1: 100, A2: 300, k: 100}\n"
    "initial: {x1: [0, 0, 0.3], x2: 0}\n"
    "reference: {channels: [{kind: constant, offset: 0}, {kind: constant, offset: 0}, {kind: constant, offset: 0}]}\n";

std::string problems_text(const std::string& text) {
  try {
    read_margins(parse_config(text, "m.yaml"));
  } catch (const InputError& e) {
    std::string s;
    for (const Problem& p : e.problems()) s += p.str() + "\n";
    return s;
  }
  return "";
}

TEST(MarginsSection, AbsentSectionGivesTheDefaultResolutions) {
  const MarginsConfig mc = read_margins(parse_config(kFile, "m.yaml"));
  EXPECT_EQ(mc.params.resolution, analysis::default_resolutions());
  EXPECT_EQ(mc.params.resolution[static_cast<std::size_t>(analysis::MarginKind::kInputDelay)], 5e-5);
  EXPECT_EQ(mc.params.resolution[static_cast<std::size_t>(analysis::MarginKind::kSamplingPeriod)], 1e-6);
  EXPECT_EQ(mc.params.resolution[static_cast<std::size_t>(analysis::MarginKind::kDisturbance)], 0.0);
  EXPECT_EQ(mc.params.refine_near, 0.35);
}

TEST(MarginsSection, ResolutionPerMarginAndRefineNearAreRead) {
  const MarginsConfig mc = read_margins(parse_config(
      kFile + "margins:\n  resolution: {disturbance: 0.01, input_delay: 0}\n  refine_near: 0.2\n", "m.yaml"));
  EXPECT_EQ(mc.params.resolution[static_cast<std::size_t>(analysis::MarginKind::kDisturbance)], 0.01);
  EXPECT_EQ(mc.params.resolution[static_cast<std::size_t>(analysis::MarginKind::kInputDelay)], 0.0);
  EXPECT_EQ(mc.params.resolution[static_cast<std::size_t>(analysis::MarginKind::kSamplingPeriod)], 1e-6);  // kept
  EXPECT_EQ(mc.params.refine_near, 0.2);
}

TEST(MarginsSection, EveryBadRefinementKeyIsReportedAtOnce) {
  const std::string err = problems_text(
      kFile + "margins:\n  resolution: {input_delay: -1, sampling_period: 1, gain: 0.1}\n  refine_near: 1.5\n"
              "  thresholds: {disturbance: -1}\n");
  EXPECT_THAT(err, HasSubstr("margins.resolution.input_delay = -1: must lie in [0, 0.5)"));
  EXPECT_THAT(err, HasSubstr("margins.resolution.sampling_period = 1: must lie in [0, 0.5)"));
  EXPECT_THAT(err, HasSubstr("margins.resolution.gain"));  // not a margin
  EXPECT_THAT(err, HasSubstr("margins.refine_near = 1.5"));
  EXPECT_THAT(err, HasSubstr("margins.thresholds.disturbance = -1"));
}

TEST(MarginsSection, ProvedSideTakesTheReachSectionsClassAndStartBox) {
  const MarginsConfig mc = read_margins(parse_config(
      kFile + "margins:\n  proved: true\n  proved_rtol: 0.05\n  proved_max_proofs: 4\n  evidence: proved\n"
              "  thresholds: {disturbance: 1.2}\n"
              "reach:\n  class: {D: [1, 2, 3], L: [0.1, 0.2, 0.3]}\n  start: {attitude: [0.01, 0.01, 0.01]}\n"
              "  step: 0.005\n  settle_by: 1.0\n",
      "m.yaml"));
  ASSERT_TRUE(mc.params.proved.has_value());
  EXPECT_EQ(mc.params.proved->rtol, 0.05);
  EXPECT_EQ(mc.params.proved->max_proofs, 4);
  EXPECT_EQ(mc.params.proved->reach.disturbance.D, Vec3d(1, 2, 3));
  EXPECT_EQ(mc.params.proved->reach.start_attitude, Vec3d::Constant(0.01));
  EXPECT_EQ(mc.params.proved->reach.step, 0.005);
  EXPECT_EQ(mc.evidence, "proved");
  // absent: simulated only
  const MarginsConfig plain = read_margins(parse_config(kFile, "m.yaml"));
  EXPECT_FALSE(plain.params.proved.has_value());
  EXPECT_EQ(plain.evidence, "simulated");
}

TEST(MarginsSection, EveryBadProvedKeyIsReportedAtOnce) {
  // proved without reach:, an evidence that is no choice
  const std::string no_reach = problems_text(kFile + "margins:\n  proved: true\n  evidence: sampled\n");
  EXPECT_THAT(no_reach, HasSubstr("margins.proved = true: needs a reach: section"));
  EXPECT_THAT(no_reach, HasSubstr("margins.evidence"));
  // settings of the proved side without it; evidence proved on a margin the tube cannot carry
  const std::string unused = problems_text(kFile + "margins:\n  proved_rtol: 0.1\n");
  EXPECT_THAT(unused, HasSubstr("margins.proved_rtol: is used only with margins.proved: true or margins.evidence: proved"));
  const std::string delay = problems_text(
      kFile + "margins:\n  evidence: proved\n  proved_rtol: 0\n  thresholds: {input_delay: 0.01, disturbance: 1.1}\n"
              "reach:\n  class: {D: [1, 1, 1], L: [1, 1, 1]}\n  settle_by: 1.0\n");
  EXPECT_THAT(delay, HasSubstr("margins.thresholds.input_delay: cannot have evidence proved"));
  EXPECT_THAT(delay, HasSubstr("margins.proved_rtol = 0: must be in (0, 1)"));
  EXPECT_THAT(delay, Not(HasSubstr("margins.thresholds.disturbance")));
}

}  // namespace
}  // namespace quadcert::config
