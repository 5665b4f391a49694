#include "reports/html/margins_html.h"

#include <fmt/format.h>

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <cmath>

#include "common/errors.h"
#include "reports/html/page.h"

namespace quadcert::reports {
namespace {

using nlohmann::json;
constexpr const char* kChannel[3] = {"roll (p)", "pitch (q)", "yaw (r)"};
constexpr const char* kAxis[3] = {"τ_p", "τ_q", "τ_r"};

double number(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number())
    throw InputError(where + "." + key, j.is_object() && j.contains(key) ? j[key].dump() : "", "missing or not a number");
  return j[key].get<double>();
}

/// Every `stride`-th element of v (and the last), so that at most `max_points` remain.
std::vector<double> thin(const std::vector<double>& v, std::size_t stride) {
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); i += stride) out.push_back(v[i]);
  if (!v.empty() && (v.size() - 1) % stride != 0) out.push_back(v.back());
  return out;
}

std::string spec_text(const json& s) {
  std::vector<std::string> parts;
  if (s.value("error", false))
    parts.push_back(fmt::format("max<sub>j</sub> |ε<sub>j</sub>(t)| ≤ E = {} rad for t ≥ {} s", cell_number(s.value("error_bound", json())),
                                cell_number(s.value("error_after", json()))));
  if (s.value("settle", false))
    parts.push_back(fmt::format("settled: |ε<sub>j</sub>(t)| ≤ b = {} rad for t ≥ {} s", cell_number(s.value("settle_band", json())),
                                cell_number(s.value("settle_by", json()))));
  parts.push_back(fmt::format("no divergence (|ε| ≤ {} rad, finite state, no Euler singularity, ≤ {} steps)",
                              cell_number(s.value("divergence_bound", json())), cell_text(s, "max_steps")));
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? "; " : "") + parts[i];
  return out;
}

struct Box2 {
  double x0, x1, y0, y1;
};

/// One projection as inline SVG: `outline` (polygon), the ±(ua, ub) box, the trajectory (xs, ys),
/// drawn in the window `w` (data coordinates; y up).
std::string projection_svg(const std::string& id, const std::string& title, const std::vector<std::array<double, 2>>& outline, double ua, double ub,
                           const std::vector<double>& xs, const std::vector<double>& ys, const Box2& w, const char* xl, const char* yl) {
  constexpr double W = 300, H = 300, pad = 36;
  auto X = [&](double x) { return pad + (x - w.x0) / (w.x1 - w.x0) * (W - 2 * pad); };
  auto Y = [&](double y) { return H - pad - (y - w.y0) / (w.y1 - w.y0) * (H - 2 * pad); };
  std::string s = fmt::format("<figure class=\"projection\"><svg viewBox=\"0 0 {} {}\" width=\"{}\" height=\"{}\" role=\"img\" "
                              "aria-label=\"{}\"><defs><clipPath id=\"clip-{}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/>"
                              "</clipPath></defs>\n",
                              W, H, W, H, html_escape(title), id, pad, pad, W - 2 * pad,
                              H - 2 * pad);
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#fff\" stroke=\"#bbb\"/>\n", pad, pad, W - 2 * pad, H - 2 * pad);
  s += fmt::format("<g clip-path=\"url(#clip-{})\">\n", id);
  if (w.x0 < 0 && w.x1 > 0) s += fmt::format("<line x1=\"{0:.2f}\" x2=\"{0:.2f}\" y1=\"{1}\" y2=\"{2}\" stroke=\"#ddd\"/>\n", X(0), pad, H - pad);
  if (w.y0 < 0 && w.y1 > 0) s += fmt::format("<line y1=\"{0:.2f}\" y2=\"{0:.2f}\" x1=\"{1}\" x2=\"{2}\" stroke=\"#ddd\"/>\n", Y(0), pad, W - pad);
  s += fmt::format("<rect class=\"umax-box\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" stroke=\"#b3261e\" "
                   "stroke-dasharray=\"6 4\"/>\n",
                   X(-ua), Y(ub), X(ua) - X(-ua), Y(-ub) - Y(ub));
  std::string pts;
  for (const auto& p : outline) pts += fmt::format("{:.2f},{:.2f} ", X(p[0]), Y(p[1]));
  s += fmt::format("<polygon class=\"attainable\" points=\"{}\" fill=\"#1f6fd1\" fill-opacity=\"0.18\" stroke=\"#1f6fd1\" stroke-width=\"1.5\"/>\n", pts);
  if (!xs.empty()) {
    std::string tr;
    for (std::size_t i = 0; i < xs.size(); ++i) tr += fmt::format("{:.2f},{:.2f} ", X(xs[i]), Y(ys[i]));
    s += fmt::format("<polyline class=\"torque\" points=\"{}\" fill=\"none\" stroke=\"#2a9d5c\" stroke-width=\"1.2\"/>\n", tr);
  }
  s += "</g>\n";
  s += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\">{} (N·m)  [{}, {}]</text>\n", W / 2, H - 8, xl,
                   cell_number(w.x0, 3), cell_number(w.x1, 3));
  s += fmt::format("<text x=\"12\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\" transform=\"rotate(-90 12 {})\">{} (N·m)  [{}, {}]</text>\n",
                   H / 2, H / 2, yl, cell_number(w.y0, 3), cell_number(w.y1, 3));
  s += fmt::format("</svg><figcaption>{}</figcaption></figure>\n", html_escape(title));
  return s;
}

