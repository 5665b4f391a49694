// The figures of the report page that read the run directory's CSV files (html_report.cc's
// paper figures 3–9, the worst-case figure): `Figures` loads each plotted column once into the
// page's embedded datasets (#qc-data) and collects the figures as reports/web/src/report.js reads
// them ({"id", "title", "panels": [{"id", "series": [{"ds", "col", ...}], "hlines"}]}).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reports/html/run_inputs.h"

namespace quadcert::reports {

inline constexpr const char* kAngleCol[3] = {"phi", "theta", "psi"};
inline constexpr const char* kRateCol[3] = {"p", "q", "r"};
inline constexpr const char* kChannelName[3] = {"roll", "pitch", "yaw"};
inline constexpr const char* kAngleTex[3] = {"\\phi", "\\theta", "\\psi"};

/// Colours per run role of reproduce's summary.json (the same controller keeps its colour).
const char* colour_of(const std::string& role);

class Figures {
 public:
  explicit Figures(const RunInputs& in) : in_(in) {}

  /// summary.json's run of this role; InputError when there is none.
  const nlohmann::json& run(const std::string& role) const;
  std::string label(const std::string& role) const;
  double u_max(const std::string& role, int j) const;

  /// A series reference {ds, col}; loads the column into the page's datasets on first use.
  /// `col` is a CSV column, or "err_<angle>" = <angle> − <angle>_d, "rate_<col>" (the slope of a
  /// piecewise-linear column), or "<a>-<b>" (fig3).
  nlohmann::json ref(const std::string& ds, const std::string& table, const std::string& col);
  /// A run's series in its colour; the desired signal (black, dashed).
  nlohmann::json run_series(const std::string& role, const std::string& col, const std::string& label);
  nlohmann::json reference_series(const std::string& role, const std::string& col, const std::string& label);

  /// A dataset given directly (x values and named columns; null = no value).
  void raw_dataset(const std::string& ds, nlohmann::json t, nlohmann::json columns) {
    datasets_[ds] = {{"t", std::move(t)}, {"columns", std::move(columns)}};
  }
  void add(nlohmann::json fig) { figures_.push_back(std::move(fig)); }
  const nlohmann::json& figures() const { return figures_; }
  const nlohmann::json& datasets() const { return datasets_; }

 private:
  const CsvTable& table_(const std::string& name) const;
  const RunInputs& in_;
  nlohmann::json datasets_ = nlohmann::json::object();
  nlohmann::json figures_ = nlohmann::json::array();
};

/// A panel of a figure; the ±u_max lines of a torque panel.
nlohmann::json panel(const std::string& id, const std::string& title, const std::string& ylabel, nlohmann::json series,
                     nlohmann::json hlines = nlohmann::json::array());
nlohmann::json limits(double u);

/// The paper's figures from reproduce's runs (by role: s1_facm, s1_ndi, s2_fdoacm, ...).
void tracking_figure(Figures& F, const std::string& id, const std::string& title, const std::string& paper,
                     const std::string& caption, const std::vector<std::string>& roles);
void torque_figure(Figures& F, const std::string& id, const std::string& title, const std::string& paper,
                   const std::string& caption, const std::vector<std::string>& roles);
void lambda_figure(Figures& F, const std::string& id, const std::string& title, const std::string& paper,
                   const std::string& caption, const std::string& role);
void observer_figure(Figures& F, const std::string& id, const std::vector<std::string>& roles);
void fig3_figure(Figures& F, const nlohmann::json& summary);

}  // namespace quadcert::reports
