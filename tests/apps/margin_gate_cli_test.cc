// Margins gateable in `quadcert certify`: rows M.<margin> with thresholds from
// margins.thresholds, required by --require or certify.require. On a short Scenario 2 (3 s, the
// FDOACM run, the disturbance margin only, a 4-point scan): the margin that `quadcert margins`
// measures is the row's value (same settings, same number); a threshold at half of it holds (exit 0),
// at twice it fails (exit 1, named in the summary); a required margin without a threshold, or
// bad thresholds, exit 2 naming each field and writing nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/apps/test_process.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::files_under;
using testing::read_file;
using testing::run_quadcert;
using testing::write_file;

const fs::path kS2 = fs::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml";

class MarginGateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(testing::quadcert_binary())) << "build the quadcert target first";
    dir_ = testing::scratch_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Scenario 2 on 3 s with a small direct check, the disturbance margin with a 4-point scan, and
  // `extra` appended inside margins: (e.g. thresholds) and after it (e.g. a certify.require).
  fs::path config(const std::string& in_margins, const std::string& certify_extra = "") {
    std::string text = read_file(kS2);
    const auto at = text.find("horizon: 10.0");
    EXPECT_NE(at, std::string::npos);
    text.replace(at, 13, "horizon: 3.0");
    // the margin rows are under test, not the tube: the reach rows stay out (they take most of the
    // run, 150 s under ASan) and no row here needs them
    if (const auto r = text.find("\n  certify: true "); r != std::string::npos) text.replace(r, 16, "\n  certify: false");
    // the shipped margins: section (if any) is replaced by this small one
    if (const auto m = text.find("\nmargins:"); m != std::string::npos) {
      auto end = text.find("\n", m + 1);
      while (end != std::string::npos && end + 1 < text.size() && (text[end + 1] == ' ' || text[end + 1] == '#'))
        end = text.find("\n", end + 1);
      text.erase(m, end == std::string::npos ? std::string::npos : end - m);
    }
    EXPECT_EQ(text.find("\ncertify:"), std::string::npos);
    text += "\ncertify:\n  direct: {samples: 100, starts: 1, max_iter: 5}\n" + certify_extra;
    text += "\nmargins:\n  controller: fdoacm\n  margins: [disturbance]\n  scan_points: 4\n"
            "  spec: {error_bound: 0.05, error_after: 2.0}\n" + in_margins;
    const fs::path p = dir_ / ("s2_" + std::to_string(++n_) + ".yaml");
    write_file(p, text);
    return p;
  }
  // `quadcert margins` on `cfg`: the disturbance margin it measures
  double measured(const fs::path& cfg) {
    const auto r = run_quadcert({"margins", cfg.string(), "--out", (dir_ / "margins").string()}, dir_);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(read_file(dir_ / "margins/margins.json"));
    EXPECT_EQ(j["margins"][0]["id"], "M.disturbance");
    EXPECT_EQ(j["margins"][0]["status"], "found");
    return j["margins"][0]["value"].get<double>();
  }
  nlohmann::json row(const fs::path& out, const std::string& id) {
    const auto j = nlohmann::json::parse(read_file(out / "certificate.json"));
    for (const auto& c : j["checks"])
      if (c["id"] == id) return c;
    ADD_FAILURE() << id << " missing from " << out;
    return {};
  }
  fs::path dir_;
  int n_ = 0;
};

TEST_F(MarginGateCli, HalfTheMeasuredMarginHoldsWithTheValueOfQuadcertMargins) {
  const double v = measured(config(""));
  ASSERT_GE(v / 2, 1.0) << "the test needs a disturbance margin >= 2 (thresholds below the file's 1 are refused)";
  const auto cfg = config("  thresholds: {disturbance: " + std::to_string(v / 2) + "}\n");
  const double tau = std::stod(std::to_string(v / 2));
  const auto r = run_quadcert({"certify", cfg.string(), "--require", "M.disturbance", "--out", (dir_ / "c").string()}, dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("CERTIFIED"));
  EXPECT_THAT(r.err, HasSubstr("margins on the run 'FDOACM'"));
  EXPECT_THAT(r.out, HasSubstr("M.disturbance"));  // the table
  const auto c = row(dir_ / "c", "M.disturbance");
  EXPECT_EQ(c["value"].get<double>(), v);  // the same simulations as `quadcert margins`: the same number
  EXPECT_DOUBLE_EQ(c["margin"].get<double>(), v - tau);
  EXPECT_TRUE(c["holds"].get<bool>());
  EXPECT_TRUE(c["required"].get<bool>());
  EXPECT_EQ(c["evidence"], "simulated");
  EXPECT_EQ(c["channel"], "all");
  EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("bracket ["));
  EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("|x1 - x1d| <= 0.05 rad from 2 s"));
  // only M.disturbance is required: the theorems' rows are there, not required
  const auto j = nlohmann::json::parse(read_file(dir_ / "c/certificate.json"));
  int required = 0;
  for (const auto& k : j["checks"]) required += k["required"].get<bool>();
  EXPECT_EQ(required, 1);
  EXPECT_GT(j["checks"].size(), 10u);
  EXPECT_EQ(j["policy"], nlohmann::json::array({"M.disturbance"}));
}

