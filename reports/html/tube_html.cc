#include "reports/html/tube_html.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "analysis/reach_verdict.h"
#include "common/errors.h"
#include "reports/html/page.h"

namespace quadcert::reports {
namespace {

using nlohmann::json;
constexpr const char* kChannel[3] = {"roll", "pitch", "yaw"};
constexpr std::size_t kMaxPlotted = 4000;  // points per plotted column

/// Every stride-th value, so that at most kMaxPlotted are drawn.
std::vector<double> thin(const std::vector<double>& v, std::size_t stride) {
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); i += stride) out.push_back(v[i]);
  return out;
}

/// A trajectory CSV as a plot dataset (t and the attitude errors).
json trajectory_dataset(const CsvTable& t) {
  const std::size_t stride = std::max<std::size_t>(1, t.rows() / kMaxPlotted + 1);
  json cols = json::object();
  for (const char* c : {"err_roll", "err_pitch", "err_yaw"}) cols[c] = plot_column(thin(t.column(c), stride));
  return {{"t", plot_column(thin(t.column("t"), stride))}, {"columns", cols}};
}

/// The verdict `j[key]` names (reach.json writes analysis::to_string); InputError naming `field`
/// when it names none.
analysis::ReachVerdict read_verdict(const json& j, const char* key, const std::string& field) {
  const std::string s = cell_text(j, key);
  if (const auto v = analysis::parse_reach_verdict(s)) return *v;
  throw InputError(field, s, "must be proved, undecided or refuted");
}

std::string rows_table(const json& rows) {
  std::string h = "<table class=\"checks\" id=\"reach-rows\"><thead><tr><th>row</th><th>claim</th><th>evidence</th><th>proved bound</th>"
                  "<th>limit</th><th>holds</th><th>best attack</th><th>ratio</th></tr></thead><tbody>\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const json& r = rows[i];
    const bool holds = r.value("holds", false);
    const analysis::ReachVerdict ev = read_verdict(r, "evidence", "reach.json.rows[" + std::to_string(i) + "].evidence");
    h += fmt::format("<tr><td><code>{}</code></td><td>{}</td><td><span class=\"badge {}\">{}</span></td><td>{}</td><td>{}</td>"
                     "<td><span class=\"badge {}\">{}</span></td><td>{}</td><td>{}</td></tr>\n",
                     html_escape(cell_text(r, "id")), html_escape(cell_text(r, "claim")),
                     ev == analysis::ReachVerdict::kProved ? "holds" : ev == analysis::ReachVerdict::kRefuted ? "fails" : "na",
                     html_escape(std::string(analysis::to_string(ev))), cell_number(r.value("value", json())), cell_number(r.value("limit", json())),
                     holds ? "holds" : "fails", holds ? "holds" : "does not hold", cell_number(r.value("attack", json())),
                     cell_number(r.value("ratio_to_attack", json()), 3));
  }
  return h + "</tbody></table>\n";
}

}  // namespace

namespace {
/// What reach_study's check of the file's own run found (reach.json `trajectories`).
std::string own_run_html(const json& tr) {
  std::string text;
  if (tr.value("run_checked_inside", false)) {
    const long outside = tr.value("run_outside_records", 0L);
    text = outside == 0
               ? fmt::format("The file's own run is a member of the class, and its attitude error lies inside the proved band at "
                             "every recorded time (allowed {} rad for the simulator's own error).",
                             cell_number(tr.value("run_allowance", json()), 2))
               : fmt::format("CONTRADICTION (a bug): the file's own run, a member of the class, leaves the proved band at t = {} s "
                             "({} recorded times).",
                             cell_number(tr.value("run_first_outside", json()), 6), outside);
  } else {
    const std::string why = tr.value("run_not_checked", std::string());
    text = "The file's own run is not checked against the band" + (why.empty() ? std::string(".") : ": " + why + ".");
    if (!tr.value("run_disturbance_in_class", false) && tr.contains("run_disturbance_note"))
      text += " " + tr.value("run_disturbance_note", std::string());
  }
  return "<p id=\"reach-own-run\">" + html_escape(text) + "</p>\n";
}

/// The class's declared steps and the observer bound's segments (reach.md §11), when there are any.
std::string steps_html(const json& settings, const json& j) {
  const json cls = settings.value("class", json::object());
  const json st = cls.value("steps", json::object());
  const json times = st.value("times", json::array());
  if (!times.is_array() || times.empty()) return "";
  std::string ts;
  for (const json& t : times) ts += (ts.empty() ? "" : ", ") + cell_number(t, 6);
  const json hgt = st.value("height", json::array());
  std::string hs;
  if (hgt.is_array())
    for (const json& v : hgt) hs += (hs.empty() ? "" : ", ") + cell_number(v, 4);
  const std::size_t segments = j.contains("observer_segments") && j["observer_segments"].is_array() ? j["observer_segments"].size() : 0;
  return "<p id=\"reach-steps\">" +
         html_escape(fmt::format("The class declares steps of d at t = {} s (heights up to [{}] rad/s²): the tube restarts at each "
                                 "from the last box with d widened by the height{} (docs/proofs/reach.md §11).",
                                 ts, hs,
                                 segments > 0 ? fmt::format(", and the observer's bound has {} segments", segments) : "")) +
         "</p>\n";
}
}  // namespace

