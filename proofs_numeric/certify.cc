#include "proofs_numeric/certify.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/reference.h"
#include "common/validate.h"
#include "proofs_numeric/bound_series.h"
#include "proofs_numeric/certify_conditions.h"
#include "proofs_numeric/certify_hints.h"
#include "proofs_numeric/certify_rows.h"
#include "proofs_numeric/certify_scope.h"
#include "proofs_numeric/certify_t1_sound.h"
#include "proofs_numeric/certify_t2.h"
#include "proofs_numeric/settling_row.h"
#include "proofs_numeric/theorem2.h"

namespace quadcert::proofs {

using controllers::Record;
using namespace certify_rows;


namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

Problems CertifyParams::validate(const std::string& prefix) const {
  Problems out = policy.validate(prefix + ".require");
  check_positive(out, prefix + ".d31", d31);
  check_positive(out, prefix + ".d32", d32);
  if (!(lemma4_theta > 0 && lemma4_theta < 1))
    out.push_back({prefix + ".lemma4_theta", format_value(lemma4_theta), "must be in (0, 1)"});
  if (!(theta_max > 0 && theta_max < 1.5))
    out.push_back({prefix + ".theta_max", format_value(theta_max), "must be in (0, 1.5) rad (A(x1) is singular at π/2)"});
  check_positive(out, prefix + ".box.phi", box_phi);
  if (!(box_theta > 0 && box_theta < 1.5))
    out.push_back({prefix + ".box.theta", format_value(box_theta), "must be in (0, 1.5) rad"});
  check_positive(out, prefix + ".box.psi", box_psi);
  check_positive(out, prefix + ".box.e2", box_e2);
  check_nonnegative(out, prefix + ".box.lambda1", box_lambda1);
  check_nonnegative(out, prefix + ".box.lambda2", box_lambda2);
  check_nonnegative(out, prefix + ".p11_min", p11_min);
  if (!(p11_max_factor > 0.5)) out.push_back({prefix + ".p11_max_factor", format_value(p11_max_factor), "must be > 0.5"});
  check_nonnegative(out, prefix + ".z2_target", z2_target);
  if (!(t2_start_factor > 1 && t2_start_factor <= 1e6))
    out.push_back({prefix + ".t2_start_factor", format_value(t2_start_factor), "must be in (1, 1e6]"});
  if (!(box_z1 > 1e-9)) out.push_back({prefix + ".box.z1", format_value(box_z1), "must be > 1e-9"});
  check_positive(out, prefix + ".box.z2", box_z2);
  const Problems d = direct.validate(prefix + ".direct");
  out.insert(out.end(), d.begin(), d.end());
  const Problems tp = t1_proof.validate(prefix + ".t1_proof");
  out.insert(out.end(), tp.begin(), tp.end());
  return out;
}


CertifyResult certify(const controllers::Scenario& cfg, const CertifyParams& params, const CertifyOptions& opts) {
  const CertifyParams s = resolve_certify_params(params, opts);
  const std::vector<std::string> known = known_check_ids();
  std::vector<Check> checks;
  std::vector<BoundSeries> series;  // the time bounds as curves for the report (bound_series.h)

  // ---------------------------------------------------------------- the simulated runs
  const CertifiedRuns runs = select_certified_runs(cfg, s);
  const controllers::RunSpec* t1_run = runs.t1 >= 0 ? &cfg.runs[static_cast<std::size_t>(runs.t1)] : &runs.synth1;
  const controllers::RunSpec& synth = runs.synth1;
  auto run_sim = [&](const controllers::RunSpec& run, controllers::ClosedLoopParams loop) {
    controllers::SimulationParams sp = cfg.simulation_for(run);
    if (sp.output_dt <= 0) sp.output_dt = 1e-3;
    auto res = controllers::simulate(loop, sp);
    if (!res.ok) throw NumericalError("simulation of " + run.label + " failed: " + res.message, res.t_end, res.variable);
    return res;
  };
  const controllers::ClosedLoopParams loop1 = cfg.loop_for(*t1_run);
  const auto sim1 = run_sim(*t1_run, loop1);
  const double t0 = cfg.simulation.t0, horizon = cfg.simulation.horizon;
  const controllers::FacmGains& g = loop1.gains;
  const controllers::ClosedLoopParams ap = t1_analysis_loop(loop1);
  const bool with_z = t1_run->dhat != controllers::DisturbanceEstimate::kKnown;
  const std::string run_note = fmt::format(" (trajectory: {})", t1_run->label);

  // ---------------------------------------------------------------- Theorem 1, per channel
  T1Constants printed;
  printed.d31 = s.d31;
  printed.d32 = s.d32;
  for (int j = 0; j < 3; ++j) {
    const double V0 = v1_of(sim1.records.front(), j);
    t1_channel_rows(checks, CheckForm::kPrinted, j, g, printed, sim1.records, ap, s, t0, horizon, V0, run_note);
    const T1Optimum opt = optimise_t1_printed(ChannelGains::of(g, j), g.m, g.n, sim1.records,
                                                              j, s.lemma4_theta, V0, horizon);
    t1_channel_rows(checks, CheckForm::kOptimised, j, g, opt.constants, sim1.records, ap, s, t0, horizon, V0,
                    "; objective: smallest V_res·max(1, T/horizon) (Lemma 4)");
  }

  // ---------------------------------------------------------------- Theorem 1, sound (joint)
  HintContext hints;  // what the rows' computations take from the runs (for the hints of failing rows)
  t1_sound_rows(T1SoundInputs{s, loop1, ap, sim1.records, with_z, t0, horizon, run_note}, checks, series, hints);

  // ---------------------------------------------------------------- Assumption 1 and Theorem 2
  const model::Disturbance dist(cfg.loop.disturbance);
  const Vec3d vartheta = dist.rate_bound(t0, t0 + horizon);
  const auto jumps = dist.jumps(t0, t0 + horizon);
  const controllers::RunSpec* t2_run = runs.t2 >= 0 ? &cfg.runs[static_cast<std::size_t>(runs.t2)] : &runs.synth2;
  const controllers::RunSpec& synth2 = runs.synth2;
  const controllers::ClosedLoopParams loop2 = cfg.loop_for(*t2_run);
  const auto sim2 = (t2_run == t1_run) ? sim1 : run_sim(*t2_run, loop2);
  const std::string t2_note = fmt::format(" (trajectory: {}{})", t2_run->label, t2_run == &synth2 ? ", added" : "");
  // segments between jumps of d (Assumption 1 holds inside each)
  std::vector<double> cuts{t0};
  for (const auto& jp : jumps) cuts.push_back(jp.time);
  cuts.push_back(t0 + horizon + 1.0);

  // ---------------------------------------------------------------- torque authority
  {
    const AuthorityMaxima mx = authority_rows(checks, loop1, dist, t0, horizon, {&sim1.records, &sim2.records});
    hints.xdd_max = mx.xdd_max;
    hints.b_max = mx.b_max;
  }

  // ---------------------------------------------------------------- scope: what no theorem covers
  {
    // the runs the theorems were checked on (comparison runs of other laws are not certified)
    std::vector<std::string> sampled_runs, filter_runs, other_law_runs;
    for (const auto* lp : {&loop1, &loop2}) {
      const std::string& label = lp == &loop1 ? t1_run->label : t2_run->label;
      if (lp == &loop2 && t2_run == t1_run) continue;
      if (lp->sampled.enabled) sampled_runs.push_back(label);
      if (lp->command_filter.enabled) filter_runs.push_back(label);
    }
    if (t1_run == &synth)
      for (const auto& r : cfg.runs) other_law_runs.push_back(r.label);
    scope_rows(checks, sampled_runs, filter_runs, other_law_runs);
  }

  // ---------------------------------------------------------------- Assumption 1 and Theorem 2, per channel
  for (int j = 0; j < 3; ++j)
    t2_channel_rows(T2ChannelInputs{s, loop2, sim2.records, jumps, cuts, vartheta[j],
                                    std::string(model::to_string(cfg.loop.disturbance.kind)), t2_note, j},
                    checks, series);

  // ---------------------------------------------------------------- policy
  for (const Check& c : checks)
    if (std::find(known.begin(), known.end(), c.id) == known.end())
      throw std::logic_error("certify: check id " + c.id + " missing from known_check_ids()");
  // a row the simulation refutes is failed, never "vacuous"
  for (Check& c : checks)
    if (c.evidence == CheckEvidence::kRefuted && c.vacuous) grade_contradicted(c);
  apply_policy(checks, s.policy);
  hints.scenario = &cfg;
  hints.loop1 = &loop1;
  hints.loop2 = &loop2;
  hints.t0 = t0;
  hints.horizon = horizon;
  hints.p11_min = s.p11_min;
  hints.p11_max_factor = s.p11_max_factor;
  hints.z2_target = s.z2_target;
  for (Check& c : checks)
    if (c.required && !c.holds) c.hint = hint_for(c, hints);
  CertifyResult out;
  for (BoundSeries& sr : series)  // a series has its row's final evidence (after premise_refuted, …)
    for (const Check& c : checks)
      if (c.id == sr.check_id && c.channel == sr.channel) sr.evidence = c.evidence;
  out.series = std::move(series);
  out.checks = checks;
  out.certified = certified(checks);
  for (const Check& c : checks)
    if (c.required && !c.holds)
      out.failed_summary += fmt::format("{}{}[{}]", out.failed_summary.empty() ? "" : ", ", c.id, c.channel);
  out.policy = s.policy;
  out.runs_note = fmt::format("Theorem 1 on the run '{}'{}; Theorem 2 on the run '{}'{}", t1_run->label,
                              t1_run == &synth ? " (ADDED: the file has no FACM/FDOACM run; gains of the file's loop)"
                                               : " (from the file)",
                              t2_run->label,
                              t2_run == &synth2 ? " (ADDED: the file has no FDOACM run with the observer)" : " (from the file)");
  return out;
}

std::vector<std::string> known_check_ids() {
  return {"T1.h1",          "T1.h2",          "T1.residual",       "T1.settling_bound",  "T1.direct",
          "G.attitude_band", "S.producible", "T1s.domain",     "T1s.h1",         "T1s.h2",            "T1s.residual",       "T1s.settling_bound",
          "T1s.direct",     "T1s.invariant_domain", "A1.rate_bound",  "T2.P",              "T2.Pi",              "T2.time_bound",
          "T2.time_bound_printed_eq",         "T2.direct",         "T2s.P",              "T2s.Pi",
          "T2s.residual",   "T2s.time_bound", "T2s.time_bound_z0", "T2s.direct",
          "T1s.settling_comparison",          "T1s.exponential_phase",              "T2s.residual_levels",
          "T2s.time_bound_levels",            "T2s.time_bound_levels_z0",           "S.authority",
          "S.sampled_data",                   "S.command_filter",                   "S.other_law"};
}

}  // namespace quadcert::proofs
