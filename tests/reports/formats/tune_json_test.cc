// reports/formats/tune_json.h: tune.json round-trips a filled result (NaN written as null and read back as
// NaN, the certificate rows through certificate.json's writer), and a missing or mistyped key is
// named with its path.
#include "reports/formats/tune_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.h"
#include "tests/reports/html/tune_fixture.h"

namespace quadcert::reports {
namespace {

using ::testing::HasSubstr;

/// Equal, or both NaN.
bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

void expect_same_checks(const std::vector<proofs::Check>& a, const std::vector<proofs::Check>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].channel, b[i].channel);
    EXPECT_EQ(a[i].form, b[i].form);
    EXPECT_TRUE(same(a[i].value, b[i].value));
    EXPECT_TRUE(same(a[i].margin, b[i].margin));
    EXPECT_EQ(a[i].holds, b[i].holds);
    EXPECT_EQ(a[i].required, b[i].required);
    EXPECT_EQ(a[i].note, b[i].note);
    EXPECT_EQ(a[i].evidence, b[i].evidence);
    EXPECT_TRUE(same(a[i].ratio_to_simulation, b[i].ratio_to_simulation));
  }
}

/// The name of the key an InputError names ("" when none is thrown).
std::string error_field(const nlohmann::json& j) {
  try {
    (void)read_tune_json(j);
  } catch (const InputError& e) {
    return e.problems().at(0).field;
  }
  return "";
}

TEST(TuneJson, RoundTripsAFilledResult) {
  const analysis::TuneResult a = testing::filled_tune_result();
  // through text, as the report reads the file
  const analysis::TuneResult b = read_tune_json(nlohmann::json::parse(tune_json(a).dump()));
  EXPECT_EQ(b.status, a.status);
  EXPECT_EQ(b.message, a.message);
  EXPECT_EQ(b.objective, a.objective);
  EXPECT_EQ(b.objective_before, a.objective_before);
  EXPECT_EQ(b.objective_after, a.objective_after);
  ASSERT_EQ(b.variables.size(), a.variables.size());
  for (std::size_t i = 0; i < a.variables.size(); ++i) {
    EXPECT_EQ(b.variables[i].path, a.variables[i].path);
    EXPECT_EQ(b.variables[i].lo, a.variables[i].lo);
    EXPECT_EQ(b.variables[i].hi, a.variables[i].hi);
    EXPECT_EQ(b.variables[i].file_value, a.variables[i].file_value);
  }
  EXPECT_EQ(b.gains_before, a.gains_before);
  EXPECT_EQ(b.gains_after, a.gains_after);
  ASSERT_EQ(b.constraints.size(), a.constraints.size());
  for (std::size_t i = 0; i < a.constraints.size(); ++i) {
    const auto &x = a.constraints[i], &y = b.constraints[i];
    EXPECT_EQ(y.id, x.id);
    EXPECT_EQ(y.channel, x.channel);
    EXPECT_EQ(y.entry, x.entry);
    EXPECT_TRUE(same(y.before, x.before));
    EXPECT_TRUE(same(y.after, x.after)) << i;
    EXPECT_EQ(y.smooth, x.smooth);
    EXPECT_EQ(y.evidence, x.evidence);
    EXPECT_EQ(y.holds_before, x.holds_before) << i;
    EXPECT_EQ(y.holds_after, x.holds_after) << i;
  }
  EXPECT_TRUE(std::isnan(b.constraints[1].after));  // written as null
  EXPECT_EQ(b.closest, a.closest);
  ASSERT_EQ(b.starts.size(), a.starts.size());
  for (std::size_t i = 0; i < a.starts.size(); ++i) {
    EXPECT_EQ(b.starts[i].index, a.starts[i].index);
    EXPECT_EQ(b.starts[i].status, a.starts[i].status);
    EXPECT_EQ(b.starts[i].iterations, a.starts[i].iterations);
    EXPECT_EQ(b.starts[i].evaluations, a.starts[i].evaluations);
    EXPECT_TRUE(same(b.starts[i].objective, a.starts[i].objective));
    EXPECT_EQ(b.starts[i].feasible, a.starts[i].feasible);
  }
  ASSERT_EQ(b.trials.size(), a.trials.size());
  for (std::size_t i = 0; i < a.trials.size(); ++i) {
    EXPECT_EQ(b.trials[i].candidate, a.trials[i].candidate);
    EXPECT_EQ(b.trials[i].t, a.trials[i].t);
    EXPECT_EQ(b.trials[i].accepted, a.trials[i].accepted);
    EXPECT_EQ(b.trials[i].reason, a.trials[i].reason);
  }
  EXPECT_EQ(b.random_search_best, a.random_search_best);
  EXPECT_EQ(b.random_search_evaluations, a.random_search_evaluations);
  EXPECT_EQ(b.wall_seconds, a.wall_seconds);
  expect_same_checks(b.certificate_before, a.certificate_before);
  expect_same_checks(b.certificate_after, a.certificate_after);
  EXPECT_EQ(b.ise_before, a.ise_before);
  EXPECT_EQ(b.ise_after, a.ise_after);
  EXPECT_EQ(b.peak_u_before, a.peak_u_before);
  EXPECT_EQ(b.peak_u_after, a.peak_u_after);
  EXPECT_EQ(b.tuned_yaml, a.tuned_yaml);
  EXPECT_EQ(b.source_file, a.source_file);
  // and the second write is the first
  EXPECT_EQ(tune_json(b).dump(), tune_json(a).dump());
}

