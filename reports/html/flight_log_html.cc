#include "reports/html/flight_log_html.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "reports/html/page.h"

namespace quadcert::reports {
namespace {

using nlohmann::json;
constexpr const char* kAngle[3] = {"phi", "theta", "psi"};
constexpr const char* kAxis[3] = {"p", "q", "r"};
constexpr const char* kChannel[3] = {"roll", "pitch", "yaw"};
constexpr const char* kColour[3] = {"#1f6fd1", "#e4572e", "#2a9d5c"};
constexpr std::size_t kMaxPlotted = 4000;  // points per plotted column

double at(const json& j, std::initializer_list<const char*> path, int index = -1) {
  const json* n = &j;
  for (const char* k : path) {
    if (!n->is_object() || !n->contains(k)) return std::nan("");
    n = &(*n)[k];
  }
  if (index >= 0) {
    if (!n->is_array() || n->size() <= static_cast<std::size_t>(index)) return std::nan("");
    n = &(*n)[static_cast<std::size_t>(index)];
  }
  return n->is_number() ? n->get<double>() : std::nan("");
}

/// A histogram of |v| as inline SVG (24 bins from 0 to max), with a bound's line when finite.
std::string histogram_svg(const std::string& title, const std::vector<double>& v, double bound, double certified) {
  constexpr int kBins = 24;
  constexpr double W = 300, H = 160, pad = 28;
  double mx = 0;
  for (double x : v) mx = std::max(mx, std::abs(x));
  if (std::isfinite(certified)) mx = std::max(mx, certified);
  if (!(mx > 0)) mx = 1;
  std::vector<long> bins(kBins, 0);
  for (double x : v) bins[static_cast<std::size_t>(std::min<double>(kBins - 1, std::floor(std::abs(x) / mx * kBins)))]++;
  const long top = std::max<long>(1, *std::max_element(bins.begin(), bins.end()));
  std::string s = fmt::format("<figure class=\"histogram\" data-quantity=\"{}\"><svg viewBox=\"0 0 {} {}\" width=\"{}\" height=\"{}\" role=\"img\" "
                              "aria-label=\"{}\">\n",
                              html_escape(title), W, H, W, H, html_escape(title));
  const double bw = (W - 2 * pad) / kBins;
  for (int b = 0; b < kBins; ++b) {
    const double h = (H - 2 * pad) * static_cast<double>(bins[static_cast<std::size_t>(b)]) / static_cast<double>(top);
    s += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"#1f6fd1\" fill-opacity=\"0.6\"/>\n", pad + b * bw,
                     H - pad - h, bw - 1, h);
  }
  auto vline = [&](double x, const char* colour, const char* label) {
    if (!std::isfinite(x)) return;
    const double X = pad + x / mx * (W - 2 * pad);
    s += fmt::format("<line x1=\"{0:.2f}\" x2=\"{0:.2f}\" y1=\"{1}\" y2=\"{2}\" stroke=\"{3}\" stroke-dasharray=\"4 3\"/>"
                     "<text x=\"{0:.2f}\" y=\"{4}\" font-size=\"10\" text-anchor=\"middle\" fill=\"{3}\">{5}</text>\n",
                     X, pad - 4, H - pad, colour, pad - 8, label);
  };
  vline(bound, "#b3261e", "D");
  vline(certified, "#6a3d9a", "certified");
  s += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\">|d̂| (rad/s²), 0 … {}</text>\n", W / 2, H - 8,
                   cell_number(mx, 3));
  s += fmt::format("</svg><figcaption>{} ({} samples, tallest bin {})</figcaption></figure>\n", html_escape(title), v.size(), top);
  return s;
}

