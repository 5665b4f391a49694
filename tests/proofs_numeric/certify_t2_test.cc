// proofs_numeric/certify_t2.h: the Theorem-2 time rows against synthetic runs whose V_FDO and
// entry times are known in closed form, so every verdict of t2_time_row (holds, refuted, vacuous,
// not applicable) is checked on its own; and t2_segments cuts a run at the disturbance's jumps.
#include "proofs_numeric/certify_t2.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace quadcert::proofs {
namespace {

using ::testing::HasSubstr;

// A record at time t with every vector zero (Eigen leaves them uninitialised).
controllers::Record zero_record(double t) {
  const Vec3d z = Vec3d::Zero();
  return controllers::Record{t, z, z, z, z, z, z, z, z, z, z, z, z, z, z};
}

// A run of channel p with x2 = x̂2 (z1 = 0) and d − d̂ = z2(t): V_FDO = t2_V(a1, P11, 0, z2) =
// P22·z2² with P22 = 2 for the P of (35) (t2_P(a1, P11) has P22 = 2).
std::vector<controllers::Record> run_with_z2(const std::function<double(double)>& z2, double t_end, double dt) {
  std::vector<controllers::Record> out;
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int i = 0; i <= n; ++i) {
    const double t = i * dt;
    controllers::Record r = zero_record(t);
    r.d[0] = z2(t);
    out.push_back(r);
  }
  return out;
}

struct Fixture {
  CertifyParams s;
  controllers::ClosedLoopParams loop;
  std::vector<controllers::Record> records;
  std::vector<model::DisturbanceJump> jumps;
  std::vector<double> cuts;
  T2ChannelInputs in() const { return T2ChannelInputs{s, loop, records, jumps, cuts, 1.0, "constant", "", 0}; }
};

constexpr double kA1 = 2.0, kP11 = 5.0;
// V_FDO of the synthetic run at z2 (z1 = 0)
double v_of(double z2) { return t2_V(kA1, kP11, 0.0, z2); }

// z2 = e^{−t}: V = V(0)e^{−2t} crosses the level V(0)/4 at t = ln 2 (one segment [0, 3]).
Fixture decaying_run() {
  Fixture f;
  f.records = run_with_z2([](double t) { return std::exp(-t); }, 3.0, 1e-3);
  f.cuts = {0.0, 4.0};
  return f;
}

TEST(CertifyT2, SegmentsAreCutAtTheJumpsAndStartWithTheirOwnV) {
  Fixture f = decaying_run();
  f.cuts = {0.0, 1.0, 2.0, 2.0005, 4.0};  // the third segment holds no record: skipped
  const std::vector<T2Segment> segs = t2_segments(f.in(), kA1, kP11, 0.0);
  ASSERT_EQ(segs.size(), 3u);
  EXPECT_DOUBLE_EQ(segs[0].t_start, 0.0);
  EXPECT_DOUBLE_EQ(segs[0].V0, v_of(1.0));
  // a later segment starts strictly after its cut and has the V of its own first record
  constexpr double kRoundoffTol = 1e-12;  // the same V formula on values <= 2: a few ulps
  EXPECT_GT(segs[1].t_start, 1.0);
  EXPECT_NEAR(segs[1].V0, v_of(std::exp(-segs[1].t_start)), kRoundoffTol);
  EXPECT_GT(segs[2].t_start, 2.0005);
}

TEST(CertifyT2, ABoundAboveTheSimulatedEntryHoldsWithItsMarginAndRatio) {
  const Fixture f = decaying_run();
  const double level = v_of(1.0) / 4, t_entry = std::log(2.0);
  const Check r = t2_time_row(f.in(), "T2s.time_bound", CheckForm::kSound, "ref", true, "", kA1, kP11, level,
                              [](double) { return 1.0; }, "", CheckEvidence::kSampled);
  EXPECT_TRUE(r.holds) << r.note;
  EXPECT_EQ(r.evidence, CheckEvidence::kSampled);
  EXPECT_FALSE(r.vacuous);
  EXPECT_DOUBLE_EQ(r.value, 1.0);
  // the entry is the first record after which V stays below the level: within one step (1 ms)
  constexpr double kStep = 1e-3;
  EXPECT_NEAR(r.margin, 1.0 - t_entry, kStep);
  EXPECT_NEAR(r.ratio_to_simulation, 1.0 / t_entry, 1.0 / t_entry * kStep / t_entry);
  EXPECT_EQ(r.channel, "p");
}

