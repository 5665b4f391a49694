// configs/margins_section.h: the margins: and motors: sections read into MarginsParams, with the
// first-failure refinement per margin (margins.resolution, margins.refine_near; issue 24) and
// every problem of both sections at once.
#include "configs/margins_section.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "configs/config.h"

namespace quadcert::config {
namespace {

using ::testing::HasSubstr;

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

}  // namespace
}  // namespace quadcert::config
