#include "reports/html/sweep_html.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "analysis/binomial.h"
#include "common/errors.h"
#include "reports/html/page.h"
#include "reports/html/sweep_inputs.h"

namespace quadcert::reports {
namespace {

using nlohmann::json;

/// Fill of a point without a result, by status (never a colour of the value scale below).
const char* status_colour(const std::string& s) {
  if (s == "failed") return "#b3261e";
  if (s == "timeout") return "#7b3fb5";
  return "#555555";  // invalid
}
const char* status_mark(const std::string& s) {
  if (s == "failed") return "×";
  if (s == "timeout") return "T";
  return "!";
}

/// A sequential light-to-dark scale (ColorBrewer YlGnBu, 5 stops), u in [0, 1].
std::string value_colour(double u) {
  static constexpr std::array<std::array<int, 3>, 5> stops = {{{255, 255, 217}, {199, 233, 180}, {65, 182, 196}, {34, 94, 168}, {8, 29, 88}}};
  u = std::clamp(u, 0.0, 1.0) * 4;
  const int i = std::min(3, static_cast<int>(u));
  const double f = u - i;
  std::array<int, 3> c{};
  for (int k = 0; k < 3; ++k) c[k] = static_cast<int>(std::lround(stops[i][k] + f * (stops[i + 1][k] - stops[i][k])));
  return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]);
}

std::string quantity_label(const json& col) {
  const std::string unit = cell_text(col, "unit", "");
  return cell_text(col, "name") + (unit.empty() || unit == "1" ? "" : " (" + unit + ")");
}

/// "path = value, ..." of row i.
std::string point_params(const CsvTable& t, const std::vector<std::string>& paths, std::size_t i) {
  std::string s;
  for (const auto& p : paths) s += fmt::format("{}{} = {}", s.empty() ? "" : ", ", p, cell_number(t.column(p)[i], 6));
  return s;
}

std::string summary_html(const json& j, const std::map<std::string, long long>& counts, std::size_t rows) {
  const json d = j.value("design", json::object());
  const json cfg = j.value("config", json::object());
  std::string h = "<table class=\"sweep-summary\"><tbody>\n";
  auto row = [&](const std::string& k, const std::string& v) { h += "<tr><th>" + k + "</th><td>" + v + "</td></tr>\n"; };
  row("run", html_escape(cell_text(j, "run")) + " of <code>" + html_escape(cell_text(cfg, "path")) + "</code> (" +
                 html_escape(cell_text(cfg, "name")) + ", sha256 " + html_escape(cell_text(cfg, "sha256").substr(0, 12)) + "…)");
  std::string what;
  if (j.contains("what") && j["what"].is_array())
    for (const auto& w : j["what"]) what += (what.empty() ? "" : ", ") + html_escape(w.is_string() ? w.get<std::string>() : w.dump());
  row("computed per point", what.empty() ? "—" : what);
  std::string design = html_escape(cell_text(d, "kind"));
  if (cell_text(d, "kind", "") != "grid")
    design += fmt::format(", {} samples, sampler {}, seed {}", html_escape(cell_text(d, "samples")), html_escape(cell_text(d, "sampler")),
                          html_escape(cell_text(d, "seed")));
  row("design", design);
  row("points", fmt::format("{} (rows of sweep.csv: {})", html_escape(cell_text(d, "points")), rows));
  std::string c;
  for (const auto& s : sweep_statuses())
    c += fmt::format("{}<span class=\"status {}\">{} {}</span>", c.empty() ? "" : ", ", s, counts.count(s) ? counts.at(s) : 0, s);
  row("points by status", c);
  row("ranks × jobs", fmt::format("{} × {}", html_escape(cell_text(j, "ranks")), html_escape(cell_text(j, "jobs"))));
  row("chunks (resumed from a checkpoint)", fmt::format("{} ({})", html_escape(cell_text(j, "chunks")), html_escape(cell_text(j, "resumed_chunks"))));
  row("wall time", html_escape(cell_text(j, "wall_s")) + " s");
  row("evidence", "<span class=\"badge na\">" + html_escape(cell_text(j, "evidence")) +
                      "</span> — each point is one run; the probabilities below hold for the sampled design only");
  h += "</tbody></table>\n";
  const json params = d.value("params", json::array());
  h += "<table class=\"sweep-params\"><thead><tr><th>parameter</th><th>spec</th><th>kind</th><th>values / range</th>"
       "<th>file's value</th></tr></thead><tbody>\n";
  for (const auto& p : params) {
    std::string range;
    if (p.contains("values") && p["values"].is_array()) {
      for (const auto& v : p["values"]) range += (range.empty() ? "" : ", ") + cell_number(v, 6);
    } else if (p.contains("mu") && p["mu"].is_number()) {
      range = fmt::format("μ = {}, σ = {}", cell_number(p["mu"], 6), cell_number(p.value("sigma", json()), 6));
    } else {
      range = fmt::format("[{}, {}]", cell_number(p.value("lo", json()), 6), cell_number(p.value("hi", json()), 6));
    }
    h += fmt::format("<tr><td><code>{}</code></td><td><code>{}</code></td><td>{}</td><td>{}</td><td class=\"num\">{}</td></tr>\n",
                     html_escape(cell_text(p, "path")), html_escape(cell_text(p, "spec")), html_escape(cell_text(p, "kind")), range,
                     cell_number(p.value("nominal", json()), 6));
  }
  h += "</tbody></table>\n";
  return h;
}

