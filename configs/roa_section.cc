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

// The defaults taken from the metrics: and simulation: sections (RoaConfig() holds the others).
void set_defaults(const Config& cfg, RoaConfig& out) {
  out.system.settle_band = cfg.metrics.settle_band;
  out.system.t0 = cfg.simulation.t0;
}

const std::string kPos = "finite, > 0";

}  // namespace

RoaConfig::RoaConfig() {
  box_params.trajectory.horizon = 6.0;
  box_params.trajectory.dwell = 1.0;
  box_params.trajectory.max_step = 0.01;
  box_params.jobs = 2;
  cells.tau = 0.1;
  slices = default_slices();
}

const std::vector<Field<RoaConfig>>& roa_fields() {
  using P = RoaConfig;
  // built once: the fields with their own readers, then the table
  static const std::vector<Field<P>> f = [] {
    Field<P> controller = documented_field<P>(
        {"controller", "", "", "the first run", "ndi | facm | fdoacm | ccfntsm (a run of the file)", "the run analysed (flag --run)"});
    controller.read = [](YamlMap& m, P& p) { return m.get_choice("controller", p.controller, {"ndi", "facm", "fdoacm", "ccfntsm"}); };
    controller.show = [](const P& p) { return p.controller; };
    const Field<P> seed = seed_field<P>({"seed", "1", "", "", "whole number ≥ 0", "seed of the designs and of the cell maps' random points (flag --seed)"}, [](auto& p) -> auto& { return p.box_params.seed; });
    Field<P> alpha = documented_field<P>(
        {"alpha", "sample units²", "α", "2 × CGAL's optimal α", kPos, "alpha-shape parameter (squared radius) of the hulls"});
    alpha.read = [](YamlMap& m, P& p) {
      double a = 0;
      if (!m.get("alpha", a)) return false;
      p.alpha = a;
      return true;
    };
    alpha.show = [](const P& p) { return p.alpha ? show_value(*p.alpha) : std::string(); };
    Field<P> disturbance = documented_field<P>(
        {"disturbance", "", "d", "", "file | zero",
         "the disturbance of every estimate: the file's d(t), or d ≡ 0 (the certified Theorem-1 estimate needs z = d − d̂ ≡ 0)"});
    disturbance.read = [](YamlMap& m, P& p) {
      std::string d = p.zero_disturbance ? "zero" : "file";
      if (!m.get_choice("disturbance", d, {"file", "zero"})) return false;
      p.zero_disturbance = d == "zero";
      return true;
    };
    disturbance.show = [](const P& p) { return std::string(p.zero_disturbance ? "zero" : "file"); };
    return std::vector<Field<P>>{
        controller,
        nested_field<P>({"samples", "1", "N", "", "whole number > 0", "Sobol samples of the 6-D box (flag --samples)"},
                        [](auto& p) -> auto& { return p.box_params.samples; }),
        nested_field<P>({"slice_samples", "1", "", "", "whole number > 0", "Sobol samples of each slice"},
                        [](auto& p) -> auto& { return p.slice_samples; }),
        seed,
        nested_field<P>({"jobs", "1", "", "", "whole number > 0", "worker processes (flag --jobs; the result does not depend on it)"},
                        [](auto& p) -> auto& { return p.box_params.jobs; }),
        nested_field<P>({"horizon", "s", "", "", kPos, "largest duration of one run (early termination decides most sooner)"},
                        [](auto& p) -> auto& { return p.box_params.trajectory.horizon; }),
        nested_field<P>({"dwell", "s", "", "", "≥ 0", "time in the settle band (metrics.settle_band) before a run counts as converged"},
                        [](auto& p) -> auto& { return p.box_params.trajectory.dwell; }),
        nested_field<P>({"divergence_bound", "state units", "", "", kPos, "max-norm of the state beyond which a run is diverged"},
                        [](auto& p) -> auto& { return p.system.divergence_bound; }),
        nested_field<P>({"rtol", "1", "", "", kPos, "dopri5 relative tolerance"},
                        [](auto& p) -> auto& { return p.box_params.trajectory.rtol; }),
        nested_field<P>({"atol", "state units", "", "", kPos, "dopri5 absolute tolerance"},
                        [](auto& p) -> auto& { return p.box_params.trajectory.atol; }),
        nested_field<P>({"max_step", "s", "", "", kPos, "dopri5 largest step"},
                        [](auto& p) -> auto& { return p.box_params.trajectory.max_step; }),
        alpha,
        disturbance,
        documented_field<P>({"box", "", "", "see roa.box", "see roa.box", "the 6-D box of initial errors"}),
        documented_field<P>({"slices", "", "", "roll (e_phi × p), pitch (e_theta × q), roll_pitch (e_phi × e_theta)",
                             "list of {name, x, y, x_range, y_range}; x, y in e_phi, e_theta, e_psi, p, q, r; names unique, [A-Za-z0-9_-]",
                             "the 2-D slices (other coordinates at the file's initial state)"}),
        documented_field<P>({"cells", "", "", "see roa.cells", "see roa.cells", "the cell mapping of each slice"}),
        documented_field<P>({"certified", "", "", "see roa.certified", "see roa.certified",
                             "the certified estimate with Theorem 1's V (docs/proofs/roa_certified.md)"}),
        documented_field<P>({"proved", "", "", "none", "see roa.proved (needs a reach: section)",
                             "proved cells of each slice: branch and bound with the reachable tube of reach:'s class (analysis/roa_proved.h)"}),
    };
  }();
  return f;
}