TEST(CertifyT2, ABoundBelowTheSimulatedEntryIsRefuted) {
  const Fixture f = decaying_run();
  const Check r = t2_time_row(f.in(), "T2s.time_bound", CheckForm::kSound, "ref", true, "", kA1, kP11, v_of(1.0) / 4,
                              [](double) { return 0.5; }, "", CheckEvidence::kSampled);  // 0.5 s < ln 2 s
  EXPECT_FALSE(r.holds);
  EXPECT_EQ(r.evidence, CheckEvidence::kRefuted);
  EXPECT_LT(r.margin, 0.0);
}

TEST(CertifyT2, EverySegmentStartingInsideIsVacuousNotAFailure) {
  const Fixture f = decaying_run();
  const Check r = t2_time_row(f.in(), "T2s.time_bound", CheckForm::kSound, "ref", true, "", kA1, kP11, 2 * v_of(1.0),
                              [](double) { return 0.0; }, "", CheckEvidence::kSampled);
  EXPECT_TRUE(r.holds) << r.note;
  EXPECT_TRUE(r.vacuous);
  EXPECT_THAT(r.note, HasSubstr("VACUOUS"));
}

TEST(CertifyT2, WithoutThePremiseOrALevelTheRowSaysNothing) {
  const Fixture f = decaying_run();
  const Check np = t2_time_row(f.in(), "T2.time_bound", CheckForm::kPrinted, "ref", false, "Π ≻ 0 fails", kA1, kP11,
                               v_of(1.0) / 4, [](double) { return 1.0; }, "", CheckEvidence::kSimulated);
  EXPECT_FALSE(np.holds);
  EXPECT_FALSE(np.vacuous);
  EXPECT_EQ(np.evidence, CheckEvidence::kNotApplicable);
  EXPECT_THAT(np.note, HasSubstr("premise fails: Π ≻ 0 fails"));
  const Check nl = t2_time_row(f.in(), "T2.time_bound", CheckForm::kPrinted, "ref", true, "no V_b", kA1, kP11,
                               std::numeric_limits<double>::quiet_NaN(), [](double) { return 1.0; }, "", CheckEvidence::kSimulated);
  EXPECT_FALSE(nl.holds);
  EXPECT_EQ(nl.evidence, CheckEvidence::kNotApplicable);
  EXPECT_THAT(nl.note, HasSubstr("no level to measure against"));
}

TEST(CertifyT2, ARunThatNeverEntersIsComparedWithItsSegmentsLength) {
  Fixture f;
  f.records = run_with_z2([](double) { return 1.0; }, 2.0, 1e-3);  // V stays at v_of(1)
  f.cuts = {0.0, 3.0};
  const Check shorter = t2_time_row(f.in(), "T2s.time_bound", CheckForm::kSound, "ref", true, "", kA1, kP11, v_of(1.0) / 4,
                                    [](double) { return 1.0; }, "", CheckEvidence::kSampled);
  EXPECT_FALSE(shorter.holds);  // a bound of 1 s, still outside after 2 s
  EXPECT_THAT(shorter.note, HasSubstr("never inside"));
  const Check longer = t2_time_row(f.in(), "T2s.time_bound", CheckForm::kSound, "ref", true, "", kA1, kP11, v_of(1.0) / 4,
                                   [](double) { return 5.0; }, "", CheckEvidence::kSampled);
  EXPECT_TRUE(longer.holds);  // not contradicted: the run is shorter than the bound
  // margin = 5 − (t_end − t_start), record times i·1e-3: round-off only (~1e-15), with margin
  constexpr double kRecordTimeRoundoffTol = 1e-9;
  EXPECT_NEAR(longer.margin, 3.0, kRecordTimeRoundoffTol);
}

}  // namespace
}  // namespace quadcert::proofs