// Two intervals agree when they match to 1e-6 (six decimals: more than any table shows).
constexpr double kIntervalAgreement = 1e-6;

std::string probabilities_html(const json& j, std::size_t points) {
  if (!j.contains("probabilities") || !j["probabilities"].is_array() || j["probabilities"].empty())
    return "<p class=\"note\">No probabilities: sweep.json has none (they are computed for Monte Carlo designs).</p>\n";
  std::string h =
      "<h3>Probabilities</h3><table class=\"sweep-probabilities\"><thead><tr><th>event</th><th>successes / trials</th><th>p</th>"
      "<th>95 % interval (sweep.json)</th><th>Clopper–Pearson recomputed here</th><th>method</th></tr></thead><tbody>\n";
  bool fewer = false;
  for (const auto& p : j["probabilities"]) {
    const json k = p.value("successes", json()), n = p.value("trials", json());
    std::string recomputed = "—", cls;
    if (k.is_number_integer() && n.is_number_integer()) {
      try {
        const auto ci = analysis::clopper_pearson(k.get<long>(), n.get<long>(), 0.95);
        recomputed = fmt::format("[{}, {}]", cell_number(ci.lo, 4), cell_number(ci.hi, 4));
        const json f = p.value("ci95", json());
        if (f.is_array() && f.size() == 2 && f[0].is_number() && f[1].is_number() &&
            (std::abs(f[0].get<double>() - ci.lo) > kIntervalAgreement || std::abs(f[1].get<double>() - ci.hi) > kIntervalAgreement)) {
          cls = " class=\"mismatch\"";
          recomputed += " <b>differs from the file's</b>";
        }
      } catch (const InputError& e) {
        recomputed = "<b>not an interval</b>: " + html_escape(e.what());
        cls = " class=\"mismatch\"";
      }
      if (n.get<long long>() < static_cast<long long>(points)) fewer = true;
    }
    const json ci = p.value("ci95", json());
    h += fmt::format("<tr data-event=\"{}\"{}><td><b>{}</b><br><small>{}</small></td><td class=\"num\">{} / {}</td><td class=\"num\">{}</td>"
                     "<td class=\"num\">{}</td><td class=\"num\">{}</td><td>{}</td></tr>\n",
                     html_escape(cell_text(p, "name")), cls, html_escape(cell_text(p, "name")), html_escape(cell_text(p, "description", "")),
                     html_escape(cell_text(p, "successes")), html_escape(cell_text(p, "trials")), cell_number(p.value("p", json())),
                     ci.is_array() && ci.size() == 2 ? fmt::format("[{}, {}]", cell_number(ci[0]), cell_number(ci[1])) : "—", recomputed,
                     html_escape(cell_text(p, "method")));
  }
  h += "</tbody></table>\n";
  if (fewer)
    h += fmt::format("<p class=\"note\">An event with fewer trials than the {} points leaves out the invalid points (values "
                     "that break a rule of the file); a failed or timed-out point is a trial in which the event does not "
                     "hold (studies/sweep.h).</p>\n", points);
  return h;
}

