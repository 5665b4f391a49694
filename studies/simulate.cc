#include "studies/simulate.h"

#include "common/errors.h"
#include "reports/formats/resolved_parameters.h"
#include "reports/formats/run_json.h"
#include "reports/formats/trajectory_csv.h"

namespace quadcert::studies {

SimulateResult run_simulate(const config::Config& cfg, const config::RunSpec& run,
                                     const controllers::SimulationParams& sim) {
  const controllers::ClosedLoopParams loop = cfg.loop_for(run);
  analysis::MetricsRun mr = analysis::simulate_with_metrics(loop, sim, cfg.metrics);
  if (!mr.result.ok) throw NumericalError(mr.result.message, mr.result.t_end, mr.result.variable);
  SimulateResult out;
  out.control = analysis::control_status(mr.result.records, mr.metrics, cfg.metrics.settle_band);
  const Vec3d& fe = out.control.final_error;
  out.summary = reports::provenance_json(cfg);
  out.summary.update({
      {"command", "simulate"},
      {"scenario", cfg.name},
      {"controller", std::string(controllers::to_string(run.controller))},
      {"label", run.label},
      {"dhat", std::string(controllers::to_string(run.dhat))},
      {"horizon", sim.horizon},
      {"output_dt", sim.output_dt},
      {"integrator", std::string(model::to_string(sim.integrator.kind))},
      {"sampled", loop.sampled.enabled},
      {"settle_band", cfg.metrics.settle_band},
      {"metrics_rate", "full: every accepted integrator step (independent of output_dt)"},
      {"simulation", reports::simulation_status_json(mr.result)},
      {"metrics", reports::metrics_json(mr.metrics)},
      // tracking | not_settled | lost_control (some |x1_j − x1d_j| > π/2 at the end)
      {"control",
       {{"status", analysis::to_string(out.control.kind)},
        {"final_error", {fe[0], fe[1], fe[2]}},
        {"lost_control_error", analysis::kLostControlError},
        {"first_lost", out.control.first_lost < 0 ? nlohmann::json(nullptr) : nlohmann::json(out.control.first_lost)},
        {"message", out.control.message}}},
  });
  out.trajectory_csv = reports::trajectory_csv(mr.result.records);
  out.metrics = mr.metrics;
  out.result = std::move(mr.result);
  return out;
}

}  // namespace quadcert::studies
