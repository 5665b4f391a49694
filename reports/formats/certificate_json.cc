#include "reports/formats/certificate_json.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "common/errors.h"
#include "proofs_numeric/attitude_guarantee.h"
#include "reports/formats/resolved_parameters.h"
#include "reports/formats/run_json.h"

namespace quadcert::reports {

namespace {
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') o += ' ';
        else o += c;
    }
  }
  return o;
}

/// The row's hint: null, or {"text", "margin_unit", "terms": [{"parameter", "unit", "value",
/// "step", "derivative", "derivative_2h"}]}.
nlohmann::json hint_json(const proofs::Hint& h) {
  if (h.text.empty()) return nullptr;
  nlohmann::json terms = nlohmann::json::array();
  for (const proofs::HintTerm& t : h.terms)
    terms.push_back({{"parameter", t.parameter},
                     {"unit", t.unit},
                     {"value", num(t.value)},
                     {"step", num(t.step)},
                     {"derivative", num(t.derivative)},
                     {"derivative_2h", num(t.derivative_2h)}});
  return {{"text", h.text}, {"margin_unit", h.margin_unit}, {"terms", terms}};
}

std::string fmt_num(double v) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.4g}", v);
}
/// e[k] as a string, or an InputError naming `at.k`.
std::string string_field(const nlohmann::json& e, const std::string& at, const char* k) {
  if (!e.contains(k) || !e[k].is_string()) throw InputError(at + "." + k, "", "must be a string");
  return e[k].get<std::string>();
}
}  // namespace

nlohmann::json checks_json(const std::vector<proofs::Check>& checks) {
  nlohmann::json arr = nlohmann::json::array();
  for (const proofs::Check& c : checks)
    arr.push_back({{"id", c.id},
                   {"channel", c.channel},
                   {"form", std::string(proofs::to_string(c.form))},
                   {"value", num(c.value)},
                   {"margin", num(c.margin)},
                   {"holds", c.holds},
                   {"required", c.required},
                   {"ref", c.ref},
                   {"note", c.note},
                   {"latex", c.latex},
                   {"vacuous", c.vacuous},
                   {"evidence", std::string(proofs::to_string(c.evidence))},
                   {"ratio_to_simulation", num(c.ratio_to_simulation)},
                   {"hint", hint_json(c.hint)}});
  return arr;
}

nlohmann::json certificate_json(const std::string& config, const std::string& config_sha256,
                                const std::vector<proofs::Check>& checks, const proofs::Policy& policy) {
  const proofs::EvidenceSummary e = proofs::evidence_summary(checks);
  return {{"config", config},
          {"config_sha256", config_sha256},
          {"version", version()},
          {"certified", proofs::certified(checks)},
          // how the required rows know it: exit 0 is "every required row holds", not "proved"
          {"evidence_summary",
           {{"required", e.required},
            {"proved", e.proved},
            {"sampled", e.sampled},
            {"simulated", e.simulated},
            {"computed", e.computed},
            {"not_applicable", e.not_applicable},
            {"refuted", e.refuted},
            {"all_proved", e.all_proved()},
            {"text", e.text}}},
          {"policy", policy.require},
          {"checks", checks_json(checks)}};
}

