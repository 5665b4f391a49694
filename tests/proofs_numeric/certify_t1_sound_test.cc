// proofs_numeric/certify_t1_sound.h: the comparison-lemma row against a synthetic run whose
// entry time is known in closed form (V = ½e^{−2t} enters V <= V0/4 at t = ln 2), so each of its
// verdicts — holds, contradicted, vacuous, not applicable, outside the |θ| domain — and its
// evidence (sampled, or simulated on a proved premise) is checked on its own.
#include "proofs_numeric/certify_t1_sound.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace quadcert::proofs {
namespace {

using ::testing::HasSubstr;

// A record at time t with every vector zero (Eigen leaves them uninitialised).
controllers::Record zero_record(double t) {
  const Vec3d z = Vec3d::Zero();
  return controllers::Record{t, z, z, z, z, z, z, z, z, z, z, z, z, z, z};
}

struct Fixture {
  CertifyParams s;
  controllers::ClosedLoopParams loop;
  std::vector<controllers::Record> records;
  T1SoundBasis basis;
  T1PremiseProof pf;
  T1SoundInputs in() const { return T1SoundInputs{s, loop, loop, records, false, 0.0, 3.0, ""}; }
};

// e1_p = e^{−t}, everything else 0: V = Σ(½e1² + ½e2²) = ½e^{−2t}, V0 = ½.
Fixture decaying_run() {
  Fixture f;
  constexpr double kDt = 1e-3;
  for (int i = 0; i <= 3000; ++i) {
    controllers::Record r = zero_record(i * kDt);
    r.e1[0] = std::exp(-r.t);
    f.records.push_back(r);
  }
  f.basis.V0 = 0.5;
  f.basis.opt.bound.applicable = true;
  f.basis.opt.bound.residual = 0.1;
  f.basis.opt.delta = 0.01;
  return f;
}

ComparisonBound validated(double time_upper) {
  ComparisonBound cb;
  cb.evidence = Evidence::kProved;
  cb.time_upper = time_upper;
  cb.time_lower = 0.5 * time_upper;
  return cb;
}

// The simulated entry is the first record after which V stays below the level: within one step.
constexpr double kStep = 1e-3;

TEST(CertifyT1Sound, ABoundAboveTheSimulatedEntryHoldsOnASampledPremise) {
  const Fixture f = decaying_run();
  const Check c = t1s_bound_row(f.in(), f.basis, f.pf, "T1s.settling_comparison", validated(1.0), 0.125, "what", "");
  EXPECT_TRUE(c.holds) << c.note;
  EXPECT_FALSE(c.vacuous);
  EXPECT_EQ(c.evidence, CheckEvidence::kSampled);  // the premise is not proved
  EXPECT_DOUBLE_EQ(c.value, 1.0);
  EXPECT_NEAR(c.margin, 1.0 - std::log(2.0), kStep);
  EXPECT_THAT(c.note, HasSubstr("not proved"));
}

TEST(CertifyT1Sound, OnAProvedPremiseTheEvidenceIsSimulatedAndTheNoteSaysWhatWasProved) {
  Fixture f = decaying_run();
  f.pf.proved = true;
  f.pf.result.h1_proved = 3.0;
  f.pf.c_top = 0.5;
  const Check c = t1s_bound_row(f.in(), f.basis, f.pf, "T1s.settling_comparison", validated(1.0), 0.125, "what", "");
  EXPECT_TRUE(c.holds);
  EXPECT_EQ(c.evidence, CheckEvidence::kSimulated);  // Δ and θ̄ still come from the run
  EXPECT_THAT(c.note, HasSubstr("premise PROVED"));
}

TEST(CertifyT1Sound, ABoundTheRunContradictsFails) {
  const Fixture f = decaying_run();
  const Check c = t1s_bound_row(f.in(), f.basis, f.pf, "T1s.settling_comparison", validated(0.5), 0.125, "what", "");
  EXPECT_FALSE(c.holds);  // 0.5 s < ln 2 s
  EXPECT_EQ(c.evidence, CheckEvidence::kRefuted);
  EXPECT_THAT(c.note, HasSubstr("CONTRADICTED"));
}

TEST(CertifyT1Sound, AStartInsideTheTargetIsVacuousNotAFailure) {
  const Fixture f = decaying_run();
  const Check c = t1s_bound_row(f.in(), f.basis, f.pf, "T1s.settling_comparison", validated(0.0), 0.6, "what", "");
  EXPECT_TRUE(c.holds) << c.note;
  EXPECT_TRUE(c.vacuous);
  EXPECT_THAT(c.note, HasSubstr("VACUOUS"));
}

TEST(CertifyT1Sound, WithoutAValidatedBoundOrBoundTheRowIsNotApplicable) {
  Fixture f = decaying_run();
  ComparisonBound undecided;
  undecided.message = "target below the equilibrium";
  const Check c = t1s_bound_row(f.in(), f.basis, f.pf, "T1s.settling_comparison", undecided, 0.125, "what", "");
  EXPECT_FALSE(c.holds);
  EXPECT_EQ(c.evidence, CheckEvidence::kNotApplicable);
  EXPECT_THAT(c.note, HasSubstr("target below the equilibrium"));
  f.basis.opt.bound.applicable = false;
  const Check d = t1s_bound_row(f.in(), f.basis, f.pf, "T1s.settling_comparison", validated(1.0), 0.125, "what", "");
  EXPECT_EQ(d.evidence, CheckEvidence::kNotApplicable);
  EXPECT_THAT(d.note, HasSubstr("h1 > 0 and h2 > 0"));
}

TEST(CertifyT1Sound, ARunLeavingTheThetaDomainInvalidatesTheBound) {
  Fixture f = decaying_run();
  f.basis.max_theta = f.s.theta_max + 0.1;
  const Check c = t1s_bound_row(f.in(), f.basis, f.pf, "T1s.settling_comparison", validated(1.0), 0.125, "what", "");
  EXPECT_FALSE(c.holds);
  EXPECT_THAT(c.note, HasSubstr("leaves the domain"));
}

TEST(CertifyT1Sound, WithoutABoundBothComparisonRowsAreStillWrittenAsNotApplicable) {
  Fixture f = decaying_run();
  f.basis.opt.bound.applicable = false;
  std::vector<Check> checks;
  std::vector<BoundSeries> series;
  t1s_comparison_rows(f.in(), f.basis, f.pf, checks, series);
  ASSERT_EQ(checks.size(), 2u);
  EXPECT_EQ(checks[0].id, "T1s.settling_comparison");
  EXPECT_EQ(checks[1].id, "T1s.exponential_phase");
  for (const Check& c : checks) EXPECT_EQ(c.evidence, CheckEvidence::kNotApplicable);
  EXPECT_TRUE(series.empty());
}

}  // namespace
}  // namespace quadcert::proofs
