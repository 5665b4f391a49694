#include "reports/html/certificate_html.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "proofs_numeric/certificate.h"
#include "reports/formats/certificate_json.h"
#include "reports/html/page.h"
#include "reports/html/section.h"
#include "reports/html/run_html.h"

namespace quadcert::reports {

using nlohmann::json;

/// A certificate note: short ones as they are; long ones (the direct checks list the worst state
/// coordinate by coordinate) as their first part with the rest behind a click.
namespace {

std::string note_html(const std::string& note) {
  constexpr std::size_t kShort = 150;
  if (note.size() <= kShort + 40) return html_escape(note);
  std::size_t cut = note.rfind(' ', kShort);
  if (cut == std::string::npos || cut < kShort / 2) cut = kShort;
  while (cut > 0 && (static_cast<unsigned char>(note[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
  return fmt::format("<details class=\"note\"><summary>{} …</summary>{}</details>", html_escape(note.substr(0, cut)),
                     html_escape(note.substr(cut)));
}

/// A tick step of about range/n: 1, 2 or 5 × 10^k.
double nice_step(double range, int n) {
  const double raw = range / n, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

/// The row of `cert` with this id and channel (null when none).
json row_of(const json& cert, const std::string& id, const std::string& channel) {
  for (const auto& k : cert["checks"])
    if (k.value("id", "") == id && k.value("channel", "") == channel) return k;
  return nullptr;
}

}  // namespace

std::string bound_series_figure(const proofs::BoundSeries& s, const json& row, const std::string& id) {
  constexpr double W = 640, H = 320, L = 64, R = 16, T = 14, B = 44;
  // x: the run's window; y: log10 V over the decades of the data (at most kBoundPlotDecades)
  double x0 = INFINITY, x1 = -INFINITY, vmax = 0, vmin = INFINITY;
  for (const auto* ts : {&s.bound_t, &s.sim_t})
    for (double t : *ts) {
      x0 = std::min(x0, t);
      x1 = std::max(x1, t);
    }
  for (const auto* vs : {&s.bound_v, &s.sim_v})
    for (double v : *vs)
      if (v > 0) {
        vmax = std::max(vmax, v);
        vmin = std::min(vmin, v);
      }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1;
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(vmax > 0)) vmax = 1, vmin = 1;
  const int d_hi = static_cast<int>(std::ceil(std::log10(vmax) - 1e-12));
  int d_lo = static_cast<int>(std::floor(std::log10(vmin) + 1e-12));
  const bool clipped = d_lo < d_hi - kBoundPlotDecades;
  d_lo = std::max(d_lo, d_hi - kBoundPlotDecades);
  if (d_lo >= d_hi) d_lo = d_hi - 1;
  const double floor_v = std::pow(10.0, d_lo);
  auto X = [&](double t) { return L + (t - x0) / (x1 - x0) * (W - L - R); };
  auto Y = [&](double v) {
    const double lv = v > floor_v ? std::log10(v) : static_cast<double>(d_lo);
    return T + (d_hi - lv) / (d_hi - d_lo) * (H - T - B);
  };
  std::string h = fmt::format(
      "<figure class=\"bound-series\" id=\"{}\" data-check=\"{}\" data-channel=\"{}\" data-evidence=\"{}\">"
      "<svg viewBox=\"0 0 {} {}\" width=\"{}\" height=\"{}\" role=\"img\" aria-label=\"{}\">\n",
      id, html_escape(s.check_id), html_escape(s.channel), html_escape(std::string(proofs::to_string(s.evidence))), W, H, W, H, html_escape(s.title));
  h += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#fff\" stroke=\"#bbb\"/>\n", L, T, W - L - R,
                   H - T - B);
  const int every = (d_hi - d_lo) > 6 ? 2 : 1;
  for (int d = d_lo; d <= d_hi; ++d) {
    if ((d - d_lo) % every) continue;
    h += fmt::format("<line x1=\"{0}\" x2=\"{1}\" y1=\"{2:.2f}\" y2=\"{2:.2f}\" stroke=\"#eee\"/>"
                     "<text x=\"{3}\" y=\"{4:.2f}\" font-size=\"10\" text-anchor=\"end\">1e{5}</text>\n",
                     L, W - R, Y(std::pow(10.0, d)), L - 4, Y(std::pow(10.0, d)) + 3, d);
  }
  const double step = nice_step(x1 - x0, 6);
  for (double t = std::ceil(x0 / step) * step; t <= x1 + 1e-9 * step; t += step)
    h += fmt::format("<line x1=\"{0:.2f}\" x2=\"{0:.2f}\" y1=\"{1}\" y2=\"{2}\" stroke=\"#eee\"/>"
                     "<text x=\"{0:.2f}\" y=\"{3}\" font-size=\"10\" text-anchor=\"middle\">{4}</text>\n",
                     X(t), T, H - B, H - B + 13, fmt::format("{:.4g}", std::abs(t) < 1e-12 * step ? 0.0 : t));
  h += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\">t (s)</text>\n", (L + W - R) / 2,
                   H - 8);
  h += fmt::format("<text x=\"14\" y=\"{0}\" font-size=\"11\" text-anchor=\"middle\" transform=\"rotate(-90 14 {0})\">"
                   "{1} (log scale)</text>\n",
                   (T + H - B) / 2, html_escape(s.y_label));
  if (!s.bound_t.empty()) {  // the staircase: V <= c_k on [t_k, t_{k+1}), the last level to the edge
    std::string d = fmt::format("M{:.2f},{:.2f}", X(s.bound_t[0]), Y(s.bound_v[0]));
    for (std::size_t k = 1; k < s.bound_t.size(); ++k)
      d += fmt::format(" H{:.2f} V{:.2f}", X(s.bound_t[k]), Y(s.bound_v[k]));
    d += fmt::format(" H{:.2f}", X(x1));
    h += fmt::format("<path class=\"envelope\" d=\"{}\" fill=\"none\" stroke=\"#b3261e\" stroke-width=\"1.8\"/>\n", d);
  }
  if (!s.sim_t.empty()) {
    std::string pts;
    for (std::size_t i = 0; i < s.sim_t.size(); ++i) pts += fmt::format("{:.2f},{:.2f} ", X(s.sim_t[i]), Y(s.sim_v[i]));
    h += fmt::format("<polyline class=\"simulated\" points=\"{}\" fill=\"none\" stroke=\"#1f6fd1\" stroke-width=\"1.3\"/>\n", pts);
  }
  h += "</svg>\n";
  h += fmt::format("<div class=\"legend\"><span style=\"color:#b3261e\">━━</span> {} envelope (premise: {}){}<br>"
                   "<span style=\"color:#1f6fd1\">━━</span> simulated {}(t) (one trajectory)</div>\n",
                   html_escape(std::string(proofs::to_string(s.evidence))), html_escape(s.premise), s.bound_t.empty() ? " — none: no proved level below the start" : "",
                   html_escape(s.y_label));
  const std::string ratio = row.is_object() ? cell_number(row.value("ratio_to_simulation", json())) : "—";
  h += fmt::format("<figcaption>{} — row <code>{}[{}]</code>: ratio bound/simulated time {}{}. The staircase bounds the "
                   "true {} from each step on; the line is the simulated one, which stays below it unless the bound is "
                   "contradicted.{}</figcaption></figure>\n",
                   html_escape(s.title), html_escape(s.check_id), html_escape(s.channel), ratio,
                   s.check_id == "T2s.time_bound_levels" ? " (the row's largest over the run's segments, not necessarily this one's)" : "",
                   html_escape(s.y_label),
                   clipped ? fmt::format(" Values below 1e{} are drawn on the bottom edge.", d_lo) : "");
  return h;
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
       "trivially: the run starts inside the row's target set (the best case), so it measures no convergence time; "
       "what the gains guarantee is row <code>G.attitude_band</code>.</p>\n";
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
        html_escape(cert.file), html_escape(cell_text(c, "config")), req_fail ? "fails" : "holds",
        req_fail ? "a required condition fails" : "every required condition holds",
        req_vacuous ? fmt::format(" <span class=\"badge vacuous\">{} required row(s) vacuous</span>", req_vacuous) : "",
        html_escape(cert.file), html_escape(cell_text(c, "config")), html_escape(cell_text(c, "config_sha256")),
        html_escape(cell_text(c, "version")), c["checks"].size(), holds, fails, req_fail, vacuous, req_vacuous);
    // how the required rows know it (computed from the rows, so older files show it too)
    std::string evidence;
    try {
      evidence = proofs::evidence_summary(checks_from_json(c)).text;
    } catch (const InputError&) {
      evidence = "the rows could not be read back";
    }
    h += "<p class=\"evidence-summary\"><b>Evidence:</b> " + html_escape(evidence) +
         " (proved = rigorous, outward rounding; sampled = no counterexample found; simulated = one run)</p>\n";
    if (c.contains("guarantee") && c["guarantee"].is_object() && c["guarantee"].contains("text") &&
        c["guarantee"]["text"].is_string())
      h += "<p class=\"guarantee\"><b>What it guarantees:</b> " + html_escape(c["guarantee"]["text"].get<std::string>()) + "</p>\n";
    if (c.contains("resolved_parameters") && c["resolved_parameters"].is_object())
      h += "<details class=\"gains\"><summary>The certified gains and limits: " + html_escape(gains_summary(c["resolved_parameters"])) +
           " (click for every parameter these checks were computed with, after defaults)</summary>\n" +
           parameters_table(c["resolved_parameters"], "gains certified") + "</details>\n";
    h += "<div class=\"scroll\"><table class=\"certificate\"><thead><tr><th>#</th><th>check · channel · form</th>"
         "<th>condition</th><th>value</th><th>margin</th><th>verdict · evidence</th><th>ref</th><th>note</th></tr></thead><tbody>\n";
    int i = 0;
    for (const auto& k : c["checks"]) {
      ++i;
      const std::string latex = cell_text(k, "latex", "");
      const std::string cond =
          latex.empty() ? "—" : fmt::format("<span class=\"tex\" data-tex=\"{}\">{}</span>", html_escape(latex), html_escape(latex));
      const bool ok = k.value("holds", false);
      const bool vac = check_is_vacuous(k);
      const bool req = k.value("required", false);
      h += fmt::format(
          "<tr class=\"{}{}\"><td class=\"num\">{}</td><td><span class=\"mono\">{}</span><br>{} · {}</td><td>{}</td>"
          "<td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"verdict {}\">{}{}<br>{}{}</td><td class=\"ref\">{}</td>"
          "<td class=\"note\">{}</td></tr>\n",
          req ? "required" : "advisory", vac ? " vacuous" : "", i, html_escape(cell_text(k, "id")),
          html_escape(cell_text(k, "channel")), html_escape(cell_text(k, "form", "")), cond, html_escape(cell_text(k, "value")),
          html_escape(cell_text(k, "margin")), ok ? "holds" : "fails", ok ? "holds" : "fails",
          vac ? " <span class=\"badge vacuous\">vacuous</span>" : "",
          req ? "<span class=\"req\">required</span>" : "<span class=\"adv\">not required</span>",
          k.contains("evidence") ? fmt::format("<br><span class=\"evidence\">evidence: {}</span>", html_escape(cell_text(k, "evidence"))) : "",
          html_escape(cell_text(k, "ref", "")),
          note_html(cell_text(k, "note", "")) +
              // the failing row's hint, as certify prints it
              (k.contains("hint") && k["hint"].is_object() && k["hint"].contains("text") && k["hint"]["text"].is_string() &&
                       !k["hint"]["text"].get<std::string>().empty()
                   ? "<br><span class=\"hint\"><b>hint:</b> " + html_escape(k["hint"]["text"].get<std::string>()) + "</span>"
                   : std::string()));
    }
    h += "</tbody></table></div>\n";
    const std::vector<proofs::BoundSeries> series = series_from_json(c);
    if (!series.empty()) {
      h += "<div class=\"bound-plots\"><h4>Time bounds against the simulation</h4><p class=\"note\">Each time-bound "
           "row as a curve: the guaranteed envelope of the Lyapunov function (red staircase: the bound holds from each "
           "step on, for every trajectory satisfying the row's premise) and the simulated one (blue, one trajectory).</p>\n";
      int n = 0;
      for (const proofs::BoundSeries& sr : series)
        h += bound_series_figure(sr, row_of(c, sr.check_id, sr.channel),
                                 fmt::format("bound-{}-{}", html_escape(cert.file), n++));
      h += "</div>\n";
    }
    h += "</div>\n";
  }
  h += "</section>\n";
  return h;
}

}  // namespace quadcert::reports
