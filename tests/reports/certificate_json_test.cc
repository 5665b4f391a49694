// certificate.json and JUnit writers: written, parsed back, and the non-finite numbers kept honest.
#include "reports/certificate_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "model/errors.h"

namespace quadcert::reports {
namespace {

std::vector<proofs::Check> sample_checks() {
  proofs::Check a{"T2.Pi", "p", "printed", -2517.0, -2517.0, false, false, "Theorem 2, eq. (34)", "never PD", "\\Pi \\succ 0", false};
  proofs::Check b{"T2s.Pi", "p", "sound", 0.55, 0.55, true, true, "Theorem 2, sound", "ok", "", false};
  proofs::Check c{"T2s.time_bound", "q", "sound", std::numeric_limits<double>::quiet_NaN(), 0.0, false, true,
                  "Theorem 2, eq. (45)", "VACUOUS", "", true};
  b.evidence = "proved";
  c.evidence = "not_applicable";
  c.ratio_to_simulation = 3.5;
  return {a, b, c};
}

TEST(CertificateJson, RoundTripsEveryFieldAndWritesNonFiniteAsNull) {
  const auto checks = sample_checks();
  const nlohmann::json j = certificate_json("configs/x.yaml", "abc123", checks, proofs::Policy{});
  EXPECT_EQ(j.at("config"), "configs/x.yaml");
  EXPECT_EQ(j.at("config_sha256"), "abc123");
  EXPECT_TRUE(j.contains("version"));
  EXPECT_FALSE(j.at("certified").get<bool>()) << "a required vacuous check fails the certificate";
  ASSERT_EQ(j.at("checks").size(), 3u);
  EXPECT_TRUE(j["checks"][2]["value"].is_null()) << "NaN must not reach JSON as a number";
  // parse back from text, as a report reading a saved file does
  const auto back = checks_from_json(nlohmann::json::parse(j.dump()));
  ASSERT_EQ(back.size(), checks.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].id, checks[i].id);
    EXPECT_EQ(back[i].channel, checks[i].channel);
    EXPECT_EQ(back[i].form, checks[i].form);
    EXPECT_EQ(back[i].holds, checks[i].holds);
    EXPECT_EQ(back[i].required, checks[i].required);
    EXPECT_EQ(back[i].vacuous, checks[i].vacuous);
    EXPECT_EQ(back[i].ref, checks[i].ref);
    EXPECT_EQ(back[i].evidence, checks[i].evidence);
  }
  EXPECT_TRUE(std::isnan(back[0].ratio_to_simulation)) << "no ratio is written as null and read back as NaN";
  EXPECT_TRUE(j["checks"][0]["ratio_to_simulation"].is_null());
  EXPECT_DOUBLE_EQ(back[2].ratio_to_simulation, 3.5);
  EXPECT_DOUBLE_EQ(back[0].value, -2517.0);
  EXPECT_TRUE(std::isnan(back[2].value));
}

TEST(CertificateJson, UnknownEvidenceIsAnInputErrorAndOldFilesWithoutItRead) {
  nlohmann::json j = certificate_json("c", "s", sample_checks(), proofs::Policy{});
  j["checks"][1]["evidence"] = "probably";
  EXPECT_THROW(checks_from_json(j), InputError);
  j["checks"][1].erase("evidence");
  j["checks"][1].erase("ratio_to_simulation");
  const auto back = checks_from_json(j);
  EXPECT_EQ(back[1].evidence, "computed");  // the default of a check without the field
  EXPECT_TRUE(std::isnan(back[1].ratio_to_simulation));
}

TEST(CertificateJson, TableShowsEvidenceAndRatio) {
  const std::string t = certificate_table(sample_checks());
  EXPECT_NE(t.find("evidence"), std::string::npos);
  EXPECT_NE(t.find("not_applicable"), std::string::npos);
  EXPECT_NE(t.find("3.5"), std::string::npos);
}

TEST(CertificateJson, MissingFieldIsAnInputError) {
  nlohmann::json j = certificate_json("c", "s", sample_checks(), proofs::Policy{});
  j["checks"][1].erase("holds");
  EXPECT_THROW(checks_from_json(j), InputError);
}