const std::vector<Field<analysis::roa::ProvedCellsParams>>& roa_proved_fields() {
  using P = analysis::roa::ProvedCellsParams;
  static const std::vector<Field<P>> f = {
      member_field(&P::max_tubes, {"max_tubes", "1", "", "", "whole number >= 1", "tubes per slice"}),
      member_field(&P::min_width, {"min_width", "1", "", "", "in (0, 1]", "smallest cell side, as a fraction of the slice's side"}),
      member_field(&P::time_limit, {"time_limit", "s", "", "", kPos, "wall time per slice"}),
  };
  return f;
}

const std::vector<Field<RoaConfig>>& roa_certified_fields() {
  using P = RoaConfig;
  static const std::vector<Field<P>> f = {
      nested_field<P>({"theta_max", "rad", "θ̄", "", "in (0, π/2)",
                       "attitude domain |θ| <= θ̄ on which ‖A(x1)‖ <= a; larger: a larger c_θ, a smaller h1"},
                      [](auto& p) -> auto& { return p.certified.theta_max; }),
      nested_field<P>({"directions", "1", "", "", "whole number ≥ 1",
                       "Sobol directions of the torque search (each used with its e1 entries zeroed too: 8 rays)"},
                      [](auto& p) -> auto& { return p.certified.directions; }),
      nested_field<P>({"times", "1", "", "", "whole number ≥ 1", "time points of the torque search on [t0, t0 + horizon]"},
                      [](auto& p) -> auto& { return p.certified.times; }),
      nested_field<P>({"confirm_samples", "1", "", "", "whole number ≥ 0",
                       "confirmation runs uniform in {V <= c}; one that fails is a soundness failure (exit 1)"},
                      [](auto& p) -> auto& { return p.certified.confirm_samples; }),
      nested_field<P>({"grid", "1", "", "", "whole number in [2, 1000]", "cells per axis of the {V <= c} mask drawn on each slice"},
                      [](auto& p) -> auto& { return p.certified_grid; }),
  };
  return f;
}

const std::vector<Field<RoaConfig>>& roa_box_fields() {
  using P = RoaConfig;
  static const std::vector<Field<P>> f = {
      nested_field<P>({"lo", "rad, rad/s", "", "", "6 numbers, each < hi", "lower corner"}, [](auto& p) -> auto& { return p.lo; }),
      nested_field<P>({"hi", "rad, rad/s", "", "", "6 numbers, each > lo", "upper corner"}, [](auto& p) -> auto& { return p.hi; }),
  };
  return f;
}