std::vector<proofs::Check> checks_from_json(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("checks") || !j["checks"].is_array())
    throw InputError("certificate", "", "must be an object with a \"checks\" array");
  std::vector<proofs::Check> out;
  std::size_t i = 0;
  for (const auto& e : j["checks"]) {
    const std::string at = fmt::format("checks[{}]", i++);
    auto str = [&](const char* k) { return string_field(e, at, k); };
    auto number = [&](const char* k) {
      if (!e.contains(k)) throw InputError(at + "." + k, "", "is missing");
      if (e[k].is_null()) return std::numeric_limits<double>::quiet_NaN();
      if (!e[k].is_number()) throw InputError(at + "." + k, e[k].dump(), "must be a number or null");
      return e[k].get<double>();
    };
    auto boolean = [&](const char* k) {
      if (!e.contains(k) || !e[k].is_boolean()) throw InputError(at + "." + k, "", "must be true or false");
      return e[k].get<bool>();
    };
    proofs::Check c;
    c.id = str("id");
    c.channel = str("channel");
    const std::string form = str("form");
    if (const auto f = proofs::parse_check_form(form)) c.form = *f;
    else throw InputError(at + ".form", form, "must be printed, optimised, sound, margin or tube");
    c.value = number("value");
    c.margin = number("margin");
    c.holds = boolean("holds");
    c.required = boolean("required");
    c.ref = str("ref");
    c.note = str("note");
    c.latex = str("latex");
    if (e.contains("vacuous")) c.vacuous = boolean("vacuous");  // optional: older certificates lack it
    // optional (older certificates lack them): the default evidence and no ratio
    if (e.contains("evidence")) {
      const std::string ev = str("evidence");
      if (const auto v = proofs::parse_check_evidence(ev)) c.evidence = *v;
      else throw InputError(at + ".evidence", ev, "must be proved, refuted, sampled, simulated, computed or not_applicable");
    }
    if (e.contains("ratio_to_simulation")) c.ratio_to_simulation = number("ratio_to_simulation");
    // optional (older certificates lack it): the hint's text and terms
    if (e.contains("hint") && !e["hint"].is_null()) {
      const auto& h = e["hint"];
      if (!h.is_object() || !h.contains("text") || !h["text"].is_string())
        throw InputError(at + ".hint", h.dump(), "must be null or an object with a \"text\" string");
      c.hint.text = h["text"].get<std::string>();
      if (h.contains("margin_unit") && h["margin_unit"].is_string()) c.hint.margin_unit = h["margin_unit"];
      if (h.contains("terms") && h["terms"].is_array())
        for (const auto& t : h["terms"]) {
          auto d = [&](const char* k) {
            return t.contains(k) && t[k].is_number() ? t[k].get<double>() : std::numeric_limits<double>::quiet_NaN();
          };
          auto str = [&](const char* k) { return t.contains(k) && t[k].is_string() ? t[k].get<std::string>() : ""; };
          c.hint.terms.push_back({str("parameter"), str("unit"), d("value"), d("step"), d("derivative"),
                                  d("derivative_2h")});
        }
    }
    out.push_back(std::move(c));
  }
  return out;
}

nlohmann::json series_json(const std::vector<proofs::BoundSeries>& series) {
  nlohmann::json arr = nlohmann::json::array();
  auto curve = [](const std::vector<double>& t, const std::vector<double>& v) {
    nlohmann::json jt = nlohmann::json::array(), jv = nlohmann::json::array();
    for (double x : t) jt.push_back(num(x));
    for (double x : v) jv.push_back(num(x));
    return nlohmann::json{{"t", jt}, {"v", jv}};
  };
  for (const proofs::BoundSeries& s : series)
    arr.push_back({{"check_id", s.check_id},
                   {"channel", s.channel},
                   {"title", s.title},
                   {"y_label", s.y_label},
                   {"premise", s.premise},
                   {"evidence", std::string(proofs::to_string(s.evidence))},
                   {"bound", curve(s.bound_t, s.bound_v)},
                   {"simulated", curve(s.sim_t, s.sim_v)}});
  return arr;
}

