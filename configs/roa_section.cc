#include "configs/roa_section.h"

#include <cctype>
#include <cmath>

#include "configs/reach_section.h"
#include "common/validate.h"

namespace quadcert::config {
namespace {

std::vector<RoaSliceSpec> default_slices() {
  return {{"roll", "e_phi", "p", {-1.5, 1.5}, {-20.0, 20.0}},
          {"pitch", "e_theta", "q", {-1.5, 1.5}, {-20.0, 20.0}},
          {"roll_pitch", "e_phi", "e_theta", {-1.5, 1.5}, {-1.5, 1.5}}};
}

// The defaults that hold when a key is absent (some taken from the metrics: and simulation: sections).
void set_defaults(const Config& cfg, RoaConfig& out) {
  out.system.settle_band = cfg.metrics.settle_band;
  out.system.t0 = cfg.simulation.t0;
  out.box_params.trajectory.horizon = 6.0;
  out.box_params.trajectory.dwell = 1.0;
  out.box_params.trajectory.max_step = 0.01;
  out.box_params.jobs = 2;
  out.cells.tau = 0.1;
  out.slices = default_slices();
}

// The run, sample, trajectory and disturbance keys of roa:.
void read_run_keys(YamlMap& m, YamlReader& reader, RoaConfig& out) {
  m.get_choice("controller", out.controller, {"ndi", "facm", "fdoacm", "ccfntsm"});
  m.get("samples", out.box_params.samples);
  m.get("slice_samples", out.slice_samples);
  long seed = 1;
  if (m.get("seed", seed)) {
    if (seed < 0) reader.add({"roa.seed", std::to_string(seed), "must be >= 0"});
    out.box_params.seed = static_cast<std::uint64_t>(seed);
  }
  m.get("jobs", out.box_params.jobs);
  m.get("horizon", out.box_params.trajectory.horizon);
  m.get("dwell", out.box_params.trajectory.dwell);
  m.get("divergence_bound", out.system.divergence_bound);
  m.get("rtol", out.box_params.trajectory.rtol);
  m.get("atol", out.box_params.trajectory.atol);
  m.get("max_step", out.box_params.trajectory.max_step);
  std::string disturbance = "file";
  if (m.get_choice("disturbance", disturbance, {"file", "zero"})) out.zero_disturbance = disturbance == "zero";
  double alpha = 0;
  m.allow("alpha");  // a key the section reads (for "did you mean" when it is misspelt)
  m.allow("slices");
  if (m.has("alpha") && m.get("alpha", alpha)) out.alpha = alpha;
}

// roa.proved: the proved-cells settings (a problem in proved_problem when there is no reach: section).
void read_proved(YamlMap& m, const Config& cfg, RoaConfig& out, Problem& proved_problem) {
  m.allow("proved");      // read below when present (for "did you mean" when it is misspelt)
  if (m.has("proved")) {  // proved cells per slice (analysis/roa_proved.h): the tube of reach:
    YamlMap c = m.map("proved");
    analysis::roa::ProvedCellsParams pc;
    c.get("max_tubes", pc.max_tubes);
    c.get("min_width", pc.min_width);
    c.get("time_limit", pc.time_limit);
    c.finish();
    if (!(cfg.reach.IsDefined() && !cfg.reach.IsNull()))
      proved_problem = {"roa.proved", "", "needs a reach: section (the disturbance class, step and observer settings of the tubes)"};
    else
      pc.reach = read_reach(cfg).study;
    out.proved = pc;
  }
}

// roa.box: the 6-D box of the box design.
void read_box(YamlMap& m, RoaConfig& out) {
  YamlMap b = m.map("box");
  b.get("lo", out.lo);
  b.get("hi", out.hi);
  b.finish();
}

// roa.slices: the slices (replacing the defaults when present).
void read_slices(YamlMap& m, YamlReader& reader, RoaConfig& out) {
  if (m.has("slices")) {
    out.slices.clear();
    int k = 0;
    for (YamlMap& s : m.list("slices")) {
      RoaSliceSpec spec;
      spec.name = "slice" + std::to_string(k);
      s.get("name", spec.name);
      s.get("x", spec.x, true);
      s.get("y", spec.y, true);
      std::vector<double> xr, yr;
      const std::string at = index_field("roa.slices", k);
      if (s.get("x_range", xr)) {
        if (xr.size() == 2) spec.x_range = {xr[0], xr[1]};
        else reader.add({join_field(at, "x_range"), std::to_string(xr.size()) + " numbers", "must be [lo, hi]"});
      }
      if (s.get("y_range", yr)) {
        if (yr.size() == 2) spec.y_range = {yr[0], yr[1]};
        else reader.add({join_field(at, "y_range"), std::to_string(yr.size()) + " numbers", "must be [lo, hi]"});
      }
      s.finish();
      out.slices.push_back(spec);
      ++k;
    }
  }
}

// roa.certified: the certified estimate's settings.
void read_certified(YamlMap& m, RoaConfig& out) {
  YamlMap c = m.map("certified");
  c.get("theta_max", out.certified.theta_max);
  c.get("directions", out.certified.directions);
  c.get("times", out.certified.times);
  c.get("confirm_samples", out.certified.confirm_samples);
  c.get("grid", out.certified_grid);
  c.finish();
}

// roa.cells: the cell map's settings.
void read_cells(YamlMap& m, RoaConfig& out) {
  YamlMap c = m.map("cells");
  c.get("nx", out.cells.nx);
  c.get("ny", out.cells.ny);
  c.get("tau", out.cells.tau);
  c.get("gcm_samples", out.cells.gcm_samples);
  c.get("gcm_amplitude", out.cells.gcm_amplitude);
  c.finish();
}

// The YAML reading of roa: and its subsections, in reading order (problems go to reader).
void read_roa_section(const Config& cfg, YamlReader& reader, RoaConfig& out, Problem& proved_problem) {
  YamlMap m(reader, cfg.roa, "roa");
  if (m.present()) {
    read_run_keys(m, reader, out);
    read_proved(m, cfg, out, proved_problem);
    read_box(m, out);
    read_slices(m, reader, out);
    read_certified(m, out);
    read_cells(m, out);
  }
  m.finish();
}

// The settings the cell map and the system take from the box design's.
void copy_shared_settings(RoaConfig& out) {
  out.cells.jobs = out.box_params.jobs;
  out.cells.seed = out.box_params.seed;
  out.cells.trajectory = out.box_params.trajectory;
  out.system.horizon = std::max(out.box_params.trajectory.horizon, out.cells.tau);
}

// The problems of the reader, of roa.proved, and of the value rules except box and slices.
Problems collect_problems(YamlReader& reader, const Problem& proved_problem, RoaConfig& out) {
  Problems ps = reader.problems();
  if (!proved_problem.field.empty()) ps.push_back(proved_problem);
  if (out.proved && proved_problem.field.empty()) {
    const Problems pv = out.proved->validate("roa.proved");
    ps.insert(ps.end(), pv.begin(), pv.end());
  }
  // value rules (all of them, even with schema problems: every problem at once)
  Problems v = out.box_params.validate("roa");
  ps.insert(ps.end(), v.begin(), v.end());
  if (out.slice_samples <= 0) ps.push_back({"roa.slice_samples", std::to_string(out.slice_samples), "must be > 0"});
  v = out.system.validate("roa");
  ps.insert(ps.end(), v.begin(), v.end());
  v = out.certified.validate("roa.certified");
  ps.insert(ps.end(), v.begin(), v.end());
  if (out.certified_grid < 2 || out.certified_grid > 1000)
    ps.push_back({"roa.certified.grid", std::to_string(out.certified_grid), "must be in [2, 1000]"});
  out.certified.seed = out.box_params.seed;
  v = out.cells.validate("roa.cells");
  ps.insert(ps.end(), v.begin(), v.end());
  if (out.alpha && !(*out.alpha > 0 && std::isfinite(*out.alpha)))
    ps.push_back({"roa.alpha", format_value(*out.alpha), "must be > 0 (omit it for 2 x CGAL's optimal alpha)"});
  return ps;
}

// roa.box: lo and hi of 6 numbers each, lo < hi.
void check_box(const RoaConfig& out, Problems& ps) {
  if (out.lo.size() != 6 || out.hi.size() != 6) {
    ps.push_back({"roa.box", std::to_string(out.lo.size()) + "/" + std::to_string(out.hi.size()) + " entries",
                  "lo and hi must each list 6 numbers (e_phi, e_theta, e_psi, p, q, r)"});
  } else {
    for (int j = 0; j < 6; ++j) {
      const double l = out.lo[static_cast<std::size_t>(j)], h = out.hi[static_cast<std::size_t>(j)];
      if (!(l < h))
        ps.push_back({index_field("roa.box.hi", j), format_value(h),
                      "must be > lo = " + format_value(l) + (l == h ? " (the box is empty)" : "")});
    }
  }
}

// roa.slices: known, distinct states, non-empty ranges, unique file-safe names.
void check_slices(const RoaConfig& out, Problems& ps) {
  for (std::size_t k = 0; k < out.slices.size(); ++k) {
    const RoaSliceSpec& s = out.slices[k];
    const std::string at = index_field("roa.slices", static_cast<int>(k));
    for (const auto& [key, name] : {std::pair<const char*, const std::string&>{"x", s.x}, {"y", s.y}})
      if (!name.empty() && analysis::roa::quadrotor_sample_index(name) < 0)
        ps.push_back({join_field(at, key), name, "unknown state: must be one of e_phi, e_theta, e_psi, p, q, r"});
    if (!s.x.empty() && s.x == s.y) ps.push_back({join_field(at, "y"), s.y, "must differ from x"});
    if (!(s.x_range[0] < s.x_range[1]))
      ps.push_back({join_field(at, "x_range"), format_value(s.x_range[1]), "hi must be > lo = " + format_value(s.x_range[0])});
    if (!(s.y_range[0] < s.y_range[1]))
      ps.push_back({join_field(at, "y_range"), format_value(s.y_range[1]), "hi must be > lo = " + format_value(s.y_range[0])});
    bool safe = !s.name.empty();
    for (char ch : s.name) safe = safe && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-');
    if (!safe) ps.push_back({join_field(at, "name"), s.name, "must be letters, digits, '_' or '-' (it names roa_cells_<name>.csv)"});
    for (std::size_t q = 0; q < k; ++q)
      if (out.slices[q].name == s.name) ps.push_back({join_field(at, "name"), s.name, "slice names must be unique"});
  }
}

}  // namespace

RoaConfig read_roa(const Config& cfg) {
  RoaConfig out;
  Problem proved_problem;  // roa.proved without a reach: section
  set_defaults(cfg, out);
  YamlReader reader(cfg.text, cfg.path);
  Problems extra;
  read_roa_section(cfg, reader, out, proved_problem);
  copy_shared_settings(out);
  Problems ps = collect_problems(reader, proved_problem, out);
  check_box(out, ps);
  check_slices(out, ps);
  reader.locate(ps);
  throw_if_any(ps);
  return out;
}

}  // namespace quadcert::config