TEST_F(MarginGateCli, TwiceTheMeasuredMarginFailsFromTheFilesPolicy) {
  const double v = measured(config(""));
  ASSERT_LE(v * 2, 100.0);
  // the policy in the file this time (certify.require), and a second row that is not required
  const auto cfg = config("  thresholds: {disturbance: " + std::to_string(v * 2) + ", sampling_period: 0.001}\n",
                          "  require: [M.disturbance]\n");
  const auto r = run_quadcert({"certify", cfg.string(), "--out", (dir_ / "c").string()}, dir_);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("NOT CERTIFIED — required checks fail: M.disturbance[all]"));
  const auto c = row(dir_ / "c", "M.disturbance");
  EXPECT_FALSE(c["holds"].get<bool>());
  EXPECT_TRUE(c["required"].get<bool>());
  EXPECT_LT(c["margin"].get<double>(), 0.0);
  EXPECT_EQ(c["value"].get<double>(), v);
  EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("FAILS"));
  const auto sp = row(dir_ / "c", "M.sampling_period");  // computed because it has a threshold
  EXPECT_FALSE(sp["required"].get<bool>());
  EXPECT_EQ(sp["evidence"], "simulated");
}

TEST_F(MarginGateCli, ProvedEvidenceTakesTheTubesEdgeTheSameAsQuadcertMarginsProved) {
  // margins.evidence: proved: the row's value is the tube's proved edge, evidence
  // proved, and the note says what the proof covers; `quadcert margins --proved` on the same file
  // finds the same edge. Scenario 2's disturbance jumps at 2 s: it is not a member of the class of
  // reach.class, and both outputs say so.
  const auto cfg = config("  thresholds: {disturbance: 1.1}\n  evidence: proved\n  proved_max_proofs: 3\n");
  const auto r = run_quadcert({"certify", cfg.string(), "--require", "M.disturbance", "--out", (dir_ / "c").string()}, dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto c = row(dir_ / "c", "M.disturbance");
  EXPECT_EQ(c["evidence"], "proved");
  EXPECT_TRUE(c["holds"].get<bool>());
  EXPECT_GE(c["value"].get<double>(), 1.1);
  EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("PROVED edge"));
  EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("jumps at 2 s"));
  EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("Simulated side"));

  const auto m = run_quadcert({"margins", cfg.string(), "--proved", "--out", (dir_ / "m").string()}, dir_);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_THAT(m.err, HasSubstr("bracket ["));
  const auto j = nlohmann::json::parse(read_file(dir_ / "m/margins.json"));
  const auto& p = j["margins"][0]["proved"];
  EXPECT_EQ(p["evidence"], "proved");
  EXPECT_FALSE(p["comparable"].get<bool>());
  EXPECT_EQ(p["edge"].get<double>(), c["value"].get<double>());
  EXPECT_LE(p["tubes"].size(), 3u);
  for (const auto& t : p["tubes"]) EXPECT_TRUE(t.contains("metric") && t.contains("why"));
}

TEST_F(MarginGateCli, RequiredMarginWithoutThresholdAndBadThresholdsExit2) {
  const auto cfg = config("  thresholds: {disturbance: 1.5}\n");
  auto r = run_quadcert({"certify", cfg.string(), "--require", "M.disturbance,M.sampling_period", "--out",
                         (dir_ / "c").string()}, dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("M.sampling_period"));
  EXPECT_THAT(r.err, HasSubstr("has no threshold: a margin row needs margins.thresholds.sampling_period"));
  EXPECT_TRUE(files_under(dir_ / "c").empty());

  // every bad threshold at once, for any command (the file is validated at load)
  const auto bad = config("  thresholds: {disturbance: -1, sampling_period: .inf, gain: 2}\n");
  r = run_quadcert({"check", bad.string()}, dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const char* f : {"margins.thresholds.disturbance", "margins.thresholds.sampling_period", "margins.thresholds.gain"})
    EXPECT_THAT(r.err, HasSubstr(f));
  EXPECT_THAT(r.err, HasSubstr("margins.thresholds.gain = 2: is not a margin"));
  EXPECT_THAT(r.err, HasSubstr("margins.thresholds.disturbance = -1: must lie in [1, 100]"));
  r = run_quadcert({"certify", bad.string(), "--out", (dir_ / "c").string()}, dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(files_under(dir_ / "c").empty());
}

}  // namespace
}  // namespace quadcert