/// The opening paragraph: the run, the spec, the file's own loop and the evidence of the margins.
std::string margins_summary(const json& m) {
  std::string h;
  const json spec = m.value("spec", json::object());
  const json nominal = m.value("nominal", json::object());
  h += fmt::format(
      "<p>Run <b>{}</b> of <code>{}</code>. Each margin moves one parameter of the loop away from the file's value and "
      "bisects, after a coarse scan, for where the performance spec first fails (analysis/margins.h). Spec: {}. Its "
      "metric m = max(peak error after t<sub>e</sub> / E, peak after t<sub>s</sub> / b) is met iff m ≤ 1. The file's "
      "own loop: m = {} (<b>{}</b>{}). {} simulations in {} s. Evidence of every margin's value: <b>{}</b> — a finite "
      "scan and bisection of simulations, not a proof.</p>\n",
      html_escape(cell_text(m, "run")), html_escape(cell_text(m, "config")), spec_text(spec), cell_number(nominal.value("metric", json())),
      nominal.value("pass", false) ? "meets the spec" : "fails the spec",
      nominal.value("why", std::string()).empty() ? "" : ": " + html_escape(nominal.value("why", std::string())),
      cell_text(m, "simulations"), cell_number(m.value("wall_s", json()), 3), html_escape(cell_text(m, "evidence")));
  return h;
}

/// One margin's row of the margins table (`where` names the margin in margins.json).
std::string margins_table_row(const json& r, const std::string& where, bool any_proved) {
  std::string h;
  const std::string unit = cell_text(r, "unit", "");
  const std::string u = unit == "1" || unit.empty() ? "" : " " + unit;
  std::string bracket = "—";
  if (r.contains("bracket") && r["bracket"].is_array() && r["bracket"].size() == 2)
    bracket = fmt::format("[{}, {}]{}", cell_number(r["bracket"][0], 6), cell_number(r["bracket"][1], 6), u);
  std::string note = cell_text(r, "message", "");
  if (r.contains("passes_again") && r["passes_again"].is_array() && !r["passes_again"].empty()) {
    std::string again;
    const json& pa = r["passes_again"];
    for (std::size_t k = 0; k < pa.size() && k < 5; ++k) again += (again.empty() ? "" : ", ") + cell_number(pa[k]);
    if (pa.size() > 5) again += fmt::format(", … ({} points in all)", pa.size());
    note += " Non-monotone: the spec is met again at " + again + u +
            " (the value is the last pass before the first failure).";
  }
  const std::string status = cell_text(r, "status");
  std::string proved_cell;
  if (any_proved) {
    const json pr = r.value("proved", json());
    if (!pr.is_object()) {
      proved_cell = "<td>—</td>";
    } else {
      const std::string ps = cell_text(pr, "status");
      // the edge, then the status on its own line (the cell wraps: the table stays within the page)
      proved_cell = fmt::format("<td class=\"proved {}\">{}{}<br><span class=\"note\">{}{}</span></td>",
                                ps == "contradiction" ? "fails" : "", cell_number(pr.value("edge", json()), 5), html_escape(u),
                                html_escape(ps), pr.value("comparable", false) ? "" : "; the file's disturbance is not in the class");
      note += " Proved side: " + cell_text(pr, "message", "") + ".";
    }
  }
  h += fmt::format(
      "<tr data-margin=\"{}\"><td class=\"mono\">{}</td><td>{}</td><td class=\"num\">{}{}</td><td class=\"num\">{}</td>{}"
      "<td class=\"num\">{}{}</td><td class=\"num\">{}</td><td class=\"verdict {}\">{}</td><td>{}</td><td class=\"note\">{}</td></tr>\n",
      html_escape(cell_text(r, "margin")), html_escape(cell_text(r, "id")), html_escape(cell_text(r, "description", "")),
      cell_number(r.value("value", json()), 6), html_escape(u), html_escape(bracket), proved_cell, cell_number(r.value("tolerance", json()), 3),
      html_escape(u), html_escape(cell_text(r, "simulations")), status == "found" ? "holds" : "na", html_escape(status),
      html_escape(cell_text(r, "evidence")), html_escape(note));
  (void)where;
  return h;
}

