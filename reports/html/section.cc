#include "reports/html/section.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "reports/html/page.h"

namespace quadcert::reports {

std::string cell_number(const nlohmann::json& v, int digits) {
  if (!v.is_number()) return "—";
  const double x = v.get<double>();
  if (!std::isfinite(x)) return "—";
  if (x != 0 && (std::abs(x) < 1e-3 || std::abs(x) >= 1e5)) return fmt::format("{:.3e}", x);
  return fmt::format("{:.{}g}", x, digits);
}

std::string cell_text(const nlohmann::json& j, const char* key, const std::string& fallback) {
  if (!j.is_object() || !j.contains(key) || j[key].is_null()) return fallback;
  if (j[key].is_string()) return j[key].get<std::string>();
  if (j[key].is_number()) return cell_number(j[key]);
  if (j[key].is_boolean()) return j[key].get<bool>() ? "yes" : "no";
  return j[key].dump();
}

double plot_value(double v) { return std::strtod(fmt::format("{:.{}g}", v, kPlotDigits).c_str(), nullptr); }

nlohmann::json plot_column(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(plot_value(x)) : nlohmann::json(nullptr));
  return a;
}

std::string figure_html(const nlohmann::json& fig, const std::string& heading, const std::string& caption) {
  std::string h = fmt::format("<div class=\"figure\" id=\"fig-{}\">", html_escape(fig["id"].get<std::string>()));
  if (!heading.empty()) h += "<h3>" + html_escape(heading) + "</h3>";
  if (!caption.empty()) h += "<p class=\"caption\">" + html_escape(caption) + "</p>";
  h += "<div class=\"grid\">\n";
  for (const auto& p : fig["panels"])
    h += fmt::format("<div class=\"plot\" data-panel=\"{}\" data-min-points=\"{}\"></div>\n", html_escape(p["id"].get<std::string>()),
                     p.value("min_points", 2));
  h += "</div></div>\n";
  return h;
}

nlohmann::json series(const std::string& ds, const std::string& col, const std::string& label, const std::string& colour) {
  return {{"ds", ds}, {"col", col}, {"label", label}, {"color", colour}};
}

}  // namespace quadcert::reports
