// `quadcert certify` on two user cases (owned by the hints helper):
//  * a loop whose torque limit u_max = 0.07 N·m is below a constant 0.09 N·m wind torque on roll
//    (disturbance given as a torque): the simulated loop flips over, S.authority[p] fails, the
//    certificate fails under the default policy, and the row carries a computed hint whose
//    direction is checked by moving the parameter and certifying again;
//  * an NDI-only file: certify says which run it certified and that it added it (stderr and
//    certificate.json "runs").
// Each certify run uses a small direct-check budget and a 2 s horizon; the rows asserted here
// (S.authority, S.other_law, the runs note) do not depend on that budget.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "test_process.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::read_file;
using testing::run_quadcert;
using testing::write_file;

const fs::path kConfigs = fs::path(QUADCERT_SOURCE_DIR) / "configs";

class CertifyHintsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(testing::quadcert_binary())) << "build the quadcert target first";
    dir_ = testing::scratch_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  static void replace(std::string& text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  /// The section `key:` of a shipped file (up to the next top-level key) replaced by `with`.
  static void replace_section(std::string& text, const std::string& key, const std::string& next,
                              const std::string& with) {
    const auto a = text.find("\n" + key + ":");
    ASSERT_NE(a, std::string::npos) << key;
    const auto b = next.empty() ? text.size() : text.find("\n" + next + ":", a + 1);
    ASSERT_NE(b, std::string::npos) << next;
    text.replace(a + 1, b - a - 1, with);
  }
  /// Scenario 2's airframe and gains, u_max = 0.07 N·m, a constant 0.09 N·m roll wind torque,
  /// only the FDOACM run, 2 s.
  fs::path wind_config(const std::string& u_max_p) {
    std::string text = read_file(kConfigs / "paper_s2.yaml");
    replace_section(text, "disturbance", "controller", "disturbance:\n  kind: constant\n  units: torque\n  constant: [0.09, 0.0, 0.0]\n\n");
    replace(text, "u_max: [0.5, 0.5, 0.5]", "u_max: [" + u_max_p + ", 0.07, 0.07]");
    replace(text, "horizon: 10.0", "horizon: 2.0");
    replace_section(text, "runs", "", "runs:\n  - {controller: fdoacm, dhat: observer, label: \"FDOACM\"}\n");
    text += "\ncertify:\n  direct: {samples: 400, starts: 1, max_iter: 15}\n";
    const fs::path p = dir_ / ("wind_" + u_max_p + ".yaml");
    write_file(p, text);
    return p;
  }
  static const nlohmann::json& row(const nlohmann::json& cert, const std::string& id, const std::string& ch) {
    for (const auto& c : cert["checks"])
      if (c["id"] == id && c["channel"] == ch) return c;
    ADD_FAILURE() << "no row " << id << "[" << ch << "]";
    return cert;
  }
  fs::path dir_;
};

