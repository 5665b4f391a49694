#include "studies/roa.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "reports/formats/csv_number.h"
#include "reports/formats/resolved_parameters.h"

namespace quadcert::studies {
namespace {

using namespace analysis::roa;
using nlohmann::json;

json counts_json(const SampledResult& r) {
  json c;
  for (int k = 0; k < kOutcomeCount; ++k) c[std::string(to_string(static_cast<Outcome>(k)))] = r.counts[static_cast<std::size_t>(k)];
  return c;
}

json hull2_json(const Hull2& h) {
  return {{"method", "CGAL convex hull and Alpha_shape_2 (REGULARIZED) of the converged points"},
          {"points", h.points},
          {"convex_area", h.convex_area},
          {"alpha", h.alpha},
          {"alpha_rule", h.alpha_optimal ? "2 x CGAL find_optimal_alpha(1)" : "given (roa.alpha)"},
          {"alpha_optimal", h.alpha_opt},
          {"alpha_area", h.alpha_area},
          {"alpha_components", h.alpha_components},
          {"nonconverged_inside_convex", h.outside_in_convex},
          {"nonconverged_inside_alpha", h.outside_in_alpha},
          {"convex_hull_vertices", h.convex_hull},
          {"alpha_boundary_edges", h.alpha_boundary},
          {"outline_note", "slice coordinates (x, y): convex_hull_vertices a counter-clockwise polygon, alpha_boundary_edges "
                           "segments [x0, y0, x1, y1]"},
          {"message", h.message}};
}

std::string samples_csv(const SampledResult& box) {
  std::string csv = "e_phi,e_theta,e_psi,p,q,r,class,t_converge\n";
  for (std::size_t i = 0; i < box.outcome.size(); ++i) {
    for (int j = 0; j < 6; ++j) csv += reports::csv_number(box.points[i * 6 + static_cast<std::size_t>(j)]) + ",";
    csv += fmt::format("{},{}\n", to_string(box.outcome[i]),
                       std::isnan(box.t_converge[i]) ? std::string() : reports::csv_number(box.t_converge[i]));
  }
  return csv;
}

std::string cells_csv(const SliceStudy& s) {
  const CellMapResult& cm = s.cells;
  const double hx = (s.slice.hi[0] - s.slice.lo[0]) / cm.nx, hy = (s.slice.hi[1] - s.slice.lo[1]) / cm.ny;
  std::string cells = "ix,iy,x,y,target,scm_basin" + std::string(cm.has_gcm ? ",gcm_capture" : "") + "\n";
  for (int iy = 0; iy < cm.ny; ++iy)
    for (int ix = 0; ix < cm.nx; ++ix) {
      const int c = ix + cm.nx * iy;
      cells += fmt::format("{},{},{},{},{},{}", ix, iy, reports::csv_number(s.slice.lo[0] + (ix + 0.5) * hx), reports::csv_number(s.slice.lo[1] + (iy + 0.5) * hy),
                           static_cast<int>(cm.target[static_cast<std::size_t>(c)]),
                           static_cast<int>(cm.scm.reaches_target[static_cast<std::size_t>(c)]));
      if (cm.has_gcm) cells += "," + reports::csv_number(cm.gcm.capture[static_cast<std::size_t>(c)]);
      cells += "\n";
    }
  return cells;
}

// the slice's samples: outcome as its index in roa.json's outcome_codes
std::string slice_csv(const SampledResult& sr) {
  std::string csv = "x,y,outcome,t_converge\n";
  for (std::size_t i = 0; i < sr.outcome.size(); ++i)
    csv += fmt::format("{},{},{},{}\n", reports::csv_number(sr.points[2 * i]), reports::csv_number(sr.points[2 * i + 1]),
                       static_cast<int>(sr.outcome[i]), std::isnan(sr.t_converge[i]) ? std::string("nan") : reports::csv_number(sr.t_converge[i]));
  return csv;
}

json certified_json(const QuadCertifiedResult& c, const config::RoaConfig& rc) {
  json j = {{"status", c.status == CertifiedStatus::kCertified        ? "certified"
                       : c.status == CertifiedStatus::kSoundnessFailure ? "soundness_failure"
                                                                         : "not_applicable"},
            {"reason", c.reason},
            {"method", "theorem-1 V, sound form (lambda = 0, z = 0): V = sum_j 1/2 e1_j^2 + 1/2 e2_j^2, "
                       "V-dot <= -h1 V - h2 V^v on {V <= c} (docs/proofs/roa_certified.md)"},
            {"wall_seconds", c.wall_seconds}};
  if (c.status == CertifiedStatus::kNotApplicable && c.level == 0) {
    if (c.h1 != 0) j["h1"] = c.h1;
    return j;
  }
  j.update(json{{"level", c.level},
                {"level_attitude", c.level_theta},
                {"level_torque", c.level_torque},
                {"limited_by", c.limited_by},
                {"torque_counterexample", c.counterexample.empty() ? json(nullptr) : json(c.counterexample)},
                {"counterexample_layout", "t, e1 (3), e2 (3), channel (-1: attitude)"},
                {"V_res", c.V_res},
                {"h1", c.h1},
                {"h2", c.h2},
                {"v", c.v},
                {"a", c.a},
                {"theta_max", c.theta_max},
                {"theta_lim", c.theta_lim},
                {"theta_d_max", c.theta_d_max},
                {"settle_level", c.settle_level},
                {"t_settle_bound", c.t_settle},
                {"evidence", std::string(proofs::to_string(c.evidence))},
                {"evidence_note", "sampled: the attitude level is exact given max |theta_d| on a time grid; the torque level is the "
                                  "smallest violation found by a ray search (t, direction) with bisection and a local search - no "
                                  "interval enclosure of the NDI torque exists yet, so nothing here is proved"},
                {"search", {{"directions", rc.certified.directions}, {"times", rc.certified.times},
                            {"radial_steps", rc.certified.radial_steps}, {"refine", rc.certified.refine},
                            {"evaluations", c.evaluations}}},
                {"confirm", {{"runs", c.confirm_runs}, {"counts", json::object()}, {"failures", c.confirm_failures},
                             {"first_failure", c.first_failure.empty() ? json(nullptr) : json(c.first_failure)}}}});
  for (int k = 0; k < kOutcomeCount; ++k)
    j["confirm"]["counts"][std::string(to_string(static_cast<Outcome>(k)))] = c.confirm_counts[static_cast<std::size_t>(k)];
  if (rc.certified.level_factor != 1.0) j["level_factor_for_tests"] = rc.certified.level_factor;
  return j;
}

json certified_inclusion_json(const SliceStudy& s) {
  if (s.certified_mask.empty()) return nullptr;
  return {{"samples_inside_certified", s.certified_inside},
          {"of_which_converged", s.certified_inside_converged},
          {"failed", s.certified_inside_failed},
          {"holds", s.certified_inside_failed == 0}};
}

json mask_json(const SliceStudy& s, const config::RoaConfig& rc) {
  std::string rows;
  for (char m : s.certified_mask) rows += m ? '1' : '0';
  return {{"n", rc.certified_grid},
          {"cells", rows},
          {"note", "{V <= c} at the cell centres of an n x n grid over the slice (x fastest, y from lo), other coordinates at "
                   "the file's initial state"}};
}

/// The slice's proved cells (analysis/roa_proved.h), or null without roa.proved.
json proved_json(const SliceStudy& s) {
  if (!s.proved) return nullptr;
  const ProvedCellsResult& p = *s.proved;
  json cells = json::array();
  for (const ProvedCell& c : p.cells)
    cells.push_back({{"x", {c.lo[0], c.hi[0]}}, {"y", {c.lo[1], c.hi[1]}}, {"verdict", std::string(to_string(c.verdict))},
                     {"why", c.why}});
  return {{"status", std::string(analysis::roa::to_string(p.status))},
          {"message", p.message},
          {"evidence", {{"certified", "proved"}, {"refuted", "simulated"}}},
          {"certified", p.certified},
          {"refuted", p.refuted},
          {"undecided", p.undecided},
          {"sampled_converged", p.sampled_converged},
          {"certified_over_sampled_converged", p.sampled_converged > 0 ? json(p.certified / p.sampled_converged) : json(nullptr)},
          {"tubes", p.tubes},
          {"wall_s", p.seconds},
          {"budget_exhausted", p.budget_exhausted},
          {"comparable", p.comparable},
          {"class_note", p.class_note},
          {"contradictions", p.contradictions},
          {"conflicts", p.conflicts},
          {"converged_in_refuted", p.converged_in_refuted},
          {"cells", cells}};
}

json slice_json(const SliceStudy& s, const config::RoaConfig& rc) {
  const CellMapResult& cm = s.cells;
  return {{"name", s.spec.name},
          {"x", s.spec.x},
          {"y", s.spec.y},
          {"x_range", s.spec.x_range},
          {"y_range", s.spec.y_range},
          {"base", s.slice.base},
          {"sampled",
           {{"samples", s.params.samples}, {"counts", counts_json(s.sampled)}, {"singular_at_start", s.sampled.singular_at_start}, {"area", s.sampled.box_measure},
            {"converged_area", s.sampled.converged_measure}, {"iid_standard_error", s.sampled.iid_standard_error},
            {"wall_seconds", s.sampled.wall_seconds}, {"hulls", hull2_json(s.hulls)}}},
          {"cell_map",
           {{"method", "simple cell mapping (CXSparse: cs_scc attractors, cs_reach basin)"},
            {"nx", cm.nx}, {"ny", cm.ny}, {"tau", rc.cells.tau},
            {"base", s.cell_slice.base},
            {"caveat", "tau-map from t0 of a time-varying loop, off-slice coordinates projected out: an approximation"},
            {"warnings", s.warnings},
            {"target_cells", cm.target_cells}, {"basin_area", cm.scm_basin_area},
            {"components", cm.scm.components}, {"closed_components", cm.scm.closed_components},
            {"other_attractors", cm.scm_other_attractors},
            {"gcm", cm.has_gcm ? json{{"samples_per_cell", rc.cells.gcm_samples}, {"amplitude", rc.cells.gcm_amplitude},
                                      {"capture_area", cm.gcm_capture_area}, {"sure_area", cm.gcm_sure_area}}
                               : json(nullptr)},
            {"message", cm.message}, {"map_seconds", cm.map_seconds}, {"graph_seconds", cm.graph_seconds}}},
          {"inclusion",
           {{"sampled_vs_cell_map_disagreement", s.disagreement},
            {"note", "fraction of the slice's samples whose class differs from the cell-map basin of their cell (the cell map's "
                     "base is zero off the slice, the samples' base is the file's initial state)"},
            {"certified_in_sampled", certified_inclusion_json(s)}}},
          {"certified_mask", s.certified_mask.empty() ? json(nullptr) : mask_json(s, rc)},
          {"proved", proved_json(s)}};
}

}  // namespace

RoaResult run_roa(const config::Config& cfg, const config::RoaConfig& rc, const RoaProgressFn& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  const config::RunSpec& run = cfg.run(rc.controller);
  const controllers::ClosedLoopParams loop = cfg.loop_for(run);
  RoaResult o;
  o.run = run.label;
  o.study = study_quadrotor_roa(loop, rc, progress);
  const QuadrotorRoaStudy& st = o.study;
  const Hull3& h3 = st.attitude_hulls;
  json& j = o.json;
  j["config"] = cfg.path;
  j["config_sha256"] = cfg.sha256;
  j.update(reports::provenance_json(cfg));  // resolved parameters, revision, defaults, warnings
  j["name"] = cfg.name;  // the report's title
  j["title"] = cfg.title;
  j["run"] = run.label;
  j["controller"] = controllers::to_string(loop.controller);
  j["evidence"] = "sampled";
  j["outcome_codes"] = json::array();
  for (int k = 0; k < kOutcomeCount; ++k) j["outcome_codes"].push_back(std::string(to_string(static_cast<Outcome>(k))));
  j["sample_coordinates"] = {"e_phi", "e_theta", "e_psi", "p", "q", "r"};
  j["classification"] = {
      {"converged", fmt::format("max_j |x1_j - x1d_j| < {} rad held for {} s", rc.system.settle_band, rc.box_params.trajectory.dwell)},
      {"diverged", fmt::format("max |x_i| > {} or non-finite", rc.system.divergence_bound)},
      {"singular", fmt::format("cos(theta) < {} (singular_at_start: of those, the start itself is past it, "
                               "outside the Euler chart)", loop.plant.cos_theta_min)},
      {"undecided", fmt::format("horizon {} s reached (or step-control failure)", rc.box_params.trajectory.horizon)}};
  j["integrator"] = {{"method", "dopri5"}, {"rtol", rc.box_params.trajectory.rtol}, {"atol", rc.box_params.trajectory.atol},
                     {"max_step", rc.box_params.trajectory.max_step}};
  j["box"] = {{"lo", rc.lo},
              {"hi", rc.hi},
              {"design", "Sobol (Boost) with a random digital shift"},
              {"samples", rc.box_params.samples},
              {"seed", rc.box_params.seed},
              {"counts", counts_json(st.box)},
              {"singular_at_start", st.box.singular_at_start},  // of counts.singular: starts outside the chart
              {"undecided_note", st.undecided_note},
              {"step_failures", st.box.step_failures},
              {"measure", st.box.box_measure},
              {"converged_measure", st.box.converged_measure},
              {"iid_standard_error", st.box.iid_standard_error},
              {"rhs_evals", st.box.rhs_evals},
              {"wall_seconds", st.box.wall_seconds},
              {"attitude_projection_3d",
               {{"method", "CGAL Delaunay_triangulation_3 / Alpha_shape_3 of the converged points projected on (e_phi, e_theta, e_psi)"},
                {"convex_volume", h3.convex_volume},
                {"alpha", h3.alpha},
                {"alpha_volume", h3.alpha_volume},
                {"alpha_components", h3.alpha_components},
                {"nonconverged_inside_convex", h3.outside_in_convex},
                {"nonconverged_inside_alpha", h3.outside_in_alpha},
                {"note", "a projection of a 6-D set: non-converged points with other rates fall inside it"}}}};
  j["disturbance"] = rc.zero_disturbance ? "zero (roa.disturbance: d = 0 for every estimate)" : "file (the file's d(t))";
  j["certified"] = certified_json(st.certified, rc);
  if (j["certified"].contains("level")) {
    j["certified"]["V_of_file_initial_state"] = st.certified_v_base;
    j["certified"]["box_samples_inside"] = {{"inside", st.certified_box_inside},
                                            {"failed", st.certified_box_failed},
                                            {"holds", st.certified_box_failed == 0}};
    if (st.certified_v_base > st.certified.level)
      j["certified"]["slices_note"] = fmt::format("V at the file's initial state (the slices' base) is {:.4g} > c = {:.4g}: a slice "
                                                  "through it can meet {{V <= c}} only where its two coordinates cancel the others' error",
                                                  st.certified_v_base, st.certified.level);
  }
  json slices = json::array();
  for (const SliceStudy& s : st.slices) {
    slices.push_back(slice_json(s, rc));
    o.cell_csvs["roa_cells_" + s.spec.name + ".csv"] = cells_csv(s);
    o.slice_csvs["roa_slice_" + s.spec.name + ".csv"] = slice_csv(s.sampled);
  }
  j["slices"] = slices;
  o.samples_csv = samples_csv(st.box);
  j["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return o;
}

}  // namespace quadcert::studies
