#include "reports/html_report.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "analysis/worst_case.h"
#include "model/errors.h"
#include "reports/margins_section.h"
#include "reports/roa_section.h"
#include "reports/run_section.h"
#include "reports/sweep_section.h"
#include "reports/web_assets.h"

namespace quadcert::reports {
namespace {

using nlohmann::json;

constexpr const char* kAngleCol[3] = {"phi", "theta", "psi"};
constexpr const char* kRateCol[3] = {"p", "q", "r"};
constexpr const char* kChannelName[3] = {"roll", "pitch", "yaw"};
constexpr const char* kAngleTex[3] = {"\\phi", "\\theta", "\\psi"};

/// Colours per run role (the same controller keeps its colour across figures).
const char* colour_of(const std::string& role) {
  if (role == "s1_facm" || role == "s2_fdoacm") return "#1f6fd1";
  if (role == "s1_ndi") return "#e4572e";
  if (role == "s2_facm") return "#d79b00";
  if (role == "s2_ccfntsm") return "#2a9d5c";
  return "#7b3fb5";
}

double round_sig(double v) {
  return std::strtod(fmt::format("{:.{}g}", v, kPlotDigits).c_str(), nullptr);
}

json round_column(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? json(round_sig(x)) : json(nullptr));
  return a;
}

std::string num(const json& v, int digits = 4) {
  if (!v.is_number()) return "—";
  const double x = v.get<double>();
  if (!std::isfinite(x)) return "—";
  if (x != 0 && (std::abs(x) < 1e-3 || std::abs(x) >= 1e5)) return fmt::format("{:.3e}", x);
  return fmt::format("{:.{}g}", x, digits);
}

std::string text_of(const json& j, const char* key, const std::string& fallback = "—") {
  if (!j.is_object() || !j.contains(key) || j[key].is_null()) return fallback;
  if (j[key].is_string()) return j[key].get<std::string>();
  if (j[key].is_number()) return num(j[key]);
  if (j[key].is_boolean()) return j[key].get<bool>() ? "yes" : "no";
  return j[key].dump();
}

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

class Figures {
 public:
  explicit Figures(const RunInputs& in) : in_(in) {}

  const json& run(const std::string& role) const {
    for (const auto& r : in_.summary["runs"])
      if (r["role"] == role) return r;
    throw InputError("summary.json.runs", role, "no run with this role (the report needs it for its figures)");
  }
  std::string label(const std::string& role) const { return run(role)["label"].get<std::string>(); }
  double u_max(const std::string& role, int j) const {
    const auto& u = run(role)["u_max"][static_cast<std::size_t>(j)];
    if (!u.is_number()) throw InputError("summary.json.runs[" + role + "].u_max", u.dump(), "must be a number");
    return u.get<double>();
  }

  /// A series reference {ds, col}; loads the column into the page's datasets on first use.
  /// `col` is a CSV column, or "err_<angle>" = <angle> − <angle>_d, or "<a>-<b>" for fig3.
  json ref(const std::string& ds, const std::string& table, const std::string& col) {
    json& d = datasets_[ds];
    const CsvTable& t = table_(table);
    if (!d.contains("t")) {
      d["t"] = round_column(t.column("t"));
      d["columns"] = json::object();
    }
    if (!d["columns"].contains(col)) {
      std::vector<double> v;
      if (col.rfind("err_", 0) == 0) {
        const std::string a = col.substr(4);
        const auto& x = t.column(a);
        const auto& xd = t.column(a + "_d");
        v.resize(x.size());
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = x[i] - xd[i];
      } else if (col.rfind("rate_", 0) == 0) {
        // Difference quotient of a piecewise-linear signal: its slope on [t_i, t_i+1], held
        // at t_i (the last sample repeats the last slope); drawn as a step.
        const auto& x = t.column(col.substr(5));
        const auto& tt = t.column("t");
        v.assign(x.size(), 0.0);
        for (std::size_t i = 0; i + 1 < v.size(); ++i)
          v[i] = tt[i + 1] > tt[i] ? (x[i + 1] - x[i]) / (tt[i + 1] - tt[i]) : (i > 0 ? v[i - 1] : 0.0);
        if (v.size() >= 2) v.back() = v[v.size() - 2];
      } else if (const auto dash = col.find("-"); dash != std::string::npos) {
        const auto& a = t.column(col.substr(0, dash));
        const auto& b = t.column(col.substr(dash + 1));
        v.resize(a.size());
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = a[i] - b[i];
      } else {
        v = t.column(col);
      }
      d["columns"][col] = round_column(v);
    }
    return {{"ds", ds}, {"col", col}};
  }
  json run_series(const std::string& role, const std::string& col, const std::string& label) {
    json s = ref(role, run(role)["csv"].get<std::string>(), col);
    s["label"] = label;
    s["color"] = colour_of(role);
    // CCFNTSM and FDOACM nearly coincide in Scenario 2: dashes keep both visible.
    if (role == "s2_ccfntsm") s["dash"] = {7, 3};
    return s;
  }
  json reference_series(const std::string& role, const std::string& col, const std::string& label) {
    json s = ref(role, run(role)["csv"].get<std::string>(), col);
    s["label"] = label;
    s["color"] = "#222";
    s["dash"] = {5, 4};
    s["width"] = 1.2;
    return s;
  }