std::vector<proofs::BoundSeries> series_from_json(const nlohmann::json& certificate) {
  std::vector<proofs::BoundSeries> out;
  if (!certificate.is_object() || !certificate.contains("series")) return out;
  const nlohmann::json& arr = certificate["series"];
  if (!arr.is_array()) throw InputError("series", arr.dump().substr(0, 60), "must be an array");
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string at = fmt::format("series[{}]", i);
    const nlohmann::json& e = arr[i];
    if (!e.is_object()) throw InputError(at, "", "must be an object");
    auto str = [&](const char* k) { return string_field(e, at, k); };
    auto curve = [&](const char* k, std::vector<double>& t, std::vector<double>& v) {
      const std::string where = at + "." + k;
      if (!e.contains(k) || !e[k].is_object()) throw InputError(where, "", "must be an object {\"t\": [...], \"v\": [...]}");
      for (const auto& [name, dst] : {std::pair<const char*, std::vector<double>*>{"t", &t}, {"v", &v}}) {
        const nlohmann::json& a = e[k].contains(name) ? e[k][name] : nlohmann::json();
        if (!a.is_array()) throw InputError(where + "." + name, "", "must be an array of numbers");
        for (std::size_t m = 0; m < a.size(); ++m) {
          if (!a[m].is_number() || !std::isfinite(a[m].get<double>()))
            throw InputError(fmt::format("{}.{}[{}]", where, name, m), a[m].dump(), "must be a finite number");
          dst->push_back(a[m].get<double>());
        }
      }
      if (t.size() != v.size())
        throw InputError(where, fmt::format("{} times, {} values", t.size(), v.size()), "t and v must have the same length");
    };
    proofs::BoundSeries s;
    s.check_id = str("check_id");
    s.channel = str("channel");
    s.title = str("title");
    s.y_label = str("y_label");
    s.premise = str("premise");
    const std::string ev = str("evidence");
    if (const auto v = proofs::parse_check_evidence(ev)) s.evidence = *v;
    else throw InputError(at + ".evidence", ev, "must be proved, refuted, sampled, simulated, computed or not_applicable");
    curve("bound", s.bound_t, s.bound_v);
    curve("simulated", s.sim_t, s.sim_v);
    out.push_back(std::move(s));
  }
  return out;
}

std::string junit_xml(const std::string& suite, const std::vector<proofs::Check>& checks) {
  int failures = 0, skipped = 0;
  for (const auto& c : checks) {
    const bool fails = !c.holds;
    if (fails && c.required) ++failures;
    if (fails && !c.required) ++skipped;
  }
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += fmt::format("<testsuites name=\"quadcert certify\" tests=\"{}\" failures=\"{}\" skipped=\"{}\">\n",
                   checks.size(), failures, skipped);
  x += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" skipped=\"{}\">\n",
                   xml_escape(suite), checks.size(), failures, skipped);
  for (const auto& c : checks) {
    x += fmt::format("    <testcase classname=\"quadcert.certify.{}\" name=\"{}[{}]\" time=\"0\">", xml_escape(std::string(proofs::to_string(c.form))),
                     xml_escape(c.id), xml_escape(c.channel));
    const std::string msg = xml_escape(fmt::format("{} (value {}, margin {}; {})", c.note, fmt_num(c.value),
                                                   fmt_num(c.margin), c.ref));
    if (!c.holds && c.required)
      x += fmt::format("\n      <failure message=\"{}\" type=\"ConditionFailed\"/>\n    ", msg);
    else if (!c.holds)
      x += fmt::format("\n      <skipped message=\"not required by the policy; fails: {}\"/>\n    ", msg);
    x += "</testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

std::string wrap_text(const std::string& text, std::size_t indent, std::size_t width) {
  std::string out, line;
  const std::string pad(indent, ' ');
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && text[i] == ' ') ++i;
    std::size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    if (j == i) break;
    const std::string word = text.substr(i, j - i);
    if (!line.empty() && indent + line.size() + 1 + word.size() > width) {
      out += pad + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    i = j;
  }
  if (!line.empty()) out += pad + line + "\n";
  return out;
}

