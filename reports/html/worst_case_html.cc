#include "reports/html/worst_case_html.h"

#include <fmt/format.h>

#include <cmath>

#include "analysis/worst_case.h"
#include "reports/html/page.h"
#include "reports/html/section.h"

namespace quadcert::reports {

using nlohmann::json;

namespace {

/// A per-channel bound [a, b, c] as "a, b, c unit" (or "a unit" when all equal).
std::string triple(const json& j, const char* key, const char* unit) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_array() || j[key].size() != 3) return "—";
  const json& v = j[key];
  if (v[0] == v[1] && v[1] == v[2]) return fmt::format("{} {} (every channel)", cell_number(v[0]), unit);
  return fmt::format("{}, {}, {} {} (p, q, r)", cell_number(v[0]), cell_number(v[1]), cell_number(v[2]), unit);
}

double number_or_nan(const json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

/// The channels' colours (p, q, r) in the worst-case figure.
constexpr const char* kColours[3] = {"#1f6fd1", "#e4572e", "#2a9d5c"};

/// The badge comparing Ipopt's worst case E with random search's best R (empty unless both are
/// finite and R ≠ 0).
std::string verdict_badge(double E, double R, bool maximise) {
  std::string verdict;
  if (std::isfinite(E) && std::isfinite(R) && R != 0) {
    const double rel = (maximise ? E - R : R - E) / std::abs(R);
    // Within 1 %: a tie, not a win (the sampled random search would be as good a worst case) —
    // the rule of worst_case.json's ipopt_vs_random_search (analysis::random_search_verdict).
    const std::string v = analysis::random_search_verdict(E, R, maximise ? 1.0 : -1.0);
    verdict = v == "tie"
                  ? fmt::format("<span class=\"badge na\">a tie with random search (Ipopt {}{} %)</span>", rel >= 0 ? "+" : "−",
                                cell_number(100 * std::abs(rel), 2))
              : v == "win" ? fmt::format("<span class=\"badge holds\">Ipopt beats random search by {} %</span>", cell_number(100 * rel, 3))
                        : fmt::format("<span class=\"badge fails\">random search beats Ipopt by {} %</span>", cell_number(-100 * rel, 3));
  }
  return verdict;
}

/// The opening paragraph: what is searched for, over which disturbance class (and whether the
/// class breaks Assumption 1).
std::string search_paragraph(const json& w, const json& klass, const std::string& name, const std::string& unit, bool maximise,
                             bool breaks) {
  std::string h;
  h += fmt::format(
      "<p>{} the <b>{}</b> ({}{}) of <b>{}</b> ({}) over the disturbance class {} — {} knots per channel, "
      "|d<sub>j</sub>| ≤ D = {}, |ḋ<sub>j</sub>| ≤ ϑ = {}{}. {}</p>\n",
      maximise ? "Search for the disturbance that maximises" : "Search for the disturbance that minimises", html_escape(name),
      html_escape(unit), name.rfind("peak_error", 0) == 0 ? fmt::format(", after t ≥ {} s", cell_text(w, "after")) : "",
      html_escape(cell_text(w, "label")), html_escape(cell_text(w, "config")),
      breaks ? "<span class=\"badge fails\">with steps: BREAKS Assumption 1</span>"
             : "<span class=\"badge holds\">of Assumption 1</span>",
      html_escape(cell_text(klass, "knots")), triple(klass, "D", "rad/s²"), triple(klass, "rate", "rad/s³"),
      klass.value("steps", 0) > 0 ? fmt::format(", plus {} step(s) of height ≤ {}", cell_text(klass, "steps"),
                                                triple(klass, "step_height", "rad/s²"))
                                  : "",
      html_escape(cell_text(klass, "note", "")) +
          (klass.contains("source") && klass["source"].is_object()
               ? " D: " + html_escape(cell_text(klass["source"], "D")) + "; ϑ: " + html_escape(cell_text(klass["source"], "rate")) +
                     "; steps: " + html_escape(cell_text(klass["source"], "steps")) + "."
               : std::string()));
  return h;
}

/// The joint worst case over the plant's inertia (nothing when the search had none).
std::string inertia_paragraph(const json& w) {
  std::string h;
  if (w.contains("inertia") && w["inertia"].is_object())
    h += fmt::format("<p>Joint worst case over the plant's inertia J<sub>p</sub> ∈ J(1 ± {}) per axis (the controller "
                     "keeps J): worst J<sub>p</sub> = {} (factor {}).</p>\n",
                     cell_text(w["inertia"], "rel"), triple(w["inertia"], "worst", "kg·m²"), triple(w["inertia"], "worst_factor", ""));
  return h;
}

/// The headline: the worst found, its re-simulation, random search's best and the verdict.
std::string headline_paragraph(const json& w, double E, double Et, double R, const std::string& unit, bool confirmed,
                               const std::string& verdict) {
  std::string h;
  h += fmt::format(
      "<p class=\"wc-headline\">Worst found (Ipopt, exact adjoint gradients): <b>{} {}</b>; re-simulated with the "
      "error-controlled integrator: <b>{} {}</b> {}. Random search over the same class with the same number of "
      "simulations ({}): <b>{} {}</b>. {}</p>\n",
      cell_number(E, 6), html_escape(unit), cell_number(Et, 6), html_escape(unit),
      confirmed ? std::string("<span class=\"badge holds\">confirmed</span>")
                : "<span class=\"badge fails\" id=\"worst-case-inconclusive\">verdict: INCONCLUSIVE</span> (" +
                      html_escape(cell_text(w, "inconclusive_reason", "not confirmed")) + ")",
      html_escape(cell_text(w, "random_search_simulations")), cell_number(R, 6), html_escape(unit), verdict);
  return h;
}

/// The note on the method and on random search as a baseline.
std::string method_note(const json& w) {
  std::string h;
  h += fmt::format(
      "<p class=\"note\">Method <code>{}</code>{}. {}The random search draws from the same structured class samples as "
      "the starts (half of them bang-bang at the rate limit), so it is a strong baseline. Where the objective has a "
      "plateau — the peak errors of FDOACM are set by how long d ramps at the rate limit ϑ, which many bang-bang "
      "samples already do — Ipopt can only tie it; on a smooth objective such as the ISE it wins clearly "
      "(docs/PERFORMANCE.md, “Worst case”).</p>\n",
      html_escape(cell_text(w, "method", "nlp")),
      cell_text(w, "method", "") == "slp"
          ? ": sequential linear programming — at each iterate Ipopt solves the LP max ∇Σᵀy over the class, then a "
            "backtracking step towards y (Frank–Wolfe); the iterates jump to vertices of the class"
          : ": Ipopt on the whole NLP (L-BFGS Hessian)",
      w.contains("mode") && w["mode"] == "quick"
          ? "This is the quick search of <code>quadcert reproduce --worst-case quick</code>. "
          : "");
  return h;
}

/// The key numbers of the search as a key-value table.
std::string key_numbers_table(const json& w, bool confirmed) {
  std::string h;
  h += "<table class=\"kv\"><tbody>\n";
  const json cost = w.value("cost", json::object());
  const std::pair<std::string, std::string> rows[] = {
      {"objective (RK4 grid)", cell_number(w.value("objective", json(nullptr)), 6)},
      {"objective_true (dopri5)", cell_number(w.value("objective_true", json(nullptr)), 6)},
      {"what Ipopt maximised, Σ (" + cell_text(w, "peak_method", "softmax") + ")", cell_number(w.value("objective_smooth", json(nullptr)), 6)},
      {"confirmation", cell_text(w, "confirmation")},
      {"verdict", confirmed ? "confirmed" : "inconclusive: " + cell_text(w, "inconclusive_reason", "not confirmed")},
      {"ipopt_status (winner)", cell_text(w, "ipopt_status") + (w.contains("ipopt_status_message") ? " — " + cell_text(w, "ipopt_status_message") : "")},
      {"iterations (winner / all starts)", cell_text(w, "iterations") + " / " + cell_text(w, "iterations_total")},
      {"starts, screened samples, max_iter", cell_text(w, "starts_requested") + ", " + cell_text(w, "screen") + ", " + cell_text(w, "max_iter")},
      {"simulations (screening + Ipopt)", cell_text(w, "simulations") + " (" + cell_text(w, "screen_simulations") + " screening)"},
      {"gradients (adjoint sweeps)", cell_text(w, "gradients")},
      {"random_search_best / simulations", cell_number(w.value("random_search_best", json(nullptr)), 6) + " / " + cell_text(w, "random_search_simulations")},
      {"one simulation / one gradient (s)", cell_number(cost.value("simulation_s", json(nullptr))) + " / " + cell_number(cost.value("gradient_s", json(nullptr)))},
      {"gradient cost ÷ simulation cost", cell_number(cost.value("gradient_cost_ratio", json(nullptr)), 3)},
      {"wall time: all / Ipopt / random search (s)", cell_number(w.value("wall_s", json(nullptr)), 3) + " / " + cell_number(w.value("ipopt_wall_s", json(nullptr)), 3) + " / " + cell_number(w.value("random_wall_s", json(nullptr)), 3)},
      {"seed", cell_text(w, "seed")},
  };
  for (const auto& [k, v] : rows) h += fmt::format("<tr><th>{}</th><td class=\"mono\">{}</td></tr>\n", html_escape(k), html_escape(v));
  h += "</tbody></table>\n";
  return h;
}

/// The table of the starts (nothing without starts); collects each start's progress in
/// `progress_cols` and the length of the longest in `longest`.
std::string starts_table(const json& w, json& progress_cols, std::size_t& longest) {
  std::string h;
  if (w.contains("starts") && w["starts"].is_array() && !w["starts"].empty()) {
    h += "<table class=\"starts\"><thead><tr><th>start</th><th>from</th><th>objective at start</th><th>final objective</th>"
         "<th>Ipopt status</th><th>iterations</th><th>simulations</th><th>gradients</th></tr></thead><tbody>\n";
    for (const auto& st : w["starts"]) {
      const bool win = st.value("index", -1) == w.value("winner", -2);
      h += fmt::format(
          "<tr{}><td class=\"num\">{}{}</td><td>{} sample {}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"mono\">{}</td>"
          "<td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td></tr>\n",
          win ? " class=\"winner\"" : "", html_escape(cell_text(st, "index")), win ? " (winner)" : "",
          html_escape(cell_text(st, "kind")), html_escape(cell_text(st, "sample")), cell_number(st.value("start_objective", json(nullptr)), 6),
          cell_number(st.value("objective", json(nullptr)), 6),
          html_escape(cell_text(st, "status") + (st.contains("status_message") ? ": " + cell_text(st, "status_message") : "")), html_escape(cell_text(st, "iterations")),
          html_escape(cell_text(st, "simulations")), html_escape(cell_text(st, "gradients")));
      if (st.contains("progress") && st["progress"].is_array()) {
        progress_cols["start" + cell_text(st, "index")] = st["progress"];
        longest = std::max(longest, st["progress"].size());
      }
    }
    h += "</tbody></table>\n";
  }
  return h;
}

/// The panels of the worst disturbance and its rate against the class bounds (none without
/// worst_disturbance.csv).
void add_disturbance_panels(const RunInputs& in, const json& klass, Figures& F, json& panels) {
  if (in.worst_disturbance) {
    const double D = klass.contains("D") && klass["D"].is_array() && klass["D"][0].is_number() ? klass["D"][0].get<double>() : std::nan("");
    const double th = klass.contains("rate") && klass["rate"].is_array() && klass["rate"][0].is_number() ? klass["rate"][0].get<double>() : std::nan("");
    json s = json::array(), r = json::array();
    for (int j = 0; j < 3; ++j) {
      json a = F.ref("worst_disturbance", "worst_disturbance.csv", std::string("d_") + kRateCol[j]);
      a["label"] = std::string("d_") + kRateCol[j];
      a["color"] = kColours[j];
      s.push_back(a);
      json b = F.ref("worst_disturbance", "worst_disturbance.csv", std::string("rate_d_") + kRateCol[j]);
      b["label"] = std::string("dd_") + kRateCol[j] + "/dt";
      b["color"] = kColours[j];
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
}

/// The panels of the tracking error under the worst disturbance and of the same for t ≥ after
/// (none without trajectory.csv's phi and phi_d).
void add_error_panels(const RunInputs& in, const json& w, Figures& F, json& panels) {
  if (in.worst_trajectory && in.worst_trajectory->has("phi") && in.worst_trajectory->has("phi_d")) {
    json e = json::array();
    for (int j = 0; j < 3; ++j) {
      json r = F.ref("worst_trajectory", "trajectory.csv", std::string("err_") + kAngleCol[j]);
      r["label"] = fmt::format("{} − {}_d", kAngleCol[j], kAngleCol[j]);
      r["color"] = kColours[j];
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
        tx.push_back(plot_value(tt[i]));
        for (int j = 0; j < 3; ++j)
          v[j].push_back(tr.column(kAngleCol[j])[i] - tr.column(std::string(kAngleCol[j]) + "_d")[i]);
      }
      if (tx.size() >= 2) {
        json es = json::array();
        for (int j = 0; j < 3; ++j) {
          cols[kAngleCol[j]] = plot_column(v[j]);
          es.push_back({{"ds", "worst_after"}, {"col", kAngleCol[j]}, {"label", fmt::format("{} − {}_d", kAngleCol[j], kAngleCol[j])},
                        {"color", kColours[j]}});
        }
        F.raw_dataset("worst_after", tx, cols);
        panels.push_back(panel("worst_err_after", fmt::format("the same for t ≥ {} s, where the objective counts", cell_number(after)),
                               "rad", es));
      }
    }
  }
}

/// The panel of the search's progress per iteration (none with fewer than 2 iterations).
void add_progress_panel(const json& w, const std::string& unit, const json& progress_cols, std::size_t longest, Figures& F,
                        json& panels) {
  if (!progress_cols.empty() && longest >= 2) {
    json it = json::array();
    for (std::size_t i = 0; i < longest; ++i) it.push_back(static_cast<double>(i));
    json cols = json::object();
    json series = json::array();
    int k = 0;
    for (const auto& [key, v] : progress_cols.items()) {
      json c = json::array();
      for (std::size_t i = 0; i < longest; ++i) c.push_back(i < v.size() && v[i].is_number() ? json(plot_value(v[i].get<double>())) : json(nullptr));
      cols[key] = c;
      series.push_back({{"ds", "worst_progress"}, {"col", key}, {"label", key}, {"color", kColours[k++ % 3]}});
    }
    F.raw_dataset("worst_progress", it, cols);
    json p = panel("worst_progress", "Ipopt progress: what it maximised (Σ) per iteration", html_escape(unit), series);
    p["xlabel"] = cell_text(w, "method", "") == "slp" ? "SLP iteration (one LP each)" : "Ipopt iteration";
    p["min_points"] = 2;
    panels.push_back(p);
  }
}

/// The worst-case figure (added to F) and its place in the page (nothing without panels).
std::string worst_figure(const json& panels, Figures& F) {
  std::string h;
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
  return h;
}

}  // namespace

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
  const std::string unit = cell_text(w, "objective_unit", "");
  const std::string name = cell_text(w, "objective_name", "objective");
  const double E = number_or_nan(w, "objective"), Et = number_or_nan(w, "objective_true"),
               R = number_or_nan(w, "random_search_best");
  const bool maximise = cell_text(w, "sense", "maximise") != "minimise";
  const bool breaks = klass.value("breaks_assumption1", false);
  const bool confirmed = w.value("confirmed", false);
  const std::string verdict = verdict_badge(E, R, maximise);
  h += search_paragraph(w, klass, name, unit, maximise, breaks);
  h += inertia_paragraph(w);
  h += headline_paragraph(w, E, Et, R, unit, confirmed, verdict);
  h += method_note(w);
  // Key numbers.
  h += key_numbers_table(w, confirmed);
  // Starts.
  json progress_cols = json::object();
  std::size_t longest = 0;
  h += starts_table(w, progress_cols, longest);
  if (progress_cols.empty() && w.contains("progress") && w["progress"].is_array()) {
    progress_cols["start" + cell_text(w, "winner")] = w["progress"];
    longest = w["progress"].size();
  }

  json panels = json::array();
  add_disturbance_panels(in, klass, F, panels);
  add_error_panels(in, w, F, panels);
  add_progress_panel(w, unit, progress_cols, longest, F, panels);
  h += worst_figure(panels, F);
  h += "</section>\n";
  return h;
}

}  // namespace quadcert::reports