void identification_plots(Section& S, const FlightLogInputs& in) {
  const CsvTable& t = *in.signals;
  const json& j = in.json;
  const std::size_t n = t.rows();
  const std::size_t stride = std::max<std::size_t>(1, (n + kMaxPlotted - 1) / kMaxPlotted);
  auto thin = [&](const std::vector<double>& v) {
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); i += stride) out.push_back(v[i]);
    return out;
  };
  json cols = json::object();
  for (const std::string c : {"phi", "theta", "psi", "phi_d", "theta_d", "psi_d", "p", "q", "r", "tau_p", "tau_q", "tau_r", "d_p", "d_q", "d_r"})
    cols[c] = plot_column(thin(t.column(c)));
  S.datasets["flight"] = {{"t", plot_column(thin(t.column("t")))}, {"columns", cols}};
  json panels = json::array();
  for (int a = 0; a < 3; ++a) {
    json d = series("flight", std::string(kAngle[a]) + "_d", "setpoint", "#222");
    d["dash"] = {5, 4};
    panels.push_back({{"id", std::string("log_") + kAngle[a]},
                      {"title", fmt::format("{} angle {} and its setpoint", kChannel[a], kAngle[a])},
                      {"ylabel", std::string(kAngle[a]) + " (rad)"},
                      {"series", json::array({d, series("flight", kAngle[a], kAngle[a], kColour[a])})}});
  }
  json rates = json::array();
  for (int a = 0; a < 3; ++a) rates.push_back(series("flight", kAxis[a], kAxis[a], kColour[a]));
  panels.push_back({{"id", "log_rates"}, {"title", "body rates"}, {"ylabel", "rad/s"}, {"series", rates}});
  const json env = j.value("envelope", json());
  for (int a = 0; a < 3; ++a) {
    json hl = json::array();
    for (const json& it : env.is_object() ? env.value("items", json::array()) : json::array())
      if (it.value("what", "") == "torque" && it.value("axis", -1) == a && it["bound"].is_number()) {
        const double u = it["bound"].get<double>();
        hl = json::array({{{"y", u}, {"label", "+u_max"}, {"color", "#999"}}, {{"y", -u}, {"label", "−u_max"}, {"color", "#999"}}});
      }
    panels.push_back({{"id", std::string("log_tau_") + kAxis[a]},
                      {"title", fmt::format("{} torque command τ_{}", kChannel[a], kAxis[a])},
                      {"ylabel", "N·m"},
                      {"series", json::array({series("flight", std::string("tau_") + kAxis[a], std::string("τ_") + kAxis[a], kColour[a])})},
                      {"hlines", hl}});
  }
  for (int a = 0; a < 3; ++a) {
    json hl = json::array();
    const double D = at(j, {"class", "D"}, a);
    if (std::isfinite(D)) hl = json::array({{{"y", D}, {"label", "+D (flight)"}, {"color", "#b3261e"}}, {{"y", -D}, {"label", "−D"}, {"color", "#b3261e"}}});
    for (const json& it : env.is_object() ? env.value("items", json::array()) : json::array())
      if (it.value("what", "") == "disturbance" && it.value("axis", -1) == a && it["bound"].is_number()) {
        const double c = it["bound"].get<double>();
        hl.push_back({{"y", c}, {"label", "+D (certified)"}, {"color", "#6a3d9a"}});
        hl.push_back({{"y", -c}, {"label", "−D (certified)"}, {"color", "#6a3d9a"}});
      }
    panels.push_back({{"id", std::string("log_d_") + kAxis[a]},
                      {"title", fmt::format("identified disturbance d̂_{} = ω̇ − B(ω) − τ/J", kAxis[a])},
                      {"ylabel", "rad/s²"},
                      {"series", json::array({series("flight", std::string("d_") + kAxis[a], std::string("d̂_") + kAxis[a], kColour[a])})},
                      {"hlines", hl}});
  }
  const json fig = {{"id", "flight"}, {"panels", panels}};
  S.figures.push_back(fig);
  S.html += figure_html(fig, "The flight (flight_signals.csv)",
                        stride > 1 ? fmt::format("Every {}th grid point plotted.", stride) : "");
  S.html += "<h3>Histograms of |d̂| per axis</h3><div class=\"histograms\">\n";
  for (int a = 0; a < 3; ++a) {
    double cert = std::nan("");
    for (const json& it : env.is_object() ? env.value("items", json::array()) : json::array())
      if (it.value("what", "") == "disturbance" && it.value("axis", -1) == a && it["bound"].is_number()) cert = it["bound"].get<double>();
    S.html += histogram_svg(fmt::format("|d̂_{}|", kAxis[a]), t.column(std::string("d_") + kAxis[a]), at(j, {"class", "D"}, a), cert);
  }
  S.html += "</div>\n";
}