TEST_F(CertifyHintsCli, WindTorqueAboveTheLimitFlipsTheLoopFailsAuthorityAndTheHintSaysWhichWay) {
  const fs::path cfg = wind_config("0.07");
  // the loop flips over: the roll error swings past π/2 the other way
  const auto sim = run_quadcert({"simulate", cfg.string(), "--out", (dir_ / "sim").string()}, dir_);
  ASSERT_EQ(sim.exit_code, 1) << sim.err;  // simulate says so: a lost control exits 1
  EXPECT_THAT(sim.err, HasSubstr("simulate: LOST CONTROL — the roll error"));
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir_ / "sim/summary.json"));
  EXPECT_GT(summary["metrics"]["p"]["overshoot"].get<double>(), M_PI / 2) << summary["metrics"]["p"].dump();
  EXPECT_EQ(summary["control"]["status"], "lost_control");

  const auto r = run_quadcert({"certify", cfg.string(), "--out", (dir_ / "a").string()}, dir_);
  ASSERT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("NOT CERTIFIED"));
  EXPECT_THAT(r.err, HasSubstr("S.authority[p]"));
  EXPECT_THAT(r.err, HasSubstr("HINT: S.authority[p] fails"));
  const nlohmann::json a = nlohmann::json::parse(read_file(dir_ / "a/certificate.json"));
  EXPECT_EQ(a["policy"], nlohmann::json::array({"sound", "-T2s.time_bound", "-T1s.invariant_domain"}));  // the default policy
  EXPECT_EQ(a["certified"], false);
  const auto& auth = row(a, "S.authority", "p");
  EXPECT_EQ(auth["required"], true);
  EXPECT_EQ(auth["holds"], false) << auth["note"];
  EXPECT_EQ(auth["evidence"], "refuted");
  // J·D = 0.09 N·m exactly (the torque converted with J⁻¹ at load and back), plus J·(ẍ1d + B)
  EXPECT_GE(auth["value"].get<double>(), 0.09 - 1e-12) << auth["note"];
  const double m1 = auth["margin"].get<double>();
  EXPECT_LT(m1, -0.02) << auth["note"];
  // the computed hint: ∂m/∂u_max = 1 and ∂m/∂scale = −J·D = −0.09 N·m (the formula is linear in
  // both, so the difference is exact up to round-off: 1e-6 of the margin's scale 0.1 N·m)
  // (central differences at h = 1e-4·p, certify_hints.cc: for a margin linear in p their
  // round-off is ~ε·|m|/h ~ 1e-12, so each tolerance below leaves room while a wrong slope fails)
  constexpr double kStepHalvingTol = 1e-7;      // the difference at h against the one at 2h
  constexpr double kUnitSlopeTol = 1e-6;        // ∂m/∂u_max = 1, slope of order 1
  constexpr double kDisturbanceSlopeTol = 1e-7; // ∂m/∂scale = −0.09 N·m
  ASSERT_TRUE(auth["hint"].is_object()) << auth.dump();
  double d_umax = NAN, d_scale = NAN;
  for (const auto& t : auth["hint"]["terms"]) {
    EXPECT_NEAR(t["derivative_2h"].get<double>(), t["derivative"].get<double>(), kStepHalvingTol) << t.dump();
    if (t["parameter"] == "plant.u_max[p]") d_umax = t["derivative"];
    if (t["parameter"] == "disturbance.scale") d_scale = t["derivative"];
  }
  EXPECT_NEAR(d_umax, 1.0, kUnitSlopeTol) << auth["hint"]["text"];
  EXPECT_NEAR(d_scale, -0.09, kDisturbanceSlopeTol) << auth["hint"]["text"];
  EXPECT_EQ(auth["hint"]["margin_unit"], "N·m");

  // Move u_max[p] the way the hint says (+0.01 N·m) and certify again: the margin rises, by about
  // the predicted 0.01 N·m (the runs' max|B(x2)| and max|ẍ1d| change with the new run: the hint
  // holds them fixed, so agreement is to 0.005 N·m, not to round-off).
  const auto r2 = run_quadcert({"certify", wind_config("0.08").string(), "--out", (dir_ / "b").string()}, dir_);
  ASSERT_EQ(r2.exit_code, 1) << r2.err;  // 0.08 N·m still cannot reject 0.09 N·m
  const nlohmann::json b = nlohmann::json::parse(read_file(dir_ / "b/certificate.json"));
  const double m2 = row(b, "S.authority", "p")["margin"].get<double>();
  EXPECT_GT(m2, m1) << "moved u_max[p] up, margin " << m1 << " -> " << m2;
  constexpr double kRecertifiedMoveTol = 0.005;  // N·m: the run-dependent terms, as said above
  EXPECT_NEAR(m2 - m1, d_umax * 0.01, kRecertifiedMoveTol) << m1 << " -> " << m2;
}

