#include "reports/html/roa_html.h"

#include <fmt/format.h>

#include <cmath>

#include "common/errors.h"
#include "reports/html/page.h"

namespace quadcert::reports {
namespace {

using nlohmann::json;

const char* outcome_colour(const std::string& o) {
  if (o == "converged") return "#17703a";
  if (o == "diverged") return "#b3261e";
  if (o == "singular") return "#7b3fb5";
  return "#d79b00";  // undecided
}

/// The counts of a sampled set (`set`: its JSON object with "counts" and "singular_at_start").
std::string counts_text(const json& set) {
  const json c = set.value("counts", json::object());
  std::string s;
  for (const char* k : {"converged", "diverged", "singular", "undecided"}) {
    s += fmt::format("{}{} {}", s.empty() ? "" : ", ", cell_text(c, k, "0"), k);
    if (std::string(k) == "singular" && set.contains("singular_at_start") && set["singular_at_start"].is_number() &&
        c.value("singular", 0L) > 0)
      s += fmt::format(" ({} of them start outside the Euler chart)", set["singular_at_start"].get<long>());
  }
  return s;
}

/// The cell map of one slice (and its samples) as inline SVG, x right, y up.
std::string slice_svg(const json& sl, const CsvTable& cells, const CsvTable* samples, const json& codes) {
  const int nx = sl["cell_map"].value("nx", 0), ny = sl["cell_map"].value("ny", 0);
  const std::string name = sl.value("name", std::string());
  if (nx <= 0 || ny <= 0 || cells.rows() != static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny))
    throw InputError("roa_cells_" + name + ".csv", std::to_string(cells.rows()) + " rows",
                     fmt::format("is not the {} x {} grid roa.json names", nx, ny));
  const double x0 = sl["x_range"][0].get<double>(), x1 = sl["x_range"][1].get<double>();
  const double y0 = sl["y_range"][0].get<double>(), y1 = sl["y_range"][1].get<double>();
  constexpr double W = 360, H = 300, pad = 40;
  auto X = [&](double x) { return pad + (x - x0) / (x1 - x0) * (W - 2 * pad); };
  auto Y = [&](double y) { return H - pad - (y - y0) / (y1 - y0) * (H - 2 * pad); };
  const double cw = (W - 2 * pad) / nx, ch = (H - 2 * pad) / ny;
  std::string s = fmt::format("<figure class=\"roa-slice\" data-slice=\"{}\"><svg viewBox=\"0 0 {} {}\" width=\"{}\" height=\"{}\" role=\"img\">\n",
                              html_escape(name), W, H, W, H);
  const auto& ix = cells.column("ix");
  const auto& iy = cells.column("iy");
  const auto& basin = cells.column("scm_basin");
  const bool has_target = cells.has("target");
  const bool has_gcm = cells.has("gcm_capture");
  for (std::size_t i = 0; i < cells.rows(); ++i) {
    const bool target = has_target && cells.column("target")[i] != 0;
    std::string fill = target ? "#0b3d1f" : basin[i] != 0 ? "#9fd8b0" : "#eeeeee";
    std::string op;
    if (has_gcm && !target && std::isfinite(cells.column("gcm_capture")[i]))
      op = fmt::format(" fill-opacity=\"{:.3f}\"", 0.25 + 0.75 * cells.column("gcm_capture")[i]);
    s += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\"{}/>\n", pad + ix[i] * cw,
                     H - pad - (iy[i] + 1) * ch, cw + 0.2, ch + 0.2, fill, op);
  }
  s += fmt::format("<rect class=\"frame\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#888\"/>\n", pad, pad, W - 2 * pad, H - 2 * pad);
  // the proved cells (roa.json: proved.cells), under the samples: certified blue, refuted outlined red
  bool drew_proved = false;
  if (sl.contains("proved") && sl["proved"].is_object() && sl["proved"].contains("cells") && sl["proved"]["cells"].is_array()) {
    for (const auto& c : sl["proved"]["cells"]) {
      const std::string v = c.value("verdict", std::string());
      if (v != "certified" && v != "refuted") continue;
      const double ax = c["x"][0].get<double>(), bx = c["x"][1].get<double>(), ay = c["y"][0].get<double>(), by = c["y"][1].get<double>();
      s += fmt::format("<rect class=\"proved-cell {}\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" {}/>\n", v, X(ax), Y(by),
                       X(bx) - X(ax), Y(ay) - Y(by),
                       v == "certified" ? "fill=\"#1f5fa8\" fill-opacity=\"0.45\" stroke=\"#1f5fa8\" stroke-width=\"0.6\""
                                        : "fill=\"none\" stroke=\"#b3261e\" stroke-width=\"0.8\"");
      drew_proved = true;
    }
  }
  if (samples) {
    const auto& sx = samples->column("x");
    const auto& sy = samples->column("y");
    const auto& so = samples->column("outcome");
    for (std::size_t i = 0; i < samples->rows(); ++i) {
      const int k = static_cast<int>(so[i]);
      const std::string o = codes.is_array() && k >= 0 && static_cast<std::size_t>(k) < codes.size() ? codes[static_cast<std::size_t>(k)].get<std::string>() : "?";
      s += fmt::format("<circle class=\"sample {}\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"2.4\" fill=\"{}\" stroke=\"#fff\" stroke-width=\"0.5\"/>\n", o, X(sx[i]),
                       Y(sy[i]), outcome_colour(o));
    }
  }
  // the CGAL outlines of the converged samples (roa.json: sampled.hulls), in slice coordinates
  const json hu = sl.contains("sampled") ? sl["sampled"].value("hulls", json::object()) : json::object();
  bool drew_hull = false, drew_alpha = false;
  if (hu.contains("convex_hull_vertices") && hu["convex_hull_vertices"].is_array() && hu["convex_hull_vertices"].size() >= 3) {
    std::string pts;
    for (const auto& v : hu["convex_hull_vertices"])
      pts += fmt::format("{}{:.2f},{:.2f}", pts.empty() ? "" : " ", X(v[0].get<double>()), Y(v[1].get<double>()));
    s += fmt::format("<polygon class=\"convex-hull\" points=\"{}\" fill=\"none\" stroke=\"#333\" stroke-width=\"1\" "
                     "stroke-dasharray=\"4 3\"/>\n", pts);
    drew_hull = true;
  }
  if (hu.contains("alpha_boundary_edges") && hu["alpha_boundary_edges"].is_array() && !hu["alpha_boundary_edges"].empty()) {
    std::string d;
    for (const auto& e : hu["alpha_boundary_edges"])
      d += fmt::format("M{:.2f} {:.2f}L{:.2f} {:.2f}", X(e[0].get<double>()), Y(e[1].get<double>()), X(e[2].get<double>()),
                       Y(e[3].get<double>()));
    s += fmt::format("<path class=\"alpha-boundary\" d=\"{}\" fill=\"none\" stroke=\"#0b3d1f\" stroke-width=\"1.6\"/>\n", d);
    drew_alpha = true;
  }
  // the certified level set {V <= c}: the boundary of roa.json's mask (cell edges between inside and outside)
  bool drew_cert = false;
  if (sl.contains("certified_mask") && sl["certified_mask"].is_object()) {
    const int n = sl["certified_mask"].value("n", 0);
    const std::string m = sl["certified_mask"].value("cells", std::string());
    if (n > 0 && m.size() == static_cast<std::size_t>(n) * static_cast<std::size_t>(n)) {
      auto in = [&](int ix, int iy) { return ix >= 0 && iy >= 0 && ix < n && iy < n && m[static_cast<std::size_t>(ix + n * iy)] == '1'; };
      const double gx = (x1 - x0) / n, gy = (y1 - y0) / n;
      std::string d;
      auto seg = [&](double ax, double ay, double bx, double by) {
        d += fmt::format("M{:.2f} {:.2f}L{:.2f} {:.2f}", X(ax), Y(ay), X(bx), Y(by));
      };
      for (int iy = 0; iy < n; ++iy)
        for (int ix = 0; ix < n; ++ix) {
          if (!in(ix, iy)) continue;
          const double xa = x0 + ix * gx, xb = xa + gx, ya = y0 + iy * gy, yb = ya + gy;
          if (!in(ix - 1, iy)) seg(xa, ya, xa, yb);
          if (!in(ix + 1, iy)) seg(xb, ya, xb, yb);
          if (!in(ix, iy - 1)) seg(xa, ya, xb, ya);
          if (!in(ix, iy + 1)) seg(xa, yb, xb, yb);
        }
      if (!d.empty()) {
        s += fmt::format("<path class=\"certified-level\" d=\"{}\" fill=\"none\" stroke=\"#1f4fb3\" stroke-width=\"2\"/>\n", d);
        drew_cert = true;
      }
    }
  }
  s += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\">{} [{}, {}]</text>\n", W / 2, H - 10,
                   html_escape(sl.value("x", std::string())), cell_number(x0, 3), cell_number(x1, 3));
  s += fmt::format("<text x=\"12\" y=\"{0}\" font-size=\"11\" text-anchor=\"middle\" transform=\"rotate(-90 12 {0})\">{1} [{2}, {3}]</text>\n",
                   H / 2, html_escape(sl.value("y", std::string())), cell_number(y0, 3), cell_number(y1, 3));
  s += fmt::format("</svg><figcaption>slice {}: cell map {} × {} (dark: target cells, light green: simple-cell-mapping basin{}, "
                   "grey: outside it){}{}</figcaption></figure>\n",
                   html_escape(name), nx, ny, has_gcm ? ", opacity: capture probability" : "",
                   samples ? "; dots: the slice's samples (green converged, red diverged, purple singular, amber undecided)" : "",
                   std::string(drew_hull ? "; dashed: convex hull of the converged samples" : "") +
                       (drew_alpha ? fmt::format("; dark line: their alpha shape (α = {})", cell_number(hu.value("alpha", json()))) : "") +
                       (drew_cert ? "; blue: the certified level set {V ≤ c} (Theorem 1's V, on the mask grid)" : "") +
                       (drew_proved ? "; blue cells: PROVED by the reachable tube for every disturbance of reach.class, red "
                                      "outlines: cells holding a failed sample (roa.json proved)"
                                    : ""));
  return s;
}

}  // namespace

