// `quadcert roa CONFIG [--run NAME] [--samples N] [--out DIR] [--jobs N] [--seed S]` (issue 12):
// region of attraction of one run of the file — sampled (6-D box and named 2-D slices, CGAL hulls)
// and cell mapping per slice, side by side, with the inclusion check cell map vs sampled.
// Writes roa.json, roa_samples.csv, roa_slice_<slice>.csv (x, y, outcome code, t_converge) and
// roa_cells_<slice>.csv atomically (reports/output_dir.h).
//
// The certified inner estimate (analysis/roa_certified.h) is reported as not applicable to this
// loop: its error dynamics are time-varying (sinusoidal reference, d(t)) and the 24-entry state is
// not the 6 sample coordinates, while the estimate needs an autonomous system on its full state.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>

#include "analysis/cell_map.h"
#include "analysis/roa_geometry.h"
#include "analysis/roa_quadrotor.h"
#include "analysis/roa_sampling.h"
#include "apps/cli_flags.h"
#include "apps/commands.h"
#include "configs/config.h"
#include "apps/exit_codes.h"
#include "apps/roa_config.h"
#include "reports/output_dir.h"

namespace quadcert::apps {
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
          {"message", h.message}};
}

void split(const SampledResult& r, int dims, const std::array<int, 3>& axes, std::vector<double>& in, std::vector<double>& out) {
  for (std::size_t i = 0; i < r.outcome.size(); ++i) {
    auto& dst = r.outcome[i] == Outcome::kConverged ? in : out;
    for (int a = 0; a < dims; ++a) dst.push_back(r.points[i * static_cast<std::size_t>(r.dim) + static_cast<std::size_t>(axes[static_cast<std::size_t>(a)])]);
  }
}

}  // namespace