Section tube_section(const ReachInputs& in) {
  Section S;
  S.id = "reach";
  S.nav = "Reachable tube";
  const json& j = in.json;
  const analysis::ReachVerdict status = read_verdict(j, "status", "reach.json.status");
  const bool proved = status == analysis::ReachVerdict::kProved;
  std::string& h = S.html;
  h = "<section id=\"reach\"><h2>Reachable tube: every start of the box, every disturbance of the class</h2>\n";
  h += fmt::format("<p>Run <b>{}</b>: <span class=\"badge {}\" id=\"reach-status\">{}</span> {}</p>\n", html_escape(cell_text(j, "run")),
                   proved ? "holds" : "fails", proved ? "PROVED" : status == analysis::ReachVerdict::kRefuted ? "REFUTED" : "UNDECIDED",
                   html_escape(j.value("message", std::string())));
  h += "<p class=\"evidence\">Evidence: <b>proved</b> rows rest on a validated tube (interval arithmetic with outward rounding, "
       "docs/proofs/reach.md) that contains every solution for every start in the box and every disturbance of the class; "
       "<b>undecided</b> rows prove nothing. The best attack is the worst-case search's confirmed trajectory in the same "
       "class — a lower bound on the truth — so the true worst case lies between the attack and the proved bound.</p>\n";
  if (j.contains("attack") && j["attack"].is_object())
    h += fmt::format("<p id=\"reach-attack\">{}</p>\n", html_escape(j["attack"].value("message", std::string())));
  h += rows_table(j["rows"]);

  // The tube's attitude-error band as a staircase over the recorded steps, with the trajectories.
  const CsvTable& t = in.tube;
  const std::size_t stride = std::max<std::size_t>(1, t.rows() / (kMaxPlotted / 2) + 1);
  std::vector<double> ts;
  std::array<std::vector<double>, 3> lo, hi;
  for (std::size_t i = 0; i < t.rows(); i += stride) {
    const std::size_t last = std::min(t.rows(), i + stride) - 1;
    ts.push_back(t.column("t_lo")[i]);
    ts.push_back(t.column("t_hi")[last]);
    for (int a = 0; a < 3; ++a) {
      double l = INFINITY, u = -INFINITY;
      for (std::size_t k = i; k <= last; ++k) {
        l = std::min(l, t.column(fmt::format("attitude_error_{}_lo", kChannel[a]))[k]);
        u = std::max(u, t.column(fmt::format("attitude_error_{}_hi", kChannel[a]))[k]);
      }
      for (int twice = 0; twice < 2; ++twice) lo[a].push_back(l), hi[a].push_back(u);
    }
  }
  json cols = json::object();
  for (int a = 0; a < 3; ++a) {
    cols[fmt::format("lo_{}", kChannel[a])] = plot_column(lo[a]);
    cols[fmt::format("hi_{}", kChannel[a])] = plot_column(hi[a]);
  }
  S.datasets["reach_tube"] = {{"t", plot_column(ts)}, {"columns", cols}};
  if (in.attack) S.datasets["reach_attack"] = trajectory_dataset(*in.attack);
  if (in.run) S.datasets["reach_run"] = trajectory_dataset(*in.run);
  const json settings = j.value("settings", json::object());
  json panels = json::array();
  for (int a = 0; a < 3; ++a) {
    json ser = json::array({series("reach_tube", fmt::format("hi_{}", kChannel[a]), "proved upper bound", "#6a3d9a"),
                            series("reach_tube", fmt::format("lo_{}", kChannel[a]), "proved lower bound", "#6a3d9a")});
    if (in.attack) ser.push_back(series("reach_attack", fmt::format("err_{}", kChannel[a]), "best attack in the class", "#b3261e"));
    if (in.run) ser.push_back(series("reach_run", fmt::format("err_{}", kChannel[a]), "the file's own run", "#1f6fd1"));
    json hl = json::array();
    if (settings.contains("band") && settings["band"].is_array() && settings["band"].size() == 3 && settings["band"][a].is_number()) {
      const double b = settings["band"][a].get<double>();
      hl = json::array({{{"y", b}, {"label", "+band"}, {"color", "#999"}}, {{"y", -b}, {"label", "−band"}, {"color", "#999"}}});
    }
    panels.push_back({{"id", fmt::format("reach_err_{}", kChannel[a])},
                      {"title", fmt::format("{} error x1 − x1d: the proved band and runs inside it", kChannel[a])},
                      {"ylabel", "rad"},
                      {"series", ser},
                      {"hlines", hl}});
  }
  const json fig = {{"id", "reach_tube"}, {"panels", panels}};
  S.figures.push_back(fig);
  const json tr = j.value("trajectories", json::object());
  const bool own_in_class = tr.value("run_disturbance_in_class", false);
  h += figure_html(fig, "The proved band of the attitude error",
                   fmt::format("reach.csv (every {} recorded step{} merged), reach_attack.csv, reach_run.csv. The file's own run uses "
                               "its own disturbance ({}){}.",
                               stride, stride > 1 ? "s" : "", html_escape(tr.value("run_disturbance", std::string("?"))),
                               own_in_class ? ", a member of the class" : ", which need not be in the class (e.g. Table 1's jumps)"));
  h += own_run_html(tr);
  h += steps_html(settings, j);
  h += "</section>\n";
  return S;
}

}  // namespace quadcert::reports
