#include "configs/reach_section.h"

#include <cmath>
#include <fmt/format.h>

#include "model/disturbance.h"
#include "common/validate.h"

namespace quadcert::config {

ReachConfig read_reach(const Config& cfg) {
  ReachConfig out;
  analysis::ReachStudyParams& p = out.study;
  p.t0 = cfg.simulation.t0;
  p.horizon = cfg.simulation.horizon;
  p.band = Vec3d::Constant(cfg.metrics.settle_band);
  bool settle_given = false, class_given = false;
  YamlReader reader(cfg.text, cfg.path);
  {
    YamlMap m(reader, cfg.reach, "reach");
    if (m.present()) {
      m.get_choice("run", out.run, {"ndi", "facm", "fdoacm", "ccfntsm"});
      m.get("certify", out.certify);
      m.get("horizon", p.horizon);
      m.get("step", p.step);
      m.get_choice("observer_bound", p.observer_bound, {"cells", "levels", "tube"});
      m.get("observer_step", p.observer_step);
      m.get("record_every", p.record_every);
      m.get("time_limit", p.time_limit);
      m.get("band", p.band);
      settle_given = m.get("settle_by", p.settle_by);
      m.get("theta_max", p.theta_max);
      m.get("attack", p.attack);
      m.get("attack_knots", p.attack_knots);
      if (m.has("class")) {
        YamlMap c = m.map("class");
        c.get("D", p.disturbance.D, true);
        c.get("L", p.disturbance.L, true);
        if (c.has("steps")) {  // declared jumps (Table 1's kind): both keys, or neither
          YamlMap st = c.map("steps");
          st.get("times", p.disturbance.step_times, true);
          st.get("height", p.disturbance.step_height, true);
          st.finish();
        }
        c.finish();
        class_given = true;
      }
      if (m.has("observer_cells")) {
        YamlMap c = m.map("observer_cells");
        analysis::ObserverCellParams& o = p.observer_cells;
        c.get("cells", o.cells);
        c.get("tau", o.tau);
        c.get("substeps", o.substeps);
        c.get("max_periods", o.max_periods);
        c.get("max_grids", o.max_grids);
        c.get("shrink", o.shrink);
        c.get("time_limit", o.time_limit);
        c.finish();
      }
      {
        YamlMap s = m.map("start");
        s.get("attitude", p.start_attitude);
        s.get("rates", p.start_rates);
        s.finish();
      }
    }
    m.finish();
  }
  if (!settle_given) p.settle_by = 0.5 * p.horizon;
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