TEST(TuneJson, WritesTheDocumentedShape) {
  analysis::TuneResult r = testing::filled_tune_result();
  r.status = analysis::TuneResult::Status::kNotCertifiable;
  r.random_search_best = std::nan("");
  const nlohmann::json j = tune_json(r);
  EXPECT_EQ(j["status"], "not_certifiable");
  EXPECT_EQ(j["objective"], "margin");
  EXPECT_TRUE(j["random_search"]["best"].is_null());
  EXPECT_EQ(j["random_search"]["evaluations"], 94);
  EXPECT_EQ(j["variables"][1]["path"], "observer.k[2]");
  EXPECT_EQ(j["variables"][1]["after"], 87.5);
  EXPECT_EQ(j["certificate_before"]["certified"], false);  // its required T1s.h1 fails
  EXPECT_EQ(j["certificate_after"]["certified"], true);    // the failing T2.Pi is not required
  EXPECT_EQ(j["certificate_after"]["checks"].size(), 3u);
}

// A failed tune must not write "certificate_after": {"certified": true, "checks": []} nor 0.0 for
// the after-numbers of a candidate that does not exist: they are null and read back as absent.
TEST(TuneJson, NothingAcceptedWritesNullAfterValues) {
  analysis::TuneResult r;  // as run_tune leaves it when no candidate is accepted
  r.status = analysis::TuneResult::Status::kNotCertifiable;
  r.certificate_before = testing::filled_tune_result().certificate_before;
  r.ise_before = 0.5;
  r.peak_u_before = 0.9;
  const nlohmann::json j = tune_json(r);
  EXPECT_TRUE(j["certificate_after"].is_null()) << j["certificate_after"].dump();
  EXPECT_TRUE(j["ise"]["after"].is_null());
  EXPECT_TRUE(j["peak_u"]["after"].is_null());
  EXPECT_TRUE(j["objective_after"].is_null());
  EXPECT_EQ(j["ise"]["before"], 0.5);
  const analysis::TuneResult back = read_tune_json(j);
  EXPECT_TRUE(back.certificate_after.empty());
  EXPECT_TRUE(std::isnan(back.ise_after) && std::isnan(back.peak_u_after) && std::isnan(back.objective_after));
  EXPECT_EQ(back.certificate_before.size(), r.certificate_before.size());
}

TEST(TuneJson, AMissingOrMistypedKeyIsNamed) {
  const nlohmann::json good = tune_json(testing::filled_tune_result());
  EXPECT_EQ(error_field(good), "");
  auto j = good;
  j.erase("objective_after");
  EXPECT_EQ(error_field(j), "tune.objective_after");
  j = good;
  j["variables"][1].erase("after");
  EXPECT_EQ(error_field(j), "tune.variables[1].after");
  j = good;
  j["constraints"][0]["smooth"] = "yes";
  EXPECT_EQ(error_field(j), "tune.constraints[0].smooth");
  j = good;
  j["random_search"].erase("evaluations");
  EXPECT_EQ(error_field(j), "tune.random_search.evaluations");
  j = good;
  j["certificate_after"]["checks"][2].erase("id");
  EXPECT_EQ(error_field(j), "tune.certificate_after.checks[2].id");
  j = good;
  j["status"] = "maybe";
  EXPECT_EQ(error_field(j), "tune.status");
  j = good;
  j["objective"] = "speed";
  EXPECT_EQ(error_field(j), "tune.objective");
  EXPECT_EQ(error_field(nlohmann::json::array()), "tune");
}

}  // namespace
}  // namespace quadcert::reports
