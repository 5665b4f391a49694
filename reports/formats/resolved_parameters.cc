#include "reports/formats/resolved_parameters.h"

#include <cmath>
#include <string>

#include "reports/formats/build_info.h"

namespace quadcert::reports {
namespace {

using nlohmann::json;

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json vec(const Vec3d& v) { return json::array({num(v[0]), num(v[1]), num(v[2])}); }
std::string str(std::string_view s) { return std::string(s); }

json integrator_json(const model::IntegratorParams& p) {
  return {{"kind", str(model::to_string(p.kind))}, {"rtol", num(p.rtol)},          {"atol", num(p.atol)},
          {"dt", num(p.dt)},                       {"max_step", num(p.max_step)},  {"max_steps", p.max_steps},
          {"rms_norm", p.rms_norm}};
}

json reference_json(const model::ReferenceParams& r) {
  json ch = json::array();
  for (const auto& c : r.channel)
    ch.push_back({{"kind", str(model::to_string(c.kind))},
                  {"amplitude", num(c.amplitude)},
                  {"omega", num(c.omega)},
                  {"phase", num(c.phase)},
                  {"offset", num(c.offset)},
                  {"from", num(c.from)},
                  {"to", num(c.to)},
                  {"start", num(c.start)},
                  {"duration", num(c.duration)}});
  return {{"scale", num(r.scale)}, {"channel", ch}};
}

json disturbance_json(const model::DisturbanceParams& d) {
  json knots = json::array(), sines = json::array(), steps = json::array();
  for (std::size_t i = 0; i < d.knot_times.size(); ++i)
    knots.push_back({{"t", num(d.knot_times[i])}, {"value", i < d.knot_values.size() ? vec(d.knot_values[i]) : json(nullptr)}});
  for (const auto& s : d.sines)
    sines.push_back({{"channel", s.channel}, {"amplitude", num(s.amplitude)}, {"omega", num(s.omega)}, {"phase", num(s.phase)}});
  for (const auto& s : d.steps) steps.push_back({{"time", num(s.time)}, {"height", vec(s.height)}});
  return {{"kind", str(model::to_string(d.kind))},
          {"unit", "rad/s^2"},
          {"scale", num(d.scale)},
          {"constant", vec(d.constant)},
          {"table1_sign", num(d.table1_sign)},
          {"knots", knots},
          {"sine_offset", vec(d.sine_offset)},
          {"sines", sines},
          {"steps", steps}};
}

json certify_json(const proofs::CertifyParams& c) {
  return {{"require", c.policy.require},
          {"run", c.run},
          {"d31", num(c.d31)},
          {"d32", num(c.d32)},
          {"lemma4_theta", num(c.lemma4_theta)},
          {"theta_max", num(c.theta_max)},
          {"box_phi", num(c.box_phi)},
          {"box_theta", num(c.box_theta)},
          {"box_psi", num(c.box_psi)},
          {"box_e2", num(c.box_e2)},
          {"box_lambda1", num(c.box_lambda1)},
          {"box_lambda2", num(c.box_lambda2)},
          {"p11_min", num(c.p11_min)},
          {"p11_max_factor", num(c.p11_max_factor)},
          {"z2_target", num(c.z2_target)},
          {"t2_start_factor", num(c.t2_start_factor)},
          {"box_z1", num(c.box_z1)},
          {"box_z2", num(c.box_z2)},
          {"direct",
           {{"samples", c.direct.samples},
            {"starts", c.direct.starts},
            {"max_iter", c.direct.max_iter},
            {"seed", c.direct.seed},
            {"tolerance", num(c.direct.tolerance)}}}};
}

}  // namespace

json resolved_parameters_json(const config::Config& cfg) {
  const controllers::ClosedLoopParams& p = cfg.loop;
  const controllers::FacmGains& g = p.gains;
  json runs = json::array();
  for (const auto& r : cfg.runs) {
    json j = {{"controller", str(controllers::to_string(r.controller))},
              {"dhat", str(controllers::to_string(r.dhat))},
              {"label", r.label}};
    j["integrator"] = r.integrator ? integrator_json(*r.integrator) : json(nullptr);
    runs.push_back(j);
  }
  json out = {
      {"plant", {{"J", vec(p.plant.J)}, {"u_max", vec(p.plant.u_max)}, {"cos_theta_min", num(p.plant.cos_theta_min)}}},
      {"reference", reference_json(p.reference)},
      {"disturbance", disturbance_json(p.disturbance)},
      {"controller",
       {{"C1", vec(g.C1)}, {"C2", vec(g.C2)}, {"C3", vec(g.C3)}, {"C4", vec(g.C4)}, {"K1", vec(g.K1)},
        {"K2", vec(g.K2)}, {"K3", vec(g.K3)}, {"K4", vec(g.K4)}, {"b1", vec(g.b1)}, {"m", g.m}, {"n", g.n},
        {"alpha", num(g.alpha())}, {"aux_sign", str(controllers::to_string(g.aux_sign))},
        {"guard_eps", num(g.guard_eps)},
        {"command_filter",
         {{"enabled", p.command_filter.enabled}, {"omega", num(p.command_filter.omega)}, {"zeta", num(p.command_filter.zeta)}}}}},
      {"observer", {{"A1", vec(p.fdo.A1)}, {"A2", vec(p.fdo.A2)}, {"k", vec(p.fdo.k)}, {"sqrt_in_dhat", p.fdo.sqrt_in_dhat}}},
      {"ccfntsm",
       {{"beta1", vec(p.ccfntsm.beta1)}, {"beta2", vec(p.ccfntsm.beta2)}, {"gamma1", vec(p.ccfntsm.gamma1)},
        {"gamma2", vec(p.ccfntsm.gamma2)}, {"k1", vec(p.ccfntsm.k1)}, {"k2", vec(p.ccfntsm.k2)},
        {"rho", num(p.ccfntsm.rho)}, {"l1", num(p.ccfntsm.l1)}, {"l2", num(p.ccfntsm.l2)}, {"L", vec(p.ccfntsm.L)}}},
      {"initial",
       {{"x1", vec(p.initial.x1)}, {"x2", vec(p.initial.x2)}, {"lambda1", vec(p.initial.lambda1)},
        {"lambda2", vec(p.initial.lambda2)}, {"xhat2", vec(p.initial.xhat2.value_or(p.initial.x2))},
        {"dhat", vec(p.initial.dhat)}}},
      {"sampled", {{"enabled", p.sampled.enabled}, {"rate_hz", num(p.sampled.rate_hz)}}},
      {"perturbation",
       {{"effectiveness", vec(p.perturbation.effectiveness)},
        {"inertia_factor", vec(p.perturbation.inertia_factor)},
        {"input_delay", num(p.perturbation.input_delay)}}},
      {"simulation",
       {{"t0", num(cfg.simulation.t0)}, {"horizon", num(cfg.simulation.horizon)},
        {"output_dt", num(cfg.simulation.output_dt)}, {"max_rows", cfg.simulation.max_rows},
        {"integrator", integrator_json(cfg.simulation.integrator)}}},
      {"runs", runs},
      {"metrics", {{"settle_band", num(cfg.metrics.settle_band)}, {"observer_after", num(cfg.metrics.observer_after)},
                   {"steady_after", num(cfg.metrics.steady_after)}}},
      {"certify", certify_json(cfg.certify)},
  };
  return out;
}

json provenance_json(const config::Config& cfg) {
  json warnings = json::array();
  for (const auto& w : cfg.warnings) warnings.push_back(w.str());
  return {{"config", cfg.path},
          {"config_sha256", cfg.sha256},
          {"name", cfg.name},
          {"title", cfg.title},
          {"version", tool_version()},
          {"git_revision", git_revision()},
          {"resolved_parameters", resolved_parameters_json(cfg)},
          {"defaults_applied", cfg.defaults_applied},
          {"warnings", warnings}};
}

}  // namespace quadcert::reports
