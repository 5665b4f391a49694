// studies/certify.h: how the reachable tube's rows enter a certificate (the end-to-end
// runs are in tests/apps/reach_cli_test.cc).
#include "studies/certify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace quadcert::studies {
namespace {

analysis::ReachRow row(std::string id, analysis::ReachVerdict evidence, bool holds, double value, double limit) {
  analysis::ReachRow r;
  r.id = std::move(id);
  r.claim = "claim of " + r.id;
  r.evidence = evidence;
  r.holds = holds;
  r.value = value;
  r.limit = limit;
  r.note = "note";
  return r;
}

analysis::ReachStudyResult study() {
  analysis::ReachStudyResult st;
  st.status = analysis::ReachVerdict::kUndecided;
  st.rows = {row("R.peak_error[0]", analysis::ReachVerdict::kProved, true, 0.002, 0.05),
             row("R.peak_error[2]", analysis::ReachVerdict::kProved, false, 0.2, 0.05),
             row("R.settle[1]", analysis::ReachVerdict::kUndecided, false, std::numeric_limits<double>::quiet_NaN(), 2.0),
             row("R.attitude_domain", analysis::ReachVerdict::kProved, true, 0.8, 1.4),
             row("R.torque[1]", analysis::ReachVerdict::kProved, false, 1.3, 1.0),
             row("R.observer[2]", analysis::ReachVerdict::kProved, true, 0.1, std::numeric_limits<double>::infinity())};
  return st;
}

const proofs::Check& find(const proofs::CertifyResult& r, const std::string& id, const std::string& ch) {
  for (const proofs::Check& c : r.checks)
    if (c.id == id && c.channel == ch) return c;
  throw std::runtime_error("no row " + id + "[" + ch + "]");
}

TEST(CertifyConfig, ReachRowsKeepTheirChannelEvidenceAndFamilyPolicy) {
  proofs::CertifyResult r;
  r.certified = true;
  add_reach_rows(study(), "FDOACM", /*default_policy=*/true, r);
  ASSERT_EQ(r.checks.size(), 6u);
  const proofs::Check& pe = find(r, "R.peak_error", "p");
  EXPECT_EQ(pe.evidence, proofs::CheckEvidence::kProved);
  EXPECT_TRUE(pe.required);
  EXPECT_TRUE(pe.holds);
  EXPECT_DOUBLE_EQ(pe.margin, 0.05 - 0.002);
  EXPECT_EQ(find(r, "R.peak_error", "r").holds, false);
  // A row the tube could not decide says nothing: not_applicable, and it fails when required.
  const proofs::Check& st = find(r, "R.settle", "q");
  EXPECT_EQ(st.evidence, proofs::CheckEvidence::kNotApplicable);
  EXPECT_TRUE(st.required);
  EXPECT_TRUE(std::isnan(st.margin));
  EXPECT_EQ(find(r, "R.attitude_domain", "all").required, true);
  // Torque and observer rows inform: a torque above u_max does not fail the certificate by itself.
  EXPECT_FALSE(find(r, "R.torque", "q").required);
  EXPECT_FALSE(find(r, "R.observer", "r").required);
  EXPECT_TRUE(std::isnan(find(r, "R.observer", "r").margin));  // no limit
  EXPECT_FALSE(r.certified);
  EXPECT_NE(r.failed_summary.find("R.peak_error[r]"), std::string::npos) << r.failed_summary;
  EXPECT_NE(r.failed_summary.find("R.settle[q]"), std::string::npos) << r.failed_summary;
  EXPECT_EQ(r.failed_summary.find("R.torque"), std::string::npos) << r.failed_summary;
  EXPECT_NE(r.runs_note.find("reachable tube on the run 'FDOACM'"), std::string::npos);
}

TEST(CertifyConfig, AnExplicitPolicyDecidesWhichReachRowsAreRequired) {
  // "none" requires nothing; a form token does not reach the tube's rows (form "tube"); R tokens
  // do, left to right, with channels.
  proofs::CertifyResult r;
  r.certified = true;
  r.policy.require = {"none"};
  add_reach_rows(study(), "FDOACM", false, r);
  for (const proofs::Check& c : r.checks) EXPECT_FALSE(c.required) << c.id;
  EXPECT_TRUE(r.certified);
  proofs::CertifyResult q;
  q.certified = true;
  q.policy.require = {"sound", "R.*", "-R.peak_error", "-R.settle", "R.peak_error:p"};
  add_reach_rows(study(), "FDOACM", false, q);
  EXPECT_TRUE(find(q, "R.peak_error", "p").required);
  EXPECT_FALSE(find(q, "R.peak_error", "r").required);
  EXPECT_FALSE(find(q, "R.settle", "q").required);
  EXPECT_TRUE(find(q, "R.torque", "q").required);  // R.* reaches the informative rows too
  EXPECT_FALSE(q.certified);                       // R.torque[q] = 1.3 > 1
  EXPECT_EQ(q.failed_summary, "R.torque[q]");
}

}  // namespace
}  // namespace quadcert::studies
