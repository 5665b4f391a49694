#include "reports/html/tune_html.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "common/errors.h"
#include "reports/html/page.h"

namespace quadcert::reports {
namespace {

using nlohmann::json;
using analysis::TuneResult;

constexpr const char* kAngle[3] = {"phi", "theta", "psi"};
constexpr const char* kRate[3] = {"p", "q", "r"};
constexpr const char* kChannel[3] = {"roll", "pitch", "yaw"};
constexpr const char* kColour[3] = {"#1f6fd1", "#e4572e", "#2a9d5c"};
/// Plotted points per run at most (the page stays small; the simulation keeps every sample).
constexpr std::size_t kMaxPlotted = 2000;

std::string num(double v, int digits = 4) { return cell_number(std::isfinite(v) ? json(v) : json(nullptr), digits); }

/// A margin cell: the number, marked when it does not hold (< 0) or is not computable (NaN; a
/// row without a numeric margin that holds says so instead).
std::string margin_cell(double v, bool holds_without_margin = false) {
  if (std::isnan(v) && holds_without_margin) return "<td class=\"num\">— <span class=\"badge holds\">holds</span></td>";
  if (std::isnan(v)) return "<td class=\"num fail\">— <span class=\"badge fails\">not computable</span></td>";
  if (v < 0) return fmt::format("<td class=\"num fail\">{} <span class=\"badge fails\">fails</span></td>", num(v));
  return fmt::format("<td class=\"num\">{}</td>", num(v));
}

std::string ratio_text(double before, double after) {
  if (!std::isfinite(before) || !std::isfinite(after) || before == 0) return "";
  return fmt::format(" (× {})", num(after / before, 3));
}

std::string summary_html(const TuneResult& r) {
  const bool tuned = r.status == TuneResult::Status::kTuned;
  std::string h = "<table class=\"tune-summary\"><tbody>\n";
  auto row = [&](const std::string& k, const std::string& v) { h += "<tr><th>" + k + "</th><td>" + v + "</td></tr>\n"; };
  row("result", fmt::format("<span class=\"badge {}\">{}</span> {}", tuned ? "holds" : "fails",
                            tuned ? "tuned: the tuned file certifies" : "not certifiable within the bounds", html_escape(r.message)));
  if (!tuned && !r.closest.empty()) row("closest to holding", html_escape(r.closest));
  row("parameter file", "<code>" + html_escape(r.source_file) + "</code>");
  row("objective", fmt::format("{}: {} → {}", html_escape(analysis::to_string(r.objective)), num(r.objective_before, 6),
                               num(r.objective_after, 6)));
  int feasible = 0, evaluations = 0;
  for (const auto& s : r.starts) {
    feasible += s.feasible ? 1 : 0;
    evaluations += s.evaluations;
  }
  const std::string stage1 = r.objective == analysis::TuneObjective::kIse
                                 ? "Ipopt (exact AD gradients, L-BFGS Hessian) multi-start on the smooth rows, then "
                                   "Nelder–Mead on the simulated ISE with the smooth rows as an exact penalty"
                                 : "Ipopt (exact AD gradients, L-BFGS Hessian) multi-start";
  row("method", fmt::format("{} + outer re-certification; random search on the same budget: best {} in {} evaluations "
                            "(Stage 1: {} starts, {} feasible, {} evaluations; Stage 2: {} trials)",
                            stage1, std::isfinite(r.random_search_best) ? num(r.random_search_best, 6) : "none feasible",
                            r.random_search_evaluations, r.starts.size(), feasible, evaluations, r.trials.size()));
  row("wall time", num(r.wall_seconds) + " s");
  h += "</tbody></table>\n";
  return h;
}

std::string gains_html(const TuneResult& r) {
  std::string h = "<h3>Gains</h3><table class=\"tune-gains\"><thead><tr><th>gain</th><th>bounds [lo, hi]</th><th>file</th>"
                  "<th>before</th><th>after</th><th>change</th></tr></thead><tbody>\n";
  for (std::size_t i = 0; i < r.variables.size(); ++i) {
    const auto& v = r.variables[i];
    const double b = i < r.gains_before.size() ? r.gains_before[i] : std::nan("");
    const double a = i < r.gains_after.size() ? r.gains_after[i] : std::nan("");
    const std::string change = std::isfinite(a) && std::isfinite(b) && b != 0 ? fmt::format("{:+.1f} %", 100 * (a - b) / b) : "—";
    h += fmt::format("<tr><td><code>{}</code></td><td class=\"num\">[{}, {}]</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
                     "<td class=\"num\">{}</td><td class=\"num\">{}</td></tr>\n",
                     html_escape(v.path), num(v.lo, 6), num(v.hi, 6), num(v.file_value, 6), num(b, 6), num(a, 6), change);
  }
  h += "</tbody></table>\n";
  return h;
}

std::string constraints_html(const TuneResult& r) {
  if (r.constraints.empty()) return "<h3>Constraints</h3><p class=\"note\">No constraints in the result.</p>\n";
  int failing = 0;
  for (const auto& c : r.constraints) failing += c.holds(true) ? 0 : 1;
  std::string h = fmt::format(
      "<h3>Constraints</h3><p class=\"note\">Margins (≥ 0 holds) at the file's gains and at the tuned gains; smooth rows are "
      "Stage 1's constraints (relative margins g<sub>i</sub>/s<sub>i</sub> − μ), the others are checked by Stage 2 only. "
      "{} of {} do not hold after tuning.</p>\n"
      "<table class=\"tune-constraints\"><thead><tr><th>constraint</th><th>channel</th><th>entry</th><th>stage</th>"
      "<th>before</th><th>after</th><th>evidence</th></tr></thead><tbody>\n",
      failing, r.constraints.size());
  for (const auto& c : r.constraints)
    h += fmt::format("<tr{}><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td>{}{}<td>{}</td></tr>\n",
                     c.holds(true) ? "" : " class=\"failing\"", html_escape(c.id), html_escape(c.channel), html_escape(c.entry),
                     c.smooth ? "1 (smooth)" : "2", margin_cell(c.before, c.holds_before), margin_cell(c.after, c.holds_after),
                     html_escape(std::string(proofs::to_string(c.evidence))));
  h += "</tbody></table>\n";
  return h;
}

std::string check_cell(const proofs::Check* c) {
  if (!c) return "<td>—</td>";
  return fmt::format("<td class=\"num{}\">{} <span class=\"badge {}\">{}</span><br><span class=\"evidence\">evidence: {}</span></td>",
                     c->holds ? "" : " fail", num(c->margin), c->holds ? "holds" : "fails", c->holds ? "holds" : "fails",
                     html_escape(std::string(proofs::to_string(c->evidence))));
}

std::string certificate_html(const TuneResult& r) {
  // the rows required before or after, matched by (id, channel), in the order they appear
  std::vector<std::pair<std::string, std::string>> keys;
  std::map<std::pair<std::string, std::string>, std::pair<const proofs::Check*, const proofs::Check*>> rows;
  auto add = [&](const std::vector<proofs::Check>& cs, bool after) {
    for (const auto& c : cs) {
      const auto k = std::make_pair(c.id, c.channel);
      if (!rows.count(k)) {
        if (!c.required) continue;
        keys.push_back(k);
        rows[k] = {nullptr, nullptr};
      }
      (after ? rows[k].second : rows[k].first) = &c;
    }
  };
  add(r.certificate_before, false);
  add(r.certificate_after, true);
  for (const auto& c : r.certificate_before)  // a row required only after tuning: its before value too
    if (rows.count({c.id, c.channel}) && !rows[{c.id, c.channel}].first) rows[{c.id, c.channel}].first = &c;
  const bool cb = !r.certificate_before.empty() && proofs::certified(r.certificate_before);
  const bool ca = !r.certificate_after.empty() && proofs::certified(r.certificate_after);
  std::string h = fmt::format(
      "<h3>Certificate (required rows)</h3><p class=\"note\">proofs::certify on the file's gains: <span class=\"badge {}\">{}</span>; "
      "on the tuned gains: <span class=\"badge {}\">{}</span>. The margin of each required row, with its evidence.</p>\n",
      cb ? "holds" : "fails", r.certificate_before.empty() ? "not computed" : cb ? "certified" : "not certified", ca ? "holds" : "fails",
      r.certificate_after.empty() ? "not computed" : ca ? "certified" : "not certified");
  if (keys.empty()) return h + "<p class=\"note\">No required rows in the result.</p>\n";
  h += "<table class=\"tune-certificate\"><thead><tr><th>row</th><th>channel</th><th>before</th><th>after</th></tr></thead><tbody>\n";
  for (const auto& k : keys) {
    const auto& [b, a] = rows[k];
    h += fmt::format("<tr{}><td><code>{}</code></td><td>{}</td>{}{}</tr>\n", a && !a->holds ? " class=\"failing\"" : "",
                     html_escape(k.first), html_escape(k.second), check_cell(b), check_cell(a));
  }
  h += "</tbody></table>\n";
  return h;
}

std::string performance_html(const TuneResult& r, const std::string& run) {
  std::string h = fmt::format("<h3>Performance of the first run{}</h3><table class=\"tune-performance\"><thead><tr><th>measure</th>"
                              "<th>before</th><th>after</th></tr></thead><tbody>\n",
                              run.empty() ? "" : " (" + html_escape(run) + ")");
  h += fmt::format("<tr><td>ISE (rad²·s)</td><td class=\"num\">{}</td><td class=\"num\">{}{}</td></tr>\n", num(r.ise_before),
                   num(r.ise_after), ratio_text(r.ise_before, r.ise_after));
  h += fmt::format("<tr><td>peak |u|/u<sub>max</sub> (max over channels)</td><td class=\"num\">{}</td><td class=\"num{}\">{}{}</td></tr>\n",
                   num(r.peak_u_before), r.peak_u_after > 1 ? " fail" : "", num(r.peak_u_after), ratio_text(r.peak_u_before, r.peak_u_after));
  h += "</tbody></table>\n";
  return h;
}

std::string starts_html(const TuneResult& r) {
  std::string h;
  if (!r.starts.empty()) {
    h += "<h3>Stage 1 starts</h3><table class=\"tune-starts\"><thead><tr><th>start</th><th>status</th><th>iterations</th>"
         "<th>evaluations</th><th>objective</th><th>feasible</th></tr></thead><tbody>\n";
    for (const auto& s : r.starts)
      h += fmt::format("<tr><td class=\"num\">{}{}</td><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
                       "<td>{}</td></tr>\n",
                       s.index, s.index == 0 ? " (file's gains)" : "", html_escape(s.status), s.iterations, s.evaluations,
                       num(s.objective, 6), s.feasible ? "yes" : "no");
    h += "</tbody></table>\n";
  }
  if (!r.trials.empty()) {
    h += "<h3>Stage 2 trials</h3><table class=\"tune-trials\"><thead><tr><th>candidate</th><th>t</th><th>accepted</th><th>reason</th>"
         "</tr></thead><tbody>\n";
    for (const auto& t : r.trials)
      h += fmt::format("<tr><td class=\"num\">{}</td><td class=\"num\">{}</td><td>{}</td><td>{}</td></tr>\n", t.candidate, num(t.t),
                       t.accepted ? "yes" : "no", html_escape(t.reason));
    h += "</tbody></table>\n";
  }
  return h;
}

void check_lengths(const TuneTrajectory& tr, const std::string& which) {
  for (int j = 0; j < 3; ++j) {
    if (tr.error[j].size() != tr.t.size())
      throw InputError(fmt::format("tune trajectories.{}.error[{}]", which, j), std::to_string(tr.error[j].size()),
                       fmt::format("must have as many samples as t ({})", tr.t.size()));
    if (tr.u[j].size() != tr.t.size())
      throw InputError(fmt::format("tune trajectories.{}.u[{}]", which, j), std::to_string(tr.u[j].size()),
                       fmt::format("must have as many samples as t ({})", tr.t.size()));
  }
}

/// The run as a dataset {t, columns err_<angle>, u_<rate>}, thinned to at most kMaxPlotted points.
json dataset(const TuneTrajectory& tr) {
  const std::size_t stride = std::max<std::size_t>(1, (tr.t.size() + kMaxPlotted - 1) / kMaxPlotted);
  auto thin = [&](const std::vector<double>& v) {
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); i += stride) out.push_back(v[i]);
    return out;
  };
  json cols = json::object();
  for (int j = 0; j < 3; ++j) {
    cols[std::string("err_") + kAngle[j]] = plot_column(thin(tr.error[j]));
    cols[std::string("u_") + kRate[j]] = plot_column(thin(tr.u[j]));
  }
  return {{"t", plot_column(thin(tr.t))}, {"columns", cols}};
}

