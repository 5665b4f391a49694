// certificate.json and JUnit writers: written, parsed back, and the non-finite numbers kept honest.
#include "reports/formats/certificate_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/errors.h"

namespace quadcert::reports {
namespace {

std::vector<proofs::Check> sample_checks() {
  proofs::Check a{"T2.Pi", "p", proofs::CheckForm::kPrinted, -2517.0, -2517.0, false, false, "Theorem 2, eq. (34)", "never PD", "\\Pi \\succ 0", false};
  proofs::Check b{"T2s.Pi", "p", proofs::CheckForm::kSound, 0.55, 0.55, true, true, "Theorem 2, sound", "ok", "", false};
  proofs::Check c{"T2s.time_bound", "q", proofs::CheckForm::kSound, std::numeric_limits<double>::quiet_NaN(), 0.0, false, true,
                  "Theorem 2, eq. (45)", "VACUOUS", "", true};
  b.evidence = proofs::CheckEvidence::kProved;
  c.evidence = proofs::CheckEvidence::kNotApplicable;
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
  EXPECT_EQ(back[1].evidence, proofs::CheckEvidence::kComputed);  // the default of a check without the field
  EXPECT_TRUE(std::isnan(back[1].ratio_to_simulation));
}

TEST(CertificateJson, TableShowsEvidenceAndRatio) {
  const std::string t = certificate_table(sample_checks());
  EXPECT_NE(t.find("evidence"), std::string::npos);
  EXPECT_NE(t.find("not_applicable"), std::string::npos);
  EXPECT_NE(t.find("3.5"), std::string::npos);
}

// certified: true alone would read as "proved": the file also says how the required rows know it.
TEST(CertificateJson, CarriesTheEvidenceSummaryOfTheRequiredRows) {
  auto checks = sample_checks();  // required: T2s.Pi (proved), T2s.time_bound (not_applicable, vacuous)
  nlohmann::json j = certificate_json("c", "s", checks, proofs::Policy{});
  const auto& e = j.at("evidence_summary");
  EXPECT_EQ(e.at("required"), 2);
  EXPECT_EQ(e.at("proved"), 1);
  EXPECT_EQ(e.at("not_applicable"), 1);
  EXPECT_EQ(e.at("sampled"), 0);
  EXPECT_FALSE(e.at("all_proved").get<bool>());
  EXPECT_EQ(e.at("text"), "required rows: 1 proved, 1 not applicable of 2 — NOT all proved");
  checks[2].required = false;
  j = certificate_json("c", "s", checks, proofs::Policy{});
  EXPECT_TRUE(j["evidence_summary"]["all_proved"].get<bool>());
  EXPECT_EQ(j["evidence_summary"]["text"], "required rows: 1 proved of 1 — all proved");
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
  // a required row that does not hold fails, whatever its vacuous flag (a vacuous row holds
  // trivially, so there is no "Vacuous" failure type)
  EXPECT_NE(x.find("type=\"ConditionFailed\""), std::string::npos) << x;
  EXPECT_EQ(x.find("type=\"Vacuous\""), std::string::npos) << x;
  EXPECT_NE(x.find("<skipped"), std::string::npos) << x;
}

}  // namespace
}  // namespace quadcert::reports