std::string class_table(const json& j) {
  const json& c = j["class"];
  std::string h = "<h3>The class that covers the flight</h3>\n<table class=\"log-class\"><thead><tr><th>quantity</th><th>p</th><th>q</th><th>r</th></tr></thead><tbody>\n";
  auto row = [&](const std::string& name, const json& v) {
    h += fmt::format("<tr><td>{}</td>", name);
    for (int a = 0; a < 3; ++a) h += fmt::format("<td class=\"num\">{}</td>", cell_number(v.is_array() && v.size() == 3 ? v[static_cast<std::size_t>(a)] : json()));
    h += "</tr>\n";
  };
  row("D = max |d̂| (rad/s²)", c.value("D", json()));
  row("ϑ = max |ḋ̂| between steps (rad/s³)", c.value("rate", json()));
  row("max |ḋ̂| with the steps (rad/s³)", c.value("rate_including_steps", json()));
  for (const json& q : c.value("quantiles", json::array())) {
    row(fmt::format("{} quantile of |d̂|", cell_number(q.value("q", json()))), q.value("abs_d", json()));
    row(fmt::format("{} quantile of |ḋ̂|", cell_number(q.value("q", json()))), q.value("abs_d_rate", json()));
  }
  row("largest step (rad/s²)", c.value("step_height", json()));
  h += "</tbody></table>\n";
  h += fmt::format("<p>{} step(s) found (|ḋ̂| above {} × its median). class.yaml holds this class as a block to paste into a "
                   "parameter file.</p>\n",
                   c.value("steps", json::array()).size(), cell_text(j.value("identification", json()), "step_factor", "log.step_factor"));
  return h;
}

std::string envelope_table(const json& e) {
  std::string h = fmt::format("<h3>Envelope check against <code>{}</code></h3>\n<p class=\"verdict {}\"><b>{}</b></p>\n",
                              html_escape(cell_text(e, "config")), e.value("inside", false) ? "holds" : "fails", html_escape(cell_text(e, "summary")));
  h += "<table class=\"envelope\"><thead><tr><th>check</th><th>axis</th><th>flight</th><th>certified</th><th>first outside (s)</th>"
       "<th>fraction outside</th><th>verdict</th><th>note</th></tr></thead><tbody>\n";
  for (const json& it : e.value("items", json::array())) {
    const int a = it.value("axis", -1);
    const std::string what = it.value("what", "");
    const std::string axis = a < 0 ? "—" : (what == "attitude_domain" ? kAngle[a] : kAxis[a]);
    h += fmt::format("<tr><td class=\"mono\">{}</td><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
                     "<td class=\"num\">{}</td><td class=\"verdict {}\">{}</td><td class=\"note\">{}</td></tr>\n",
                     html_escape(what), axis, cell_number(it.value("flight", json())), cell_number(it.value("bound", json())),
                     cell_number(it.value("first_time", json())), cell_number(it.value("fraction_outside", json()), 3),
                     it.value("inside", false) ? "holds" : "fails", it.value("inside", false) ? "inside" : "outside",
                     html_escape(it.value("note", "")));
  }
  h += "</tbody></table>\n";
  h += fmt::format("<p>Evidence: <b>{}</b>.</p>\n", html_escape(cell_text(e, "evidence")));
  return h;
}

}  // namespace