/// The table of the margins, with the proved column when any margin has a proved side.
std::string margins_table(const json& m, const std::string& src) {
  std::string h;
  bool any_proved = false;
  for (const auto& r : m["margins"]) any_proved = any_proved || (r.contains("proved") && r["proved"].is_object());
  if (any_proved)
    h += "<p>The <b>proved</b> column is the other side of each bracket: the largest (torque_limit: smallest) factor at "
         "which the reachable tube (docs/proofs/reach.md) proves the same spec for <em>every</em> disturbance of the "
         "class <code>reach.class</code> and every start of <code>reach.start</code>, found by bisection over tubes "
         "(analysis/margin_proof.h; evidence <b>proved</b>, outward rounding). When the file's own disturbance is not a "
         "member of the class (a jump, a bound or a rate outside it) the two sides bracket different perturbations, and "
         "the row says so.</p>\n";
  h += std::string("<table class=\"margins\"><thead><tr><th>margin</th><th>what</th><th>value</th><th>bracket [passing, failing]</th>") +
       (any_proved ? "<th>proved</th>" : "") +
       "<th>tolerance</th><th>simulations</th><th>status</th><th>evidence</th><th>note</th></tr></thead><tbody>\n";
  for (std::size_t i = 0; i < m["margins"].size(); ++i) {
    const json& r = m["margins"][i];
    const std::string where = src + ".margins[" + std::to_string(i) + "]";
    h += margins_table_row(r, where, any_proved);
  }
  h += "</tbody></table>\n";
  return h;
}

/// The saturation profile of the file's run per channel (nothing when margins.json has none).
std::string saturation_profile_table(const json& m) {
  std::string h;
  if (m.contains("saturation_profile") && m["saturation_profile"].contains("channels") && m["saturation_profile"]["channels"].is_array()) {
    const json& sp = m["saturation_profile"];
    h += fmt::format("<h3>Saturation profile of the file's run</h3><p class=\"note\">At every accepted integrator step ({} steps){}.</p>\n",
                     cell_text(sp, "steps"), sp.value("ok", true) ? "" : "; " + html_escape(cell_text(sp, "message")));
    h += "<table class=\"saturation\"><thead><tr><th>channel</th><th>peak |u|/u_max</th><th>time saturated (s)</th><th>episodes</th>"
         "<th>longest episode (s)</th><th>first entry (s)</th><th>time to leave (s)</th><th>saturated at end</th><th>peak |λ1|</th>"
         "<th>peak |λ2|</th></tr></thead><tbody>\n";
    for (const auto& c : sp["channels"]) {
      const int ch = c.value("channel", 0);
      h += fmt::format("<tr><td>{}</td>", ch >= 0 && ch < 3 ? kChannel[ch] : "?");
      for (const char* k : {"peak_u_ratio", "time_saturated", "episodes", "longest_episode", "first_entry", "time_to_leave"})
        h += fmt::format("<td class=\"num\">{}</td>", cell_number(c.value(k, json())));
      h += fmt::format("<td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td></tr>\n", cell_text(c, "saturated_at_end"),
                       cell_number(c.value("peak_lambda1", json())), cell_number(c.value("peak_lambda2", json())));
    }
    h += "</tbody></table>\n";
  }
  return h;
}

