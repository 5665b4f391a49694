#include "configs/reach_section.h"

#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "model/disturbance.h"
#include "common/validate.h"

namespace quadcert::config {
namespace {

const std::string kPos = "finite, > 0";

}  // namespace

const std::vector<Field<ReachConfig>>& reach_fields() {
  using P = ReachConfig;
  // built once: the fields with their own readers, then the table
  static const std::vector<Field<P>> f = [] {
    // read into a temporary: settle_by stays NaN (read_reach's mark of "not given") unless a valid value is read
    Field<P> settle_by = documented_field<P>({"settle_by", "s", "", "horizon / 2", "in [0, horizon)", "the spec time after t0"});
    settle_by.read = [](YamlMap& m, P& p) {
      double v = 0;
      if (!m.get("settle_by", v)) return false;
      p.study.settle_by = v;
      return true;
    };
    settle_by.show = [](const P& p) { return show_value(p.study.settle_by); };
    return std::vector<Field<P>>{
        choice_field<P>({"run", "", "", "the first run", "ndi | facm | fdoacm (a run of the file; ccfntsm is not supported)",
                         "the run analysed (flag --run)"},
                        {"ndi", "facm", "fdoacm", "ccfntsm"},
                        [](auto& p) -> auto& { return p.run; }),
        member_field(&P::certify, {"certify", "", "", "", "true | false",
                                   "`quadcert certify` (and reproduce, sweep, Python) adds the tube's rows R.*: R.peak_error, R.settle, R.attitude_domain required (unless the policy is none), R.torque, R.observer informative"}),
        nested_field<P>({"horizon", "s", "T", "simulation.horizon", kPos, "length of the tube"},
                        [](auto& p) -> auto& { return p.study.horizon; }),
        nested_field<P>({"step", "s", "h", "", kPos + ", <= horizon", "grid step of the attitude tube"},
                        [](auto& p) -> auto& { return p.study.step; }),
        choice_field<P>({"observer_bound", "", "", "", "cells | levels | tube",
                         "how d − d̂ is bounded for fdoacm (analysis/reach_observer.h): Theorem 2's proved level sets then a validated cell iteration below them, the level sets alone, or the observer's own tube (tight, lasts ~30 ms)"},
                        {"cells", "levels", "tube"},
                        [](auto& p) -> auto& { return p.study.observer_bound; }),
        nested_field<P>({"observer_step", "s", "", "", kPos, "step of the FDO error tube (observer_bound: tube)"},
                        [](auto& p) -> auto& { return p.study.observer_step; }),
        documented_field<P>({"observer_cells", "", "", "see reach.observer_cells", "see reach.observer_cells",
                             "the cell iteration (observer_bound: cells)"}),
        nested_field<P>({"record_every", "1", "", "", "whole number >= 1", "grid steps per recorded box of reach.json/reach.csv"},
                        [](auto& p) -> auto& { return p.study.record_every; }),
        nested_field<P>({"time_limit", "s", "", "", kPos, "wall-time budget; a tube that runs out is undecided"},
                        [](auto& p) -> auto& { return p.study.time_limit; }),
        nested_field<P>({"band", "rad", "", "metrics.settle_band on every axis", "3 numbers > 0",
                         "spec band on |x1 − x1d| after settle_by (rows R.peak_error, R.settle)"},
                        [](auto& p) -> auto& { return p.study.band; }),
        settle_by,
        nested_field<P>({"theta_max", "rad", "θ̄", "", "in (0, π/2)", "attitude domain |θ| <= θ̄ (row R.attitude_domain)"},
                        [](auto& p) -> auto& { return p.study.theta_max; }),
        nested_field<P>({"attack", "", "", "", "true | false",
                         "also run the worst-case search in the same class: each row gets `attack` (a lower bound on the truth) and `ratio_to_attack`"},
                        [](auto& p) -> auto& { return p.study.attack; }),
        nested_field<P>({"attack_knots", "1", "", "", "whole number >= 2", "knots per channel of the attack's piecewise-linear class"},
                        [](auto& p) -> auto& { return p.study.attack_knots; }),
        documented_field<P>({"class", "", "", "see reach.class", "see reach.class", "the disturbance class"}),
        documented_field<P>({"start", "", "", "see reach.start", "see reach.start", "the box of starts"}),
    };
  }();
  return f;
}

const std::vector<Field<analysis::ObserverCellParams>>& reach_observer_cells_fields() {
  using P = analysis::ObserverCellParams;
  static const std::vector<Field<P>> f = {
      member_field(&P::cells, {"cells", "1", "", "", "whole number in [2, 2000]", "cells per axis of each grid"}),
      member_field(&P::tau, {"tau", "s", "τ", "", kPos, "period of the time-τ map"}),
      member_field(&P::substeps, {"substeps", "1", "", "", "whole number >= 1", "box-method steps per period"}),
      member_field(&P::max_periods, {"max_periods", "1", "", "", "whole number >= 0", "periods iterated at most"}),
      member_field(&P::max_grids, {"max_grids", "1", "", "", "whole number >= 1", "grids at most (each the hull of the last invariant set)"}),
      member_field(&P::shrink, {"shrink", "1", "", "", "in (0, 1)", "regrid once the set spans at most this fraction of its grid on an axis"}),
      member_field(&P::time_limit, {"time_limit", "s", "", "", kPos, "wall-time budget per channel"}),
  };
  return f;
}

const std::vector<Field<analysis::ReachDisturbanceClass>>& reach_class_fields() {
  using P = analysis::ReachDisturbanceClass;
  static const std::vector<Field<P>> f = {
      nested_field<P>({"D", "rad/s²", "D", "the file's disturbance's bound over the horizon", "3 numbers >= 0",
                       "magnitude bound per axis, at every time"},
                      [](auto& p) -> auto& { return p.D; },
                      true),
      nested_field<P>({"L", "rad/s³", "ϑ", "the file's disturbance's rate bound over the horizon", "3 numbers >= 0",
                       "rate bound per axis, between the steps"},
                      [](auto& p) -> auto& { return p.L; },
                      true),
      documented_field<P>({"steps", "", "", "see reach.class.steps", "see reach.class.steps", "declared jumps (Table 1's kind)"}),
  };
  return f;
}

const std::vector<Field<analysis::ReachDisturbanceClass>>& reach_class_steps_fields() {
  using P = analysis::ReachDisturbanceClass;
  static const std::vector<Field<P>> f = {
      nested_field<P>({"times", "s", "τ_s", "the file's jump times", "strictly increasing, finite",
                       "the jump times (those in (t0, t0 + horizon) count)"},
                      [](auto& p) -> auto& { return p.step_times; },
                      true),
      nested_field<P>({"height", "rad/s²", "H", "the file's largest jump per axis", "3 numbers >= 0", "bound on each jump's height per axis"},
                      [](auto& p) -> auto& { return p.step_height; },
                      true),
  };
  return f;
}

const std::vector<Field<analysis::ReachStudyParams>>& reach_start_fields() {
  using P = analysis::ReachStudyParams;
  static const std::vector<Field<P>> f = {
      member_field(&P::start_attitude, {"attitude", "rad", "", "", "3 numbers >= 0", "around initial.x1"}),
      member_field(&P::start_rates, {"rates", "rad/s", "", "", "3 numbers >= 0", "around initial.x2"}),
  };
  return f;
}

void add_reach_schema(std::vector<SectionDoc>& s) {
  s.push_back({"reach", "settings of `quadcert reach` (analysis/reach_study.h, docs/proofs/reach.md): the validated tube of one run for every start in a box and every disturbance of a class",
               "optional (numerical settings)", key_docs(reach_fields()), {}});
  s.push_back({"reach.observer_cells", "the cell iteration that continues Theorem 2's level sets below their residual level (analysis/reach_observer.h, docs/proofs/reach.md §5)",
               "optional (numerical settings)", key_docs(reach_observer_cells_fields()), {}});
  s.push_back({"reach.class", "the disturbance class of the tube: every d with |d_j| <= D_j and |ḋ_j| <= L_j between the declared steps (Assumption 1 with a magnitude bound), and a jump of at most the step height at each declared step",
               "optional (absent: the file's disturbance's own bounds over the horizon, its jumps as the declared steps)",
               key_docs(reach_class_fields()), {}});
  s.push_back({"reach.class.steps", "declared jumps of d (docs/proofs/reach.md §11): at each time d_j may jump by at most height_j (|d| <= D still holds); the tube restarts there with d and the observer's error widened by the height",
               "optional (absent with reach.class given: no jump; both keys when present)", key_docs(reach_class_steps_fields()), {}});
  s.push_back({"reach.start", "half-widths of the box of starts around initial.x1 and initial.x2 (λ, d̂ and x̂2 start as the file says)", "optional",
               key_docs(reach_start_fields()), {}});
}

ReachConfig read_reach(const Config& cfg) {
  ReachConfig out;
  analysis::ReachStudyParams& p = out.study;
  p.t0 = cfg.simulation.t0;
  p.horizon = cfg.simulation.horizon;
  p.band = Vec3d::Constant(cfg.metrics.settle_band);
  p.settle_by = std::numeric_limits<double>::quiet_NaN();  // "not given" (a file cannot write NaN)
  bool class_given = false;
  YamlReader reader(cfg.text, cfg.path);
  {
    YamlMap m(reader, cfg.reach, "reach");
    if (m.present()) {
      read_fields(reach_fields(), m, out);
      if (m.has("class")) {
        YamlMap c = m.map("class");
        read_fields(reach_class_fields(), c, p.disturbance);
        if (c.has("steps")) {  // declared jumps (Table 1's kind): both keys, or neither
          YamlMap st = c.map("steps");
          read_fields(reach_class_steps_fields(), st, p.disturbance);
          st.finish();
        }
        c.finish();
        class_given = true;
      }
      if (m.has("observer_cells")) {
        YamlMap c = m.map("observer_cells");
        read_fields(reach_observer_cells_fields(), c, p.observer_cells);
        c.finish();
      }
      {
        YamlMap s = m.map("start");
        read_fields(reach_start_fields(), s, p);
        s.finish();
      }
    }
    m.finish();
  }
  if (std::isnan(p.settle_by)) p.settle_by = 0.5 * p.horizon;
  Problems ps = reader.problems();
  // the class is read off the file's disturbance only when that is valid (its own problems are reported
  // by the loader; an invalid one must not be evaluated)
  if (!class_given && std::isfinite(p.horizon) && p.horizon > 0 && cfg.loop.disturbance.validate().empty()) {
    const model::Disturbance d(cfg.loop.disturbance);
    // its jumps (Table 1's two) become the class's declared steps, each as high as the highest
    p.disturbance.D = d.magnitude_bound(p.t0, p.t0 + p.horizon);
    p.disturbance.L = d.rate_bound(p.t0, p.t0 + p.horizon);
    for (const model::DisturbanceJump& j : d.jumps(p.t0, p.t0 + p.horizon)) {
      p.disturbance.step_times.push_back(j.time);
      p.disturbance.step_height = p.disturbance.step_height.cwiseMax(j.size.cwiseAbs());
    }
    out.class_from_file = true;
  }
  // The chosen run's own simulation is checked against its tube (ReachStudyParams::own_run); a
  // run the file does not have is reported by the caller that simulates it.
  for (const controllers::RunSpec& r : cfg.runs)
    if (out.run.empty() || controllers::to_string(r.controller) == out.run) {
      p.own_run = cfg.simulation_for(r);
      break;
    }
  const Problems v = p.validate("reach");
  ps.insert(ps.end(), v.begin(), v.end());
  reader.locate(ps);
  throw_if_any(ps);
  return out;
}

}  // namespace quadcert::config