std::string trajectories_html(Section& S, const TuneTrajectories& t) {
  check_lengths(t.before, "before");
  check_lengths(t.after, "after");
  const bool hb = !t.before.t.empty(), ha = !t.after.t.empty();
  std::string h;
  if (!hb && !ha)
    return "<h3>Trajectories</h3><p class=\"note\" id=\"tune-no-trajectories\">No trajectories: the run was not simulated "
           "before or after tuning.</p>\n";
  if (hb) S.datasets["tune_before"] = dataset(t.before);
  if (ha) S.datasets["tune_after"] = dataset(t.after);
  json panels = json::array();
  for (int j = 0; j < 3; ++j) {
    json s = json::array();
    const std::string col = std::string("err_") + kAngle[j];
    if (hb) {
      json b = series("tune_before", col, "before", "#888");
      b["dash"] = {5, 4};
      s.push_back(b);
    }
    if (ha) s.push_back(series("tune_after", col, "after", kColour[j]));
    panels.push_back({{"id", std::string("tune_err_") + kAngle[j]},
                      {"title", fmt::format("{} error {} − {}_d", kChannel[j], kAngle[j], kAngle[j])},
                      {"ylabel", "rad"},
                      {"series", s}});
  }
  for (int j = 0; j < 3; ++j) {
    json s = json::array();
    const std::string col = std::string("u_") + kRate[j];
    if (hb) {
      json b = series("tune_before", col, "before", "#888");
      b["dash"] = {5, 4};
      s.push_back(b);
    }
    if (ha) s.push_back(series("tune_after", col, "after", kColour[j]));
    json hl = json::array();
    if (t.u_max[j] > 0)
      hl = json::array({{{"y", t.u_max[j]}, {"label", "+u_max"}, {"color", "#b3261e"}}, {{"y", -t.u_max[j]}, {"label", "−u_max"}, {"color", "#b3261e"}}});
    panels.push_back({{"id", std::string("tune_u_") + kRate[j]},
                      {"title", fmt::format("{} torque u_{}", kChannel[j], kRate[j])},
                      {"ylabel", "N·m"},
                      {"series", s},
                      {"hlines", hl}});
  }
  const json fig = {{"id", "tune"}, {"panels", panels}};
  S.figures.push_back(fig);
  if (!hb) h += "<p class=\"note\" id=\"tune-no-before\">No trajectory with the file's gains (not simulated): the tuned run alone.</p>\n";
  if (!ha) h += "<p class=\"note\" id=\"tune-no-after\">No trajectory with tuned gains (none were accepted): the file's run alone.</p>\n";
  h += figure_html(fig, "Trajectories before and after" + (t.run.empty() ? std::string() : " (" + t.run + ")"),
                   "The file's gains dashed grey, the tuned gains in colour, on the same axes. Drag to zoom, double-click to reset.");
  return h;
}

}  // namespace

Section tune_section(const TuneResult& r, const TuneTrajectories& t) {
  Section S;
  S.id = "tune";
  S.nav = "Gain tuning";
  std::string& h = S.html;
  h += "<section id=\"tune\"><h2>Gain tuning</h2>\n";
  h += summary_html(r);
  h += gains_html(r);
  h += constraints_html(r);
  h += certificate_html(r);
  h += performance_html(r, t.run);
  h += trajectories_html(S, t);
  h += starts_html(r);
  h += "</section>\n";
  return S;
}

}  // namespace quadcert::reports