Section flight_log_section(const FlightLogInputs& in) {
  Section S;
  S.id = "flight_log";
  S.nav = "Flight log";
  const json& j = in.json;
  const json& f = j["file"];
  std::string& h = S.html;
  h += "<section id=\"flight_log\"><h2>Flight log</h2>\n";
  h += fmt::format("<p><code>{}</code>: ULog version {}, {} s logged, {} topics, {} logged messages and {} events, {} parameters, "
                   "{} dropouts, {} reader warnings{}.</p>\n",
                   html_escape(cell_text(f, "path")), cell_text(f, "version"), cell_number(f.value("duration_s", json())),
                   j["topics"].size(), f.value("messages", json::array()).size(), f.value("events", json::array()).size(),
                   f.value("parameters", json::object()).size(), f.value("dropouts", json::array()).size(),
                   f.value("warnings", json::array()).size(), f.value("corrupt", false) ? " (the file is damaged: data was skipped)" : "");
  // segments
  std::string seg;
  for (const json& s : j.value("segments", json::array()))
    seg += fmt::format("{} [{}, {}] s; ", html_escape(s.value("what", "")), cell_number(s.value("from", json())), cell_number(s.value("to", json())));
  h += fmt::format("<p>Segments: {}</p>\n", seg.empty() ? "none found (no vehicle_status / vehicle_land_detected)" : seg);
  // messages
  h += "<details><summary>Logged messages and events</summary><ul class=\"log-messages\">\n";
  for (const char* key : {"messages", "events"})
    for (const json& m : f.value(key, json::array()))
      h += fmt::format("<li><span class=\"mono\">{:.3f} s {}</span> {}</li>\n", m.value("t", 0.0), html_escape(m.value("level", "")),
                       html_escape(m.value("text", "")));
  h += "</ul></details>\n";
  const json& id = j.value("identification", json());
  if (id.is_object() && in.signals) {
    const json& src = id.value("sources", json::object());
    const json& dif = id.value("differentiator", json::object());
    h += fmt::format(
        "<p>Window [{}, {}] s since the log's start on a {} Hz grid. Attitude: {}; rates: {}; setpoint: {}; torque: {} — {}. "
        "ω̇ and ḋ̂: {} over {} points, −3 dB at {} Hz, no delay (offline). Noise floor of d̂: [{}, {}, {}] rad/s². Evidence: "
        "<b>measured</b> — an estimate from the log, not a bound.</p>\n",
        cell_number(at(id, {"window", "from"})), cell_number(at(id, {"window", "to"})), cell_number(at(id, {"grid", "rate_hz"})),
        html_escape(cell_text(src, "attitude")), html_escape(cell_text(src, "rates")), html_escape(cell_text(src, "setpoint")),
        html_escape(cell_text(src, "torque")), html_escape(cell_text(src, "torque_model")), html_escape(cell_text(dif, "method")),
        cell_text(dif, "points"), cell_number(dif.value("bandwidth_hz", json()), 3), cell_number(at(id, {"d_noise_floor"}, 0), 3),
        cell_number(at(id, {"d_noise_floor"}, 1), 3), cell_number(at(id, {"d_noise_floor"}, 2), 3));
    h += "<ul class=\"notes\">\n";
    for (const json& note : id.value("notes", json::array())) h += "<li>" + html_escape(note.is_string() ? note.get<std::string>() : note.dump()) + "</li>\n";
    h += "</ul>\n";
    identification_plots(S, in);
    if (j.contains("class") && j["class"].is_object()) h += class_table(j);
    if (j.contains("envelope") && j["envelope"].is_object()) h += envelope_table(j["envelope"]);
  } else {
    h += "<p>Not identified: run <code>quadcert log FILE --config AIRFRAME_OR_GAINS.yaml</code> (the inertia and the torque scale "
         "come from that file).</p>\n";
  }
  h += "</section>\n";
  return S;
}

}  // namespace quadcert::reports