/// Adds the proved side of one margin's scan panel: the tubes' proved metric as series, the
/// proved edge as a vertical line (and clears `positive` when a tube's value is not > 0).
void add_proved_side(const json& r, const std::string& name, Section& S, json& all_series, json& vlines, bool& positive) {
  // the proved side: each tube's proved metric m̄(v) (an upper bound on the simulated metric of
  // every member of the class) and the proved edge
  if (r.contains("proved") && r["proved"].is_object() && r["proved"].contains("tubes")) {
    const json& pr = r["proved"];
    std::vector<std::pair<double, std::pair<double, bool>>> tubes;
    for (const auto& q : pr["tubes"])
      if (q.value("value", json()).is_number() && q.value("metric", json()).is_number())
        tubes.push_back({q["value"].get<double>(), {q["metric"].get<double>(), q.value("proved", false)}});
    std::sort(tubes.begin(), tubes.end());
    std::vector<double> tx, tp, tn;
    for (const auto& [x, mp] : tubes) {
      if (!tx.empty() && tx.back() == x) continue;
      tx.push_back(x);
      tp.push_back(mp.second ? mp.first : std::nan(""));
      tn.push_back(mp.second ? std::nan("") : mp.first);
      if (!(x > 0)) positive = false;
    }
    if (!tx.empty()) {
      const std::string dsp = "proved_" + name;
      S.datasets[dsp] = {{"t", plot_column(tx)}, {"columns", {{"proved", plot_column(tp)}, {"not_proved", plot_column(tn)}}}};
      json c = series(dsp, "proved", "tube proves (m̄ ≤ 1)", "#1f5fa8"), d = series(dsp, "not_proved", "tube does not prove", "#e08a1e");
      c["points"] = d["points"] = true;
      c["width"] = d["width"] = 0;
      all_series.push_back(c);
      all_series.push_back(d);
    }
    if (pr.value("edge", json()).is_number()) vlines.push_back({{"x", pr["edge"]}, {"label", "proved edge"}, {"color", "#1f5fa8"}});
  }
}