const std::vector<Field<RoaConfig>>& roa_cells_fields() {
  using P = RoaConfig;
  static const std::vector<Field<P>> f = {
      nested_field<P>({"nx", "1", "", "", "whole number ≥ 2, nx·ny ≤ 4e6", "cells along the slice's x"},
                      [](auto& p) -> auto& { return p.cells.nx; }),
      nested_field<P>({"ny", "1", "", "", "whole number ≥ 2", "cells along the slice's y"}, [](auto& p) -> auto& { return p.cells.ny; }),
      nested_field<P>({"tau", "s", "τ", "", kPos, "the cell map's time step"}, [](auto& p) -> auto& { return p.cells.tau; }),
      nested_field<P>({"gcm_samples", "1", "", "0 (simple cell mapping only)", "whole number ≥ 0",
                       "random points per cell of the generalised cell map"},
                      [](auto& p) -> auto& { return p.cells.gcm_samples; }),
      nested_field<P>({"gcm_amplitude", "rad/s²", "", "", "≥ 0", "amplitude of the random constant disturbance of the generalised cell map"},
                      [](auto& p) -> auto& { return p.cells.gcm_amplitude; }),
  };
  return f;
}

void add_roa_schema(std::vector<SectionDoc>& s) {
  s.push_back({"roa", "settings of `quadcert roa` (analysis/roa_study.h): the region of attraction of one run, sampled and by cell mapping",
               "optional (numerical settings)", key_docs(roa_fields()), {}});
  s.push_back({"roa.proved", "proved cells per slice (analysis/roa_proved.h): each cell's reachable tube, for every disturbance of reach.class and every start of the cell, certifies it when it converges (inside metrics.settle_band for the dwell, |θ| <= reach.theta_max); a failed sample of the slice's design refutes a cell; the rest is split until the budget", "optional",
               key_docs(roa_proved_fields()), {}});
  s.push_back({"roa.certified", "the certified inner estimate {V <= c} with Theorem 1's V (analysis/roa_quadrotor_certified.h)", "optional",
               key_docs(roa_certified_fields()), {}});
}

void add_roa_box_cells_schema(std::vector<SectionDoc>& s) {
  s.push_back({"roa.box", "the 6-D box of initial tracking errors e_phi, e_theta, e_psi (rad) and body rates p, q, r (rad/s)", "optional",
               key_docs(roa_box_fields()), {}});
  s.push_back({"roa.cells", "cell mapping of each slice (CXSparse for the graph, UMFPACK for the capture probabilities)", "optional",
               key_docs(roa_cells_fields()), {}});
}

namespace {

// roa.proved: the proved-cells settings (a problem in proved_problem when there is no reach: section).
void read_proved(YamlMap& m, const Config& cfg, RoaConfig& out, Problem& proved_problem) {
  m.allow("proved");      // read below when present (for "did you mean" when it is misspelt)
  if (m.has("proved")) {  // proved cells per slice (analysis/roa_proved.h): the tube of reach:
    YamlMap c = m.map("proved");
    analysis::roa::ProvedCellsParams pc;
    read_fields(roa_proved_fields(), c, pc);
    c.finish();
    if (!(cfg.reach.IsDefined() && !cfg.reach.IsNull()))
      proved_problem = {"roa.proved", "", "needs a reach: section (the disturbance class, step and observer settings of the tubes)"};
    else
      pc.reach = read_reach(cfg).study;
    out.proved = pc;
  }
}

// A sub-section of roa: read through its table.
void read_sub(YamlMap& m, const std::string& key, const std::vector<Field<RoaConfig>>& fields, RoaConfig& out) {
  YamlMap c = m.map(key);
  read_fields(fields, c, out);
  c.finish();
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

// The YAML reading of roa: and its subsections, in reading order (problems go to reader).
void read_roa_section(const Config& cfg, YamlReader& reader, RoaConfig& out, Problem& proved_problem) {
  YamlMap m(reader, cfg.roa, "roa");
  if (m.present()) {
    read_fields(roa_fields(), m, out);
    m.allow("slices");  // read below when present (for "did you mean" when it is misspelt)
    read_proved(m, cfg, out, proved_problem);
    read_sub(m, "box", roa_box_fields(), out);
    read_slices(m, reader, out);
    read_sub(m, "certified", roa_certified_fields(), out);
    read_sub(m, "cells", roa_cells_fields(), out);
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
