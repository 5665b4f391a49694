// The policy deciding which checks are required.
#include "proofs_numeric/certificate.h"

#include <gtest/gtest.h>

namespace quadcert::proofs {
namespace {

std::vector<Check> rows() {
  std::vector<Check> c(4);
  c[0].id = "T1.h1", c[0].channel = "p", c[0].form = CheckForm::kPrinted, c[0].holds = false;
  c[1].id = "T1s.h1", c[1].channel = "all", c[1].form = CheckForm::kSound, c[1].holds = true;
  c[2].id = "T2s.Pi", c[2].channel = "q", c[2].form = CheckForm::kSound, c[2].holds = true;
  c[3].id = "T2s.direct", c[3].channel = "q", c[3].form = CheckForm::kSound, c[3].holds = false;
  return c;
}

TEST(Policy, DefaultIsTheSoundForms) {
  auto c = rows();
  apply_policy(c, Policy{});
  EXPECT_FALSE(c[0].required);
  EXPECT_TRUE(c[1].required && c[2].required && c[3].required);
  EXPECT_FALSE(certified(c));  // T2s.direct fails
}

TEST(Policy, DefaultLeavesOutTheLemmaStyleT2TimeBoundOnly) {
  // T2s.time_bound (to V_b) is vacuous on runs that start inside V <= V_b; the default policy
  // rests the observer's time on T2s.time_bound_levels instead (certificate.h).
  std::vector<Check> c(3);
  c[0].id = "T2s.time_bound", c[0].channel = "p", c[0].form = CheckForm::kSound, c[0].vacuous = true;
  c[1].id = "T2s.time_bound_levels", c[1].channel = "p", c[1].form = CheckForm::kSound, c[1].holds = true;
  c[2].id = "T2s.time_bound_z0", c[2].channel = "p", c[2].form = CheckForm::kSound, c[2].holds = true;
  apply_policy(c, Policy{});
  EXPECT_FALSE(c[0].required);
  EXPECT_TRUE(c[1].required && c[2].required);
  EXPECT_TRUE(certified(c));
  c[1].holds = false;  // a failing level-set bound fails the certificate
  EXPECT_FALSE(certified(c));
}

TEST(Policy, EvidenceNames) {
  for (const char* e : {"proved", "refuted", "sampled", "simulated", "computed", "not_applicable"})
    EXPECT_TRUE(parse_check_evidence(e).has_value()) << e;
  EXPECT_FALSE(parse_check_evidence("undecided").has_value());
  EXPECT_FALSE(parse_check_evidence("").has_value());
}

TEST(Policy, TokensIdsPrefixesChannelsAndExclusions) {
  auto c = rows();
  apply_policy(c, Policy{{"sound", "-T2s.direct"}});
  EXPECT_TRUE(certified(c));
  apply_policy(c, Policy{{"T2s.*:q"}});
  EXPECT_TRUE(c[2].required && c[3].required && !c[1].required);
  apply_policy(c, Policy{{"T1.h1:q"}});  // wrong channel: nothing
  EXPECT_FALSE(c[0].required);
  apply_policy(c, Policy{{"all", "none"}});
  EXPECT_TRUE(certified(c));
  EXPECT_EQ(split_list(" a, b ,,c"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_FALSE(Policy{{"bad id"}}.validate("x").empty());
}

// A start inside the target is the best case: a vacuous row holds (so a realistic start inside
// the residual set cannot fail gains that a worse start would certify); what the gains guarantee
// is G.attitude_band's to judge.
TEST(Policy, AVacuousRequiredCheckHoldsTheStartIsTheBestCase) {
  auto c = rows();
  c[3].holds = true;  // T2s.direct now holds: the sound forms certify
  apply_policy(c, Policy{});
  EXPECT_TRUE(certified(c));
  c[2].vacuous = true;  // satisfied trivially from its start: still holds
  EXPECT_TRUE(certified(c));
  c[2].holds = false;  // a failing row fails, vacuous flag or not
  EXPECT_FALSE(certified(c));
  apply_policy(c, Policy{{"sound", "-T2s.Pi"}});  // unless the policy excludes it explicitly
  EXPECT_TRUE(certified(c));
}

// "Certified" must not hide that required rows were only sampled or simulated: the summary
// counts the required rows by evidence and says when they are not all proved.
TEST(EvidenceSummary, CountsTheRequiredRowsByEvidence) {
  auto c = rows();
  c[0].evidence = CheckEvidence::kComputed;  // not required under the default policy
  c[1].evidence = CheckEvidence::kProved;
  c[2].evidence = CheckEvidence::kSampled;
  c[3].evidence = CheckEvidence::kSimulated;
  apply_policy(c, Policy{});
  EvidenceSummary e = evidence_summary(c);
  EXPECT_EQ(e.required, 3);
  EXPECT_EQ(e.proved, 1);
  EXPECT_EQ(e.sampled, 1);
  EXPECT_EQ(e.simulated, 1);
  EXPECT_EQ(e.computed, 0);
  EXPECT_FALSE(e.all_proved());
  EXPECT_EQ(e.text, "required rows: 1 proved, 1 sampled (no counterexample found), 1 simulated (one run) of 3 — NOT all proved");
  c[2].evidence = c[3].evidence = CheckEvidence::kProved;
  e = evidence_summary(c);
  EXPECT_TRUE(e.all_proved());
  EXPECT_EQ(e.text, "required rows: 3 proved of 3 — all proved");
  apply_policy(c, Policy{{"none"}});
  EXPECT_EQ(evidence_summary(c).text, "no required rows");
  EXPECT_FALSE(evidence_summary(c).all_proved());
}

}  // namespace
}  // namespace quadcert::proofs
