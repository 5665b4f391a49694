// A user's own airframe end to end: the starter of `quadcert init --airframe
// crazyflie21` is refused a certificate for a stated reason (no yaw disturbance: the yaw observer
// starts inside its residual level set, so its time bound certifies nothing), and
// configs/crazyflie21_wind.yaml — the same airframe in a three-axis wind — is CERTIFIED, a
// non-paper file that certifies, with Theorem 2's rows proved and Theorem 1's only sampled.
// (Slow under the sanitizers: scripts/sanitize.sh leaves it to the Release suite.)
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "tests/apps/test_process.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

const nlohmann::json* row(const nlohmann::json& cert, const std::string& id, const std::string& channel) {
  for (const auto& c : cert["checks"])
    if (c["id"] == id && c["channel"] == channel) return &c;
  return nullptr;
}

// The starter's yaw observer starts inside its proved level: a vacuous row, the best case, so it
// holds and is not what fails; crazyflie21_wind.yaml's own motors produce only 0.339 of its u_max
// box. Both are judged on what the gains guarantee (G.attitude_band: Theorem 1 alone, 2.9 rad
// against 0.01) and on the rotors (S.producible), not on the start.
TEST(OwnAirframe, StarterAndWindyFileAreJudgedOnTheGuaranteeAndTheRotorsNotOnTheStart) {
  const fs::path dir = testing::scratch_dir("own_airframe");
  const fs::path starter = dir / "mine.yaml";
  ASSERT_EQ(testing::run_quadcert({"init", "--airframe", "crazyflie21", starter.string()}, dir).exit_code, 0);
  auto r = testing::run_quadcert({"certify", starter.string(), "--samples", "300", "--out", (dir / "starter").string()}, dir);
  ASSERT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("NOT CERTIFIED"));
  EXPECT_THAT(r.err, HasSubstr("G.attitude_band[all]"));
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("T2s.time_bound_levels[r]")));
  const auto bad = nlohmann::json::parse(testing::read_file(dir / "starter/certificate.json"));
  EXPECT_EQ(bad["certified"], false);
  const nlohmann::json* yaw = row(bad, "T2s.time_bound_levels", "r");
  ASSERT_NE(yaw, nullptr);
  EXPECT_EQ((*yaw)["vacuous"], true);
  EXPECT_EQ((*yaw)["holds"], true);

  const fs::path windy = fs::path(QUADCERT_SOURCE_DIR) / "configs/crazyflie21_wind.yaml";
  r = testing::run_quadcert({"certify", windy.string(), "--samples", "300", "--out", (dir / "windy").string()}, dir);
  ASSERT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("required checks fail: S.producible[all], G.attitude_band[all]\n"));
  const auto good = nlohmann::json::parse(testing::read_file(dir / "windy/certificate.json"));
  EXPECT_EQ(good["certified"], false);
  const nlohmann::json* prod = row(good, "S.producible", "all");
  ASSERT_NE(prod, nullptr);
  // the same number as `quadcert margins` on this file (box_scale of analysis/attainable_moments.h),
  // which prints it to 3 significant digits: half a unit of the third digit
  constexpr double kThreeDigitsTol = 5e-4;
  EXPECT_NEAR((*prod)["value"].get<double>(), 0.339, kThreeDigitsTol);
  EXPECT_EQ((*prod)["required"], true);
  EXPECT_THAT((*prod)["hint"]["text"].get<std::string>(), HasSubstr("lower plant.u_max to at most"));
  // every theorem row holds as before: the verdict is about the guarantee and the rotors
  for (const auto& c : good["checks"])
    if (c["required"] == true && c["id"] != "S.producible" && c["id"] != "G.attitude_band") {
      EXPECT_EQ(c["holds"], true) << c["id"] << "[" << c["channel"] << "]: " << c["note"];
    }
  for (const char* ch : {"p", "q", "r"}) {
    const nlohmann::json* t = row(good, "T2s.time_bound_levels", ch);
    ASSERT_NE(t, nullptr) << ch;
    EXPECT_EQ((*t)["holds"], true) << ch;
    EXPECT_EQ((*t)["vacuous"], false) << ch;
    EXPECT_EQ((*t)["evidence"], "proved") << ch;
    const nlohmann::json* d = row(good, "T2s.direct", ch);
    ASSERT_NE(d, nullptr) << ch;
    EXPECT_EQ((*d)["evidence"], "proved") << ch;
  }
  const nlohmann::json* t1 = row(good, "T1s.direct", "all");
  ASSERT_NE(t1, nullptr);
  // Theorem 1's premise is proved by the interval proof on the file's set (theorem1.md §8)
  EXPECT_EQ((*t1)["evidence"], "proved") << (*t1)["note"];
  EXPECT_EQ((*t1)["required"], true);
  fs::remove_all(dir);
}

