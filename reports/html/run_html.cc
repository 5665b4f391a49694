#include "reports/html/run_html.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "reports/html/page.h"

namespace quadcert::reports {
namespace {

using nlohmann::json;
constexpr const char* kAngle[3] = {"phi", "theta", "psi"};
constexpr const char* kRate[3] = {"p", "q", "r"};
constexpr const char* kChannel[3] = {"roll", "pitch", "yaw"};
constexpr const char* kColour[3] = {"#1f6fd1", "#e4572e", "#2a9d5c"};

std::string value_text(const json& v) {
  if (v.is_number()) return cell_number(v, 6);
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_array() && std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); })) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + cell_number(v[i], 6);
    return s + "]";
  }
  return v.dump();
}

std::string title_of(const json& j) {
  if (!j.is_object()) return "";
  if (j.contains("title") && j["title"].is_string() && !j["title"].get<std::string>().empty()) return j["title"].get<std::string>();
  return "";
}

std::string name_of(const json& j) {
  return j.is_object() && j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>() : "";
}

}  // namespace

std::string page_title(const RunInputs& in) {
  std::vector<const json*> sources;
  if (in.summary.is_object()) sources.push_back(&in.summary);
  for (const auto& c : in.certificates) sources.push_back(&c.json);
  if (in.worst_case) sources.push_back(&in.worst_case->json);
  if (in.margins) sources.push_back(&in.margins->json);
  if (in.roa) sources.push_back(&in.roa->json);
  for (const json* j : sources)
    if (!title_of(*j).empty()) return title_of(*j);
  for (const json* j : sources)
    if (!name_of(*j).empty()) return name_of(*j);
  if (in.manifest && in.manifest->contains("config") && (*in.manifest)["config"].is_string())
    return std::filesystem::path((*in.manifest)["config"].get<std::string>()).stem().string();
  if (in.flight_log && in.flight_log->json.contains("file") && in.flight_log->json["file"].contains("path") &&
      in.flight_log->json["file"]["path"].is_string())
    return "flight log " + std::filesystem::path(in.flight_log->json["file"]["path"].get<std::string>()).filename().string();
  return "quadcert report";
}

std::string parameters_table(const json& rp, const std::string& css_class) {
  if (!rp.is_object()) return "";
  std::string h = fmt::format("<table class=\"{}\"><thead><tr><th>section</th><th>parameter</th><th>value</th></tr></thead><tbody>\n",
                              html_escape(css_class));
  for (const char* sec : {"controller", "observer", "plant", "disturbance", "initial", "perturbation"}) {
    if (!rp.contains(sec) || !rp[sec].is_object()) continue;
    bool first = true;
    const std::size_t n = rp[sec].size();
    for (const auto& [k, v] : rp[sec].items()) {
      h += "<tr>";
      if (first) h += fmt::format("<th rowspan=\"{}\">{}</th>", n, sec);
      first = false;
      h += fmt::format("<td class=\"mono\">{}</td><td class=\"mono\">{}</td></tr>\n", html_escape(k), html_escape(value_text(v)));
    }
  }
  h += "</tbody></table>\n";
  return h;
}

std::string gains_summary(const json& rp) {
  std::string out;
  const std::pair<const char*, const char*> keys[] = {{"controller", "K1"}, {"controller", "K2"}, {"controller", "K3"}, {"controller", "K4"},
                                                      {"controller", "C1"}, {"controller", "C2"}, {"controller", "C3"}, {"controller", "C4"},
                                                      {"observer", "k"},    {"observer", "A1"},   {"observer", "A2"},   {"plant", "u_max"}};
  for (const auto& [sec, k] : keys)
    if (rp.is_object() && rp.contains(sec) && rp[sec].is_object() && rp[sec].contains(k))
      out += fmt::format("{}{} = {}", out.empty() ? "" : ", ", k, value_text(rp[sec][k]));
  return out;
}