/// One margin's panel of the scan figure: the spec metric against the scaled parameter, every
/// simulation of its scan and bisection (its dataset goes to S.datasets).
json scan_panel(const json& r, const MarginsInputs& in, Section& S) {
  const std::string name = r["margin"].get<std::string>();
  const CsvTable& t = in.scans.at(r["scan_csv"].get<std::string>());
  const auto& v = t.column("value");
  const auto& mt = t.column("metric");
  std::vector<std::size_t> order(v.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> xs, pass_m, fail_m;
  const auto& pass = t.column("pass");
  bool positive = true;
  for (std::size_t i : order) {
    if (!xs.empty() && xs.back() == v[i]) continue;  // a value evaluated twice: keep one point
    xs.push_back(v[i]);
    pass_m.push_back(pass[i] != 0 ? mt[i] : std::nan(""));
    fail_m.push_back(pass[i] != 0 ? std::nan("") : mt[i]);
    if (!(v[i] > 0)) positive = false;
  }
  const std::string ds = "scan_" + name;
  S.datasets[ds] = {{"t", plot_column(xs)}, {"columns", {{"pass", plot_column(pass_m)}, {"fail", plot_column(fail_m)}}}};
  json a = series(ds, "pass", "meets the spec", "#17703a"), b = series(ds, "fail", "fails", "#b3261e");
  a["points"] = b["points"] = true;
  a["width"] = b["width"] = 0;
  json all_series = json::array({a, b});
  json vlines = json::array();
  if (r.contains("value") && r["value"].is_number()) vlines.push_back({{"x", r["value"]}, {"label", "simulated edge"}, {"color", "#7b3fb5"}});
  add_proved_side(r, name, S, all_series, vlines, positive);
  const std::string unit = cell_text(r, "unit", "");
  json p = {{"id", "scan-" + name},
            {"title", fmt::format("{}: spec metric against v (edge {} {})", name, cell_number(r.value("value", json()), 5),
                                  unit == "1" ? "" : unit)},
            {"xlabel", unit == "1" || unit.empty() ? "v (scale factor)" : "v (" + unit + ")"},
            {"ylabel", "metric m (≤ 1: met)"},
            {"series", all_series},
            {"hlines", json::array({{{"y", 1.0}, {"label", "spec: m = 1"}, {"color", "#555"}}})},
            {"xlog", positive},
            {"ylog", true},
            {"min_points", 2},
            {"height", 240}};
  if (!vlines.empty()) p["vlines"] = vlines;
  return p;
}

/// The figure of the spec metric against each scaled parameter (added to S.figures; nothing
/// when there are no margins).
std::string scan_figure(const MarginsInputs& in, Section& S) {
  const json& m = in.json;
  std::string h;
  json scan_fig = {{"id", "margin-scans"}, {"panels", json::array()}};
  for (const auto& r : m["margins"]) scan_fig["panels"].push_back(scan_panel(r, in, S));
  if (!scan_fig["panels"].empty()) {
    h += figure_html(scan_fig, "The spec metric against each scaled parameter",
                     "Every simulation of each margin's scan and bisection (scans/<margin>.csv): green meets the spec, red "
                     "fails it; the dashed line is the spec m = 1 and the purple line the edge found (the passing end of "
                     "the final bracket). With the proved side, blue points are tubes that prove the spec (their proved "
                     "metric m̄, an upper bound for every member of the class), orange ones tubes that do not, and the blue "
                     "line is the proved edge: the bracket is the interval between the two lines. Logarithmic axes; a run "
                     "that diverged (or a tube that stopped) has m = ∞ and is not drawn (it is in the CSV and margins.json).");
    S.figures.push_back(scan_fig);
  }
  return h;
}

/// The vertices of the attainable moment set A (`where` names margins.json's motors section).
std::vector<std::array<double, 3>> attainable_vertices(const json& mo, const std::string& where) {
  std::vector<std::array<double, 3>> verts;
  for (std::size_t i = 0; i < mo["vertices"].size(); ++i) {
    const json& v = mo["vertices"][i];
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      throw InputError(where + ".vertices[" + std::to_string(i) + "]", v.dump(), "must be 3 numbers");
    verts.push_back({v[0].get<double>(), v[1].get<double>(), v[2].get<double>()});
  }
  if (verts.size() < 4) throw InputError(where + ".vertices", "", "fewer than 4 vertices: not a 3-D polytope");
  return verts;
}

/// The file's u_max per axis (NaN where margins.json's resolved parameters do not give it).
std::array<double, 3> file_u_max(const json& m) {
  std::array<double, 3> umax{std::nan(""), std::nan(""), std::nan("")};
  const json& rp = m.value("resolved_parameters", json::object());
  if (rp.contains("plant") && rp["plant"].contains("u_max") && rp["plant"]["u_max"].is_array() && rp["plant"]["u_max"].size() == 3)
    for (std::size_t j = 0; j < 3; ++j) umax[j] = rp["plant"]["u_max"][j].get<double>();
  return umax;
}

/// The motor level's heading and paragraph: the mixer, A and the largest box inside it.
std::string motors_paragraph(const json& mo, double box_scale) {
  std::string h;
  h += "<h3>Motor level: the attainable moment set at hover</h3>\n";
  h += fmt::format(
      "<p>Mixer <code>{}</code>, hover collective thrust {} N ({}). The body torques four thrust-limited rotors produce at "
      "the hover thrust form a polytope A (CGAL convex_hull_3, analysis/attainable_moments.h) of volume {} (N·m)³. The "
      "largest box s·[−u_max, u_max] inside A has s = <b>{}</b>: the file's torque box is <span class=\"badge {}\">{}</span>. "
      "Along the file's run the commanded torque u1 = sat(u) is at signed distance ≥ <b>{} N·m</b> from ∂A (negative: not "
      "producible; minimum at t = {} s), and outside A for {} s.</p>\n",
      html_escape(cell_text(mo, "mixer")), cell_number(mo.value("hover_thrust", json())), html_escape(cell_text(mo, "source", "source not given")),
      cell_number(mo.value("volume", json())), cell_number(box_scale), box_scale >= 1 ? "holds" : "fails",
      box_scale >= 1 ? "producible" : "not producible by these rotors", cell_number(mo.value("min_torque_distance", json())),
      cell_number(mo.value("time_of_min", json())), cell_number(mo.value("time_outside", json())));
  return h;
}

/// The key-value table of the motor level: A's vertices, cube, axis reach and the file's u_max.
std::string motors_table(const json& mo, const std::vector<std::array<double, 3>>& verts, const std::array<double, 3>& umax) {
  std::string h;
  h += "<table class=\"kv motors\"><tbody>\n";
  const std::pair<const char*, std::string> rows[] = {
      {"vertices of A", std::to_string(verts.size())},
      {"largest cube [−a, a]³ inside A: a (N·m)", cell_number(mo.value("cube_half_side", json()))},
      {"reach along ±τ_p, ±τ_q, ±τ_r (N·m)",
       mo.contains("axis_reach") && mo["axis_reach"].is_array() && mo["axis_reach"].size() == 3
           ? cell_number(mo["axis_reach"][0]) + ", " + cell_number(mo["axis_reach"][1]) + ", " + cell_number(mo["axis_reach"][2])
           : "—"},
      {"the file's u_max (N·m)", cell_number(umax[0]) + ", " + cell_number(umax[1]) + ", " + cell_number(umax[2])},
  };
  for (const auto& [k, v] : rows) h += fmt::format("<tr><th>{}</th><td class=\"mono\">{}</td></tr>\n", html_escape(k), html_escape(v));
  h += "</tbody></table>\n";
  return h;
}

/// The projections of A, the ±u_max box and the commanded torque `u` on the planes of two torque
/// axes, once at a scale that shows everything and once zoomed to A.
std::string projection_figures(const std::vector<std::array<double, 3>>& verts, const std::array<double, 3>& umax,
                               const std::array<std::vector<double>, 3>& u, bool have_u) {
  std::string h;
  const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int zoom = 0; zoom < 2; ++zoom) {
    h += zoom == 0 ? "<p class=\"note\">Projections on the planes of two torque axes, at a scale that shows everything: A (blue, the "
                     "outline of the projection of its vertices), the file's ±u_max box (red, dashed) and the commanded torque of "
                     "the file's run (green).</p>\n<div class=\"projections\">\n"
                   : "<p class=\"note\">The same, zoomed to A (what lies outside the frame is cut).</p>\n<div class=\"projections\">\n";
    for (const auto& pr : pairs) {
      const int a = pr[0], b = pr[1];
      const auto outline = projected_outline(verts, a, b);
      double ex = 0, ey = 0;
      for (const auto& p : outline) ex = std::max(ex, std::abs(p[0])), ey = std::max(ey, std::abs(p[1]));
      if (zoom == 0) {
        if (std::isfinite(umax[static_cast<std::size_t>(a)])) ex = std::max(ex, umax[static_cast<std::size_t>(a)]);
        if (std::isfinite(umax[static_cast<std::size_t>(b)])) ey = std::max(ey, umax[static_cast<std::size_t>(b)]);
        if (have_u)
          for (std::size_t i = 0; i < u[0].size(); ++i)
            ex = std::max(ex, std::abs(u[static_cast<std::size_t>(a)][i])), ey = std::max(ey, std::abs(u[static_cast<std::size_t>(b)][i]));
      }
      ex = ex > 0 ? 1.1 * ex : 1;
      ey = ey > 0 ? 1.1 * ey : 1;
      static const std::vector<double> none;
      h += projection_svg(fmt::format("proj-{}{}{}", zoom, a, b), fmt::format("{}–{}{}", kAxis[a], kAxis[b], zoom ? " (zoomed to A)" : ""), outline,
                          umax[static_cast<std::size_t>(a)], umax[static_cast<std::size_t>(b)],
                          have_u ? u[static_cast<std::size_t>(a)] : none, have_u ? u[static_cast<std::size_t>(b)] : none,
                          {-ex, ex, -ey, ey}, kAxis[a], kAxis[b]);
    }
    h += "</div>\n";
  }
  return h;
}