// Two user airframes are example files (examples/airframes/): both track in simulation, and
// certify's first lines state what the certificate guarantees in radians of attitude error —
// Theorem 1's residual, from V_res, against the settle band (the theorems' budget kept small here:
// this is about what is stated).
TEST(OwnAirframe, ExampleAirframesTrackAndCertifyStatesTheGuaranteeInAttitudeTerms) {
  // the guarantee is the closed form √(2 V_res) + λ̄1 of the row's value (certificate.json writes
  // round-trip digits): only the round-off of the square root and the sum (|g| ~ 3) separates them
  constexpr double kGuaranteeTol = 1e-12;
  const fs::path dir = testing::scratch_dir("example_airframes");
  for (const std::string name : {"f450", "quad250"}) {
    const fs::path src = fs::path(QUADCERT_SOURCE_DIR) / "examples/airframes" / (name + ".yaml");
    auto r = testing::run_quadcert({"simulate", src.string(), "--out", (dir / ("sim_" + name)).string()}, dir);
    ASSERT_EQ(r.exit_code, 0) << name << r.err;
    EXPECT_EQ(nlohmann::json::parse(testing::read_file(dir / ("sim_" + name) / "summary.json"))["control"]["status"],
              "tracking") << name;
    const fs::path fast = dir / (name + ".yaml");
    testing::write_file(fast, testing::read_file(src) + "certify:\n  direct: {samples: 200, starts: 1, max_iter: 10}\n");
    r = testing::run_quadcert({"certify", fast.string(), "--out", (dir / ("cert_" + name)).string()}, dir);
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << name << r.err;
    EXPECT_EQ(r.out.rfind("certificate of " + name, 0), 0u) << r.out.substr(0, 300);
    std::string head = r.out.substr(0, r.out.find("gains and limits:"));
    std::replace(head.begin(), head.end(), '\n', ' ');  // wrapped at spaces where the path's length puts the breaks
    EXPECT_THAT(head, HasSubstr("guaranteed attitude error: |x1 − x1d| <= ")) << name;
    EXPECT_THAT(head, HasSubstr("× the settle band 0.01 rad")) << name;
    const auto cert = nlohmann::json::parse(testing::read_file(dir / ("cert_" + name) / "certificate.json"));
    const double g = cert["guarantee"]["theorem1_attitude_error"].get<double>();
    const nlohmann::json* res = row(cert, "T1s.residual", "all");
    ASSERT_NE(res, nullptr);
    EXPECT_NEAR(g, std::sqrt(2 * (*res)["value"].get<double>()) + 0.2, kGuaranteeTol) << name;  // (10), λ̄1 = certify.box.lambda1
    // the verdict is the guarantee's: NOT CERTIFIED on G.attitude_band alone, whose value is g
    EXPECT_EQ(r.exit_code, 1) << name << r.err;
    const nlohmann::json* band = row(cert, "G.attitude_band", "all");
    ASSERT_NE(band, nullptr) << name;
    EXPECT_DOUBLE_EQ((*band)["value"].get<double>(), g) << name;
    EXPECT_EQ((*band)["holds"], false) << name;
    EXPECT_THAT(r.err, HasSubstr("required checks fail: G.attitude_band[all]\n")) << name;
    // F450 starts inside its residual set (V0 = 0.046 < V_res = 0.26): its time rows hold trivially,
    // and T1s.direct's proof on the single level V = V_res is not run (it would cover no state)
    if (name == "f450") {
      const nlohmann::json* settle = row(cert, "T1s.settling_bound", "all");
      ASSERT_NE(settle, nullptr);
      EXPECT_EQ((*settle)["vacuous"], true);
      EXPECT_EQ((*settle)["holds"], true);
      const nlohmann::json* direct = row(cert, "T1s.direct", "all");
      ASSERT_NE(direct, nullptr);
      EXPECT_NE((*direct)["evidence"], "proved");
      EXPECT_THAT((*direct)["note"].get<std::string>(), HasSubstr("is the single level V = V_res"));
      EXPECT_THAT((*direct)["note"].get<std::string>(), ::testing::Not(HasSubstr("stays in the proved set")));
    }
  }
}

}  // namespace
}  // namespace quadcert
