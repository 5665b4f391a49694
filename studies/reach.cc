#include "studies/reach.h"

#include <cmath>
#include <fmt/format.h>

#include "controllers/simulation.h"
#include "reports/formats/csv_number.h"
#include "reports/formats/resolved_parameters.h"

namespace quadcert::studies {

namespace {
using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json interval(const analysis::Interval& a) { return json::array({number(a.lo), number(a.hi)}); }
json vec3(const Vec3d& v) { return json::array({v[0], v[1], v[2]}); }

/// t, x1 − x1d, u/u_max, d − d̂ per axis of recorded samples.
std::string trajectory_csv(const std::vector<controllers::Record>& records, const Vec3d& u_max) {
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "t,err_roll,err_pitch,err_yaw,u_ratio_roll,u_ratio_pitch,u_ratio_yaw,"
                                        "obs_err_roll,obs_err_pitch,obs_err_yaw\n");
  for (const controllers::Record& r : records) {
    reports::append_csv_number(b, r.t);
    for (int j = 0; j < 3; ++j) b.push_back(','), reports::append_csv_number(b, r.x1[j] - r.x1d[j]);
    for (int j = 0; j < 3; ++j) b.push_back(','), reports::append_csv_number(b, r.u[j] / u_max[j]);
    for (int j = 0; j < 3; ++j) b.push_back(','), reports::append_csv_number(b, r.d[j] - r.dhat[j]);
    b.push_back('\n');
  }
  return fmt::to_string(b);
}
}  // namespace

namespace {
/// What the observer's bound rests on (reach.json's observer_tube / observer_levels /
/// observer_cells), for one segment.
json observer_json(const analysis::ObserverErrorBound* bound) {
  json out = json::object();
  if (const auto* tb = dynamic_cast<const analysis::ObserverTubeBound*>(bound)) {
    json ob = json::array();
    for (const analysis::ReachResult& t : tb->tubes())
      ob.push_back({{"status", analysis::to_string(t.status)}, {"message", t.message}, {"t_reached", t.t_reached}});
    out["observer_tube"] = ob;
  } else {
    const analysis::ObserverLevelBound* lb = dynamic_cast<const analysis::ObserverLevelBound*>(bound);
    const auto* cb = dynamic_cast<const analysis::ObserverCellBound*>(bound);
    if (cb) lb = &cb->levels();
    if (lb) {
      json ob = json::array();
      for (const analysis::ObserverLevelChannel& c : lb->channels())
        ob.push_back({{"proved", c.proved}, {"message", c.message}, {"P11", c.P11}, {"V0", c.V0},
                      {"c_res", c.proved ? json(c.levels.c_res) : json(nullptr)}, {"t", c.t}, {"z2_bound", c.z2}});
      out["observer_levels"] = ob;
    }
    if (cb) {
      json ob = json::array();
      for (const analysis::ObserverCellChannel& c : cb->cells()) {
        const bool run = std::isfinite(c.from);
        ob.push_back({{"message", c.message}, {"from", run ? json(c.from) : json(nullptr)},
                      {"tail_from", run ? json(c.tail_from) : json(nullptr)},
                      {"tail", run ? json::array({c.tail.lo, c.tail.hi}) : json(nullptr)},
                      {"grids", c.grids}, {"periods", c.periods}, {"cell_tubes", c.cell_tubes}});
      }
      out["observer_cells"] = ob;
    }
  }
  return out;
}
}  // namespace

