// analysis/roa_study.h on Scenario 2's FDOACM loop, made small: the study's box result is the
// one sample_box gives for the same design (consistency between modules), each slice's
// disagreement is the fraction recomputed here from its samples and cell map, progress names
// every stage, and a sampled-data loop is refused (the flow needs continuous control).
#include "analysis/roa_study.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace quadcert::analysis::roa {
namespace {

controllers::ClosedLoopParams fdoacm() {
  controllers::ClosedLoopParams p;
  p.controller = controllers::ControllerKind::kFdoacm;
  p.dhat = controllers::DisturbanceEstimate::kObserver;
  return p;
}

QuadrotorRoaStudyParams small() {
  QuadrotorRoaStudyParams p;
  p.box_params.samples = 48;
  p.box_params.trajectory.horizon = 3.0;
  p.box_params.trajectory.dwell = 0.5;
  p.box_params.trajectory.max_step = 0.01;
  p.slice_samples = 24;
  p.system.horizon = 3.0;
  p.slices = {{"roll", "e_phi", "p", {-1.0, 1.0}, {-10.0, 10.0}}};
  p.cells.nx = 8;
  p.cells.ny = 6;
  p.cells.tau = 0.1;
  p.cells.trajectory = p.box_params.trajectory;
  return p;
}

TEST(RoaStudy, BoxIsSampleBoxAndDisagreementIsRecomputable) {
  const auto loop = fdoacm();
  const QuadrotorRoaStudyParams p = small();
  std::vector<std::string> lines;
  const QuadrotorRoaStudy st = study_quadrotor_roa(loop, p, [&](const std::string& l) { lines.push_back(l); });
  const QuadrotorSystem sys(loop, false, p.system);
  const SampledResult direct = sample_box(sys, p.lo, p.hi, p.box_params);
  ASSERT_EQ(st.box.outcome, direct.outcome);
  EXPECT_EQ(st.box.points, direct.points);
  EXPECT_EQ(st.box.counts, direct.counts);
  EXPECT_EQ(st.base, sys.file_sample());
  ASSERT_EQ(st.slices.size(), 1u);
  const SliceStudy& s = st.slices[0];
  EXPECT_EQ(s.sampled.outcome.size(), 24u);
  EXPECT_EQ(s.slice.base, st.base);
  EXPECT_EQ(s.cell_slice.base, std::vector<double>(6, 0.0));
  long disagree = 0;
  for (std::size_t i = 0; i < s.sampled.outcome.size(); ++i) {
    const double x = s.sampled.points[2 * i], y = s.sampled.points[2 * i + 1];
    const int ix = std::min(7, static_cast<int>((x + 1.0) / (2.0 / 8)));
    const int iy = std::min(5, static_cast<int>((y + 10.0) / (20.0 / 6)));
    disagree += (s.cells.scm.reaches_target[static_cast<std::size_t>(ix + 8 * iy)] != 0) !=
                (s.sampled.outcome[i] == Outcome::kConverged);
  }
  EXPECT_DOUBLE_EQ(s.disagreement, static_cast<double>(disagree) / 24.0);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("48 samples of the 6-D box"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("slice roll (e_phi x p): 24 samples, 8 x 6 cells"), std::string::npos) << lines[1];
}

TEST(RoaStudy, SampledDataLoopIsRefused) {
  auto loop = fdoacm();
  loop.sampled.enabled = true;
  EXPECT_THROW(study_quadrotor_roa(loop, small()), InputError);
}

}  // namespace
}  // namespace quadcert::analysis::roa