TEST_F(CertifyHintsCli, NdiOnlyFileSaysWhichRunWasCertifiedAndThatItWasAdded) {
  std::string text = read_file(kConfigs / "paper_s1.yaml");
  replace_section(text, "runs", "", "runs:\n  - {controller: ndi, dhat: known, label: \"NDI only\"}\n");
  replace(text, "horizon: 10.0", "horizon: 2.0");
  text += "\ncertify:\n  direct: {samples: 400, starts: 1, max_iter: 15}\n";
  write_file(dir_ / "ndi.yaml", text);
  const auto r = run_quadcert({"certify", (dir_ / "ndi.yaml").string(), "--out", (dir_ / "out").string()}, dir_);
  ASSERT_EQ(r.exit_code, 1) << r.err;  // S.other_law fails under the default policy
  EXPECT_THAT(r.err, HasSubstr("Theorem 1 on the run 'FACM (for Theorem 1)' (ADDED: the file has no FACM/FDOACM run"));
  EXPECT_THAT(r.err, HasSubstr("Theorem 2 on the run 'FDOACM (for Theorem 2)' (ADDED"));
  EXPECT_THAT(r.err, HasSubstr("S.other_law[all]"));
  const nlohmann::json j = nlohmann::json::parse(read_file(dir_ / "out/certificate.json"));
  ASSERT_TRUE(j.contains("runs")) << "certificate.json must say which runs were certified";
  EXPECT_THAT(j["runs"].get<std::string>(), HasSubstr("'FACM (for Theorem 1)' (ADDED"));
  const auto& other = row(j, "S.other_law", "all");
  EXPECT_EQ(other["holds"], false);
  EXPECT_THAT(other["note"].get<std::string>(), HasSubstr("NDI only"));
}

// Same gains, same verdict, whatever the start: paper_s1 from its own start (observer error 0,
// inside the proved level c_res: T2s.time_bound_levels vacuous) and from a worse start (a wrong
// d̂(0)) are judged alike. The start inside the target is the best case: both starts give the same
// verdict for the same reason (the guarantee row), the vacuous row holds, and no hint proposes a
// worse start.
TEST_F(CertifyHintsCli, ScenarioOneSameGainsFromTwoStartsSameVerdictAndNoHintProposesAWorseStart) {
  auto s1 = [&](const std::string& dhat) {
    std::string text = read_file(kConfigs / "paper_s1.yaml");
    replace(text, "horizon: 10.0", "horizon: 2.0");
    if (!dhat.empty()) replace(text, "  dhat: [0, 0, 0]", "  dhat: [" + dhat + ", 0, 0]");
    text += "\ncertify:\n  direct: {samples: 400, starts: 1, max_iter: 15}\n";
    const fs::path p = dir_ / ("s1_" + std::to_string(dhat.size()) + ".yaml");
    write_file(p, text);
    return p;
  };
  const auto r = run_quadcert({"certify", s1("").string(), "--out", (dir_ / "a").string()}, dir_);
  ASSERT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("required checks fail: G.attitude_band[all]\n"));
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("d(0)")));
  const nlohmann::json a = nlohmann::json::parse(read_file(dir_ / "a/certificate.json"));
  const auto& lv = row(a, "T2s.time_bound_levels", "p");
  EXPECT_EQ(lv["vacuous"], true) << lv["note"];
  EXPECT_EQ(lv["holds"], true) << lv["note"];
  EXPECT_TRUE(lv["hint"].is_null());
  // 3.65 rad/s² on roll: 1.2× the start (c_res/2)^{1/2} = 3.04 above which the row is not vacuous
  const auto r2 = run_quadcert({"certify", s1("-3.65").string(), "--out", (dir_ / "b").string()}, dir_);
  EXPECT_EQ(r2.exit_code, r.exit_code) << r2.err;
  const nlohmann::json b = nlohmann::json::parse(read_file(dir_ / "b/certificate.json"));
  const auto& lv2 = row(b, "T2s.time_bound_levels", "p");
  EXPECT_EQ(lv2["vacuous"], false) << lv2["note"];
  EXPECT_EQ(lv2["holds"], true) << lv2["note"];
  EXPECT_EQ(a["certified"], b["certified"]);
  std::set<std::string> fail_a, fail_b;
  for (const auto& c : a["checks"]) if (c["required"] == true && c["holds"] == false) fail_a.insert(c["id"].get<std::string>());
  for (const auto& c : b["checks"]) if (c["required"] == true && c["holds"] == false) fail_b.insert(c["id"].get<std::string>());
  EXPECT_EQ(fail_a, fail_b);
  EXPECT_EQ(fail_a, (std::set<std::string>{"G.attitude_band"}));
}

}  // namespace
}  // namespace quadcert
