#include "reports/certificate_section.h"

#include <fmt/format.h>

#include "reports/html_report.h"
#include "reports/report_section.h"
#include "reports/run_section.h"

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

}  // namespace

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
        html_escape(cert.file), html_escape(cell_text(c, "config")), req_fail ? "fails" : "holds",
        req_fail ? "a required condition fails" : "every required condition holds",
        req_vacuous ? fmt::format(" <span class=\"badge vacuous\">{} required row(s) vacuous</span>", req_vacuous) : "",
        html_escape(cert.file), html_escape(cell_text(c, "config")), html_escape(cell_text(c, "config_sha256")),
        html_escape(cell_text(c, "version")), c["checks"].size(), holds, fails, req_fail, vacuous, req_vacuous);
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
          html_escape(cell_text(k, "ref", "")), note_html(cell_text(k, "note", "")));
    }
    h += "</tbody></table></div>\n";
    h += "</div>\n";
  }
  h += "</section>\n";
  return h;
}

}  // namespace quadcert::reports