ReachResult run_reach(const config::Config& cfg, const config::ReachConfig& rc) {
  const config::RunSpec& run = cfg.run(rc.run);
  const controllers::ClosedLoopParams loop = cfg.loop_for(run);
  ReachResult o;
  o.run = run.label;
  // The run actually studied (`quadcert reach --run` may name another than reach.run): its own
  // simulation settings for the check of its run against the tube.
  analysis::ReachStudyParams study = rc.study;
  study.own_run = cfg.simulation_for(run);
  o.study = analysis::reach_study(loop, study);
  const analysis::ReachStudyResult& st = o.study;
  const analysis::ReachStudyParams& p = rc.study;
  json& j = o.json;
  j["config"] = cfg.path;
  j["config_sha256"] = cfg.sha256;
  j.update(reports::provenance_json(cfg));
  j["name"] = cfg.name;
  j["title"] = cfg.title;
  j["run"] = run.label;
  j["controller"] = controllers::to_string(loop.controller);
  j["dhat"] = controllers::to_string(loop.dhat);
  j["status"] = std::string(analysis::to_string(st.status));
  j["message"] = st.message;
  j["evidence"] = "proved rows rest on a validated tube (outward rounding; docs/proofs/reach.md); undecided rows prove nothing";
  j["settings"] = {{"t0", p.t0},
                   {"horizon", p.horizon},
                   {"step", p.step},
                   {"observer_step", p.observer_step},
                   {"record_every", p.record_every},
                   {"time_limit", p.time_limit},
                   {"band", vec3(p.band)},
                   {"settle_by", p.settle_by},
                   {"theta_max", p.theta_max},
                   {"class", {{"D", vec3(p.disturbance.D)}, {"L", vec3(p.disturbance.L)},
                              {"steps", {{"times", p.disturbance.step_times}, {"height", vec3(p.disturbance.step_height)}}},
                              {"from_file", rc.class_from_file}}},
                   {"start", {{"attitude", vec3(p.start_attitude)}, {"rates", vec3(p.start_rates)}}}};
  json rows = json::array();
  for (const analysis::ReachRow& r : st.rows)
    rows.push_back({{"id", r.id}, {"claim", r.claim}, {"evidence", std::string(analysis::to_string(r.evidence))}, {"holds", r.holds}, {"value", number(r.value)},
                    {"limit", number(r.limit)}, {"note", r.note}, {"attack", number(r.attack)},
                    {"ratio_to_attack", number(r.ratio_to_attack)}});
  j["rows"] = rows;
  j["attack"] = {{"message", st.attack_message}, {"peak_error", number(st.attack_objective)},
                 {"contradiction", st.contradiction},
                 {"meaning", "the worst-case search's confirmed trajectory in the same class: a lower bound on each row's true worst "
                             "case; [attack, value] brackets it"}};
  j["tube"] = {{"status", analysis::to_string(st.tube.status)},
               {"message", st.tube.message},
               {"t_reached", st.tube.t_reached},
               {"failed_state", st.tube.failed_component >= 0 ? json(st.state_names[static_cast<std::size_t>(st.tube.failed_component)]) : json(nullptr)},
               {"substeps", st.tube.substeps},
               {"field_evaluations", st.tube.field_evaluations},
               {"states", st.state_names}};
  if (const auto* sb = dynamic_cast<const analysis::SteppedObserverBound*>(st.observer.get())) {
    // one bound per stretch between declared steps (reach.md §11); the first one's keys as without steps
    j.update(observer_json(sb->segments().front().get()));
    json segs = json::array();
    for (std::size_t k = 0; k < sb->segments().size(); ++k) {
      json o = observer_json(sb->segments()[k].get());
      o["from"] = sb->from()[k];
      segs.push_back(o);
    }
    j["observer_segments"] = segs;
  } else {
    j.update(observer_json(st.observer.get()));
  }
  j["seconds"] = st.seconds;
  // The steps, as columns.
  json steps = {{"t_lo", json::array()}, {"t_hi", json::array()}};
  for (const std::string& n : st.state_names) steps[n] = json::array();
  static const char* const kDerived[] = {"attitude_error", "torque_ratio", "observer_error"};
  static const char* const kAxis[] = {"roll", "pitch", "yaw"};
  for (const char* d : kDerived)
    for (const char* a : kAxis) steps[fmt::format("{}_{}", d, a)] = json::array();
  steps["theta"] = json::array();
  fmt::memory_buffer csv;
  fmt::format_to(std::back_inserter(csv), "t_lo,t_hi");
  for (const std::string& n : st.state_names) fmt::format_to(std::back_inserter(csv), ",{0}_lo,{0}_hi", n);
  for (const char* d : kDerived)
    for (const char* a : kAxis) fmt::format_to(std::back_inserter(csv), ",{0}_{1}_lo,{0}_{1}_hi", d, a);
  fmt::format_to(std::back_inserter(csv), ",theta_lo,theta_hi\n");
  for (std::size_t k = 0; k < st.tube.steps.size() && k < st.bands.size(); ++k) {
    const analysis::ReachStep& s = st.tube.steps[k];
    const analysis::ReachBand& b = st.bands[k];
    steps["t_lo"].push_back(s.t_lo);
    steps["t_hi"].push_back(s.t_hi);
    reports::append_csv_number(csv, s.t_lo);
    csv.push_back(',');
    reports::append_csv_number(csv, s.t_hi);
    auto cell = [&](const analysis::Interval& a) {
      csv.push_back(',');
      reports::append_csv_number(csv, a.lo);
      csv.push_back(',');
      reports::append_csv_number(csv, a.hi);
    };
    for (std::size_t i = 0; i < st.state_names.size(); ++i) {
      steps[st.state_names[i]].push_back(interval(s.over[i]));
      cell(s.over[i]);
    }
    const std::array<const std::array<analysis::Interval, 3>*, 3> derived{&b.attitude_error, &b.torque_ratio, &b.observer_error};
    for (int d = 0; d < 3; ++d)
      for (int a = 0; a < 3; ++a) {
        steps[fmt::format("{}_{}", kDerived[d], kAxis[a])].push_back(interval((*derived[static_cast<std::size_t>(d)])[static_cast<std::size_t>(a)]));
        cell((*derived[static_cast<std::size_t>(d)])[static_cast<std::size_t>(a)]);
      }
    steps["theta"].push_back(interval(b.pitch));
    cell(b.pitch);
    csv.push_back('\n');
  }
  j["steps"] = steps;
  o.csv = fmt::to_string(csv);
  // The trajectories drawn against the tube: the attack (a member of the class) and the file's
  // own run (its own disturbance, which may lie outside the class: reach.json says).
  if (!st.attack_run.empty()) o.attack_csv = trajectory_csv(st.attack_run, loop.plant.u_max);
  // The file's own run (reach_study checked it against the tube: ReachStudyParams::own_run).
  const analysis::ReachOwnRun& own = st.own_run;
  o.run_csv = trajectory_csv(own.records, loop.plant.u_max);
  j["trajectories"] = {{"attack", o.attack_csv.empty() ? json(nullptr) : json("reach_attack.csv")},
                       {"run", "reach_run.csv"},
                       {"run_ok", own.ok},
                       {"run_disturbance", std::string(model::to_string(loop.disturbance.kind))},
                       {"run_disturbance_in_class", own.member},
                       {"run_disturbance_note", own.member_note},
                       {"run_checked_inside", own.checked},
                       {"run_not_checked", own.not_checked},
                       {"run_allowance", own.allowance},
                       {"run_outside_records", own.outside},
                       {"run_first_outside", std::isfinite(own.first_outside) ? json(own.first_outside) : json(nullptr)}};
  if (own.outside > 0) o.warnings.push_back(st.message);
  return o;
}

}  // namespace quadcert::studies