namespace quadcert::reports {
namespace {

// unwrapped, certify's lines reach 713 characters; every line of the table fits kTableWidth,
// and a long note keeps all its words (wrapped onto indented lines below its row)
TEST(CertificateTable, LongNotesAreWrappedAndKeepEveryWord) {
  std::string note;
  for (int i = 0; i < 80; ++i) note += "word" + std::to_string(i) + " ";
  proofs::Check c{"T1s.direct", "all", proofs::CheckForm::kSound, 1.0, 0.5, true, true, "Theorem 1", note, "", false};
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
  proofs::Check s{"T2s.Pi", "p", proofs::CheckForm::kSound, 0.55, 0.55, true, true, "Theorem 2", "ok", "", false};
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

proofs::BoundSeries sample_series() {
  proofs::BoundSeries s;
  s.check_id = "T2s.time_bound_levels_z0";
  s.channel = "q";
  s.title = "Theorem 2, channel q: V_FDO from z1 = 0 <&>";
  s.y_label = "V_FDO";
  s.premise = "V̇ <= −w_k on each slab";
  s.evidence = proofs::CheckEvidence::kProved;
  s.bound_t = {0.0, 0.1, 0.25};
  s.bound_v = {4.0, 1.0 / 3.0, 1e-3};
  s.sim_t = {0.0, 0.05, 0.1 + 1e-17, 0.3};
  s.sim_v = {4.0, 0.9, 0.1, 2.5e-7};
  return s;
}

// "series" is written with certificate.json and read back exactly (JSON doubles round-trip).
TEST(CertificateJson, SeriesRoundTripAndOldFilesWithoutThem) {
  const proofs::BoundSeries a = sample_series();
  proofs::BoundSeries b = a;
  b.check_id = "T1s.settling_comparison";
  b.channel = "all";
  b.evidence = proofs::CheckEvidence::kSampled;
  b.bound_t.clear();
  b.bound_v.clear();
  nlohmann::json cert = certificate_json("c.yaml", "sha", sample_checks(), proofs::Policy{});
  EXPECT_FALSE(cert.contains("series"));
  EXPECT_TRUE(series_from_json(cert).empty());  // an older certificate: no series, no error
  cert["series"] = series_json({a, b});
  const nlohmann::json back_json = nlohmann::json::parse(cert.dump(2));
  ASSERT_EQ(back_json["series"][0]["bound"]["t"].size(), 3u);
  const std::vector<proofs::BoundSeries> back = series_from_json(back_json);
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const proofs::BoundSeries& x = i == 0 ? a : b;
    EXPECT_EQ(back[i].check_id, x.check_id);
    EXPECT_EQ(back[i].channel, x.channel);
    EXPECT_EQ(back[i].title, x.title);
    EXPECT_EQ(back[i].y_label, x.y_label);
    EXPECT_EQ(back[i].premise, x.premise);
    EXPECT_EQ(back[i].evidence, x.evidence);
    EXPECT_EQ(back[i].bound_t, x.bound_t);
    EXPECT_EQ(back[i].bound_v, x.bound_v);
    EXPECT_EQ(back[i].sim_t, x.sim_t);
    EXPECT_EQ(back[i].sim_v, x.sim_v);
  }
}

TEST(CertificateJson, MalformedSeriesAreInputErrors) {
  const nlohmann::json good = {{"checks", nlohmann::json::array()}, {"series", series_json({sample_series()})}};
  ASSERT_EQ(series_from_json(good).size(), 1u);
  auto broken = [&](const auto& edit) {
    nlohmann::json j = good;
    edit(j["series"][0]);
    return j;
  };
  EXPECT_THROW(series_from_json(broken([](nlohmann::json& e) { e["bound"]["v"].push_back(1.0); })), InputError);  // lengths
  EXPECT_THROW(series_from_json(broken([](nlohmann::json& e) { e["simulated"]["t"][1] = nullptr; })), InputError);
  EXPECT_THROW(series_from_json(broken([](nlohmann::json& e) { e["simulated"]["t"][1] = "0.1"; })), InputError);
  EXPECT_THROW(series_from_json(broken([](nlohmann::json& e) { e.erase("premise"); })), InputError);
  EXPECT_THROW(series_from_json(broken([](nlohmann::json& e) { e["evidence"] = "likely"; })), InputError);
  EXPECT_THROW(series_from_json(broken([](nlohmann::json& e) { e.erase("bound"); })), InputError);
  nlohmann::json not_array = good;
  not_array["series"] = nlohmann::json::object();
  EXPECT_THROW(series_from_json(not_array), InputError);
  // the message names the field
  try {
    series_from_json(broken([](nlohmann::json& e) { e["bound"]["t"][2] = nullptr; }));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("series[0].bound.t[2]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace quadcert::reports