Section roa_section(const RoaInputs& in) {
  const json& r = in.json;
  Section S;
  S.id = "roa";
  S.nav = "Region of attraction";
  std::string& h = S.html;
  h += "<section id=\"roa\"><h2>Region of attraction</h2>\n";
  h += fmt::format("<p>Run <b>{}</b> ({}) of <code>{}</code>. Initial states are the 6-D error state ({}); each trajectory is "
                   "classified as:</p><ul class=\"classes\">\n",
                   html_escape(cell_text(r, "run")), html_escape(cell_text(r, "controller")), html_escape(cell_text(r, "config")),
                   r.contains("sample_coordinates") ? html_escape(r["sample_coordinates"].dump()) : "—");
  const json classes = r.value("classification", json::object());
  for (const auto& [k, v] : classes.items())
    h += fmt::format("<li><b>{}</b>: {}</li>\n", html_escape(k), html_escape(v.is_string() ? v.get<std::string>() : v.dump()));
  h += "</ul>\n";
  const json box = r.value("box", json::object());
  const json p3 = box.value("attitude_projection_3d", json::object());
  h += fmt::format(
      "<p class=\"roa-box\">Sampled estimate over the box lo = {}, hi = {} ({}, seed {}): <b>{}</b> samples — {}. Converged "
      "measure {} of {} (i.i.d. standard error {}). Evidence: <span class=\"badge na\">sampled</span> — a finite design; a "
      "converged sample says nothing about its neighbours.</p>\n",
      html_escape(box.value("lo", json()).dump()), html_escape(box.value("hi", json()).dump()), html_escape(cell_text(box, "design")),
      html_escape(cell_text(box, "seed")), html_escape(cell_text(box, "samples")), counts_text(box),
      cell_number(box.value("converged_measure", json())), cell_number(box.value("measure", json())),
      cell_number(box.value("iid_standard_error", json())));
  if (!cell_text(box, "undecided_note", "").empty())
    h += fmt::format("<p class=\"warning\"><b>undecided</b>: {}</p>\n", html_escape(cell_text(box, "undecided_note", "")));
  if (!p3.empty())
    h += fmt::format("<p class=\"note\">Converged points projected on the attitude errors: convex hull volume {}, alpha shape (α = {}) "
                     "volume {} in {} component(s); non-converged samples inside them: {} (hull), {} (alpha shape). {}</p>\n",
                     cell_number(p3.value("convex_volume", json())), cell_number(p3.value("alpha", json())),
                     cell_number(p3.value("alpha_volume", json())), cell_text(p3, "alpha_components"),
                     cell_text(p3, "nonconverged_inside_convex"), cell_text(p3, "nonconverged_inside_alpha"), html_escape(cell_text(p3, "note", "")));
  const json cert = r.value("certified", json::object());
  h += fmt::format("<p>Certified inner estimate: <b>{}</b>{}.</p>\n", html_escape(cell_text(cert, "status")),
                   cert.contains("reason") ? " — " + html_escape(cell_text(cert, "reason")) : "");
  if (cert.contains("level"))
    h += fmt::format("<p class=\"roa-certified\">Method: {}. Level c = {} (attitude {}, torque {}; limited by {}), h1 = {}, h2 = {}, "
                     "θ̄ = {}, V_res = {}, settling bound {} s. Evidence: <span class=\"badge na\">{}</span>. Confirmation: {} runs, "
                     "{} failures.</p>\n",
                     html_escape(cell_text(cert, "method")), cell_number(cert.value("level", json())),
                     cell_number(cert.value("level_attitude", json())), cell_number(cert.value("level_torque", json())),
                     html_escape(cell_text(cert, "limited_by")), cell_number(cert.value("h1", json())), cell_number(cert.value("h2", json())),
                     cell_number(cert.value("theta_max", json())), cell_number(cert.value("V_res", json())),
                     cell_number(cert.value("t_settle_bound", json())), html_escape(cell_text(cert, "evidence")),
                     cert.contains("confirm") ? cell_text(cert["confirm"], "runs") : "—",
                     cert.contains("confirm") ? cell_text(cert["confirm"], "failures") : "—");
  if (cert.contains("slices_note")) h += fmt::format("<p class=\"note\">{}</p>\n", html_escape(cell_text(cert, "slices_note")));
  if (r.contains("slices") && !r["slices"].empty()) {
    h += "<h3>Slices</h3><table class=\"roa-slices\"><thead><tr><th>slice</th><th>axes</th><th>samples</th><th>classes</th>"
         "<th>converged area / slice area</th><th>convex hull area</th><th>alpha shape (α) area</th><th>non-converged inside hull / alpha</th>"
         "<th>cell map</th><th>cell-map basin area</th><th>sampled vs cell map: disagreeing samples</th></tr></thead><tbody>\n";
    for (const auto& sl : r["slices"]) {
      const json sm = sl.value("sampled", json::object());
      const json hu = sm.value("hulls", json::object());
      const json cm = sl.value("cell_map", json::object());
      const json inc = sl.value("inclusion", json::object());
      h += fmt::format(
          "<tr data-slice=\"{}\"><td>{}</td><td>{} × {}</td><td class=\"num\">{}</td><td>{}</td><td class=\"num\">{} / {}</td>"
          "<td class=\"num\">{}</td><td class=\"num\">{} ({})</td><td class=\"num\">{} / {}</td><td>{} × {}, τ = {} s</td>"
          "<td class=\"num\">{}</td><td class=\"num\">{}</td></tr>\n",
          html_escape(cell_text(sl, "name")), html_escape(cell_text(sl, "name")), html_escape(cell_text(sl, "x")), html_escape(cell_text(sl, "y")),
          cell_text(sm, "samples"), counts_text(sm), cell_number(sm.value("converged_area", json())),
          cell_number(sm.value("area", json())), cell_number(hu.value("convex_area", json())), cell_number(hu.value("alpha_area", json())),
          cell_number(hu.value("alpha", json())), cell_text(hu, "nonconverged_inside_convex"), cell_text(hu, "nonconverged_inside_alpha"),
          cell_text(cm, "nx"), cell_text(cm, "ny"), cell_number(cm.value("tau", json())), cell_number(cm.value("basin_area", json())),
          inc.contains("sampled_vs_cell_map_disagreement") && inc["sampled_vs_cell_map_disagreement"].is_number()
              ? fmt::format("{} %", cell_number(100 * inc["sampled_vs_cell_map_disagreement"].get<double>(), 3))
              : "—");
    }
    h += "</tbody></table>\n<div class=\"projections\">\n";
    for (const auto& sl : r["slices"]) {
      const std::string name = sl["name"].get<std::string>();
      const auto s = in.samples.find(name);
      h += slice_svg(sl, in.cells.at(name), s == in.samples.end() ? nullptr : &s->second, r.value("outcome_codes", json()));
    }
    h += "</div>\n";
    for (const auto& sl : r["slices"]) {
      const json cm = sl.value("cell_map", json::object());
      std::string notes = cell_text(cm, "caveat", "");
      if (!cell_text(cm, "message", "").empty()) notes += (notes.empty() ? "" : ". ") + cell_text(cm, "message", "");
      if (!notes.empty())
        h += fmt::format("<p class=\"note\">Cell map of {}: {}</p>\n", html_escape(cell_text(sl, "name")), html_escape(notes));
      // the warnings are not a grey caveat: each is a box of its own
      if (cm.contains("warnings") && cm["warnings"].is_array())
        for (const auto& w : cm["warnings"])
          if (w.is_string())
            h += fmt::format("<p class=\"warning\"><b>warning</b> (cell map of {}): {}</p>\n", html_escape(cell_text(sl, "name")),
                             html_escape(w.get<std::string>()));
      // the proved cells: what they state, in numbers
      if (sl.contains("proved") && sl["proved"].is_object()) {
        const json& pr = sl["proved"];
        const bool bad = pr.value("contradictions", 0L) > 0;
        h += fmt::format("<p class=\"{}\"><b>Proved cells</b> of {} (evidence <b>proved</b>: the reachable tube from every start "
                         "of a cell, for every disturbance of reach.class; refuted cells hold a failed sample, evidence "
                         "simulated): {}{}</p>\n",
                         bad ? "warning" : "note", html_escape(cell_text(sl, "name")), html_escape(cell_text(pr, "message", "")),
                         pr.value("comparable", true) ? "" : ". " + html_escape(cell_text(pr, "class_note", "")));
      }
    }
  }
  h += "</section>\n";
  return S;
}

}  // namespace quadcert::reports
