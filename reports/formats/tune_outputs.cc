#include "reports/formats/tune_outputs.h"

#include "common/errors.h"
#include "reports/formats/csv_number.h"
#include "reports/formats/csv_table.h"
#include "reports/formats/tune_json.h"

namespace quadcert::reports {
namespace {

std::string trajectory_csv(const TuneTrajectory& t) {
  std::string s = "t,e_p,e_q,e_r,u_p,u_q,u_r\n";
  for (std::size_t i = 0; i < t.t.size(); ++i) {
    s += csv_number(t.t[i]);
    for (const auto* col : {&t.error, &t.u})
      for (const auto& c : *col) s += "," + csv_number(c[i]);
    s += "\n";
  }
  return s;
}

}  // namespace

void stage_tune_outputs(OutputDir& dir, const analysis::TuneResult& result, const TuneTrajectories& trajectories) {
  nlohmann::json j = tune_json(result);
  j["trajectories"] = {{"run", trajectories.run},
                       {"u_max", trajectories.u_max},
                       {"before", "tune_before.csv"},
                       {"after", trajectories.after.t.empty() ? nlohmann::json(nullptr) : nlohmann::json("tune_after.csv")}};
  dir.write("tune.json", j.dump(2) + "\n");
  dir.write("tune_before.csv", trajectory_csv(trajectories.before));
  if (!trajectories.after.t.empty()) dir.write("tune_after.csv", trajectory_csv(trajectories.after));
  if (result.status == analysis::TuneResult::Status::kTuned) dir.write("tuned.yaml", result.tuned_yaml);
}

TuneTrajectories read_tune_trajectories(const nlohmann::json& tune, const std::function<std::string(const std::string&)>& text_of) {
  TuneTrajectories t;
  if (!tune.contains("trajectories") || !tune["trajectories"].is_object())
    throw InputError("tune.json.trajectories", "", "missing or not an object");
  const auto& tj = tune["trajectories"];
  try {
    t.run = tj.at("run").get<std::string>();
    t.u_max = tj.at("u_max").get<std::array<double, 3>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError("tune.json.trajectories", "", std::string("run/u_max: ") + e.what());
  }
  auto load = [&](const char* key, TuneTrajectory& out) {
    if (!tj.contains(key) || tj[key].is_null()) return;
    if (!tj[key].is_string()) throw InputError(std::string("tune.json.trajectories.") + key, "", "must be a file name");
    const std::string name = tj[key].get<std::string>();
    const CsvTable c = CsvTable::parse(text_of(name), name);
    out.t = c.column("t");
    const char* e[3] = {"e_p", "e_q", "e_r"};
    const char* u[3] = {"u_p", "u_q", "u_r"};
    for (int k = 0; k < 3; ++k) {
      out.error[static_cast<std::size_t>(k)] = c.column(e[k]);
      out.u[static_cast<std::size_t>(k)] = c.column(u[k]);
    }
  };
  load("before", t.before);
  load("after", t.after);
  return t;
}

}  // namespace quadcert::reports