Section simulate_section(const json& s, const CsvTable& t) {
  Section S;
  S.id = "run";
  S.nav = "Simulation";
  const std::size_t stride = std::max<std::size_t>(1, t.rows() / 4000);
  auto thin = [&](const std::vector<double>& v) {
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); i += stride) out.push_back(v[i]);
    return out;
  };
  json cols = json::object();
  auto add = [&](const std::string& name, const std::vector<double>& v) { cols[name] = plot_column(thin(v)); };
  for (int j = 0; j < 3; ++j) {
    const std::string a = kAngle[j], r = kRate[j];
    add(a, t.column(a));
    add(a + "_d", t.column(a + "_d"));
    std::vector<double> e(t.column(a));
    for (std::size_t i = 0; i < e.size(); ++i) e[i] -= t.column(a + "_d")[i];
    add("err_" + a, e);
    add("u1_" + r, t.column("u1_" + r));
    for (const std::string& c : {"lambda1_" + a, "lambda2_" + r, "d_" + r, "dhat_" + r})
      if (t.has(c)) add(c, t.column(c));
  }
  S.datasets["sim"] = {{"t", plot_column(thin(t.column("t")))}, {"columns", cols}};
  const json rp = s.value("resolved_parameters", json::object());
  json panels = json::array();
  for (int j = 0; j < 3; ++j) {
    const std::string a = kAngle[j];
    json d = series("sim", a + "_d", "desired", "#222");
    d["dash"] = {5, 4};
    panels.push_back({{"id", "sim_" + a}, {"title", fmt::format("{} angle {}", kChannel[j], a)}, {"ylabel", a + " (rad)"},
                      {"series", json::array({d, series("sim", a, a, kColour[j])})}});
  }
  json err = json::array();
  for (int j = 0; j < 3; ++j) err.push_back(series("sim", std::string("err_") + kAngle[j], fmt::format("{} − {}_d", kAngle[j], kAngle[j]), kColour[j]));
  panels.push_back({{"id", "sim_err"}, {"title", "tracking errors x1 − x1d"}, {"ylabel", "rad"}, {"series", err}});
  for (int j = 0; j < 3; ++j) {
    const std::string r = kRate[j];
    json hl = json::array();
    if (rp.contains("plant") && rp["plant"].contains("u_max") && rp["plant"]["u_max"].is_array() && rp["plant"]["u_max"].size() == 3) {
      const double u = rp["plant"]["u_max"][static_cast<std::size_t>(j)].get<double>();
      hl = json::array({{{"y", u}, {"label", "+u_max"}, {"color", "#999"}}, {{"y", -u}, {"label", "−u_max"}, {"color", "#999"}}});
    }
    panels.push_back({{"id", "sim_u_" + r}, {"title", fmt::format("{} torque u1_{} (applied)", kChannel[j], r)}, {"ylabel", "N·m"},
                      {"series", json::array({series("sim", "u1_" + r, "u1_" + r, kColour[j])})}, {"hlines", hl}});
  }
  json l1 = json::array(), l2 = json::array(), dd = json::array();
  for (int j = 0; j < 3; ++j) {
    if (cols.contains(std::string("lambda1_") + kAngle[j])) l1.push_back(series("sim", std::string("lambda1_") + kAngle[j], std::string("λ1,") + kAngle[j], kColour[j]));
    if (cols.contains(std::string("lambda2_") + kRate[j])) l2.push_back(series("sim", std::string("lambda2_") + kRate[j], std::string("λ2,") + kRate[j], kColour[j]));
    if (cols.contains(std::string("d_") + kRate[j])) {
      dd.push_back(series("sim", std::string("d_") + kRate[j], std::string("d_") + kRate[j], kColour[j]));
      if (cols.contains(std::string("dhat_") + kRate[j])) {
        json e = series("sim", std::string("dhat_") + kRate[j], std::string("d̂_") + kRate[j], kColour[j]);
        e["dash"] = {5, 3};
        dd.push_back(e);
      }
    }
  }
  if (!l1.empty()) panels.push_back({{"id", "sim_l1"}, {"title", "anti-saturation state λ1"}, {"ylabel", "rad"}, {"series", l1}});
  if (!l2.empty()) panels.push_back({{"id", "sim_l2"}, {"title", "anti-saturation state λ2"}, {"ylabel", "rad/s"}, {"series", l2}});
  if (!dd.empty()) panels.push_back({{"id", "sim_d"}, {"title", "disturbance d and the estimate d̂ used"}, {"ylabel", "rad/s²"}, {"series", dd}});
  const json fig = {{"id", "sim"}, {"panels", panels}};
  S.figures.push_back(fig);

  std::string& h = S.html;
  h += "<section id=\"run\"><h2>Simulation</h2>\n";
  h += fmt::format("<p><b>{}</b> ({}, d̂ from {}) over {} s, integrator {}; {} output rows{}.</p>\n", html_escape(cell_text(s, "label")),
                   html_escape(cell_text(s, "controller")), html_escape(cell_text(s, "dhat")), cell_text(s, "horizon"),
                   html_escape(cell_text(s, "integrator")), t.rows(), stride > 1 ? fmt::format(" (plotted: every {}th)", stride) : "");
  h += figure_html(fig, "Trajectories (trajectory.csv)",
                   "Drag to zoom, double-click to reset, hover for values, click a legend entry to hide it.");
  struct Col {
    const char* key;
    const char* head;
  };
  const Col metric_cols[] = {{"settling_time", "settling time (s)"}, {"first_entry_time", "first entry (s)"}, {"overshoot", "overshoot (rad)"},
                             {"iae", "IAE (rad·s)"}, {"ise", "ISE (rad²·s)"}, {"time_saturated", "time saturated (s)"},
                             {"peak_u", "peak |u| (N·m)"}, {"peak_u_ratio", "peak |u|/u_max"}, {"peak_lambda1", "peak |λ1|"},
                             {"peak_lambda2", "peak |λ2|"}, {"observer_peak_after", "observer peak |d − d̂|"},
                             {"observer_rms_after", "observer RMS |d − d̂|"}};
  h += fmt::format("<h3>Metrics</h3><p class=\"note\">Settling band {} rad; {}.</p>\n<table class=\"metrics\"><thead><tr><th>channel</th>",
                   cell_number(s.value("settle_band", json())), html_escape(cell_text(s, "metrics_rate", "")));
  for (const auto& c : metric_cols) h += fmt::format("<th>{}</th>", html_escape(c.head));
  h += "</tr></thead><tbody>\n";
  for (int j = 0; j < 3; ++j) {
    const json m = s["metrics"].value(kRate[j], json::object());
    h += fmt::format("<tr><td>{}</td>", kChannel[j]);
    for (const auto& c : metric_cols) h += fmt::format("<td class=\"num\">{}</td>", cell_number(m.value(c.key, json())));
    h += "</tr>\n";
  }
  h += "</tbody></table>\n";
  if (!rp.empty()) h += "<h3>Parameters of this run</h3>\n" + parameters_table(rp);
  h += "</section>\n";
  return S;
}