/// The figure of the commanded torque's signed distance to ∂A over time, every `stride`-th row
/// (added to S.figures; nothing without torque_distance.csv).
std::string torque_distance_figure(const MarginsInputs& in, std::size_t stride, Section& S) {
  std::string h;
  if (in.torque_distance) {
    S.datasets["torque_distance"] = {{"t", plot_column(thin(in.torque_distance->column("t"), stride))},
                                     {"columns", {{"distance", plot_column(thin(in.torque_distance->column("distance"), stride))}}}};
    json fig = {{"id", "torque-distance"},
                {"panels", json::array({{{"id", "torque_distance"},
                                         {"title", "signed distance of the commanded torque to ∂A"},
                                         {"ylabel", "N·m"},
                                         {"series", json::array({series("torque_distance", "distance", "distance", "#1f6fd1")})},
                                         {"hlines", json::array({{{"y", 0.0}, {"label", "∂A"}, {"color", "#b3261e"}}})}}})}};
    h += figure_html(fig, "", fmt::format("torque_distance.csv{}: positive inside A, negative where the rotors cannot produce the "
                                          "commanded torque (the largest facet-plane violation, a lower bound on the distance).",
                                          stride > 1 ? fmt::format(", every {}th row", stride) : ""));
    S.figures.push_back(fig);
  }
  return h;
}