void add_roa(CLI::App& app, CommandResult& result) {
  struct Opts {
    std::string config, run, out = "out/roa";
    int samples = -1, jobs = -1;
    long seed = -1;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("roa", "Region of attraction of a run: sampled (CGAL hulls) and cell mapping, per slice");
  sub->add_option("CONFIG", o->config, "YAML parameter file (its roa: section)")->required();
  sub->add_option("--run", o->run, "run (controller) analysed: ndi, facm, fdoacm or ccfntsm (default: roa.controller, else the first)");
  sub->add_option("--samples", o->samples, "N of the 6-D box design (default: roa.samples)")->check(flags::integer(1, 100000000));
  sub->add_option("--jobs", o->jobs, "worker threads (default: roa.jobs); the result does not depend on it")
      ->check(flags::integer(1, 1024));
  sub->add_option("--seed", o->seed, "seed of the designs (default: roa.seed)")
      ->check(flags::integer(0, std::numeric_limits<long>::max()));
  sub->add_option("--out", o->out, "output directory")->capture_default_str();
  sub->callback([o, &result] {
    const auto wall0 = std::chrono::steady_clock::now();
    const config::Config cfg = config::load_config(o->config);
    config::RoaConfig rc = config::read_roa(cfg);
    if (!o->run.empty()) rc.controller = o->run;
    if (o->samples > 0) rc.box_params.samples = o->samples;
    if (o->jobs > 0) rc.box_params.jobs = rc.cells.jobs = o->jobs;
    if (o->seed >= 0) rc.box_params.seed = rc.cells.seed = static_cast<std::uint64_t>(o->seed);
    const config::RunSpec& run = cfg.run(rc.controller);
    const controllers::ClosedLoopParams loop = cfg.loop_for(run);
    const QuadrotorSystem sys(loop, false, rc.system);  // rejects loop.sampled.enabled
    reports::OutputDir dir(o->out);

    // 6-D box
    std::cerr << fmt::format("roa: {} / {}: {} samples of the 6-D box, {} jobs\n", cfg.name, run.label,
                             rc.box_params.samples, rc.box_params.jobs);
    const SampledResult box = sample_box(sys, rc.lo, rc.hi, rc.box_params);
    std::string csv = "e_phi,e_theta,e_psi,p,q,r,class,t_converge\n";
    for (std::size_t i = 0; i < box.outcome.size(); ++i) {
      for (int j = 0; j < 6; ++j) csv += fmt::format("{:.9g},", box.points[i * 6 + static_cast<std::size_t>(j)]);
      csv += fmt::format("{},{}\n", to_string(box.outcome[i]),
                         std::isnan(box.t_converge[i]) ? std::string() : fmt::format("{:.6g}", box.t_converge[i]));
    }
    dir.write("roa_samples.csv", csv);
    std::vector<double> in3, out3;
    split(box, 3, {0, 1, 2}, in3, out3);
    const Hull3 h3 = hulls_3d(in3, out3, rc.alpha.value_or(0.0));
    json j;
    j["config"] = cfg.path;
    j["config_sha256"] = cfg.sha256;
    j["name"] = cfg.name;    // the report's title
    j["title"] = cfg.title;
    j["run"] = run.label;
    j["controller"] = controllers::to_string(loop.controller);
    j["outcome_codes"] = json::array();
    for (int k = 0; k < kOutcomeCount; ++k) j["outcome_codes"].push_back(std::string(to_string(static_cast<Outcome>(k))));
    j["sample_coordinates"] = {"e_phi", "e_theta", "e_psi", "p", "q", "r"};
    j["classification"] = {
        {"converged", fmt::format("max_j |x1_j - x1d_j| < {} rad held for {} s", rc.system.settle_band, rc.box_params.trajectory.dwell)},
        {"diverged", fmt::format("max |x_i| > {} or non-finite", rc.system.divergence_bound)},
        {"singular", fmt::format("cos(theta) < {}", loop.plant.cos_theta_min)},
        {"undecided", fmt::format("horizon {} s reached (or step-control failure)", rc.box_params.trajectory.horizon)}};
    j["integrator"] = {{"method", "dopri5"}, {"rtol", rc.box_params.trajectory.rtol}, {"atol", rc.box_params.trajectory.atol},
                       {"max_step", rc.box_params.trajectory.max_step}};
    j["box"] = {{"lo", rc.lo},
                {"hi", rc.hi},
                {"design", "Sobol (Boost) with a random digital shift"},
                {"samples", rc.box_params.samples},
                {"seed", rc.box_params.seed},
                {"counts", counts_json(box)},
                {"step_failures", box.step_failures},
                {"measure", box.box_measure},
                {"converged_measure", box.converged_measure},
                {"iid_standard_error", box.iid_standard_error},
                {"rhs_evals", box.rhs_evals},
                {"wall_seconds", box.wall_seconds},
                {"attitude_projection_3d",
                 {{"method", "CGAL Delaunay_triangulation_3 / Alpha_shape_3 of the converged points projected on (e_phi, e_theta, e_psi)"},
                  {"convex_volume", h3.convex_volume},
                  {"alpha", h3.alpha},
                  {"alpha_volume", h3.alpha_volume},
                  {"alpha_components", h3.alpha_components},
                  {"nonconverged_inside_convex", h3.outside_in_convex},
                  {"nonconverged_inside_alpha", h3.outside_in_alpha},
                  {"note", "a projection of a 6-D set: non-converged points with other rates fall inside it"}}}};
    j["certified"] = {{"status", "not_applicable"},
                      {"reason", "the quadrotor's error dynamics are time-varying (reference, d(t)); the certified estimate "
                                 "(analysis/roa_certified.h) needs an autonomous system on its full state"}};
    // slices
    const std::vector<double> base = sys.file_sample();
    json slices = json::array();
    for (const auto& spec : rc.slices) {
      Slice s;
      s.name = spec.name;
      s.axis = {quadrotor_sample_index(spec.x), quadrotor_sample_index(spec.y)};
      s.lo = {spec.x_range[0], spec.y_range[0]};
      s.hi = {spec.x_range[1], spec.y_range[1]};
      s.base = base;
      SampledParams sp = rc.box_params;
      sp.samples = rc.slice_samples;
      std::cerr << fmt::format("roa: slice {} ({} x {}): {} samples, {} x {} cells\n", s.name, spec.x, spec.y, sp.samples,
                               rc.cells.nx, rc.cells.ny);
      const SampledResult sr = sample_slice(sys, s, sp);
      // the slice's samples for the report's scatter: outcome as its index in j["outcome_codes"]
      std::string scsv = "x,y,outcome,t_converge\n";
      for (std::size_t i = 0; i < sr.outcome.size(); ++i)
        scsv += fmt::format("{:.9g},{:.9g},{},{}\n", sr.points[2 * i], sr.points[2 * i + 1], static_cast<int>(sr.outcome[i]),
                            std::isnan(sr.t_converge[i]) ? std::string("nan") : fmt::format("{:.6g}", sr.t_converge[i]));
      dir.write("roa_slice_" + s.name + ".csv", scsv);
      std::vector<double> in2, out2;
      split(sr, 2, {0, 1, 2}, in2, out2);
      const Hull2 h2 = hulls_2d(in2, out2, rc.alpha.value_or(0.0));
      Slice cs = s;
      cs.base.assign(6, 0.0);  // cell mapping: the target must lie in the slice (zero error and rates off it)
      const CellMapResult cm = cell_map(sys, cs, rc.cells);
      // inclusion: sampled class vs the cell-map basin of the cell each sample falls in
      long disagree = 0;
      const double hx = (s.hi[0] - s.lo[0]) / cm.nx, hy = (s.hi[1] - s.lo[1]) / cm.ny;
      for (std::size_t i = 0; i < sr.outcome.size(); ++i) {
        const int ix = std::min(cm.nx - 1, static_cast<int>((sr.points[2 * i] - s.lo[0]) / hx));
        const int iy = std::min(cm.ny - 1, static_cast<int>((sr.points[2 * i + 1] - s.lo[1]) / hy));
        const bool basin = cm.scm.reaches_target[static_cast<std::size_t>(ix + cm.nx * iy)];
        disagree += basin != (sr.outcome[i] == Outcome::kConverged);
      }
      std::string cells = "ix,iy,x,y,target,scm_basin" + std::string(cm.has_gcm ? ",gcm_capture" : "") + "\n";
      for (int iy = 0; iy < cm.ny; ++iy)
        for (int ix = 0; ix < cm.nx; ++ix) {
          const int c = ix + cm.nx * iy;
          cells += fmt::format("{},{},{:.9g},{:.9g},{},{}", ix, iy, s.lo[0] + (ix + 0.5) * hx, s.lo[1] + (iy + 0.5) * hy,
                               static_cast<int>(cm.target[static_cast<std::size_t>(c)]),
                               static_cast<int>(cm.scm.reaches_target[static_cast<std::size_t>(c)]));
          if (cm.has_gcm) cells += fmt::format(",{:.9g}", cm.gcm.capture[static_cast<std::size_t>(c)]);
          cells += "\n";
        }
      dir.write("roa_cells_" + s.name + ".csv", cells);
      slices.push_back(
          {{"name", s.name},
           {"x", spec.x},
           {"y", spec.y},
           {"x_range", spec.x_range},
           {"y_range", spec.y_range},
           {"base", base},
           {"sampled",
            {{"samples", sp.samples}, {"counts", counts_json(sr)}, {"area", sr.box_measure},
             {"converged_area", sr.converged_measure}, {"iid_standard_error", sr.iid_standard_error},
             {"wall_seconds", sr.wall_seconds}, {"hulls", hull2_json(h2)}}},
           {"cell_map",
            {{"method", "simple cell mapping (CXSparse: cs_scc attractors, cs_reach basin)"},
             {"nx", cm.nx}, {"ny", cm.ny}, {"tau", rc.cells.tau},
             {"base", cs.base},
             {"caveat", "tau-map from t0 of a time-varying loop, off-slice coordinates projected out: an approximation"},
             {"target_cells", cm.target_cells}, {"basin_area", cm.scm_basin_area},
             {"components", cm.scm.components}, {"closed_components", cm.scm.closed_components},
             {"other_attractors", cm.scm_other_attractors},
             {"gcm", cm.has_gcm ? json{{"samples_per_cell", rc.cells.gcm_samples}, {"amplitude", rc.cells.gcm_amplitude},
                                       {"capture_area", cm.gcm_capture_area}, {"sure_area", cm.gcm_sure_area}}
                                : json(nullptr)},
             {"message", cm.message}, {"map_seconds", cm.map_seconds}, {"graph_seconds", cm.graph_seconds}}},
           {"inclusion",
            {{"sampled_vs_cell_map_disagreement", sr.outcome.empty() ? 0.0 : static_cast<double>(disagree) / static_cast<double>(sr.outcome.size())},
             {"note", "fraction of the slice's samples whose class differs from the cell-map basin of their cell (the cell map's "
                      "base is zero off the slice, the samples' base is the file's initial state)"},
             {"certified_in_sampled", nullptr}}}});
    }
    j["slices"] = slices;
    j["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    dir.write("roa.json", j.dump(2) + "\n");
    dir.commit();
    std::cerr << fmt::format("roa: box: {} converged, {} diverged, {} singular, {} undecided of {}; wrote {}\n", box.counts[0],
                             box.counts[1], box.counts[2], box.counts[3], box.outcome.size(), o->out);
    result.code = kExitOk;
  });
}

}  // namespace quadcert::apps
