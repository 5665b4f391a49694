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
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_NE(lines[0].find("48 samples of the 6-D box"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("certified estimate (theorem-1 V)"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("slice roll (e_phi x p): 24 samples, 8 x 6 cells"), std::string::npos) << lines[2];
}

TEST(RoaStudy, ZeroDisturbanceCertifiedSetLiesInsideTheSampledConvergedSet) {
  // the paper's Table 1 disturbance: with roa.disturbance = file the certified estimate does not
  // apply (observer error z unbounded a priori); with zero it does, and on the slice every sample
  // inside {V <= c} converged (certified ⊆ sampled-converged), the mask is {V <= c} at the centres
  auto loop = fdoacm();
  loop.disturbance.kind = model::DisturbanceKind::kTable1;
  for (auto& c : loop.reference.channel) c = model::ReferenceChannel{};  // constant 0: x2d(e1 = 0) = 0
  loop.initial.x1 = Vec3d::Zero();  // the slices' base: zero error, zero rates, V = 0
  loop.initial.x2 = Vec3d::Zero();
  QuadrotorRoaStudyParams p = small();
  p.box_params.samples = 8;
  p.lo = {-0.05, -0.05, -0.05, -0.1, -0.1, -0.1};  // a small box: its samples fall inside {V <= c}
  p.hi = {0.05, 0.05, 0.05, 0.1, 0.1, 0.1};
  p.slice_samples = 64;
  p.slices = {{"roll", "e_phi", "p", {-0.3, 0.3}, {-1.0, 1.0}}};
  p.certified.directions = 16;
  p.certified.times = 4;
  p.certified.confirm_samples = 8;
  p.certified_grid = 10;
  const QuadrotorRoaStudy file = study_quadrotor_roa(loop, p);
  EXPECT_EQ(file.certified.status, CertifiedStatus::kNotApplicable);
  EXPECT_TRUE(file.slices[0].certified_mask.empty());
  p.zero_disturbance = true;
  const QuadrotorRoaStudy st = study_quadrotor_roa(loop, p);
  ASSERT_EQ(st.certified.status, CertifiedStatus::kCertified) << st.certified.reason;
  const SliceStudy& s = st.slices[0];
  EXPECT_GT(s.certified_inside, 0) << "the slice must reach into the certified set for the check to say anything";
  EXPECT_EQ(s.certified_inside_converged, s.certified_inside);
  EXPECT_EQ(s.certified_inside_failed, 0);
  EXPECT_EQ(st.certified_box_failed, 0);
  EXPECT_GT(st.certified_box_inside, 0) << "c = " << st.certified.level;
  ASSERT_EQ(s.certified_mask.size(), 100u);
  long inside = 0;
  for (int iy = 0; iy < 10; ++iy)
    for (int ix = 0; ix < 10; ++ix) {
      std::vector<double> full = st.base;
      full[0] = -0.3 + (ix + 0.5) * 0.06;
      full[3] = -1.0 + (iy + 0.5) * 0.2;
      const bool in = theorem_v_of_sample(loop, 0.0, full.data()) <= st.certified.level;
      EXPECT_EQ(s.certified_mask[static_cast<std::size_t>(ix + 10 * iy)] != 0, in) << ix << " " << iy;
      inside += in;
    }
  EXPECT_GT(inside, 0) << "c = " << st.certified.level << " inside samples " << s.certified_inside << " base " << st.base[0] << " "
                       << st.base[1] << " " << st.base[2] << " " << st.base[3] << " " << st.base[4] << " " << st.base[5];
  EXPECT_LT(inside, 100);
}

// When the undecided samples of a box (e.g. S2's 6-D box: 53 %, all at |r| > 10 rad/s) share a
// coordinate, the note points to the axis's authority and the horizon: it names the coordinate and
// the time the axis needs to stop the box's largest rate: J_z·|r|/u_max,z.
TEST(RoaStudy, UndecidedNoteNamesTheRateAndTheTimeItsAuthorityNeedsToStopIt) {
  SampledResult box;
  box.dim = 6;
  // 10 samples: 4 undecided, all with |r| in the outer half of [-20, 20]; the others near zero
  for (int i = 0; i < 10; ++i) {
    const bool und = i < 4;
    const double r = und ? (i % 2 ? 15.0 : -18.0) : 1.0;
    box.points.insert(box.points.end(), {0.1 * i - 0.5, 0.0, 0.0, 0.0, 0.0, r});
    box.outcome.push_back(und ? Outcome::kUndecided : Outcome::kConverged);
    ++box.counts[static_cast<std::size_t>(box.outcome.back())];
  }
  controllers::ClosedLoopParams loop;
  loop.plant.J = Vec3d(0.004, 0.004, 0.006);
  loop.plant.u_max = Vec3d(0.5, 0.5, 0.05);
  const std::vector<double> lo = {-1.5, -1.5, -1.5, -20, -20, -20}, hi = {1.5, 1.5, 1.5, 20, 20, 20};
  const std::string note = undecided_note(box, lo, hi, loop, 6.0);
  EXPECT_NE(note.find("40.0 % of the box is undecided at the horizon (6 s)"), std::string::npos) << note;
  EXPECT_NE(note.find("100 % of those start in the outer half of r"), std::string::npos) << note;
  EXPECT_NE(note.find("J·|ω|/u_max = 2.4 s"), std::string::npos) << note;  // 0.006 · 20 / 0.05
  EXPECT_NE(note.find("plant.u_max[2] = 0.05 N·m"), std::string::npos) << note;
  // at most 10 % undecided: no note
  EXPECT_EQ(undecided_note(box, lo, hi, loop, 6.0, 0.5), "");
  // Undecided runs spread as a uniform design spreads them (half of them in every outer half):
  // no coordinate is named, the note says they are spread (the F450 example's 57 % at |r| > 10
  // was such a non-pointer).
  SampledResult spread;
  spread.dim = 6;
  for (int i = 0; i < 8; ++i) {
    const double s = (i % 2) ? 1.0 : 0.2;  // outer half on every coordinate for odd i only: 50 %
    spread.points.insert(spread.points.end(), {1.5 * s, -1.5 * s, 1.5 * s, 20 * s, -20 * s, 20 * s});
    spread.outcome.push_back(Outcome::kUndecided);
    ++spread.counts[static_cast<std::size_t>(Outcome::kUndecided)];
  }
  const std::string flat = undecided_note(spread, lo, hi, loop, 6.0);
  EXPECT_NE(flat.find("spread over the box"), std::string::npos) << flat;
  EXPECT_NE(flat.find("more than 50 %"), std::string::npos) << flat;
  EXPECT_EQ(flat.find("J·|ω|/u_max"), std::string::npos) << flat;
}

TEST(RoaStudy, SampledDataLoopIsRefused) {
  auto loop = fdoacm();
  loop.sampled.enabled = true;
  EXPECT_THROW(study_quadrotor_roa(loop, small()), InputError);
}

}  // namespace
}  // namespace quadcert::analysis::roa