// Only the required failing check is a <failure>; the unrequired failing one is <skipped>.
TEST(CertificateJson, JunitCountsOnlyRequiredFailures) {
  const std::string x = junit_xml("paper_s2", sample_checks());
  EXPECT_NE(x.find("tests=\"3\""), std::string::npos) << x;
  EXPECT_NE(x.find("failures=\"1\""), std::string::npos) << x;
  EXPECT_NE(x.find("type=\"Vacuous\""), std::string::npos) << x;
  EXPECT_NE(x.find("<skipped"), std::string::npos) << x;
}

}  // namespace
}  // namespace quadcert::reports

namespace quadcert::reports {
namespace {

// issue 9: certify lines were up to 713 characters; every line of the table now fits kTableWidth,
// and a long note keeps all its words (wrapped onto indented lines below its row)
TEST(CertificateTable, LongNotesAreWrappedAndKeepEveryWord) {
  std::string note;
  for (int i = 0; i < 80; ++i) note += "word" + std::to_string(i) + " ";
  proofs::Check c{"T1s.direct", "all", "sound", 1.0, 0.5, true, true, "Theorem 1", note, "", false};
  const std::string t = certificate_table({c});
  std::size_t start = 0, longest = 0;
  while (start < t.size()) {
    const std::size_t nl = t.find('\n', start);
    longest = std::max(longest, nl - start);
    start = nl + 1;
  }
  EXPECT_LE(longest, kTableWidth);
  for (int i = 0; i < 80; ++i) {
    const std::string w = "word" + std::to_string(i);
    EXPECT_TRUE(t.find(w + " ") != std::string::npos || t.find(w + "\n") != std::string::npos) << w;
  }
  // a short note stays on its row
  proofs::Check s{"T2s.Pi", "p", "sound", 0.55, 0.55, true, true, "Theorem 2", "ok", "", false};
  EXPECT_NE(certificate_table({s}).find(" n/a ok\n"), std::string::npos) << certificate_table({s});
}

TEST(CertificateTable, WrapTextBreaksAtSpacesOnly) {
  EXPECT_EQ(wrap_text("aaa bbb ccc", 2, 9), "  aaa bbb\n  ccc\n");
  EXPECT_EQ(wrap_text("averyveryverylongword x", 0, 5), "averyveryverylongword\nx\n");
}

TEST(CertificateJson, HintIsWrittenReadBackAndShownInTheTable) {
  auto checks = sample_checks();
  checks[0].hint = {"T2.Pi[p] fails: margin = m; raising observer.k[p] (now 100) raises it",
                    "1",
                    {{"observer.k[p]", "1", 100.0, 0.01, 0.125, 0.1251}}};
  const nlohmann::json j = certificate_json("c", "s", checks, proofs::Policy{});
  EXPECT_TRUE(j["checks"][1]["hint"].is_null()) << "a row without a hint has hint: null";
  const auto& h = j["checks"][0]["hint"];
  ASSERT_TRUE(h.is_object());
  EXPECT_EQ(h["terms"][0]["parameter"], "observer.k[p]");
  const auto back = checks_from_json(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(back[0].hint.text, checks[0].hint.text);
  ASSERT_EQ(back[0].hint.terms.size(), 1u);
  EXPECT_DOUBLE_EQ(back[0].hint.terms[0].derivative, 0.125);
  EXPECT_DOUBLE_EQ(back[0].hint.terms[0].derivative_2h, 0.1251);
  EXPECT_DOUBLE_EQ(back[0].hint.terms[0].step, 0.01);
  EXPECT_TRUE(back[1].hint.text.empty());
  EXPECT_NE(certificate_table(checks).find("HINT: T2.Pi[p] fails"), std::string::npos);
  nlohmann::json bad = j;
  bad["checks"][0]["hint"] = 3;
  EXPECT_THROW(checks_from_json(bad), InputError);
}

}  // namespace
}  // namespace quadcert::reports
