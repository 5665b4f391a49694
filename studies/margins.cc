#include "studies/margins.h"

#include <fmt/format.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "analysis/attainable_moments.h"
#include "analysis/margin_proof.h"
#include "analysis/saturation_profile.h"
#include "reports/formats/csv_number.h"
#include "reports/formats/resolved_parameters.h"
#include "reports/formats/trajectory_csv.h"

namespace quadcert::studies {

namespace {

nlohmann::json vec(const Vec3d& v) { return {v[0], v[1], v[2]}; }

std::string scan_csv(const analysis::EdgeResult& e) {
  std::string s = "value,metric,pass,phase\n";
  for (const auto& p : e.scan)
    s += fmt::format("{},{},{},scan\n", reports::csv_number(p.value), reports::csv_number(p.eval.metric), p.eval.pass ? 1 : 0);
  for (const auto& p : e.refinement)
    s += fmt::format("{},{},{},refinement\n", reports::csv_number(p.value), reports::csv_number(p.eval.metric), p.eval.pass ? 1 : 0);
  for (const auto& p : e.bisection)
    s += fmt::format("{},{},{},bisection\n", reports::csv_number(p.value), reports::csv_number(p.eval.metric), p.eval.pass ? 1 : 0);
  return s;
}

/// The proved side of one margin's bracket (analysis/margin_proof.h), or null without it.
nlohmann::json proved_json(const std::optional<analysis::ProvedEdge>& p) {
  if (!p) return nullptr;
  nlohmann::json proofs = nlohmann::json::array();
  for (const analysis::MarginProof& q : p->proofs)
    proofs.push_back({{"value", q.value}, {"proved", q.proved}, {"metric", q.metric}, {"why", q.why}, {"wall_s", q.seconds}});
  const bool decided = analysis::decided(p->status);
  return {{"status", std::string(analysis::to_string(p->status))},
          {"message", p->message},
          {"edge", p->edge},
          {"not_proved", p->not_proved},
          {"evidence", decided ? "proved" : "undecided"},
          {"comparable", p->comparable},
          {"class_note", p->class_note},
          {"tubes", proofs},
          {"wall_s", p->seconds}};
}

nlohmann::json spec_json(const analysis::MarginSpec& s) {
  return {{"error", s.error_enabled},       {"error_bound", s.error_bound}, {"error_after", s.error_after},
          {"settle", s.settle_enabled},     {"settle_band", s.settle_band}, {"settle_by", s.settle_by},
          {"divergence_bound", s.divergence_bound}, {"max_steps", s.max_steps}};
}

}  // namespace

MarginsResult run_margins(const config::Config& cfg, const config::MarginsConfig& mc) {
  MarginsResult out;
  const config::RunSpec& run = cfg.run(mc.controller);
  const controllers::ClosedLoopParams loop = cfg.loop_for(run);
  const controllers::SimulationParams sim = cfg.simulation_for(run);

  const auto t0 = std::chrono::steady_clock::now();
  const analysis::SaturationRun sat = analysis::saturation_profile(loop, sim);
  const analysis::MarginsResult mr = analysis::compute_margins(loop, sim, mc.params);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json j;
  j["config"] = cfg.path;
  j["config_sha256"] = cfg.sha256;
  j.update(reports::provenance_json(cfg));  // resolved parameters, revision, defaults, warnings
  j["run"] = std::string(controllers::to_string(run.controller));
  j["spec"] = spec_json(mr.spec);
  j["nominal"] = {{"pass", mr.nominal.pass}, {"metric", mr.nominal.metric}, {"why", mr.nominal.why}};
  j["simulations"] = mr.simulations;
  j["wall_s"] = wall;
  j["evidence"] = "simulated";
  nlohmann::json sj = nlohmann::json::array();
  for (int c = 0; c < 3; ++c) {
    const auto& s = sat.profile.channel[static_cast<std::size_t>(c)];
    sj.push_back({{"channel", c}, {"peak_u_ratio", s.peak_u_ratio}, {"time_saturated", s.time_saturated},
                  {"episodes", s.episodes}, {"longest_episode", s.longest_episode}, {"first_entry", s.first_entry},
                  {"time_to_leave", s.time_to_leave}, {"saturated_at_end", s.saturated_at_end},
                  {"peak_lambda1", s.peak_lambda1}, {"peak_lambda2", s.peak_lambda2}});
  }
  j["saturation_profile"] = {{"ok", sat.ok}, {"message", sat.message}, {"steps", sat.profile.samples}, {"channels", sj}};
  nlohmann::json mj = nlohmann::json::array();
  controllers::SimulationParams edge_sim = sim;
  for (const auto& m : mr.margins) {
    const auto& e = m.edge;
    const std::string name(analysis::to_string(m.kind));
    nlohmann::json scan = nlohmann::json::array();
    for (const auto& p : e.scan) scan.push_back({p.value, p.eval.metric, p.eval.pass});
    mj.push_back({{"id", "M." + name},
                  {"margin", name},
                  {"unit", std::string(analysis::margin_unit(m.kind))},
                  {"description", std::string(analysis::margin_description(m.kind))},
                  {"status", std::string(analysis::to_string(e.status))},
                  {"message", e.message},
                  {"value", e.value},
                  {"bracket", {e.passing, e.failing}},
                  {"tolerance", e.tolerance},
                  {"simulations", e.evaluations},
                  {"passes_again", e.passes_again},
                  // the first-failure search (analysis/bisection.h step 3): grid step, points, guard
                  {"refinement", {{"resolution", e.resolution}, {"near", mc.params.refine_near},
                                  {"simulations", e.refinement.size()}, {"truncated", e.refinement_truncated}}},
                  {"evidence", "simulated"},
                  {"proved", proved_json(m.proved)},
                  {"scan_csv", "scans/" + name + ".csv"},
                  {"edge_trajectory_csv", "edges/" + name + ".csv"},
                  {"rerun", "analysis::apply_margin(loop, " + name + ", bracket[0])"}});
    out.files.emplace("scans/" + name + ".csv", scan_csv(e));
    const auto edge = controllers::simulate(m.at_passing, edge_sim);
    out.files.emplace("edges/" + name + ".csv", reports::trajectory_csv(edge.records, 10));
  }
  j["margins"] = mj;
  if (mc.motors) {
    const analysis::AttainableSet a = analysis::attainable_moments(*mc.motors, loop.plant.u_max);
    const auto nominal = controllers::simulate(loop, sim);
    const analysis::TorqueDistance td = analysis::torque_distance(a, nominal.records);
    nlohmann::json verts = nlohmann::json::array();
    for (const auto& v : a.vertices) verts.push_back(vec(v));
    j["motors"] = {{"mixer", mc.motors->mixer},
                   {"source", mc.motors->source},
                   {"hover_thrust", a.hover_thrust},
                   {"volume", a.volume},
                   {"vertices", verts},
                   {"box_scale", a.box_scale},
                   {"box_producible", a.box_scale >= 1.0},
                   {"cube_half_side", a.cube_half_side},
                   {"axis_reach", vec(a.axis_reach)},
                   {"min_torque_distance", td.min_distance},
                   {"time_of_min", td.time_of_min},
                   {"time_outside", td.time_outside}};
    // u1_*: the commanded (saturated) torque whose distance this is, for the report's projections
    std::string csv = "t,distance,u1_p,u1_q,u1_r\n";
    for (std::size_t i = 0; i < td.t.size(); ++i) {
      const Vec3d& u1 = nominal.records[i].u1;
      csv += fmt::format("{},{},{},{},{}\n", reports::csv_number(td.t[i]), reports::csv_number(td.distance[i]), reports::csv_number(u1[0]),
                         reports::csv_number(u1[1]), reports::csv_number(u1[2]));
    }
    out.files.emplace("torque_distance.csv", csv);
  }
  out.files.emplace("margins.json", j.dump(2) + "\n");
  for (const auto& m : mr.margins) {
    out.summary += fmt::format("margins: {:<17} {:<13} {:.6g} {}", analysis::to_string(m.kind),
                               analysis::to_string(m.edge.status), m.edge.value, analysis::margin_unit(m.kind));
    if (m.proved) out.summary += "  " + analysis::bracket_text(m.kind, m.edge, *m.proved);
    out.summary += "\n";
  }
  out.wall_s = wall;
  out.result = mr;
  return out;
}

}  // namespace quadcert::studies
