#include "reports/html/figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "common/errors.h"
#include "reports/html/section.h"

namespace quadcert::reports {

using nlohmann::json;

/// Colours per run role (the same controller keeps its colour across figures).
const char* colour_of(const std::string& role) {
  if (role == "s1_facm" || role == "s2_fdoacm") return "#1f6fd1";
  if (role == "s1_ndi") return "#e4572e";
  if (role == "s2_facm") return "#d79b00";
  if (role == "s2_ccfntsm") return "#2a9d5c";
  return "#7b3fb5";
}

const json& Figures::run(const std::string& role) const {
  for (const auto& r : in_.summary["runs"])
    if (r["role"] == role) return r;
  throw InputError("summary.json.runs", role, "no run with this role (the report needs it for its figures)");
}

std::string Figures::label(const std::string& role) const { return run(role)["label"].get<std::string>(); }

double Figures::u_max(const std::string& role, int j) const {
  const auto& u = run(role)["u_max"][static_cast<std::size_t>(j)];
  if (!u.is_number()) throw InputError("summary.json.runs[" + role + "].u_max", u.dump(), "must be a number");
  return u.get<double>();
}

json Figures::ref(const std::string& ds, const std::string& table, const std::string& col) {
  json& d = datasets_[ds];
  const CsvTable& t = table_(table);
  if (!d.contains("t")) {
    d["t"] = plot_column(t.column("t"));
    d["columns"] = json::object();
  }
  if (!d["columns"].contains(col)) {
    std::vector<double> v;
    if (col.rfind("err_", 0) == 0) {
      const std::string a = col.substr(4);
      const auto& x = t.column(a);
      const auto& xd = t.column(a + "_d");
      v.resize(x.size());
      for (std::size_t i = 0; i < v.size(); ++i) v[i] = x[i] - xd[i];
    } else if (col.rfind("rate_", 0) == 0) {
      // Difference quotient of a piecewise-linear signal: its slope on [t_i, t_i+1], held
      // at t_i (the last sample repeats the last slope); drawn as a step.
      const auto& x = t.column(col.substr(5));
      const auto& tt = t.column("t");
      v.assign(x.size(), 0.0);
      for (std::size_t i = 0; i + 1 < v.size(); ++i)
        v[i] = tt[i + 1] > tt[i] ? (x[i + 1] - x[i]) / (tt[i + 1] - tt[i]) : (i > 0 ? v[i - 1] : 0.0);
      if (v.size() >= 2) v.back() = v[v.size() - 2];
    } else if (const auto dash = col.find("-"); dash != std::string::npos) {
      const auto& a = t.column(col.substr(0, dash));
      const auto& b = t.column(col.substr(dash + 1));
      v.resize(a.size());
      for (std::size_t i = 0; i < v.size(); ++i) v[i] = a[i] - b[i];
    } else {
      v = t.column(col);
    }
    d["columns"][col] = plot_column(v);
  }
  return {{"ds", ds}, {"col", col}};
}

json Figures::run_series(const std::string& role, const std::string& col, const std::string& label) {
  json s = ref(role, run(role)["csv"].get<std::string>(), col);
  s["label"] = label;
  s["color"] = colour_of(role);
  // CCFNTSM and FDOACM nearly coincide in Scenario 2: dashes keep both visible.
  if (role == "s2_ccfntsm") s["dash"] = {7, 3};
  return s;
}

json Figures::reference_series(const std::string& role, const std::string& col, const std::string& label) {
  json s = ref(role, run(role)["csv"].get<std::string>(), col);
  s["label"] = label;
  s["color"] = "#222";
  s["dash"] = {5, 4};
  s["width"] = 1.2;
  return s;
}

const CsvTable& Figures::table_(const std::string& name) const {
  if (name == "worst_disturbance.csv" && in_.worst_disturbance) return *in_.worst_disturbance;
  if (name == "trajectory.csv" && in_.worst_trajectory) return *in_.worst_trajectory;
  const auto it = in_.tables.find(name);
  if (it == in_.tables.end()) throw InputError(name, "", "missing from the run directory");
  return it->second;
}

json panel(const std::string& id, const std::string& title, const std::string& ylabel, json series,
           json hlines) {
  return {{"id", id}, {"title", title}, {"ylabel", ylabel}, {"series", std::move(series)}, {"hlines", std::move(hlines)}};
}

json limits(double u) {
  return json::array({{{"y", u}, {"label", "+u_max"}, {"color", "#999"}}, {{"y", -u}, {"label", "−u_max"}, {"color", "#999"}}});
}

void tracking_figure(Figures& F, const std::string& id, const std::string& title, const std::string& paper,
                     const std::string& caption, const std::vector<std::string>& roles) {
  json panels = json::array();
  for (int j = 0; j < 3; ++j) {
    json att = json::array({F.reference_series(roles[0], std::string(kAngleCol[j]) + "_d", "desired")});
    json err = json::array();
    for (const auto& r : roles) {
      att.push_back(F.run_series(r, kAngleCol[j], F.label(r)));
      err.push_back(F.run_series(r, std::string("err_") + kAngleCol[j], F.label(r)));
    }
    panels.push_back(panel(fmt::format("{}_{}_att", id, kAngleCol[j]), fmt::format("{} angle {}", kChannelName[j], kAngleCol[j]),
                           fmt::format("{} (rad)", kAngleCol[j]), att));
    panels.push_back(panel(fmt::format("{}_{}_err", id, kAngleCol[j]),
                           fmt::format("{} tracking error {} − {}_d", kChannelName[j], kAngleCol[j], kAngleCol[j]),
                           "error (rad)", err));
  }
  F.add({{"id", id}, {"title", title}, {"paper", paper}, {"caption", caption}, {"columns", 2}, {"panels", panels}});
}

void torque_figure(Figures& F, const std::string& id, const std::string& title, const std::string& paper,
                   const std::string& caption, const std::vector<std::string>& roles) {
  json panels = json::array();
  for (int j = 0; j < 3; ++j) {
    json s = json::array();
    for (const auto& r : roles) s.push_back(F.run_series(r, std::string("u1_") + kRateCol[j], F.label(r)));
    panels.push_back(panel(fmt::format("{}_{}", id, kRateCol[j]), fmt::format("{} torque u1_{} (applied)", kChannelName[j], kRateCol[j]),
                           "torque (N·m)", s, limits(F.u_max(roles[0], j))));
  }
  F.add({{"id", id}, {"title", title}, {"paper", paper}, {"caption", caption}, {"columns", 3}, {"panels", panels}});
}

void lambda_figure(Figures& F, const std::string& id, const std::string& title, const std::string& paper,
                   const std::string& caption, const std::string& role) {
  const char* colours[3] = {"#1f6fd1", "#e4572e", "#2a9d5c"};
  json l1 = json::array(), l2 = json::array();
  for (int j = 0; j < 3; ++j) {
    json a = F.ref(role, F.run(role)["csv"].get<std::string>(), std::string("lambda1_") + kAngleCol[j]);
    a["label"] = fmt::format("λ1,{}", kAngleCol[j]);
    a["color"] = colours[j];
    l1.push_back(a);
    json b = F.ref(role, F.run(role)["csv"].get<std::string>(), std::string("lambda2_") + kRateCol[j]);
    b["label"] = fmt::format("λ2,{}", kRateCol[j]);
    b["color"] = colours[j];
    l2.push_back(b);
  }
  json panels = json::array({panel(id + "_l1", F.label(role) + ": λ1", "λ1 (rad)", l1),
                             panel(id + "_l2", F.label(role) + ": λ2", "λ2 (rad/s)", l2)});
  // Say so when nothing saturated: a flat zero line is the result, not a drawing failure.
  double peak = 0, peak_u = 0;
  for (const char* ch : kRateCol) {
    const json& m = F.run(role)["metrics"].value(ch, json::object());
    for (const char* k : {"peak_lambda1", "peak_lambda2"})
      if (m.contains(k) && m[k].is_number()) peak = std::max(peak, m[k].get<double>());
    if (m.contains("peak_u_ratio") && m["peak_u_ratio"].is_number()) peak_u = std::max(peak_u, m["peak_u_ratio"].get<double>());
  }
  std::string cap = caption;
  if (peak == 0)
    cap += fmt::format(" In this run every λ stays exactly 0: no torque reaches its limit (largest |u|/u_max = {}), so the "
                       "auxiliary system is never driven.",
                       cell_number(peak_u, 3));
  F.add({{"id", id}, {"title", title}, {"paper", paper}, {"caption", cap}, {"columns", 2}, {"panels", panels}});
}

void observer_figure(Figures& F, const std::string& id, const std::vector<std::string>& roles) {
  json panels = json::array();
  for (int j = 0; j < 3; ++j) {
    json s = json::array();
    json d = F.ref(roles[0], F.run(roles[0])["csv"].get<std::string>(), std::string("d_") + kRateCol[j]);
    d["label"] = "true d";
    d["color"] = "#222";
    d["width"] = 2.2;
    s.push_back(d);
    for (const auto& r : roles) s.push_back(F.run_series(r, std::string("dhat_obs_") + kRateCol[j], F.label(r) + " estimate"));
    panels.push_back(panel(fmt::format("{}_{}", id, kRateCol[j]), fmt::format("{} disturbance d_{} and estimates", kChannelName[j], kRateCol[j]),
                           "rad/s²", s));
  }
  F.add({{"id", id},
         {"title", "Disturbance and its estimates (Scenario 2)"},
         {"paper", "Fig. 9"},
         {"caption",
          "Table 1 disturbance and the observers' estimates d̂: the FDO (30)–(31) of FDOACM and the super-twisting "
          "observer of the CCFNTSM baseline [46] (reconstructed, MODEL.md §6). Drag over the first 0.3 s to see the "
          "start, or around t = 2 s and 6 s for the steps."},
         {"columns", 3},
         {"panels", panels}});
}

void fig3_figure(Figures& F, const json& summary) {
  const std::string csv = summary["fig3"]["csv"].get<std::string>();
  auto s = [&](const std::string& col, const std::string& label, const char* colour, double width) {
    json r = F.ref("fig3", csv, col);
    r["label"] = label;
    r["color"] = colour;
    r["width"] = width;
    return r;
  };
  json est = json::array({s("d", "true d(t)", "#222", 2.2), s("dhat_fdo", "FDO (46)", "#1f6fd1", 1.5),
                          s("dhat_hom", "homogeneous observer [31] (47)", "#e4572e", 1.5)});
  json err = json::array({s("dhat_fdo-d", "FDO (46) error", "#1f6fd1", 1.5),
                          s("dhat_hom-d", "[31] error", "#e4572e", 1.5)});
  F.add({{"id", "fig3"},
         {"title", "Observer comparison on the scalar plant ẋ = −x + d(t)"},
         {"paper", "Fig. 3"},
         {"caption",
          "The FDO (46) against the homogeneous observer of [31] (47, reconstructed), both observing Example 1 of "
          "[31] with d(t) = 2 sin t + cos 2t (MODEL.md §6)."},
         {"columns", 2},
         {"panels", json::array({panel("fig3_est", "d and its estimates", "rad/s²", est),
                                 panel("fig3_err", "estimation error d̂ − d", "rad/s²", err)})}});
}

}  // namespace quadcert::reports
