// The cheap certificate (proofs_numeric/certify_conditions.h): the rows that are functions of the
// gains alone, on known answers (the paper's Table-1 gains), the runs it picks, what it leaves
// out, and the policy. That its rows equal the full certificate's is checked end to end in
// tests/apps/certify_cli_test.cc (DefaultPolicyRestsOnTheProvedLevelSetRowsAndCertifiesS2).
#include "proofs_numeric/certify_conditions.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "common/errors.h"

namespace quadcert::proofs {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::Not;

// closed-form rows of the gains (sizes <= 20): a few ulps
constexpr double kRoundoffTol = 1e-12;

/// The default loop (the paper's gains, controllers/gains.h) with one FDOACM run and a sine
/// disturbance of known rate bound (amplitude 1, ω = 2 → ϑ = 2 rad/s³).
controllers::Scenario fdoacm_scenario() {
  controllers::Scenario s;
  s.loop.disturbance.kind = model::DisturbanceKind::kSines;
  for (int j = 0; j < 3; ++j) s.loop.disturbance.sines.push_back({j, 1.0, 2.0, 0.0});
  controllers::RunSpec r;
  r.controller = controllers::ControllerKind::kFdoacm;
  r.dhat = controllers::DisturbanceEstimate::kObserver;
  r.label = "FDOACM";
  s.runs = {r};
  return s;
}

const Check& row(const ConditionsResult& r, const std::string& id, const std::string& ch) {
  const auto it = std::find_if(r.checks.begin(), r.checks.end(), [&](const Check& c) { return c.id == id && c.channel == ch; });
  EXPECT_NE(it, r.checks.end()) << id << "[" << ch << "]";
  return *it;
}

TEST(CertifyConditions, PrintedTheorem1CoefficientsOfThePaperGains) {
  // h1 = min{2c1 − k1² − b1², 2c3 − k3²} with ω = 1 (the printed constants): c1 = 3.75, k1 = 5,
  // b1 = 0.05, c3 = 15, k3 = 2 → min{7.5 − 25 − 0.0025, 30 − 4} = −17.5025 (fails), exactly in
  // floating point up to a few ulps.
  const ConditionsResult r = certify_conditions(fdoacm_scenario(), CertifyParams{});
  for (const char* ch : {"p", "q", "r"}) {
    const Check& h1 = row(r, "T1.h1", ch);
    EXPECT_NEAR(h1.value, -17.5025, kRoundoffTol);
    EXPECT_FALSE(h1.holds);
    EXPECT_EQ(h1.form, CheckForm::kPrinted);
    EXPECT_EQ(h1.evidence, CheckEvidence::kComputed);
  }
}

TEST(CertifyConditions, AssumptionOneRateOfASineAndTheObserverConditions) {
  const ConditionsResult r = certify_conditions(fdoacm_scenario(), CertifyParams{});
  const Check& a1 = row(r, "A1.rate_bound", "p");
  EXPECT_NEAR(a1.value, 2.0, kRoundoffTol);  // |ḋ| = Aω |cos| <= 2
  EXPECT_TRUE(a1.holds);
  // The paper's observer gains: Π ≻ 0 fails near r = 0 for the printed (34) (det Π → −(P11/2 + 2ϑ)²),
  // the sound replacement holds on [r0, 1] (docs/proofs/theorem2.md).
  EXPECT_FALSE(row(r, "T2.Pi", "q").holds);
  EXPECT_TRUE(row(r, "T2s.P", "q").holds);
  EXPECT_TRUE(row(r, "T2s.Pi", "q").holds);
  const Check& res = row(r, "T2s.residual", "q");
  EXPECT_TRUE(res.holds);
  EXPECT_GT(res.value, 0.0);
  EXPECT_THAT(res.note, HasSubstr("premise T2s.direct not checked"));
  EXPECT_EQ(res.evidence, CheckEvidence::kComputed);  // never "proved" without the prover's T2s.direct
}

TEST(CertifyConditions, ConditionsHoldIsNotACertificateAndSaysWhatIsLeftOut) {
  const ConditionsResult r = certify_conditions(fdoacm_scenario(), CertifyParams{});
  // default policy: sound minus T2s.time_bound; the sound rows on the gains alone all hold here
  EXPECT_TRUE(r.hold);
  for (const char* id : {"T1s.direct", "T1s.h1", "T2s.direct", "T2s.time_bound_levels", "S.authority"})
    EXPECT_THAT(r.not_evaluated, Contains(std::string(id)));
  for (const char* id : {"T2s.Pi", "T2s.residual", "S.sampled_data", "T2s.time_bound"})
    EXPECT_THAT(r.not_evaluated, Not(Contains(std::string(id))));
  ASSERT_FALSE(r.checks.empty());  // else the loop below checks nothing
  for (const Check& c : r.checks) {
    EXPECT_NE(c.evidence, CheckEvidence::kSampled) << c.id;
    EXPECT_NE(c.evidence, CheckEvidence::kSimulated) << c.id;
    EXPECT_NE(c.evidence, CheckEvidence::kProved) << c.id;
  }
}

TEST(CertifyConditions, AFailingConditionOrAnUncoveredFeatureFails) {
  controllers::Scenario s = fdoacm_scenario();
  s.loop.command_filter.enabled = true;  // not covered by Theorems 1–2 (S.command_filter)
  const ConditionsResult r = certify_conditions(s, CertifyParams{});
  EXPECT_FALSE(row(r, "S.command_filter", "all").holds);
  EXPECT_TRUE(row(r, "S.command_filter", "all").required);
  EXPECT_FALSE(r.hold);
  // and the same file with the row excluded by the policy holds again
  CertifyOptions o;
  o.require = std::vector<std::string>{"sound", "-T2s.time_bound", "-S.command_filter"};
  EXPECT_TRUE(certify_conditions(s, CertifyParams{}, o).hold);
}

TEST(CertifyConditions, NoFdoacmRunSynthesisesTheRunsCertifyWould) {
  controllers::Scenario s = fdoacm_scenario();
  s.runs[0].controller = controllers::ControllerKind::kNdi;
  s.runs[0].dhat = controllers::DisturbanceEstimate::kKnown;
  s.runs[0].label = "NDI";
  const ConditionsResult r = certify_conditions(s, CertifyParams{});
  EXPECT_FALSE(row(r, "S.other_law", "all").holds);  // the file's only law is not the paper's
  EXPECT_THAT(row(r, "S.other_law", "all").note, HasSubstr("NDI"));
  EXPECT_THAT(row(r, "T1.h1", "p").note, HasSubstr("FACM (for Theorem 1)"));
}

TEST(CertifyConditions, BadPolicyTokensAreInputErrors) {
  CertifyOptions o;
  o.require = std::vector<std::string>{"T9.nothing"};
  EXPECT_THROW(certify_conditions(fdoacm_scenario(), CertifyParams{}, o), InputError);
  o.require = std::vector<std::string>{};
  EXPECT_THROW(certify_conditions(fdoacm_scenario(), CertifyParams{}, o), InputError);
  CertifyParams bad;
  bad.d31 = -1;
  EXPECT_THROW(certify_conditions(fdoacm_scenario(), bad), InputError);
}

}  // namespace
}  // namespace quadcert::proofs