  /// A dataset given directly (x values and named columns; null = no value).
  void raw_dataset(const std::string& ds, json t, json columns) { datasets_[ds] = {{"t", std::move(t)}, {"columns", std::move(columns)}}; }
  void add(json fig) { figures_.push_back(std::move(fig)); }
  const json& figures() const { return figures_; }
  const json& datasets() const { return datasets_; }

 private:
  const CsvTable& table_(const std::string& name) const {
    if (name == "worst_disturbance.csv" && in_.worst_disturbance) return *in_.worst_disturbance;
    if (name == "trajectory.csv" && in_.worst_trajectory) return *in_.worst_trajectory;
    const auto it = in_.tables.find(name);
    if (it == in_.tables.end()) throw InputError(name, "", "missing from the run directory");
    return it->second;
  }
  const RunInputs& in_;
  json datasets_ = json::object();
  json figures_ = json::array();
};

json panel(const std::string& id, const std::string& title, const std::string& ylabel, json series,
           json hlines = json::array()) {
  return {{"id", id}, {"title", title}, {"ylabel", ylabel}, {"series", std::move(series)}, {"hlines", std::move(hlines)}};
}

json limits(double u) {
  return json::array({{{"y", u}, {"label", "+u_max"}, {"color", "#999"}}, {{"y", -u}, {"label", "−u_max"}, {"color", "#999"}}});
}

void tracking_figure(Figures& F, const std::string& id, const std::string& title, const std::string& paper,
                     const std::string& caption, const std::vector<std::string>& roles) {
  json panels = json::array();
  for (int j = 0; j < 3; ++j) {
    json att = json::array({F.reference_series(roles[0], std::string(kAngleCol[j]) + "_d", "desired")});
    json err = json::array();
    for (const auto& r : roles) {
      att.push_back(F.run_series(r, kAngleCol[j], F.label(r)));
      err.push_back(F.run_series(r, std::string("err_") + kAngleCol[j], F.label(r)));
    }
    panels.push_back(panel(fmt::format("{}_{}_att", id, kAngleCol[j]), fmt::format("{} angle {}", kChannelName[j], kAngleCol[j]),
                           fmt::format("{} (rad)", kAngleCol[j]), att));
    panels.push_back(panel(fmt::format("{}_{}_err", id, kAngleCol[j]),
                           fmt::format("{} tracking error {} − {}_d", kChannelName[j], kAngleCol[j], kAngleCol[j]),
                           "error (rad)", err));
  }
  F.add({{"id", id}, {"title", title}, {"paper", paper}, {"caption", caption}, {"columns", 2}, {"panels", panels}});
}

void torque_figure(Figures& F, const std::string& id, const std::string& title, const std::string& paper,
                   const std::string& caption, const std::vector<std::string>& roles) {
  json panels = json::array();
  for (int j = 0; j < 3; ++j) {
    json s = json::array();
    for (const auto& r : roles) s.push_back(F.run_series(r, std::string("u1_") + kRateCol[j], F.label(r)));
    panels.push_back(panel(fmt::format("{}_{}", id, kRateCol[j]), fmt::format("{} torque u1_{} (applied)", kChannelName[j], kRateCol[j]),
                           "torque (N·m)", s, limits(F.u_max(roles[0], j))));
  }
  F.add({{"id", id}, {"title", title}, {"paper", paper}, {"caption", caption}, {"columns", 3}, {"panels", panels}});
}

void lambda_figure(Figures& F, const std::string& id, const std::string& title, const std::string& paper,
                   const std::string& caption, const std::string& role) {
  const char* colours[3] = {"#1f6fd1", "#e4572e", "#2a9d5c"};
  json l1 = json::array(), l2 = json::array();
  for (int j = 0; j < 3; ++j) {
    json a = F.ref(role, F.run(role)["csv"].get<std::string>(), std::string("lambda1_") + kAngleCol[j]);
    a["label"] = fmt::format("λ1,{}", kAngleCol[j]);
    a["color"] = colours[j];
    l1.push_back(a);
    json b = F.ref(role, F.run(role)["csv"].get<std::string>(), std::string("lambda2_") + kRateCol[j]);
    b["label"] = fmt::format("λ2,{}", kRateCol[j]);
    b["color"] = colours[j];
    l2.push_back(b);
  }
  json panels = json::array({panel(id + "_l1", F.label(role) + ": λ1", "λ1 (rad)", l1),
                             panel(id + "_l2", F.label(role) + ": λ2", "λ2 (rad/s)", l2)});
  // Say so when nothing saturated: a flat zero line is the result, not a drawing failure.
  double peak = 0, peak_u = 0;
  for (const char* ch : kRateCol) {
    const json& m = F.run(role)["metrics"].value(ch, json::object());
    for (const char* k : {"peak_lambda1", "peak_lambda2"})
      if (m.contains(k) && m[k].is_number()) peak = std::max(peak, m[k].get<double>());
    if (m.contains("peak_u_ratio") && m["peak_u_ratio"].is_number()) peak_u = std::max(peak_u, m["peak_u_ratio"].get<double>());
  }
  std::string cap = caption;
  if (peak == 0)
    cap += fmt::format(" In this run every λ stays exactly 0: no torque reaches its limit (largest |u|/u_max = {}), so the "
                       "auxiliary system is never driven.",
                       num(peak_u, 3));
  F.add({{"id", id}, {"title", title}, {"paper", paper}, {"caption", cap}, {"columns", 2}, {"panels", panels}});
}

void observer_figure(Figures& F, const std::string& id, const std::vector<std::string>& roles) {
  json panels = json::array();
  for (int j = 0; j < 3; ++j) {
    json s = json::array();
    json d = F.ref(roles[0], F.run(roles[0])["csv"].get<std::string>(), std::string("d_") + kRateCol[j]);
    d["label"] = "true d";
    d["color"] = "#222";
    d["width"] = 2.2;
    s.push_back(d);
    for (const auto& r : roles) s.push_back(F.run_series(r, std::string("dhat_obs_") + kRateCol[j], F.label(r) + " estimate"));
    panels.push_back(panel(fmt::format("{}_{}", id, kRateCol[j]), fmt::format("{} disturbance d_{} and estimates", kChannelName[j], kRateCol[j]),
                           "rad/s²", s));
  }
  F.add({{"id", id},
         {"title", "Disturbance and its estimates (Scenario 2)"},
         {"paper", "Fig. 9"},
         {"caption",
          "Table 1 disturbance and the observers' estimates d̂: the FDO (30)–(31) of FDOACM and the super-twisting "
          "observer of the CCFNTSM baseline [46] (reconstructed, MODEL.md §6). Drag over the first 0.3 s to see the "
          "start, or around t = 2 s and 6 s for the steps."},
         {"columns", 3},
         {"panels", panels}});
}

void fig3_figure(Figures& F, const json& summary) {
  const std::string csv = summary["fig3"]["csv"].get<std::string>();
  auto s = [&](const std::string& col, const std::string& label, const char* colour, double width) {
    json r = F.ref("fig3", csv, col);
    r["label"] = label;
    r["color"] = colour;
    r["width"] = width;
    return r;
  };
  json est = json::array({s("d", "true d(t)", "#222", 2.2), s("dhat_fdo", "FDO (46)", "#1f6fd1", 1.5),
                          s("dhat_hom", "homogeneous observer [31] (47)", "#e4572e", 1.5)});
  json err = json::array({s("dhat_fdo-d", "FDO (46) error", "#1f6fd1", 1.5),
                          s("dhat_hom-d", "[31] error", "#e4572e", 1.5)});
  F.add({{"id", "fig3"},
         {"title", "Observer comparison on the scalar plant ẋ = −x + d(t)"},
         {"paper", "Fig. 3"},
         {"caption",
          "The FDO (46) against the homogeneous observer of [31] (47, reconstructed), both observing Example 1 of "
          "[31] with d(t) = 2 sin t + cos 2t (MODEL.md §6)."},
         {"columns", 2},
         {"panels", json::array({panel("fig3_est", "d and its estimates", "rad/s²", est),
                                 panel("fig3_err", "estimation error d̂ − d", "rad/s²", err)})}});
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
    const std::string v = text_of(c, "verdict");
    (v == "holds" ? hold : v == "does not hold" ? fail : und)++;
  }
  h += "<section id=\"claims\"><h2>The paper says / we measured</h2>\n";
  h += fmt::format(
      "<p>{} claims of the paper's Section 4 (MODEL.md §7), each checked against our simulation: "
      "<span class=\"badge holds\">{} hold</span> <span class=\"badge fails\">{} do not hold</span>{}. "
      "The verdicts are computed by <code>reports/claims.cc</code> from the full-rate runs; the thresholds that make "
      "the paper's words quantitative are listed under the table.</p>\n",
      claims.size(), hold, fail, und ? fmt::format(" <span class=\"badge na\">{} undetermined</span>", und) : "");
  h += "<table class=\"claims\"><thead><tr><th>claim</th><th>figure</th><th>the paper says</th><th>we measured</th>"
       "<th>verdict</th></tr></thead><tbody>\n";
  for (const auto& c : claims) {
    const std::string v = text_of(c, "verdict");
    h += fmt::format(
        "<tr id=\"claim-{}\"><td><b>{}</b><br><span class=\"mono\">{}</span></td><td>{}</td><td>{}</td>"
        "<td>{}<br><span class=\"caption\">{}</span></td><td class=\"verdict {}\">{}</td></tr>\n",
        html_escape(text_of(c, "id")), html_escape(text_of(c, "scenario")), html_escape(text_of(c, "id")),
        html_escape(text_of(c, "figure")), html_escape(text_of(c, "paper")), html_escape(text_of(c, "measured")),
        html_escape(text_of(c, "definition")), verdict_class(v), html_escape(v));
  }
  h += "</tbody></table>\n";
  if (summary.contains("claim_thresholds")) {
    h += "<p class=\"note\">Thresholds: ";
    bool first = true;
    for (const auto& [k, v] : summary["claim_thresholds"].items()) {
      h += fmt::format("{}<code>{}</code> = {}", first ? "" : ", ", html_escape(k), num(v));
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
      num(summary.value("settle_band", json(nullptr))), num(summary.value("observer_after", json(nullptr))));
  std::string last_scenario;
  for (const auto& r : summary["runs"]) {
    const std::string sc = text_of(r, "scenario");
    if (sc != last_scenario) {
      if (!last_scenario.empty()) h += "</tbody></table>\n";
      h += fmt::format("<h3>{}</h3><table class=\"metrics\"><thead><tr><th>controller</th><th>channel</th>",
                       html_escape(text_of(r, "scenario_title", sc)));
      for (const auto& c : cols) h += fmt::format("<th>{}</th>", html_escape(c.head));
      h += "</tr></thead><tbody>\n";
      last_scenario = sc;
    }
    for (int j = 0; j < 3; ++j) {
      const json& m = r["metrics"].value(kRateCol[j], json::object());
      h += "<tr>";
      if (j == 0) h += fmt::format("<td rowspan=\"3\"><b>{}</b></td>", html_escape(text_of(r, "label")));
      h += fmt::format("<td>{}</td>", kChannelName[j]);
      for (const auto& c : cols) h += fmt::format("<td class=\"num\">{}</td>", num(m.value(c.key, json(nullptr))));
      h += "</tr>\n";
    }
  }
  if (!last_scenario.empty()) h += "</tbody></table>\n";
  h += "</section>\n";
  return h;
}

/// A certificate note: short ones as they are; long ones (the direct checks list the worst state
/// coordinate by coordinate) as their first part with the rest behind a click.
std::string note_html(const std::string& note) {
  constexpr std::size_t kShort = 150;
  if (note.size() <= kShort + 40) return html_escape(note);
  std::size_t cut = note.rfind(' ', kShort);
  if (cut == std::string::npos || cut < kShort / 2) cut = kShort;
  while (cut > 0 && (static_cast<unsigned char>(note[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
  return fmt::format("<details class=\"note\"><summary>{} …</summary>{}</details>", html_escape(note.substr(0, cut)),
                     html_escape(note.substr(cut)));
}

std::string certificate_section(const RunInputs& in) {
  std::string h = "<section id=\"certificate\"><h2>Certificate: the theorems' conditions</h2>\n";
  if (in.certificates.empty()) {
    h += "<p class=\"notrun\" id=\"certificate-not-run\">Certification: <b>not run</b> — no certificate*.json in the run "
         "directory (run <code>quadcert certify CONFIG --out RUN_DIR</code>, then <code>quadcert report RUN_DIR</code>)."
         "</p>\n</section>\n";
    return h;
  }
  h += "<p class=\"note\">One row per condition checked by <code>quadcert certify</code>: the condition as the "
       "paper states it (or its sound replacement), the number checked, the margin to failing, and the verdict. "
       "<b>Required</b> rows decide the certificate (policy <code>certify.require</code>, default: the sound forms); "
       "the others are reported, not required. A row marked <span class=\"badge vacuous\">vacuous</span> holds "
       "only trivially (e.g. a time bound from a state already inside the target set): it certifies nothing.</p>\n";
  for (const auto& cert : in.certificates) {
    const json& c = cert.json;
    int holds = 0, fails = 0, req_fail = 0, vacuous = 0, req_vacuous = 0;
    for (const auto& k : c["checks"]) {
      const bool ok = k.value("holds", false);
      (ok ? holds : fails)++;
      if (!ok && k.value("required", false)) req_fail++;
      if (check_is_vacuous(k)) {
        ++vacuous;
        if (k.value("required", false)) ++req_vacuous;
      }
    }
    h += fmt::format(
        "<div class=\"cert\" data-file=\"{}\"><h3>{} <span class=\"badge {}\">{}</span>{}</h3>"
        "<p class=\"note\">From <code>{}</code>: config <code>{}</code>, SHA-256 <code>{}</code>, quadcert {}. "
        "{} checks: {} hold, {} do not ({} of them required); {} vacuous ({} of them required).</p>\n",
        html_escape(cert.file), html_escape(text_of(c, "config")), req_fail ? "fails" : "holds",
        req_fail ? "a required condition fails" : "every required condition holds",
        req_vacuous ? fmt::format(" <span class=\"badge vacuous\">{} required row(s) vacuous</span>", req_vacuous) : "",
        html_escape(cert.file), html_escape(text_of(c, "config")), html_escape(text_of(c, "config_sha256")),
        html_escape(text_of(c, "version")), c["checks"].size(), holds, fails, req_fail, vacuous, req_vacuous);
    if (c.contains("resolved_parameters") && c["resolved_parameters"].is_object())
      h += "<details class=\"gains\"><summary>The certified gains and limits: " + html_escape(gains_summary(c["resolved_parameters"])) +
           " (click for every parameter these checks were computed with, after defaults)</summary>\n" +
           parameters_table(c["resolved_parameters"], "gains certified") + "</details>\n";
    h += "<div class=\"scroll\"><table class=\"certificate\"><thead><tr><th>#</th><th>check · channel · form</th>"
         "<th>condition</th><th>value</th><th>margin</th><th>verdict · evidence</th><th>ref</th><th>note</th></tr></thead><tbody>\n";
    int i = 0;
    for (const auto& k : c["checks"]) {
      ++i;
      const std::string latex = text_of(k, "latex", "");
      const std::string cond =
          latex.empty() ? "—" : fmt::format("<span class=\"tex\" data-tex=\"{}\">{}</span>", html_escape(latex), html_escape(latex));
      const bool ok = k.value("holds", false);
      const bool vac = check_is_vacuous(k);
      const bool req = k.value("required", false);
      h += fmt::format(
          "<tr class=\"{}{}\"><td class=\"num\">{}</td><td><span class=\"mono\">{}</span><br>{} · {}</td><td>{}</td>"
          "<td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"verdict {}\">{}{}<br>{}{}</td><td class=\"ref\">{}</td>"
          "<td class=\"note\">{}</td></tr>\n",
          req ? "required" : "advisory", vac ? " vacuous" : "", i, html_escape(text_of(k, "id")),
          html_escape(text_of(k, "channel")), html_escape(text_of(k, "form", "")), cond, html_escape(text_of(k, "value")),
          html_escape(text_of(k, "margin")), ok ? "holds" : "fails", ok ? "holds" : "fails",
          vac ? " <span class=\"badge vacuous\">vacuous</span>" : "",
          req ? "<span class=\"req\">required</span>" : "<span class=\"adv\">not required</span>",
          k.contains("evidence") ? fmt::format("<br><span class=\"evidence\">evidence: {}</span>", html_escape(text_of(k, "evidence"))) : "",
          html_escape(text_of(k, "ref", "")), note_html(text_of(k, "note", "")));
    }
    h += "</tbody></table></div>\n";
    h += "</div>\n";
  }
  h += "</section>\n";
  return h;
}

/// A per-channel bound [a, b, c] as "a, b, c unit" (or "a unit" when all equal).
std::string triple(const json& j, const char* key, const char* unit) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_array() || j[key].size() != 3) return "—";
  const json& v = j[key];
  if (v[0] == v[1] && v[1] == v[2]) return fmt::format("{} {} (every channel)", num(v[0]), unit);
  return fmt::format("{}, {}, {} {} (p, q, r)", num(v[0]), num(v[1]), num(v[2]), unit);
}

double number_or_nan(const json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

std::string worst_case_section(const RunInputs& in, Figures& F) {
  std::string h = "<section id=\"worst-case\"><h2>Worst-case disturbance</h2>\n";
  if (!in.worst_case) {
    h += "<p class=\"notrun\" id=\"worst-case-not-run\">Worst-case search: <b>not run</b> — no worst_case.json in the run "
         "directory (run <code>quadcert worst-case CONFIG --out RUN_DIR</code>, then <code>quadcert report RUN_DIR</code>)."
         "</p>\n</section>\n";
    return h;
  }
  const json& w = in.worst_case->json;
  const json klass = w.value("class", json::object());
  const std::string unit = text_of(w, "objective_unit", "");
  const std::string name = text_of(w, "objective_name", "objective");
  const double E = number_or_nan(w, "objective"), Et = number_or_nan(w, "objective_true"),
               R = number_or_nan(w, "random_search_best");
  const bool maximise = text_of(w, "sense", "maximise") != "minimise";
  const bool breaks = klass.value("breaks_assumption1", false);
  const bool confirmed = w.value("confirmed", false);
  std::string verdict;
  if (std::isfinite(E) && std::isfinite(R) && R != 0) {
    const double rel = (maximise ? E - R : R - E) / std::abs(R);
    // Within 1 %: a tie, not a win (the sampled random search would be as good a worst case) —
    // the rule of worst_case.json's ipopt_vs_random_search (analysis::random_search_verdict).
    const std::string v = analysis::random_search_verdict(E, R, maximise ? 1.0 : -1.0);
    verdict = v == "tie"
                  ? fmt::format("<span class=\"badge na\">a tie with random search (Ipopt {}{} %)</span>", rel >= 0 ? "+" : "−",
                                num(100 * std::abs(rel), 2))
              : v == "win" ? fmt::format("<span class=\"badge holds\">Ipopt beats random search by {} %</span>", num(100 * rel, 3))
                        : fmt::format("<span class=\"badge fails\">random search beats Ipopt by {} %</span>", num(-100 * rel, 3));
  }
  h += fmt::format(
      "<p>{} the <b>{}</b> ({}{}) of <b>{}</b> ({}) over the disturbance class {} — {} knots per channel, "
      "|d<sub>j</sub>| ≤ D = {}, |ḋ<sub>j</sub>| ≤ ϑ = {}{}. {}</p>\n",
      maximise ? "Search for the disturbance that maximises" : "Search for the disturbance that minimises", html_escape(name),
      html_escape(unit), name.rfind("peak_error", 0) == 0 ? fmt::format(", after t ≥ {} s", text_of(w, "after")) : "",
      html_escape(text_of(w, "label")), html_escape(text_of(w, "config")),
      breaks ? "<span class=\"badge fails\">with steps: BREAKS Assumption 1</span>"
             : "<span class=\"badge holds\">of Assumption 1</span>",
      html_escape(text_of(klass, "knots")), triple(klass, "D", "rad/s²"), triple(klass, "rate", "rad/s³"),
      klass.value("steps", 0) > 0 ? fmt::format(", plus {} step(s) of height ≤ {}", text_of(klass, "steps"),
                                                triple(klass, "step_height", "rad/s²"))
                                  : "",
      html_escape(text_of(klass, "note", "")) +
          (klass.contains("source") && klass["source"].is_object()
               ? " D: " + html_escape(text_of(klass["source"], "D")) + "; ϑ: " + html_escape(text_of(klass["source"], "rate")) +
                     "; steps: " + html_escape(text_of(klass["source"], "steps")) + "."
               : std::string()));
  if (w.contains("inertia") && w["inertia"].is_object())
    h += fmt::format("<p>Joint worst case over the plant's inertia J<sub>p</sub> ∈ J(1 ± {}) per axis (the controller "
                     "keeps J): worst J<sub>p</sub> = {} (factor {}).</p>\n",
                     text_of(w["inertia"], "rel"), triple(w["inertia"], "worst", "kg·m²"), triple(w["inertia"], "worst_factor", ""));
  h += fmt::format(
      "<p class=\"wc-headline\">Worst found (Ipopt, exact adjoint gradients): <b>{} {}</b>; re-simulated with the "
      "error-controlled integrator: <b>{} {}</b> {}. Random search over the same class with the same number of "
      "simulations ({}): <b>{} {}</b>. {}</p>\n",
      num(E, 6), html_escape(unit), num(Et, 6), html_escape(unit),
      confirmed ? std::string("<span class=\"badge holds\">confirmed</span>")
                : "<span class=\"badge fails\" id=\"worst-case-inconclusive\">verdict: INCONCLUSIVE</span> (" +
                      html_escape(text_of(w, "inconclusive_reason", "not confirmed")) + ")",
      html_escape(text_of(w, "random_search_simulations")), num(R, 6), html_escape(unit), verdict);
  h += fmt::format(
      "<p class=\"note\">Method <code>{}</code>{}. {}The random search draws from the same structured class samples as "
      "the starts (half of them bang-bang at the rate limit), so it is a strong baseline. Where the objective has a "
      "plateau — the peak errors of FDOACM are set by how long d ramps at the rate limit ϑ, which many bang-bang "
      "samples already do — Ipopt can only tie it; on a smooth objective such as the ISE it wins clearly "
      "(docs/PERFORMANCE.md, “Worst case”).</p>\n",
      html_escape(text_of(w, "method", "nlp")),
      text_of(w, "method", "") == "slp"
          ? ": sequential linear programming — at each iterate Ipopt solves the LP max ∇Σᵀy over the class, then a "
            "backtracking step towards y (Frank–Wolfe); the iterates jump to vertices of the class"
          : ": Ipopt on the whole NLP (L-BFGS Hessian)",
      w.contains("mode") && w["mode"] == "quick"
          ? "This is the quick search of <code>quadcert reproduce --worst-case quick</code>. "
          : "");
  // Key numbers.
  h += "<table class=\"kv\"><tbody>\n";
  const json cost = w.value("cost", json::object());
  const std::pair<std::string, std::string> rows[] = {
      {"objective (RK4 grid)", num(w.value("objective", json(nullptr)), 6)},
      {"objective_true (dopri5)", num(w.value("objective_true", json(nullptr)), 6)},
      {"what Ipopt maximised, Σ (" + text_of(w, "peak_method", "softmax") + ")", num(w.value("objective_smooth", json(nullptr)), 6)},
      {"confirmation", text_of(w, "confirmation")},
      {"verdict", confirmed ? "confirmed" : "inconclusive: " + text_of(w, "inconclusive_reason", "not confirmed")},
      {"ipopt_status (winner)", text_of(w, "ipopt_status") + (w.contains("ipopt_status_message") ? " — " + text_of(w, "ipopt_status_message") : "")},
      {"iterations (winner / all starts)", text_of(w, "iterations") + " / " + text_of(w, "iterations_total")},
      {"starts, screened samples, max_iter", text_of(w, "starts_requested") + ", " + text_of(w, "screen") + ", " + text_of(w, "max_iter")},
      {"simulations (screening + Ipopt)", text_of(w, "simulations") + " (" + text_of(w, "screen_simulations") + " screening)"},
      {"gradients (adjoint sweeps)", text_of(w, "gradients")},
      {"random_search_best / simulations", num(w.value("random_search_best", json(nullptr)), 6) + " / " + text_of(w, "random_search_simulations")},
      {"one simulation / one gradient (s)", num(cost.value("simulation_s", json(nullptr))) + " / " + num(cost.value("gradient_s", json(nullptr)))},
      {"gradient cost ÷ simulation cost", num(cost.value("gradient_cost_ratio", json(nullptr)), 3)},
      {"wall time: all / Ipopt / random search (s)", num(w.value("wall_s", json(nullptr)), 3) + " / " + num(w.value("ipopt_wall_s", json(nullptr)), 3) + " / " + num(w.value("random_wall_s", json(nullptr)), 3)},
      {"seed", text_of(w, "seed")},
  };
  for (const auto& [k, v] : rows) h += fmt::format("<tr><th>{}</th><td class=\"mono\">{}</td></tr>\n", html_escape(k), html_escape(v));
  h += "</tbody></table>\n";
  // Starts.
  json progress_cols = json::object();
  std::size_t longest = 0;
  if (w.contains("starts") && w["starts"].is_array() && !w["starts"].empty()) {
    h += "<table class=\"starts\"><thead><tr><th>start</th><th>from</th><th>objective at start</th><th>final objective</th>"
         "<th>Ipopt status</th><th>iterations</th><th>simulations</th><th>gradients</th></tr></thead><tbody>\n";
    for (const auto& st : w["starts"]) {
      const bool win = st.value("index", -1) == w.value("winner", -2);
      h += fmt::format(
          "<tr{}><td class=\"num\">{}{}</td><td>{} sample {}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"mono\">{}</td>"
          "<td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td></tr>\n",
          win ? " class=\"winner\"" : "", html_escape(text_of(st, "index")), win ? " (winner)" : "",
          html_escape(text_of(st, "kind")), html_escape(text_of(st, "sample")), num(st.value("start_objective", json(nullptr)), 6),
          num(st.value("objective", json(nullptr)), 6),
          html_escape(text_of(st, "status") + (st.contains("status_message") ? ": " + text_of(st, "status_message") : "")), html_escape(text_of(st, "iterations")),
          html_escape(text_of(st, "simulations")), html_escape(text_of(st, "gradients")));
      if (st.contains("progress") && st["progress"].is_array()) {
        progress_cols["start" + text_of(st, "index")] = st["progress"];
        longest = std::max(longest, st["progress"].size());
      }
    }
    h += "</tbody></table>\n";
  }
  if (progress_cols.empty() && w.contains("progress") && w["progress"].is_array()) {
    progress_cols["start" + text_of(w, "winner")] = w["progress"];
    longest = w["progress"].size();
  }

  const char* colours[3] = {"#1f6fd1", "#e4572e", "#2a9d5c"};
  json panels = json::array();
  if (in.worst_disturbance) {
    const double D = klass.contains("D") && klass["D"].is_array() && klass["D"][0].is_number() ? klass["D"][0].get<double>() : std::nan("");
    const double th = klass.contains("rate") && klass["rate"].is_array() && klass["rate"][0].is_number() ? klass["rate"][0].get<double>() : std::nan("");
    json s = json::array(), r = json::array();
    for (int j = 0; j < 3; ++j) {
      json a = F.ref("worst_disturbance", "worst_disturbance.csv", std::string("d_") + kRateCol[j]);
      a["label"] = std::string("d_") + kRateCol[j];
      a["color"] = colours[j];
      s.push_back(a);
      json b = F.ref("worst_disturbance", "worst_disturbance.csv", std::string("rate_d_") + kRateCol[j]);
      b["label"] = std::string("dd_") + kRateCol[j] + "/dt";
      b["color"] = colours[j];
      b["stepped"] = true;
      r.push_back(b);
    }
    auto bounds = [](double v, const char* what) {
      json l = json::array();
      if (std::isfinite(v)) {
        l.push_back({{"y", v}, {"label", std::string("+") + what}, {"color", "#b3261e"}});
        l.push_back({{"y", -v}, {"label", std::string("−") + what}, {"color", "#b3261e"}});
      }
      return l;
    };
    json p1 = panel("worst_d", "worst disturbance d(t) against ±D", "rad/s²", s, bounds(D, "D"));
    p1["min_points"] = 2;
    json p2 = panel("worst_rate", "its rate dd/dt against ±ϑ (Assumption 1)", "rad/s³", r, bounds(th, "ϑ"));
    p2["min_points"] = 2;
    panels.push_back(p1);
    panels.push_back(p2);
  }
  if (in.worst_trajectory && in.worst_trajectory->has("phi") && in.worst_trajectory->has("phi_d")) {
    json e = json::array();
    for (int j = 0; j < 3; ++j) {
      json r = F.ref("worst_trajectory", "trajectory.csv", std::string("err_") + kAngleCol[j]);
      r["label"] = fmt::format("{} − {}_d", kAngleCol[j], kAngleCol[j]);
      r["color"] = colours[j];
      e.push_back(r);
    }
    panels.push_back(panel("worst_err", "tracking error under it (trajectory.csv, dopri5)", "rad", e));
    // The objective only counts t >= after: the same errors there, where the peak is visible.
    const double after = number_or_nan(w, "after");
    if (std::isfinite(after)) {
      const CsvTable& tr = *in.worst_trajectory;
      const auto& tt = tr.column("t");
      json tx = json::array(), cols = json::object();
      std::vector<std::vector<double>> v(3);
      for (std::size_t i = 0; i < tt.size(); ++i) {
        if (tt[i] < after) continue;
        tx.push_back(round_sig(tt[i]));
        for (int j = 0; j < 3; ++j)
          v[j].push_back(tr.column(kAngleCol[j])[i] - tr.column(std::string(kAngleCol[j]) + "_d")[i]);
      }
      if (tx.size() >= 2) {
        json es = json::array();
        for (int j = 0; j < 3; ++j) {
          cols[kAngleCol[j]] = round_column(v[j]);
          es.push_back({{"ds", "worst_after"}, {"col", kAngleCol[j]}, {"label", fmt::format("{} − {}_d", kAngleCol[j], kAngleCol[j])},
                        {"color", colours[j]}});
        }
        F.raw_dataset("worst_after", tx, cols);
        panels.push_back(panel("worst_err_after", fmt::format("the same for t ≥ {} s, where the objective counts", num(after)),
                               "rad", es));
      }
    }
  }
  if (!progress_cols.empty() && longest >= 2) {
    json it = json::array();
    for (std::size_t i = 0; i < longest; ++i) it.push_back(static_cast<double>(i));
    json cols = json::object();
    json series = json::array();
    int k = 0;
    for (const auto& [key, v] : progress_cols.items()) {
      json c = json::array();
      for (std::size_t i = 0; i < longest; ++i) c.push_back(i < v.size() && v[i].is_number() ? json(round_sig(v[i].get<double>())) : json(nullptr));
      cols[key] = c;
      series.push_back({{"ds", "worst_progress"}, {"col", key}, {"label", key}, {"color", colours[k++ % 3]}});
    }
    F.raw_dataset("worst_progress", it, cols);
    json p = panel("worst_progress", "Ipopt progress: what it maximised (Σ) per iteration", html_escape(unit), series);
    p["xlabel"] = text_of(w, "method", "") == "slp" ? "SLP iteration (one LP each)" : "Ipopt iteration";
    p["min_points"] = 2;
    panels.push_back(p);
  }
  if (!panels.empty()) {
    F.add({{"id", "worst"}, {"title", "The worst disturbance found"}, {"paper", "not in the paper"},
           {"caption", "worst_disturbance.csv against the class bounds (piecewise linear between knots; the rate is "
                       "its slope per knot interval), the tracking error of the re-simulated worst case, and what Ipopt "
                       "maximised per iteration: Σ, the error at the start's peak time (peak_method target, a lower bound "
                       "of the peak) or the log-sum-exp (softmax, an upper bound)."},
           {"columns", 2}, {"panels", panels}});
    h += "<div class=\"figure\" id=\"fig-worst\"><div class=\"grid\">\n";
    for (const auto& p : panels)
      h += fmt::format("<div class=\"plot\" data-panel=\"{}\" data-min-points=\"{}\"></div>\n", html_escape(p["id"].get<std::string>()),
                       p.value("min_points", 100));
    h += "</div></div>\n";
  }
  h += "</section>\n";
  return h;
}

std::string integrator_text(const json& i) {
  const std::string kind = text_of(i, "kind");
  if (kind == "rk4") return fmt::format("RK4, fixed step {} s", text_of(i, "dt"));
  if (kind == "dopri5")
    return fmt::format("Dormand–Prince 5(4), rtol {}, atol {}, max step {} s", text_of(i, "rtol"), text_of(i, "atol"),
                       text_of(i, "max_step"));
  return i.dump();
}

std::string config_section(const json& summary) {
  std::string h = "<section id=\"configuration\"><h2>Configuration</h2>\n"
                  "<p class=\"note\">Every parameter of the run: the parameter files as read, byte for byte, with "
                  "their SHA-256, and how each loop was integrated.</p>\n";
  h += "<table><thead><tr><th>file</th><th>scenario</th><th>SHA-256</th></tr></thead><tbody>\n";
  for (const auto& c : summary["configs"])
    h += fmt::format("<tr><td class=\"mono\">{}</td><td>{}</td><td class=\"mono\">{}</td></tr>\n", html_escape(text_of(c, "path")),
                     html_escape(text_of(c, "title")), html_escape(text_of(c, "sha256")));
  h += "</tbody></table>\n";
  h += "<table><thead><tr><th>run</th><th>controller</th><th>d̂</th><th>integrator</th><th>output step (s)</th>"
       "<th>horizon (s)</th><th>rhs evaluations</th><th>CSV (5 ms)</th><th>CSV (full rate)</th></tr></thead><tbody>\n";
  for (const auto& r : summary["runs"]) {
    const json sim = r.value("simulation", json::object());
    h += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td class=\"mono\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
        "<td class=\"num\">{}</td><td class=\"mono\">{}</td><td class=\"mono\">{}</td></tr>\n",
        html_escape(text_of(r, "label")), html_escape(text_of(r, "controller")), html_escape(text_of(r, "dhat")),
        html_escape(integrator_text(r.value("integrator", json::object()))), html_escape(text_of(r, "output_dt")),
        html_escape(text_of(r, "horizon")), html_escape(text_of(sim, "rhs_evals")), html_escape(text_of(r, "csv")),
        html_escape(text_of(r, "full_csv")));
  }
  h += "</tbody></table>\n";
  for (const auto& c : summary["configs"]) {
    h += fmt::format("<details><summary>{} — <code>{}</code></summary><pre class=\"config\">{}</pre></details>\n",
                     html_escape(text_of(c, "name")), html_escape(text_of(c, "path")), html_escape(text_of(c, "text", "")));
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
                                html_escape(text_of(c.json, "config", c.file)),
                                fail ? "a required condition fails" : "every required condition holds");
    }
    if (req_vacuous)
      cert_badge += fmt::format("<a class=\"badge vacuous\" href=\"#certificate\">{} required condition(s) hold only "
                                "vacuously</a>", req_vacuous);
  }
  std::string configs;
  if (reproduce) {
    for (const auto& c : s["configs"]) {
      if (!configs.empty()) configs += ", ";
      configs += fmt::format("<code>{}</code> (sha256 {}…)", html_escape(text_of(c, "path")),
                             html_escape(text_of(c, "sha256").substr(0, 12)));
    }
  } else if (in.manifest) {
    configs = fmt::format("<code>{}</code> (sha256 {}…)", html_escape(text_of(*in.manifest, "config")),
                          html_escape(text_of(*in.manifest, "config_sha256").substr(0, 12)));
  }
  const std::string title = reproduce ? text_of(s, "title", "quadcert report") : page_title(in);
  const json& prov = reproduce || !in.manifest ? s : *in.manifest;
  const std::string version = text_of(prov, "version");
  const std::string command = reproduce ? text_of(s, "command", "") : in.command;

  std::string h;
  h.reserve(4 << 20);
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       // No network: the policy forbids every fetch but inline script/style and data: fonts/images.
       "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
       "style-src 'unsafe-inline'; font-src data:; img-src data:\">\n";
  h += fmt::format("<title>quadcert report — {}</title>\n", html_escape(reproduce ? text_of(s, "title", "run") : title));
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
