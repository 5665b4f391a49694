// studies/tune_simulated.cc: the derivative-free stage of tune on Scenario 2 (3-s horizon,
// controller.C1 free). Known answers: from gains that already pass the simulated tests the
// feasibility search ends with violation 0; the ISE search never returns a point worse than its
// start (Nelder–Mead keeps the best vertex, and the start is one); with the printed constants (all
// 1) T1s.h1's first entry 2c1 − k1² − b1² − 2a is at most 1.3 for c1 <= 15, against its scale
// |7.5 − 25.0025 − 2a| ≈ 21 at the file, so no C1 in the box keeps μ = 0.5 and every point is
// refused without a simulation.
#include "studies/tune_simulated.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "analysis/metrics.h"
#include "analysis/tune_solver.h"
#include "configs/tune_section.h"
#include "model/disturbance.h"
#include "proofs_numeric/theorem1.h"

namespace quadcert::studies {
namespace {

struct Setup {
  config::Config cfg;
  analysis::TuneParams params;
  std::unique_ptr<analysis::tune::CertificateProblem> cp;
  SimulatedSearchInputs in;
};

std::unique_ptr<Setup> s2_c1(double margin) {
  auto s = std::make_unique<Setup>();
  std::ifstream f(std::string(QUADCERT_SOURCE_DIR) + "/configs/paper_s2.yaml");
  std::stringstream ss;
  ss << f.rdbuf();
  std::string text = ss.str();
  text.replace(text.find("horizon: 10.0"), 13, "horizon: 3.0");
  s->cfg = config::parse_config(text + "\ntune:\n  free: [controller.C1]\n  ise_evaluations: 30\n", "s2.yaml");
  s->params = config::read_tune(s->cfg, "fdoacm");
  s->params.margin = margin;
  analysis::tune::SmoothInputs si;
  si.gains = s->cfg.loop.gains;
  si.fdo = s->cfg.loop.fdo;
  si.vartheta = model::Disturbance(s->cfg.loop.disturbance).rate_bound(0.0, 3.0);
  si.a = proofs::a_norm(s->cfg.certify.theta_max);
  si.variables = s->params.free;
  si.margin = margin;
  s->cp = std::make_unique<analysis::tune::CertificateProblem>(si);
  s->in.cfg = &s->cfg;
  s->in.root = YAML::Load(s->cfg.text);
  Problems ps;
  s->in.paths = {config::parse_param_path("controller.C1", "tune.free", ps)};
  s->in.cp = s->cp.get();
  // the certificate constants of Stage 1's optimum (the printed constants fail T1s.h1)
  s->in.y_constants = analysis::tune::solve_smooth(s->cp->problem(), s->cp->file_point()).y;
  const auto& run = s->cfg.runs.front();
  const auto mr = analysis::simulate_with_metrics(s->cfg.loop_for(run), s->cfg.simulation_for(run), s->cfg.metrics);
  for (const auto& c : mr.metrics.channel) s->in.ise_file += c.ise;
  return s;
}

TEST(TuneSimulated, FeasibilityFromPassingGainsEndsWithoutViolation) {
  const auto s = s2_c1(0.05);
  const SimulatedSearch r = simulated_search(s->in, s->params, {3.75}, SimulatedGoal::kFeasibility);
  EXPECT_EQ(r.violation, 0.0);
  EXPECT_EQ(r.cost, 0.0);
  EXPECT_LE(r.evaluations, s->params.ise_evaluations);
  EXPECT_GT(r.simulations, 0);
  ASSERT_EQ(r.gains.size(), 1u);
  EXPECT_GE(r.gains[0], s->params.free[0].lo);
  EXPECT_LE(r.gains[0], s->params.free[0].hi);
}

TEST(TuneSimulated, IseSearchIsNoWorseThanItsStart) {
  const auto s = s2_c1(0.05);
  const SimulatedSearch r = simulated_search(s->in, s->params, {3.75}, SimulatedGoal::kIse);
  // at the start the cost is ISE/ISE_file = 1 (the same run), with no violation
  EXPECT_LE(r.cost, 1.0 + 1e-12);
  EXPECT_EQ(r.violation, 0.0);
}

TEST(TuneSimulated, AMarginNoRowCanKeepRefusesEveryPointUnsimulated) {
  auto s = s2_c1(0.5);
  s->in.y_constants = s->cp->file_point();  // the printed constants
  const SimulatedSearch r = simulated_search(s->in, s->params, {3.75}, SimulatedGoal::kFeasibility);
  EXPECT_EQ(r.simulations, 0);
  EXPECT_TRUE(std::isinf(r.violation));
  EXPECT_GE(r.cost, 1e6);
}

}  // namespace
}  // namespace quadcert::studies