Section provenance_section(const RunInputs& in) {
  Section S;
  S.id = "configuration";
  S.nav = "Configuration";
  std::string& h = S.html;
  h += "<section id=\"configuration\"><h2>Configuration and provenance</h2>\n";
  const json m = in.manifest.value_or(json::object());
  h += "<table class=\"kv\"><tbody>\n";
  for (const char* k : {"command", "config", "config_sha256", "version", "git_revision"})
    h += fmt::format("<tr><th>{}</th><td class=\"mono\">{}</td></tr>\n", k, html_escape(cell_text(m, k)));
  std::string files;
  if (m.contains("files") && m["files"].is_array())
    for (const auto& f : m["files"]) files += (files.empty() ? "" : ", ") + f.get<std::string>();
  h += fmt::format("<tr><th>files (run.json)</th><td class=\"mono\">{}</td></tr>\n", html_escape(files));
  h += "</tbody></table>\n";
  // the first output JSON that embeds provenance
  std::vector<const json*> outs;
  if (in.summary.is_object()) outs.push_back(&in.summary);
  for (const auto& c : in.certificates) outs.push_back(&c.json);
  if (in.worst_case) outs.push_back(&in.worst_case->json);
  if (in.margins) outs.push_back(&in.margins->json);
  if (in.roa) outs.push_back(&in.roa->json);
  for (const json* j : outs) {
    if (!j->contains("resolved_parameters")) continue;
    for (const char* k : {"defaults_applied", "warnings"})
      if (j->contains(k) && (*j)[k].is_array() && !(*j)[k].empty()) {
        h += fmt::format("<p class=\"note\"><b>{}</b>:</p><ul class=\"{}\">\n", k, k);
        for (const auto& d : (*j)[k]) h += "<li>" + html_escape(d.is_string() ? d.get<std::string>() : d.dump()) + "</li>\n";
        h += "</ul>\n";
      }
    h += fmt::format("<details><summary>every resolved parameter (as the run used it, after defaults)</summary><pre class=\"config\">{}</pre></details>\n",
                     html_escape((*j)["resolved_parameters"].dump(2)));
    break;
  }
  h += "</section>\n";
  return S;
}

}  // namespace quadcert::reports
