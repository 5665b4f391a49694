// A small synthetic run directory (as texts) for the report tests: the five runs of reproduce
// with made-up smooth signals, a fig3.csv, and a summary.json referring to them.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "reports/html/run_inputs.h"
#include "reports/formats/trajectory_csv.h"

namespace quadcert::reports::testing {

inline std::string synthetic_csv(double phase, std::size_t rows = 400) {
  std::vector<controllers::Record> recs(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    auto& r = recs[i];
    const double t = 0.005 * static_cast<double>(i);
    r.t = t;
    for (int j = 0; j < 3; ++j) {
      r.x1d[j] = 0.3 * std::sin(t + j);
      r.x1[j] = r.x1d[j] + 0.2 * std::exp(-2 * t) * std::cos(3 * t + phase);
      r.x2[j] = r.x2d[j] = r.e1[j] = r.e2[j] = 0;
      r.u[j] = 0.05 * std::sin(5 * t + phase);
      r.u1[j] = std::clamp(r.u[j], -0.03, 0.03);
      r.lambda1[j] = 0.01 * std::exp(-3 * t);
      r.lambda2[j] = 0.1 * std::exp(-3 * t);
      r.d[j] = t < 1 ? -3 : 2;
      r.dhat[j] = r.dhat_obs[j] = r.d[j] * (1 - std::exp(-10 * t));
      r.xhat2[j] = 0;
    }
  }
  return trajectory_csv(recs);
}

inline FileTexts synthetic_run(const std::string& label0 = "FACM") {
  FileTexts f;
  nlohmann::json runs = nlohmann::json::array();
  const char* roles[] = {"s1_facm", "s1_ndi", "s2_fdoacm", "s2_facm", "s2_ccfntsm"};
  int k = 0;
  for (const char* role : roles) {
    const std::string csv = std::string(role) + ".csv";
    f[csv] = synthetic_csv(0.3 * k);
    nlohmann::json m = nlohmann::json::object();
    for (const char* ch : {"p", "q", "r"})
      m[ch] = {{"settling_time", 1.5}, {"overshoot", 0.01}, {"iae", 0.2}, {"peak_lambda1", 0.01}, {"peak_u_ratio", 1.6}};
    runs.push_back({{"role", role},
                    {"scenario", k < 2 ? "paper_s1" : "paper_s2"},
                    {"label", k == 0 ? label0 : std::string(role)},
                    {"controller", "facm"},
                    {"csv", csv},
                    {"u_max", {0.03, 0.03, 0.005}},
                    {"integrator", {{"kind", "rk4"}, {"dt", 1e-5}}},
                    {"metrics", m}});
    ++k;
  }
  std::string fig3 = "t,x,d,dhat_fdo,dhat_hom\n";
  for (int i = 0; i < 300; ++i) {
    const double t = 0.01 * i;
    fig3 += std::to_string(t) + ",0," + std::to_string(std::sin(t)) + "," + std::to_string(0.9 * std::sin(t)) + "," +
            std::to_string(0.8 * std::sin(t)) + "\n";
  }
  f["fig3.csv"] = fig3;
  nlohmann::json summary = {
      {"version", "test"},
      {"title", "synthetic"},
      {"configs", {{{"name", "paper_s1"}, {"path", "configs/paper_s1.yaml"}, {"sha256", "abc"}, {"text", "a: <1>\n"}}}},
      {"runs", runs},
      {"fig3", {{"csv", "fig3.csv"}}},
      {"claims",
       {{{"id", "S1.x"}, {"scenario", "Scenario 1"}, {"paper", "p"}, {"measured", "m"}, {"verdict", "holds"}},
        {{"id", "S1.y"}, {"scenario", "Scenario 1"}, {"paper", "p"}, {"measured", "m"}, {"verdict", "does not hold"}}}},
  };
  f["summary.json"] = summary.dump(2);
  return f;
}

inline std::string synthetic_certificate(int checks) {
  nlohmann::json c = {{"config", "configs/paper_s2.yaml"}, {"config_sha256", "abc"}, {"version", "test"}};
  c["checks"] = nlohmann::json::array();
  for (int i = 0; i < checks; ++i)
    c["checks"].push_back({{"id", "T1.h" + std::to_string(i)},
                           {"channel", "p"},
                           {"form", "printed"},
                           {"value", 1.5 - i},
                           {"margin", 1.5 - i},
                           {"holds", i == 0},
                           {"required", true},
                           {"ref", "(27)"},
                           {"note", ""},
                           {"latex", "h_1 = \\min\\{2c_1 - k_1^2 - b_1^2,\\; 2c_3 - k_3^2\\} > 0"}});
  return c.dump();
}

/// synthetic_certificate(3) with two required rows that hold only vacuously: row 0 by its note
/// (VACUOUS), row 1 by its `vacuous` field; row 2 fails.
inline nlohmann::json vacuous_certificate() {
  auto c = nlohmann::json::parse(synthetic_certificate(3));
  c["checks"][0]["holds"] = true;
  c["checks"][0]["note"] = "bound 0 s; VACUOUS: the initial state is already inside the residual set";
  c["checks"][1]["vacuous"] = true;
  return c;
}

}  // namespace quadcert::reports::testing