std::string certificate_table(const std::vector<proofs::Check>& checks) {
  std::string s = fmt::format("{:<26} {:<3} {:<9} {:>11} {:>11} {:<12} {:<14} {:>9} {}\n", "check", "ch", "form",
                              "value", "margin", "verdict", "evidence", "ratio", "note");
  for (const auto& c : checks) {
    const std::string verdict = std::string(!c.holds ? "FAILS" : c.vacuous ? "holds(vac)" : "holds") + (c.required ? "*" : "");
    const std::string row = fmt::format("{:<26} {:<3} {:<9} {:>11} {:>11} {:<12} {:<14} {:>9}", c.id, c.channel, c.form,
                                        fmt_num(c.value), fmt_num(c.margin), verdict, c.evidence,
                                        fmt_num(c.ratio_to_simulation));
    if (row.size() + 1 + c.note.size() <= kTableWidth) {
      s += row + " " + c.note + "\n";
    } else {
      std::string r = row;
      while (!r.empty() && r.back() == ' ') r.pop_back();
      s += r + "\n" + wrap_text(c.note, 4, kTableWidth);
    }
    if (!c.hint.text.empty()) s += wrap_text("HINT: " + c.hint.text, 4, kTableWidth);
  }
  s += wrap_text("(* = required by the policy; VACUOUS = satisfied only trivially, certifies nothing, counts as failing; "
                 "ratio = bound / simulated time of the same event)", 0, kTableWidth);
  return s;
}

std::string certificate_table(const config::Config& cfg, const std::vector<proofs::Check>& checks) {
  const controllers::FacmGains& g = cfg.loop.gains;
  auto v = [](const Vec3d& x) { return fmt::format("[{:g}, {:g}, {:g}]", x[0], x[1], x[2]); };
  // the first line: the verdict and how the required rows know it
  std::string s = wrap_text(fmt::format("certificate of {} ({}): {}; {}", cfg.name, cfg.path,
                                        proofs::certified(checks) ? "CERTIFIED" : "NOT CERTIFIED",
                                        proofs::evidence_summary(checks).text),
                            0, kTableWidth);
  // what it guarantees about the attitude, in radians of attitude error
  s += wrap_text(proofs::attitude_guarantee(checks, cfg.certify.box_lambda1, cfg.metrics.settle_band).text, 0, kTableWidth);
  s += "gains and limits:\n";
  s += wrap_text(fmt::format("controller: C1 {} C2 {} C3 {} C4 {} K1 {} K2 {} K3 {} K4 {} b1 {} alpha = {}/{}", v(g.C1),
                             v(g.C2), v(g.C3), v(g.C4), v(g.K1), v(g.K2), v(g.K3), v(g.K4), v(g.b1), g.m, g.n),
                 2, kTableWidth);
  s += wrap_text(fmt::format("observer: A1 {} A2 {} k {}; plant: J {} kg m^2, u_max {} N m", v(cfg.loop.fdo.A1),
                             v(cfg.loop.fdo.A2), v(cfg.loop.fdo.k), v(cfg.loop.plant.J), v(cfg.loop.plant.u_max)),
                 2, kTableWidth);
  return s + certificate_table(checks);
}

nlohmann::json certificate_json(const config::Config& cfg, const std::vector<proofs::Check>& checks,
                                const proofs::Policy& policy, const std::string& runs_note,
                                const std::vector<proofs::BoundSeries>& series) {
  nlohmann::json j = provenance_json(cfg);
  j.update(certificate_json(cfg.path, cfg.sha256, checks, policy));
  if (!runs_note.empty()) j["runs"] = runs_note;
  const proofs::AttitudeGuarantee g = proofs::attitude_guarantee(checks, cfg.certify.box_lambda1, cfg.metrics.settle_band);
  auto finite_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json tube = nlohmann::json::array();
  for (double v : g.tube) tube.push_back(finite_or_null(v));
  j["guarantee"] = {{"text", g.text},
                    {"theorem1_attitude_error", finite_or_null(g.theorem1)},
                    {"theorem1_evidence", g.theorem1_evidence ? std::string(proofs::to_string(*g.theorem1_evidence)) : std::string()},
                    {"tube_attitude_error", tube},
                    {"tube_after", g.tube_after},
                    {"tube_evidence", g.tube_evidence ? std::string(proofs::to_string(*g.tube_evidence)) : std::string()},
                    {"settle_band", g.band}};
  j["series"] = series_json(series);
  j["command"] = "certify";
  return j;
}

}  // namespace quadcert::reports
