// Every output states what it describes: resolved_parameters_json lists the values the
// run used — the file's own and the defaults — and provenance_json adds the config's SHA-256,
// the version, the git revision, the defaults applied and the warnings.
#include "reports/formats/resolved_parameters.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/formats/build_info.h"
#include "tests/shipped_configs.h"

namespace quadcert::reports {
namespace {

std::string s2_text() { return quadcert::testing::shipped_config_text("paper_s2"); }

config::Config s2_with(const std::string& from, const std::string& to) {
  std::string s = s2_text();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return config::parse_config(s, "s2.yaml");
}

TEST(ResolvedParameters, StateTheGainsLimitsAndDisturbanceThatRan) {
  const config::Config cfg = s2_with("C1: [3.75, 3.75, 3.75]", "C1: [3.5, 3.75, 4.25]");
  const auto j = resolved_parameters_json(cfg);
  EXPECT_EQ(j["controller"]["C1"], nlohmann::json::array({3.5, 3.75, 4.25}));
  EXPECT_EQ(j["controller"]["K1"][0].get<double>(), cfg.loop.gains.K1[0]);
  EXPECT_EQ(j["controller"]["m"].get<int>(), 99);
  EXPECT_EQ(j["plant"]["u_max"][2].get<double>(), cfg.loop.plant.u_max[2]);
  EXPECT_EQ(j["plant"]["J"][0].get<double>(), cfg.loop.plant.J[0]);
  EXPECT_EQ(j["observer"]["k"][1].get<double>(), cfg.loop.fdo.k[1]);
  EXPECT_EQ(j["disturbance"]["kind"].get<std::string>(), std::string(model::to_string(cfg.loop.disturbance.kind)));
  EXPECT_EQ(j["simulation"]["integrator"]["rtol"].get<double>(), cfg.simulation.integrator.rtol);
  EXPECT_EQ(j["runs"].size(), cfg.runs.size());
  EXPECT_EQ(j["runs"][0]["controller"].get<std::string>(), "fdoacm");
  EXPECT_EQ(j["metrics"]["settle_band"].get<double>(), cfg.metrics.settle_band);
  EXPECT_EQ(j["certify"]["require"].get<std::vector<std::string>>(), cfg.certify.policy.require);
  // a default the file does not set still appears with the value used
  EXPECT_EQ(j["controller"]["guard_eps"].get<double>(), cfg.loop.gains.guard_eps);
}

TEST(ResolvedParameters, ProvenanceCarriesHashVersionRevisionDefaultsAndWarnings) {
  config::Config cfg = s2_with("C1: [3.75, 3.75, 3.75]", "C1: [3.75, 3.75, 3.75]");
  cfg.defaults_applied = {"simulation.integrator.rtol = 1e-08"};
  cfg.warnings = {Problem{"plant.J", "[11, 11, 21]", "outside the range of real multirotors", 3, 0}};
  const auto j = provenance_json(cfg);
  EXPECT_EQ(j["config_sha256"].get<std::string>(), cfg.sha256);
  EXPECT_EQ(j["config_sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(j["version"].get<std::string>(), tool_version());
  EXPECT_FALSE(j["git_revision"].get<std::string>().empty());
  EXPECT_EQ(j["defaults_applied"], nlohmann::json::array({"simulation.integrator.rtol = 1e-08"}));
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_NE(j["warnings"][0].get<std::string>().find("plant.J"), std::string::npos);
  EXPECT_EQ(j["resolved_parameters"], resolved_parameters_json(cfg));
}

}  // namespace
}  // namespace quadcert::reports
