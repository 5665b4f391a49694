// A filled analysis::TuneResult for the tune.json and tune-section tests: every field set, a NaN in
// a constraint and a start, text with HTML metacharacters, one failing constraint after tuning.
#pragma once

#include <cmath>
#include <limits>

#include "analysis/tune.h"

namespace quadcert::reports::testing {

inline proofs::Check tune_check(const std::string& id, const std::string& ch, double value, bool holds, bool required) {
  proofs::Check c;
  c.id = id;
  c.channel = ch;
  c.form = quadcert::proofs::CheckForm::kSound;
  c.value = value;
  c.margin = value;
  c.holds = holds;
  c.required = required;
  c.ref = "Theorem 1";
  c.note = "h1 = min(2c1 - k1^2, ...)";
  c.latex = "h_1 > 0";
  c.evidence = quadcert::proofs::CheckEvidence::kComputed;
  return c;
}

inline analysis::TuneResult filled_tune_result() {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  analysis::TuneResult r;
  r.status = analysis::TuneResult::Status::kTuned;
  r.message = "tuned: every required row holds <with> margin 0.05 & more";
  r.objective = analysis::TuneObjective::kMargin;
  r.objective_before = -0.25;
  r.objective_after = 0.0731;
  r.variables = {{"controller.C1", 0.9375, 15, 3.75}, {"observer.k[2]", 25, 400, 100}};
  r.gains_before = {3.75, 100};
  r.gains_after = {5.125, 87.5};
  r.constraints = {{"T1s.h1", "p", "e1", -0.25, 0.0731, true, proofs::CheckEvidence::kComputed, false, true},
                   {"T2s.Pi", "q", "r0,+", 0.5, nan, true, proofs::CheckEvidence::kComputed, true, false},
                   {"S.authority", "all", "", 0.2, -0.0417, false, proofs::CheckEvidence::kSimulated, true, false},
                   // a verdict without a numeric margin (holds): not "not computable"
                   {"S.sampled_data", "all", "", nan, nan, false, proofs::CheckEvidence::kComputed, true, true}};
  r.closest = "";
  r.starts = {{0, "Solve_Succeeded", 31, 64, 0.0731, true}, {1, "Infeasible_Problem_Detected", 12, 30, nan, false}};
  r.trials = {{0, 1, false, "S.authority: peak |u| 1.04 u_max"}, {0, 0.5, true, ""}};
  r.random_search_best = 0.0412;
  r.random_search_evaluations = 94;
  r.wall_seconds = 12.5;
  r.certificate_before = {tune_check("T1s.h1", "p", -0.25, false, true), tune_check("T2s.P", "q", 0.3, true, true),
                          tune_check("T2.Pi", "r", 0.1, true, false)};
  r.certificate_after = {tune_check("T1s.h1", "p", 0.0731, true, true), tune_check("T2s.P", "q", 0.29, true, true),
                         tune_check("T2.Pi", "r", -0.2, false, false)};
  r.certificate_after[0].ratio_to_simulation = 3.5;
  r.ise_before = 0.0123;
  r.ise_after = 0.0189;
  r.peak_u_before = 0.61;
  r.peak_u_after = 0.83;
  r.tuned_yaml = "name: paper_s2\ncontroller:\n  C1: [5.125, 5.125, 5.125]\n";
  r.source_file = "configs/<paper_s2>.yaml";
  return r;
}

}  // namespace quadcert::reports::testing