std::string worst_html(const json& j) {
  if (!j.contains("worst") || !j["worst"].is_array() || j["worst"].empty()) return "";
  std::string h = "<h3>Worst points</h3><table class=\"sweep-worst\"><thead><tr><th>quantity</th><th>point</th><th>value</th>"
                  "<th>parameters</th></tr></thead><tbody>\n";
  for (const auto& w : j["worst"]) {
    std::string ps;
    if (w.contains("params") && w["params"].is_object())
      for (const auto& [k, v] : w["params"].items()) ps += fmt::format("{}{} = {}", ps.empty() ? "" : ", ", html_escape(k), cell_number(v, 6));
    h += fmt::format("<tr><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td>{}</td></tr>\n", html_escape(cell_text(w, "quantity")),
                     html_escape(cell_text(w, "index")), cell_number(w.value("value", json())), ps);
  }
  return h + "</tbody></table>\n";
}

/// Heat maps and histograms side by side (wrapping), not one per line.
constexpr const char* kTile = "display:inline-block;vertical-align:top;margin:0 28px 16px 0;max-width:100%;overflow-x:auto";

constexpr std::size_t kMaxNumberedColumns = 16;  // heat-map columns up to which each cell shows its number

constexpr std::size_t kMaxListed = 100;  // rows of the "without a result" table before "and N more"

std::string no_result_html(const CsvTable& t, const std::vector<std::string>& paths) {
  const auto& status = t.text_column("status");
  const auto& msg = t.text_column("message");
  const auto& index = t.column("index");
  std::size_t n = 0;
  std::string rows;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (status[i] == "ok") continue;
    if (++n <= kMaxListed)
      rows += fmt::format("<tr class=\"status {}\"><td class=\"num\">{}</td><td>{}</td><td><span class=\"status {}\">{}</span></td><td>{}</td></tr>\n",
                          status[i], cell_number(index[i], 12), html_escape(point_params(t, paths, i)), status[i], status[i], html_escape(msg[i]));
  }
  if (n == 0) return "<p class=\"sweep-all-ok\">Every point has a result (status ok).</p>\n";
  std::string h = fmt::format("<h3>Points without a result ({})</h3><table class=\"sweep-no-result\"><thead><tr><th>point</th>"
                              "<th>parameters</th><th>status</th><th>message</th></tr></thead><tbody>\n", n);
  h += rows + "</tbody></table>\n";
  if (n > kMaxListed) h += fmt::format("<p class=\"note\">… and {} more (all in sweep.csv).</p>\n", n - kMaxListed);
  return h;
}

/// Position of `v` in a grid's values (`exact`: value → position): exact, else the nearest within
/// 1e-9 relative (a value written by another formatter); npos when none.
std::size_t grid_position(const std::vector<double>& values, const std::map<double, std::size_t>& exact, double v) {
  if (const auto e = exact.find(v); e != exact.end()) return e->second;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (std::abs(values[i] - v) <= 1e-9 * std::max(1.0, std::abs(values[i]))) return i;
  return std::string::npos;
}

bool is_grid_param(const json& p) {
  const std::string k = cell_text(p, "kind", "");
  return (k == "grid" || k == "log_grid" || k == "list") && p.contains("values") && p["values"].is_array() && !p["values"].empty();
}

std::vector<double> values_of(const json& p, const std::string& where) {
  std::vector<double> v;
  for (std::size_t i = 0; i < p["values"].size(); ++i) {
    if (!p["values"][i].is_number()) throw InputError(where + ".values[" + std::to_string(i) + "]", p["values"][i].dump(), "must be a number");
    v.push_back(p["values"][i].get<double>());
  }
  return v;
}

