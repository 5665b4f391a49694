#include "reports/html/page.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "analysis/worst_case.h"
#include "common/errors.h"
#include "reports/html/certificate_html.h"
#include "reports/html/margins_html.h"
#include "reports/html/figures.h"
#include "reports/html/section.h"
#include "reports/html/roa_html.h"
#include "reports/html/run_html.h"
#include "reports/html/sweep_html.h"
#include "reports/html/tube_html.h"
#include "reports/html/tune_html.h"
#include "reports/html/flight_log_html.h"
#include "reports/html/web_assets.h"
#include "reports/html/worst_case_html.h"

namespace quadcert::reports {
namespace {

using nlohmann::json;

/// `j` as JSON text safe inside <script type="application/json">: every '<' becomes \u003c
/// (it can only occur inside strings), so no "</script" or "<!--" can appear.
std::string script_json(const json& j) {
  const std::string s = j.dump();
  std::string out;
  out.reserve(s.size() + 64);
  for (char c : s) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

std::string verdict_class(const std::string& v) {
  if (v == "holds") return "holds";
  if (v == "does not hold") return "fails";
  return "na";
}

std::string claims_section(const json& summary) {
  std::string h;
  const json& claims = summary["claims"];
  int hold = 0, fail = 0, und = 0;
  for (const auto& c : claims) {
    const std::string v = cell_text(c, "verdict");
    (v == "holds" ? hold : v == "does not hold" ? fail : und)++;
  }
  h += "<section id=\"claims\"><h2>The paper says / we measured</h2>\n";
  h += fmt::format(
      "<p>{} claims of the paper's Section 4 (MODEL.md §7), each checked against our simulation: "
      "<span class=\"badge holds\">{} hold</span> <span class=\"badge fails\">{} do not hold</span>{}. "
      "The verdicts are computed by <code>studies/paper/claims.cc</code> from the full-rate runs; the thresholds that make "
      "the paper's words quantitative are listed under the table.</p>\n",
      claims.size(), hold, fail, und ? fmt::format(" <span class=\"badge na\">{} undetermined</span>", und) : "");
  h += "<table class=\"claims\"><thead><tr><th>claim</th><th>figure</th><th>the paper says</th><th>we measured</th>"
       "<th>verdict</th></tr></thead><tbody>\n";
  for (const auto& c : claims) {
    const std::string v = cell_text(c, "verdict");
    h += fmt::format(
        "<tr id=\"claim-{}\"><td><b>{}</b><br><span class=\"mono\">{}</span></td><td>{}</td><td>{}</td>"
        "<td>{}<br><span class=\"caption\">{}</span></td><td class=\"verdict {}\">{}</td></tr>\n",
        html_escape(cell_text(c, "id")), html_escape(cell_text(c, "scenario")), html_escape(cell_text(c, "id")),
        html_escape(cell_text(c, "figure")), html_escape(cell_text(c, "paper")), html_escape(cell_text(c, "measured")),
        html_escape(cell_text(c, "definition")), verdict_class(v), html_escape(v));
  }
  h += "</tbody></table>\n";
  if (summary.contains("claim_thresholds")) {
    h += "<p class=\"note\">Thresholds: ";
    bool first = true;
    for (const auto& [k, v] : summary["claim_thresholds"].items()) {
      h += fmt::format("{}<code>{}</code> = {}", first ? "" : ", ", html_escape(k), cell_number(v));
      first = false;
    }
    h += ". Excess total variation of an estimate d̂ of d over a window is (TV(d̂) − TV(d)) / TV(d) with "
         "TV(v) = Σ|v<sub>i</sub> − v<sub>i−1</sub>| over the samples: 0 for an estimate that rises and falls "
         "exactly as d does, positive for chattering or overshoot. Slope reversals count sign changes of the "
         "sampled dd̂/dt after dropping slopes below the dead band.</p>\n";
  }
  h += "</section>\n";
  return h;
}

std::string figures_section(const json& figures) {
  std::string h = "<section id=\"figures\"><h2>The paper's figures, reproduced</h2>\n"
                  "<p class=\"note\">Interactive: drag to zoom (horizontally or as a box), double-click to reset, "
                  "hover for values, click a legend entry to hide or show that series. The panels of one figure "
                  "share their cursor. Plotted at the CSVs' 5 ms step, rounded to 6 significant digits.</p>\n";
  for (const auto& fig : figures) {
    const std::string id = fig["id"].get<std::string>();
    h += fmt::format("<div class=\"figure\" id=\"fig-{}\"><h3>{} <span class=\"paper\">— the paper's {}</span></h3>"
                     "<p class=\"caption\">{}</p><div class=\"grid{}\">\n",
                     html_escape(id), html_escape(fig["title"].get<std::string>()), html_escape(fig["paper"].get<std::string>()),
                     html_escape(fig["caption"].get<std::string>()), fig["columns"].get<int>() == 3 ? " three" : "");
    for (const auto& p : fig["panels"])
      h += fmt::format("<div class=\"plot\" data-panel=\"{}\"></div>\n", html_escape(p["id"].get<std::string>()));
    h += "</div></div>\n";
  }
  h += "</section>\n";
  return h;
}

std::string metrics_section(const json& summary) {
  struct Col {
    const char* key;
    const char* head;
  };
  const Col cols[] = {{"settling_time", "settling time (s)"},
                      {"first_entry_time", "first entry (s)"},
                      {"overshoot", "overshoot (rad)"},
                      {"iae", "IAE (rad·s)"},
                      {"ise", "ISE (rad²·s)"},
                      {"time_saturated", "time saturated (s)"},
                      {"last_saturated", "last saturated (s)"},
                      {"peak_u", "peak |u| (N·m)"},
                      {"peak_u_ratio", "peak |u|/u_max"},
                      {"peak_lambda1", "peak |λ1|"},
                      {"peak_lambda2", "peak |λ2|"},
                      {"observer_peak_after", "observer peak |d − d̂|"},
                      {"observer_rms_after", "observer RMS |d − d̂|"}};
  std::string h = "<section id=\"metrics\"><h2>Metrics per controller</h2>\n";
  h += fmt::format(
      "<p class=\"note\">Tracking error ε = x1 − x1d. Settling: |ε| ≤ {} rad from then to the end of the run (— : "
      "never; in Scenario 2 the disturbance steps at 2 s and 6 s knock every loop out of the band for a moment). "
      "Overshoot: largest excursion of ε past zero, opposite to its initial sign. Time saturated: time with "
      "|u| > u_max (commanded torque). Observer errors over t ≥ {} s. Computed at the full 1 ms rate "
      "(analysis/metrics.h).</p>\n",
      cell_number(summary.value("settle_band", json(nullptr))), cell_number(summary.value("observer_after", json(nullptr))));
  std::string last_scenario;
  for (const auto& r : summary["runs"]) {
    const std::string sc = cell_text(r, "scenario");
    if (sc != last_scenario) {
      if (!last_scenario.empty()) h += "</tbody></table>\n";
      h += fmt::format("<h3>{}</h3><table class=\"metrics\"><thead><tr><th>controller</th><th>channel</th>",
                       html_escape(cell_text(r, "scenario_title", sc)));
      for (const auto& c : cols) h += fmt::format("<th>{}</th>", html_escape(c.head));
      h += "</tr></thead><tbody>\n";
      last_scenario = sc;
    }
    for (int j = 0; j < 3; ++j) {
      const json& m = r["metrics"].value(kRateCol[j], json::object());
      h += "<tr>";
      if (j == 0) h += fmt::format("<td rowspan=\"3\"><b>{}</b></td>", html_escape(cell_text(r, "label")));
      h += fmt::format("<td>{}</td>", kChannelName[j]);
      for (const auto& c : cols) h += fmt::format("<td class=\"num\">{}</td>", cell_number(m.value(c.key, json(nullptr))));
      h += "</tr>\n";
    }
  }
  if (!last_scenario.empty()) h += "</tbody></table>\n";
  h += "</section>\n";
  return h;
}


std::string integrator_text(const json& i) {
  const std::string kind = cell_text(i, "kind");
  if (kind == "rk4") return fmt::format("RK4, fixed step {} s", cell_text(i, "dt"));
  if (kind == "dopri5")
    return fmt::format("Dormand–Prince 5(4), rtol {}, atol {}, max step {} s", cell_text(i, "rtol"), cell_text(i, "atol"),
                       cell_text(i, "max_step"));
  return i.dump();
}

std::string config_section(const json& summary) {
  std::string h = "<section id=\"configuration\"><h2>Configuration</h2>\n"
                  "<p class=\"note\">Every parameter of the run: the parameter files as read, byte for byte, with "
                  "their SHA-256, and how each loop was integrated.</p>\n";
  h += "<table><thead><tr><th>file</th><th>scenario</th><th>SHA-256</th></tr></thead><tbody>\n";
  for (const auto& c : summary["configs"])
    h += fmt::format("<tr><td class=\"mono\">{}</td><td>{}</td><td class=\"mono\">{}</td></tr>\n", html_escape(cell_text(c, "path")),
                     html_escape(cell_text(c, "title")), html_escape(cell_text(c, "sha256")));
  h += "</tbody></table>\n";
  h += "<table><thead><tr><th>run</th><th>controller</th><th>d̂</th><th>integrator</th><th>output step (s)</th>"
       "<th>horizon (s)</th><th>rhs evaluations</th><th>CSV (5 ms)</th><th>CSV (full rate)</th></tr></thead><tbody>\n";
  for (const auto& r : summary["runs"]) {
    const json sim = r.value("simulation", json::object());
    h += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td class=\"mono\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
        "<td class=\"num\">{}</td><td class=\"mono\">{}</td><td class=\"mono\">{}</td></tr>\n",
        html_escape(cell_text(r, "label")), html_escape(cell_text(r, "controller")), html_escape(cell_text(r, "dhat")),
        html_escape(integrator_text(r.value("integrator", json::object()))), html_escape(cell_text(r, "output_dt")),
        html_escape(cell_text(r, "horizon")), html_escape(cell_text(sim, "rhs_evals")), html_escape(cell_text(r, "csv")),
        html_escape(cell_text(r, "full_csv")));
  }
  h += "</tbody></table>\n";
  for (const auto& c : summary["configs"]) {
    h += fmt::format("<details><summary>{} — <code>{}</code></summary><pre class=\"config\">{}</pre></details>\n",
                     html_escape(cell_text(c, "name")), html_escape(cell_text(c, "path")), html_escape(cell_text(c, "text", "")));
  }
  h += "</section>\n";
  return h;
}

}  // namespace

bool check_is_vacuous(const json& k) {
  if (!k.is_object()) return false;
  if (k.contains("vacuous") && k["vacuous"].is_boolean()) return k["vacuous"].get<bool>();
  return k.contains("note") && k["note"].is_string() && k["note"].get<std::string>().find("VACUOUS") != std::string::npos;
}

std::string html_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size() + s.size() / 8);
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string render_report_html(const RunInputs& in) {
  if (!web::available())
    throw std::runtime_error(
        "this quadcert was built without the report's front-end (reports/web/node_modules was missing when cmake "
        "ran): run `npm ci` in reports/web, re-run cmake and rebuild");
  const json& s = in.summary;
  const bool reproduce = in.has_reproduce_summary();
  Figures F(in);
  if (reproduce) {
    if (s.contains("fig3") && !s["fig3"].is_null()) fig3_figure(F, s);
    torque_figure(F, "fig4", "Torques against their limits (Scenario 1)", "Fig. 4",
                  "Applied torque u1 = sat(u) of FACM and NDI with the limits ±u_max (0.03, 0.03, 0.005 N·m).",
                  {"s1_facm", "s1_ndi"});
    tracking_figure(F, "fig5", "Attitude tracking and errors (Scenario 1)", "Fig. 5",
                    "Desired and actual attitude, and the tracking error, of FACM and NDI with the disturbance known.",
                    {"s1_facm", "s1_ndi"});
    lambda_figure(F, "fig6", "Anti-saturation auxiliary states (Scenario 1)", "Fig. 6",
                  "λ1 and λ2 of FACM's auxiliary system (12)–(13); NDI has none.", "s1_facm");
    tracking_figure(F, "fig7", "Attitude tracking and errors under the Table 1 disturbance (Scenario 2)", "Fig. 7",
                    "FDOACM, FACM without observer and CCFNTSM [46] under the unknown disturbance of Table 1.",
                    {"s2_fdoacm", "s2_facm", "s2_ccfntsm"});
    lambda_figure(F, "fig8", "Anti-saturation auxiliary states with the observer (Scenario 2)", "Fig. 8",
                  "λ1 and λ2 of FDOACM.", "s2_fdoacm");
    observer_figure(F, "fig9", {"s2_fdoacm", "s2_ccfntsm"});
    torque_figure(F, "s2u", "Torques against their limits (Scenario 2)", "Figs. 7–9 (torques not plotted there)",
                  "Applied torques of the three loops of Scenario 2 with the limit ±0.5 N·m.",
                  {"s2_fdoacm", "s2_facm", "s2_ccfntsm"});
  }

  // One layout for every run directory: each kind of file present adds its sections.
  std::string body;
  std::vector<std::pair<std::string, std::string>> nav;  // (id, entry)
  json extra_datasets = json::object(), extra_figures = json::array();
  auto add_section = [&](const Section& sec) {
    body += sec.html;
    nav.emplace_back(sec.id, sec.nav);
    for (const auto& [k, v] : sec.datasets.items()) extra_datasets[k] = v;
    for (const auto& f : sec.figures) extra_figures.push_back(f);
  };
  if (reproduce) {
    body += claims_section(s);
    body += figures_section(F.figures());
    body += metrics_section(s);
    nav.insert(nav.end(), {{"claims", "Paper says / we measured"}, {"figures", "Figures 3–9"}, {"metrics", "Metrics"}});
  } else if (in.has_simulate_summary()) {
    add_section(simulate_section(s, in.tables.at("trajectory.csv")));
  }
  if (reproduce || !in.certificates.empty()) {
    body += certificate_section(in);
    nav.emplace_back("certificate", "Certificate");
  }
  if (reproduce || in.worst_case) {
    body += worst_case_section(in, F);  // may add the worst-case figure
    nav.emplace_back("worst-case", "Worst case");
  }
  if (in.margins) add_section(margins_section(*in.margins));
  if (in.roa) add_section(roa_section(*in.roa));
  if (in.sweep) add_section(sweep_section(*in.sweep));
  if (in.tune) add_section(tune_section(in.tune->result, in.tune->trajectories));
  if (in.flight_log) add_section(flight_log_section(*in.flight_log));
  if (in.reach) add_section(tube_section(*in.reach));
  if (reproduce) {
    body += config_section(s);
    nav.emplace_back("configuration", "Configuration");
  } else {
    add_section(provenance_section(in));
  }

  json data = {{"datasets", F.datasets()}, {"figures", F.figures()}};
  for (const auto& [k, v] : extra_datasets.items()) data["datasets"][k] = v;
  for (const auto& f : extra_figures) data["figures"].push_back(f);

  std::string cert_badge = reproduce ? "<span class=\"badge na\">certificate not run</span>" : "";
  if (!in.certificates.empty()) {
    // One badge per certificate file, so the header says which gain set fails.
    cert_badge.clear();
    int req_vacuous = 0;
    for (const auto& c : in.certificates) {
      bool fail = false;
      for (const auto& k : c.json["checks"]) {
        if (!k.value("holds", false) && k.value("required", false)) fail = true;
        if (k.value("required", false) && check_is_vacuous(k)) ++req_vacuous;
      }
      cert_badge += fmt::format("<span class=\"badge {}\">{}: {}</span> ", fail ? "fails" : "holds",
                                html_escape(cell_text(c.json, "config", c.file)),
                                fail ? "a required condition fails" : "every required condition holds");
    }
    if (req_vacuous)
      cert_badge += fmt::format("<a class=\"badge vacuous\" href=\"#certificate\">{} required condition(s) hold "
                                "trivially (start inside the target)</a>", req_vacuous);
  }
  std::string configs;
  if (reproduce) {
    for (const auto& c : s["configs"]) {
      if (!configs.empty()) configs += ", ";
      configs += fmt::format("<code>{}</code> (sha256 {}…)", html_escape(cell_text(c, "path")),
                             html_escape(cell_text(c, "sha256").substr(0, 12)));
    }
  } else if (in.manifest) {
    configs = fmt::format("<code>{}</code> (sha256 {}…)", html_escape(cell_text(*in.manifest, "config")),
                          html_escape(cell_text(*in.manifest, "config_sha256").substr(0, 12)));
  }
  const std::string title = reproduce ? cell_text(s, "title", "quadcert report") : page_title(in);
  const json& prov = reproduce || !in.manifest ? s : *in.manifest;
  const std::string version = cell_text(prov, "version");
  const std::string command = reproduce ? cell_text(s, "command", "") : in.command;

  std::string h;
  h.reserve(4 << 20);
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       // No network: the policy forbids every fetch but inline script/style and data: fonts/images.
       "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
       "style-src 'unsafe-inline'; font-src data:; img-src data:\">\n";
  h += fmt::format("<title>quadcert report — {}</title>\n", html_escape(reproduce ? cell_text(s, "title", "run") : title));
  h += "<style>\n";
  h += web::stylesheet();
  h += "\n</style>\n</head><body>\n";
  h += fmt::format(
      "<header class=\"top\"><h1>{}</h1><p>Zhang, Li, Zhang, <i>Finite-Time Attitude Control of Quadrotor UAV with "
      "Disturbance and Actuator Saturation</i>, Appl. Sci. 2024, 14, 3639 — NDI + finite-time disturbance observer + "
      "anti-saturation auxiliary system.</p><p>quadcert {} · {} · parameter files {}</p><p>{}</p></header>\n",
      html_escape(title), html_escape(version), html_escape(command), configs, cert_badge);
  h += "<nav class=\"toc\">";
  for (const auto& [id, entry] : nav) h += fmt::format("<a href=\"#{}\">{}</a>", html_escape(id), html_escape(entry));
  h += "</nav>\n<main>\n";
  h += body;
  h += "</main>\n";
  h += fmt::format(
      "<footer>Written by quadcert {} from the JSON and CSV files of this run directory (<code>quadcert report "
      "RUN_DIR</code> rebuilds it). Charts: uPlot {}; math: KaTeX {} (both MIT, inlined; front-end bundle sha256 "
      "{}…). The page makes no network request.</footer>\n",
      html_escape(version), web::uplot_version(), web::katex_version(), web::bundle_sha256().substr(0, 12));
  h += "<script type=\"application/json\" id=\"qc-data\">";
  h += script_json(data);
  h += "</script>\n<script>\n";
  h += web::script();
  h += "\n</script>\n</body></html>\n";
  return h;
}

}  // namespace quadcert::reports