/// The motor level (nothing when margins.json has no motors section): A, its projections and
/// the torque distance.
std::string motors_subsection(const MarginsInputs& in, const std::string& src, Section& S) {
  const json& m = in.json;
  std::string h;
  if (m.contains("motors") && m["motors"].is_object()) {
    const json& mo = m["motors"];
    const std::string where = src + ".motors";
    const std::vector<std::array<double, 3>> verts = attainable_vertices(mo, where);
    const std::array<double, 3> umax = file_u_max(m);
    const double box_scale = number(mo, "box_scale", where);
    h += motors_paragraph(mo, box_scale);
    h += motors_table(mo, verts, umax);

    // the commanded torque, thinned for drawing
    std::array<std::vector<double>, 3> u;
    const bool have_u = in.torque_distance && in.torque_distance->has("u1_p") && in.torque_distance->has("u1_q") && in.torque_distance->has("u1_r");
    std::size_t stride = 1;
    if (in.torque_distance) stride = std::max<std::size_t>(1, in.torque_distance->rows() / 2000);
    if (have_u)
      for (int j = 0; j < 3; ++j) u[static_cast<std::size_t>(j)] = thin(in.torque_distance->column(std::string("u1_") + "pqr"[j]), stride);
    h += projection_figures(verts, umax, u, have_u);
    if (!have_u) h += "<p class=\"note\">torque_distance.csv has no u1 columns: the commanded torque is not drawn.</p>\n";
    h += torque_distance_figure(in, stride, S);
  }
  return h;
}

}  // namespace

std::vector<std::array<double, 2>> projected_outline(const std::vector<std::array<double, 3>>& vertices, int a, int b) {
  namespace bg = boost::geometry;
  using P = bg::model::d2::point_xy<double>;
  bg::model::multi_point<P> pts;
  for (const auto& v : vertices) pts.push_back(P(v[static_cast<std::size_t>(a)], v[static_cast<std::size_t>(b)]));
  bg::model::polygon<P, /*clockwise=*/false, /*closed=*/true> hull;
  bg::convex_hull(pts, hull);
  std::vector<std::array<double, 2>> out;
  for (const auto& p : hull.outer()) out.push_back({p.x(), p.y()});
  return out;
}

Section margins_section(const MarginsInputs& in) {
  const json& m = in.json;
  const std::string src = "margins.json";
  Section S;
  S.id = "margins";
  S.nav = "Margins";
  std::string& h = S.html;
  h += "<section id=\"margins\"><h2>Saturation and robustness margins</h2>\n";
  h += margins_summary(m);

  // the table
  h += margins_table(m, src);

  // saturation profile
  h += saturation_profile_table(m);

  // metric against scale
  h += scan_figure(in, S);

  // motors
  h += motors_subsection(in, src, S);
  h += "</section>\n";
  return S;
}

}  // namespace quadcert::reports