/// One heat map per quantity: x = the first parameter (columns), y = the second (rows, top = largest index).
std::string heat_maps_html(const SweepInputs& in, const std::vector<std::string>& paths, const std::vector<std::string>& quantities) {
  const json& params = in.json["design"]["params"];
  const auto xs = values_of(params[0], "sweep.json.design.params[0]"), ys = values_of(params[1], "sweep.json.design.params[1]");
  const CsvTable& t = in.points;
  std::map<double, std::size_t> xpos, ypos;
  for (std::size_t i = xs.size(); i-- > 0;) xpos[xs[i]] = i;  // the first of equal values wins
  for (std::size_t i = ys.size(); i-- > 0;) ypos[ys[i]] = i;
  // a wide grid's cells carry no number (the page stays small; the value is in the cell's title)
  const bool numbers = xs.size() <= kMaxNumberedColumns;
  std::vector<long> cell(xs.size() * ys.size(), -1);  // row of sweep.csv at each grid point
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const std::size_t ix = grid_position(xs, xpos, t.column(paths[0])[i]), iy = grid_position(ys, ypos, t.column(paths[1])[i]);
    if (ix == std::string::npos || iy == std::string::npos)
      throw InputError("sweep.csv", "row " + std::to_string(i + 1) + ": " + point_params(t, paths, i), "is not a point of the grid sweep.json describes");
    long& c = cell[iy * xs.size() + ix];
    if (c >= 0) throw InputError("sweep.csv", "row " + std::to_string(i + 1) + ": " + point_params(t, paths, i), "a second row for one grid point");
    c = static_cast<long>(i);
  }
  const auto& status = t.text_column("status");
  const auto& msg = t.text_column("message");
  std::string h = "<h3>Heat maps</h3><div class=\"heatmaps\">\n";
  for (std::size_t qi = 0; qi < quantities.size(); ++qi) {
    const auto& q = quantities[qi];
    const auto& v = t.column(q);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (std::size_t i = 0; i < t.rows(); ++i)
      if (status[i] == "ok" && std::isfinite(v[i])) lo = std::min(lo, v[i]), hi = std::max(hi, v[i]);
    h += fmt::format("<figure class=\"heatmap\" data-quantity=\"{}\" style=\"{}\"><table class=\"heatmap\"><caption>{}</caption><tbody>\n", html_escape(q), kTile,
                     html_escape(quantity_label(in.json["columns"][qi])));
    for (std::size_t r = ys.size(); r-- > 0;) {
      h += fmt::format("<tr><th class=\"num\">{}</th>", cell_number(ys[r], 4));
      for (std::size_t c = 0; c < xs.size(); ++c) {
        const long i = cell[r * xs.size() + c];
        const std::string where = fmt::format("{} = {}, {} = {}", paths[0], cell_number(xs[c], 6), paths[1], cell_number(ys[r], 6));
        if (i < 0) {
          h += "<td class=\"cell missing\" title=\"" + html_escape(where + ": no row in sweep.csv") + "\">?</td>";
        } else if (status[i] != "ok") {
          h += fmt::format("<td class=\"cell {}\" style=\"background:{};color:#fff\" title=\"{}\">{}</td>", status[i], status_colour(status[i]),
                           html_escape(fmt::format("{}: point {} {}: {}", where, cell_number(t.column("index")[i], 12), status[i], msg[i])),
                           status_mark(status[i]));
        } else if (std::isinf(v[i])) {  // e.g. a settling time never reached: not on the colour scale
          h += std::string("<td class=\"cell ok infinite\" title=\"") + html_escape(where + ": infinite") + "\">" + (v[i] > 0 ? "∞" : "−∞") + "</td>";
        } else if (!std::isfinite(v[i])) {
          h += "<td class=\"cell ok novalue\" title=\"" + html_escape(where + ": no value") + "\">—</td>";
        } else {
          const double u = hi > lo ? (v[i] - lo) / (hi - lo) : 0.5;
          h += fmt::format("<td class=\"cell ok\" style=\"background:{};color:{}\" title=\"{}\">{}</td>", value_colour(u), u > 0.55 ? "#fff" : "#000",
                           html_escape(where + ": " + cell_number(v[i], 6)), numbers ? cell_number(v[i], 3) : "");
        }
      }
      h += "</tr>\n";
    }
    h += "<tr><th></th>";
    for (double x : xs) h += "<th class=\"num\">" + cell_number(x, 4) + "</th>";
    h += fmt::format("</tr>\n</tbody></table><figcaption>columns: {}, rows: {}; colour from {} (light) to {} (dark)</figcaption></figure>\n",
                     html_escape(paths[0]), html_escape(paths[1]), cell_number(lo), cell_number(hi));
  }
  h += "</div>\n<p class=\"legend\">Cells without a result: <span class=\"status failed\" style=\"background:#b3261e;color:#fff\">× failed</span> "
       "<span class=\"status timeout\" style=\"background:#7b3fb5;color:#fff\">T timeout</span> "
       "<span class=\"status invalid\" style=\"background:#555555;color:#fff\">! invalid</span>; — a point with no value of that quantity. "
       "∞ an infinite value (outside the colour scale). Hover a cell for its parameters and message.</p>\n";
  return h;
}

