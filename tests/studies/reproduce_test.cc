// studies/reproduce.h: bad options are listed together before any work; a missing file is an
// InputError naming it; the claims of summary.json — computed in the parent from the records that
// travelled back from the worker processes (common/wire.h) — equal the claims of the same runs
// simulated here, so not a bit of a record is lost on the way; the files are the documented set.
#include "studies/reproduce.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "analysis/metrics.h"
#include "configs/config.h"
#include "controllers/homogeneous_observer.h"
#include "model/disturbance.h"
#include "studies/paper/claims.h"

namespace quadcert::studies {
namespace {

namespace fs = std::filesystem;

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The paper's files on short horizons with a small direct check, in a scratch directory.
fs::path small_configs() {
  const fs::path src = fs::path(QUADCERT_SOURCE_DIR) / "configs";
  const fs::path dir = fs::temp_directory_path() / ("quadcert_reproduce_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const auto& [name, horizon] : {std::pair{"paper_s1.yaml", "1.0"}, {"paper_s2.yaml", "3.0"}, {"paper_fig3.yaml", "1.0"}}) {
    std::string text = text_of(src / name);
    text.replace(text.find("horizon: 10.0"), 13, std::string("horizon: ") + horizon);
    if (std::string(name) != "paper_fig3.yaml" && text.find("\ncertify:") == std::string::npos)
      text += "\ncertify:\n  direct: {samples: 300, starts: 1, max_iter: 10}\n";
    // The claims come from the runs; S2's reachable tube (its R.* rows) is proved in ReachCli.*
    // and ReachStudy.*, and would take three of this test's four minutes under the sanitizers.
    if (const auto at = text.find("  certify: true "); at != std::string::npos) text.replace(at, 16, "  certify: false");
    std::ofstream(dir / name) << text;
  }
  return dir;
}

TEST(Reproduce, EveryBadOptionIsListedBeforeAnyWork) {
  ReproduceOptions o;
  o.worst_case = "all";
  o.margins = "quick";
  o.roa = "huge";
  o.jobs = 0;
  try {
    run_reproduce(o);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    std::set<std::string> fields;
    for (const auto& p : e.problems()) fields.insert(p.field);
    EXPECT_EQ(fields, (std::set<std::string>{"configs_dir", "worst_case", "margins", "roa", "jobs"})) << e.what();
  }
}

TEST(Reproduce, AMissingConfigIsAnInputErrorNamingIt) {
  ReproduceOptions o;
  o.configs_dir = (fs::temp_directory_path() / "quadcert_no_such_dir").string();
  try {
    run_reproduce(o);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("paper_s1.yaml"), std::string::npos) << e.what();
  }
}

TEST(Reproduce, ClaimsFromTheWorkersRecordsEqualTheClaimsOfTheSameRunsHere) {
  const fs::path dir = small_configs();
  ReproduceOptions o;
  o.configs_dir = dir.string();
  o.worst_case = o.margins = o.roa = "none";
  o.jobs = 2;
  std::vector<std::string> lines;
  const ReproduceResult r = run_reproduce(o, [&](const std::string& l) { lines.push_back(l); });

  std::set<std::string> names;
  for (const auto& [name, text] : r.files) names.insert(name);
  for (const char* f : {"s1_facm.csv", "s1_ndi.csv", "s2_fdoacm.csv", "s2_facm.csv", "s2_ccfntsm.csv", "fig3.csv",
                        "full/s2_fdoacm.csv", "full/fig3.csv", "certificate_paper_s1.json", "certificate_paper_s2.json",
                        "summary.json", "index.html"})
    EXPECT_TRUE(names.count(f)) << f;
  EXPECT_FALSE(names.count("worst_case.json") || names.count("margins.json") || names.count("roa.json"));
  EXPECT_EQ(r.summary.dump(2) + "\n", r.files.at("summary.json"));
  EXPECT_EQ(r.claims_total, static_cast<int>(r.summary["claims"].size()));

  // The same claims from runs simulated in this process.
  const config::Config s1 = config::load_config((dir / "paper_s1.yaml").string());
  const config::Config s2 = config::load_config((dir / "paper_s2.yaml").string());
  const config::Config f3 = config::load_config((dir / "paper_fig3.yaml").string());
  auto sig = [](const config::Config& c, const char* controller, const char* role) {
    const auto& spec = c.run(controller);
    const analysis::MetricsRun mr = analysis::simulate_with_metrics(c.loop_for(spec), c.simulation_for(spec), c.metrics);
    return run_signals(role, spec.label, mr.result.records, mr.metrics);
  };
  ClaimInputs ci;
  ci.s1_facm = sig(s1, "facm", "s1_facm");
  ci.s1_ndi = sig(s1, "ndi", "s1_ndi");
  ci.s2_fdoacm = sig(s2, "fdoacm", "s2_fdoacm");
  ci.s2_facm = sig(s2, "facm", "s2_facm");
  ci.s2_ccfntsm = sig(s2, "ccfntsm", "s2_ccfntsm");
  const auto& spec = s2.run("fdoacm");
  const auto sim = s2.simulation_for(spec);
  for (const auto& jump : model::Disturbance(s2.loop_for(spec).disturbance).jumps(sim.t0, sim.t0 + sim.horizon))
    ci.s2_steps.push_back(jump.time);
  ci.fig3 = fig3_signals(controllers::simulate_fig3(*f3.fig3).records);
  ci.settle_band = s2.metrics.settle_band;
  ci.observer_after = s2.metrics.observer_after;
  EXPECT_EQ(claims_json(evaluate_claims(ci)).dump(), r.summary["claims"].dump());
  EXPECT_FALSE(lines.empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadcert::studies
