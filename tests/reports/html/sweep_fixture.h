// Hand-written sweep run directories (as texts) in the format `quadcert sweep` writes:
// a 3 × 2 grid over two parameters with one failed point, a one-parameter grid, and a Monte
// Carlo design of 20 points (one timeout, one invalid). The numbers are made up; the layout is
// the engine's: sweep.csv `index,<paths>,status,message,<quantities>`, an empty cell for a value
// a point does not have, a message CSV-quoted.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/binomial.h"
#include "reports/formats/csv_number.h"
#include "reports/html/run_inputs.h"

namespace quadcert::reports::testing {

/// The failed point's message: a comma, quotes and markup (the report must escape it).
inline const std::string kFailedMessage = "step size underflow at t = 1.25, in \"rk45\" <b>x</b>";

inline std::string csv_quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

inline nlohmann::json sweep_columns() {
  return nlohmann::json::array({{{"name", "settling_time_p"}, {"unit", "s"}, {"description", "roll settling time"}},
                                {{"name", "ise_p"}, {"unit", "rad^2 s"}, {"description", "integral of the squared roll error"}},
                                {{"name", "spec_pass"}, {"unit", "1"}, {"description", "the margins' performance spec holds"}}});
}

inline nlohmann::json sweep_json_base(const nlohmann::json& design, const nlohmann::json& counts) {
  return {{"command", "quadcert sweep"}, {"version", "test"},
          {"config", {{"path", "c.yaml"}, {"name", "paper_s2"}, {"sha256", "0123456789abcdef0123"}}},
          {"run", "fdoacm"}, {"what", {"metrics"}}, {"design", design}, {"columns", sweep_columns()}, {"counts", counts},
          {"probabilities", nlohmann::json::array()}, {"worst", nlohmann::json::array()},
          {"ranks", 1}, {"jobs", 2}, {"chunks", 3}, {"resumed_chunks", 0}, {"wall_s", 1.5}, {"evidence", "simulated"}};
}

/// 3 × 2 grid: controller.C1[0] ∈ {2, 5, 8} (fastest), plant.J[2] ∈ {0.01, 0.02}; point 4
/// (C1 = 5, J = 0.02) failed. settling_time_p = 0.1·C1 + 100·J (point 0: 1.2).
inline FileTexts sweep_grid_2d() {
  const double xs[3] = {2, 5, 8}, ys[2] = {0.01, 0.02};
  std::string csv = "index,controller.C1[0],plant.J[2],status,message,settling_time_p,ise_p,spec_pass\n";
  for (int i = 0; i < 6; ++i) {
    const double x = xs[i % 3], y = ys[i / 3];
    csv += std::to_string(i) + "," + csv_number(x) + "," + csv_number(y) + ",";
    if (i == 4) csv += "failed," + csv_quote(kFailedMessage) + ",,,\n";
    else csv += "ok,," + csv_number(0.1 * x + 100 * y) + "," + csv_number(1e-3 * x * y) + "," + (x < 8 ? "1" : "0") + "\n";
  }
  nlohmann::json design = {{"kind", "grid"}, {"points", 6}, {"samples", 0}, {"seed", 1}, {"sampler", "sobol"},
                           {"params", {{{"path", "controller.C1[0]"}, {"spec", "2:8:3"}, {"kind", "grid"}, {"values", {2, 5, 8}},
                                        {"lo", 2}, {"hi", 8}, {"mu", nullptr}, {"sigma", nullptr}, {"nominal", 4.0}},
                                       {{"path", "plant.J[2]"}, {"spec", "0.01,0.02"}, {"kind", "list"}, {"values", {0.01, 0.02}},
                                        {"lo", 0.01}, {"hi", 0.02}, {"mu", nullptr}, {"sigma", nullptr}, {"nominal", 0.0154}}}}};
  nlohmann::json j = sweep_json_base(design, {{"ok", 5}, {"failed", 1}, {"timeout", 0}, {"invalid", 0}});
  j["worst"] = nlohmann::json::array({{{"quantity", "settling_time_p"}, {"index", 5}, {"value", 2.8},
                                       {"params", {{"controller.C1[0]", 8}, {"plant.J[2]", 0.02}}}}});
  return {{"sweep.json", j.dump(2) + "\n"}, {"sweep.csv", csv}};
}

/// One grid parameter, 5 points, point 2 timed out.
inline FileTexts sweep_grid_1d() {
  std::string csv = "index,controller.C1[0],status,message,settling_time_p,ise_p,spec_pass\n";
  for (int i = 0; i < 5; ++i) {
    const double x = 2 + 1.5 * i;
    csv += std::to_string(i) + "," + csv_number(x) + (i == 2 ? ",timeout,per-point time limit 10 s,,,\n"
                                                           : ",ok,," + csv_number(3 / x) + "," + csv_number(0.01 / x) + ",1\n");
  }
  nlohmann::json design = {{"kind", "grid"}, {"points", 5}, {"samples", 0}, {"seed", 1}, {"sampler", "sobol"},
                           {"params", {{{"path", "controller.C1[0]"}, {"spec", "2:8:5"}, {"kind", "grid"}, {"values", {2, 3.5, 5, 6.5, 8}},
                                        {"lo", 2}, {"hi", 8}, {"mu", nullptr}, {"sigma", nullptr}, {"nominal", 4.0}}}}};
  return {{"sweep.json", sweep_json_base(design, {{"ok", 4}, {"failed", 0}, {"timeout", 1}, {"invalid", 0}}).dump() + "\n"},
          {"sweep.csv", csv}};
}

/// Monte Carlo, 20 points over plant.J[2] ~ normal and controller.C1[0] ~ uniform; point 7 timed
/// out, point 13 invalid; spec_pass holds at 14 of the 18 others (fails at points 0, 6, 12, 18);
/// point 19 has no ise_p (an empty cell).
inline FileTexts sweep_monte_carlo() {
  std::string csv = "index,plant.J[2],controller.C1[0],status,message,settling_time_p,ise_p,spec_pass\n";
  long pass = 0;
  for (int i = 0; i < 20; ++i) {
    const double j = 0.0154 * (1 + 0.05 * std::sin(1.7 * i)), c = 2 + 6 * std::fmod(0.618034 * i, 1.0);
    csv += std::to_string(i) + "," + csv_number(j) + "," + csv_number(c) + ",";
    if (i == 7) { csv += "timeout,per-point time limit 10 s,,,\n"; continue; }
    if (i == 13) { csv += "invalid,\"plant.J[2] = -1, must be > 0\",,,\n"; continue; }
    const bool ok = i % 6 != 0;
    pass += ok;
    csv += "ok,," + csv_number(0.5 + 0.05 * i) + "," + (i == 19 ? std::string() : csv_number(1e-4 * (1 + i))) + "," + (ok ? "1" : "0") + "\n";
  }
  nlohmann::json design = {{"kind", "monte_carlo"}, {"points", 20}, {"samples", 20}, {"seed", 7}, {"sampler", "sobol"},
                           {"params", {{{"path", "plant.J[2]"}, {"spec", "normal(0.0154,0.00077)"}, {"kind", "normal"}, {"lo", nullptr},
                                        {"hi", nullptr}, {"mu", 0.0154}, {"sigma", 0.00077}, {"nominal", 0.0154}},
                                       {{"path", "controller.C1[0]"}, {"spec", "uniform(2,8)"}, {"kind", "uniform"}, {"lo", 2},
                                        {"hi", 8}, {"mu", nullptr}, {"sigma", nullptr}, {"nominal", 4.0}}}}};
  nlohmann::json js = sweep_json_base(design, {{"ok", 18}, {"failed", 0}, {"timeout", 1}, {"invalid", 1}});
  const auto ci = analysis::clopper_pearson(pass, 18);
  js["probabilities"] = nlohmann::json::array({{{"name", "spec_pass"}, {"description", "the margins: performance spec holds"},
                                                {"successes", pass}, {"trials", 18}, {"p", ci.p}, {"ci95", {ci.lo, ci.hi}},
                                                {"method", "Clopper-Pearson"}}});
  js["worst"] = nlohmann::json::array({{{"quantity", "settling_time_p"}, {"index", 19}, {"value", 1.45},
                                        {"params", {{"plant.J[2]", 0.0154}, {"controller.C1[0]", 2.0}}}}});
  return {{"sweep.json", js.dump(2) + "\n"}, {"sweep.csv", csv}};
}

/// run.json of a sweep directory listing `files`.
inline std::string sweep_manifest() {
  return nlohmann::json({{"command", "sweep"}, {"version", "test"}, {"git_revision", "test"}, {"config", "c.yaml"},
                         {"config_sha256", "0123456789abcdef0123"}, {"files", {"sweep.json", "sweep.csv"}}}).dump() + "\n";
}

}  // namespace quadcert::reports::testing