/// Each quantity against the one grid parameter (uPlot); a red line at each point without a result.
void line_plots(Section& S, const SweepInputs& in, const std::string& path, const std::vector<std::string>& quantities) {
  const CsvTable& t = in.points;
  const auto& x = t.column(path);
  const auto& status = t.text_column("status");
  std::vector<std::size_t> order(t.rows());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> xs;
  json vlines = json::array();
  bool positive = true;
  for (std::size_t i : order) {
    xs.push_back(x[i]);
    if (!(x[i] > 0)) positive = false;
    if (status[i] != "ok") vlines.push_back({{"x", x[i]}, {"label", status[i]}, {"color", status_colour(status[i])}});
  }
  json cols = json::object();
  for (const auto& q : quantities) {
    std::vector<double> v;
    for (std::size_t i : order) v.push_back(status[i] == "ok" ? t.column(q)[i] : std::nan(""));
    cols[q] = plot_column(v);
  }
  S.datasets["sweep_1d"] = {{"t", plot_column(xs)}, {"columns", cols}};
  json fig = {{"id", "sweep-1d"}, {"panels", json::array()}};
  const std::string log = cell_text(in.json["design"]["params"][0], "kind", "");
  for (std::size_t qi = 0; qi < quantities.size(); ++qi) {
    json s = series("sweep_1d", quantities[qi], quantities[qi], "#1f6fd1");
    s["points"] = true;
    json p = {{"id", "sweep-1d-" + quantities[qi]}, {"title", quantity_label(in.json["columns"][qi])}, {"xlabel", path},
              {"ylabel", quantity_label(in.json["columns"][qi])}, {"series", json::array({s})}, {"xlog", log == "log_grid" && positive},
              {"min_points", 1}, {"height", 220}};
    if (!vlines.empty()) p["vlines"] = vlines;
    fig["panels"].push_back(p);
  }
  S.html += figure_html(fig, "Each quantity against " + path,
                        "One dot per point with a result; a vertical line (red failed, purple timeout, grey invalid) at each point without one.");
  S.figures.push_back(fig);
}

