// A user's own airframe end to end (issues 9 and 11): the starter of `quadcert init --airframe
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

TEST(OwnAirframe, StarterFailsForItsStatedReasonAndTheWindyFileCertifies) {
  const fs::path dir = testing::scratch_dir("own_airframe");
  const fs::path starter = dir / "mine.yaml";
  ASSERT_EQ(testing::run_quadcert({"init", "--airframe", "crazyflie21", starter.string()}, dir).exit_code, 0);
  auto r = testing::run_quadcert({"certify", starter.string(), "--samples", "300", "--out", (dir / "starter").string()}, dir);
  ASSERT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("NOT CERTIFIED"));
  EXPECT_THAT(r.err, HasSubstr("T2s.time_bound_levels[r] (vacuous)"));
  const auto bad = nlohmann::json::parse(testing::read_file(dir / "starter/certificate.json"));
  EXPECT_EQ(bad["certified"], false);
  const nlohmann::json* yaw = row(bad, "T2s.time_bound_levels", "r");
  ASSERT_NE(yaw, nullptr);
  EXPECT_EQ((*yaw)["vacuous"], true);
  EXPECT_EQ((*yaw)["holds"], false);

  const fs::path windy = fs::path(QUADCERT_SOURCE_DIR) / "configs/crazyflie21_wind.yaml";
  r = testing::run_quadcert({"certify", windy.string(), "--samples", "300", "--out", (dir / "windy").string()}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("CERTIFIED — every required check holds"));
  const auto good = nlohmann::json::parse(testing::read_file(dir / "windy/certificate.json"));
  EXPECT_EQ(good["certified"], true);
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

// Issue 27's two airframes are example files (examples/airframes/): both track in simulation, and
// certify's first lines state what the certificate guarantees in radians of attitude error —
// Theorem 1's residual, from V_res, against the settle band (the theorems' budget kept small here:
// this is about what is stated).
TEST(OwnAirframe, ExampleAirframesTrackAndCertifyStatesTheGuaranteeInAttitudeTerms) {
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
    EXPECT_NEAR(g, std::sqrt(2 * (*res)["value"].get<double>()) + 0.2, 1e-12) << name;  // (10), λ̄1 = certify.box_lambda1
  }
}

}  // namespace
}  // namespace quadcert