/// A histogram per quantity over the points with a value (inline SVG).
std::string histograms_html(const SweepInputs& in, const std::vector<std::string>& quantities) {
  const CsvTable& t = in.points;
  const auto& status = t.text_column("status");
  std::size_t no_result = 0;
  for (const auto& s : status) no_result += s != "ok";
  std::string h = "<h3>Histograms</h3><div class=\"histograms\">\n";
  for (std::size_t qi = 0; qi < quantities.size(); ++qi) {
    const auto& col = t.column(quantities[qi]);
    std::vector<double> v;
    for (std::size_t i = 0; i < t.rows(); ++i)
      if (status[i] == "ok" && std::isfinite(col[i])) v.push_back(col[i]);
    const std::size_t no_value = t.rows() - no_result - v.size();
    const std::string caption = fmt::format("{}: {} of {} points drawn; {} without a result (failed, timeout, invalid), {} with no finite value",
                                            html_escape(quantity_label(in.json["columns"][qi])), v.size(), t.rows(), no_result, no_value);
    if (v.empty()) {
      h += fmt::format("<figure class=\"histogram empty\" data-quantity=\"{}\"><figcaption>{}: nothing to draw</figcaption></figure>\n",
                       html_escape(quantities[qi]), caption);
      continue;
    }
    const auto [mn, mx] = std::minmax_element(v.begin(), v.end());
    const double lo = *mn, hi = *mx;
    // bins: √n (at least 1, at most 30); a single bin when every value is the same
    const std::size_t bins = hi > lo ? std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(v.size())))), 1, 30) : 1;
    std::vector<std::size_t> count(bins, 0);
    for (double x : v) ++count[hi > lo ? std::min(bins - 1, static_cast<std::size_t>((x - lo) / (hi - lo) * static_cast<double>(bins))) : 0];
    const std::size_t top = *std::max_element(count.begin(), count.end());
    constexpr double W = 360, H = 200, pad = 30;
    const double bw = (W - 2 * pad) / static_cast<double>(bins);
    h += fmt::format("<figure class=\"histogram\" data-quantity=\"{}\" data-drawn=\"{}\" data-no-result=\"{}\" style=\"{}\"><svg viewBox=\"0 0 {} {}\" width=\"{}\" "
                     "height=\"{}\" role=\"img\">\n", html_escape(quantities[qi]), v.size(), no_result, kTile, W, H, W, H);
    for (std::size_t b = 0; b < bins; ++b) {
      const double bh = (H - 2 * pad) * static_cast<double>(count[b]) / static_cast<double>(top);
      const double b0 = lo + (hi - lo) * static_cast<double>(b) / static_cast<double>(bins), b1 = lo + (hi - lo) * static_cast<double>(b + 1) / static_cast<double>(bins);
      h += fmt::format("<rect class=\"bin\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"#1f6fd1\" stroke=\"#fff\"><title>[{}, {}]: {}</title></rect>\n",
                       pad + static_cast<double>(b) * bw, H - pad - bh, bw, bh, cell_number(b0), cell_number(b1), count[b]);
    }
    h += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"#888\"/>\n", pad, H - pad, W - pad);
    h += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\">{}</text><text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"end\">{}</text>\n", pad,
                     H - pad + 14, cell_number(lo), W - pad, H - pad + 14, cell_number(hi));
    h += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\">max {} per bin</text>\n", pad, pad - 8, top);
    h += fmt::format("</svg><figcaption>{}</figcaption></figure>\n", caption);
  }
  return h + "</div>\n";
}

}  // namespace

Section sweep_section(const SweepInputs& in) {
  const json& j = in.json;
  const auto paths = sweep_param_paths(j);
  const auto quantities = sweep_quantity_names(j);
  std::map<std::string, long long> counts;
  for (const auto& s : in.points.text_column("status")) ++counts[s];
  Section S;
  S.id = "sweep";
  S.nav = "Sweep";
  S.html = "<section id=\"sweep\"><h2>Parameter sweep</h2>\n";
  S.html += summary_html(j, counts, in.points.rows());
  S.html += probabilities_html(j, in.points.rows());
  S.html += worst_html(j);
  S.html += no_result_html(in.points, paths);
  const std::string kind = cell_text(j["design"], "kind", "");
  const json& params = j["design"]["params"];
  const bool all_grid = std::all_of(params.begin(), params.end(), is_grid_param);
  if (kind == "grid" && all_grid && params.size() == 2) {
    S.html += heat_maps_html(in, paths, quantities);
  } else if (kind == "grid" && all_grid && params.size() == 1) {
    line_plots(S, in, paths[0], quantities);
  } else if (kind == "monte_carlo" || kind == "grid_monte_carlo") {
    S.html += histograms_html(in, quantities);
  } else {
    S.html += fmt::format("<p class=\"note\">No plot for a {} design over {} parameters (heat maps need exactly two grid parameters, "
                          "line plots one; every point is in sweep.csv).</p>\n", html_escape(kind), params.size());
  }
  S.html += "</section>\n";
  return S;
}

}  // namespace quadcert::reports
