#include "studies/certify.h"

#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <optional>

#include "analysis/attainable_moments.h"
#include "configs/margins_section.h"
#include "proofs_numeric/attitude_guarantee.h"
#include "configs/reach_section.h"

namespace quadcert::studies {
namespace {

/// Appends a row whose `required` is already decided: a failing required row joins the summary,
/// and the verdict is recomputed.
void append_row(const proofs::Check& c, proofs::CertifyResult& r) {
  if (c.required && !c.holds) r.failed_summary += (r.failed_summary.empty() ? "" : ", ") + c.id + "[" + c.channel + "]";
  r.checks.push_back(c);
  r.certified = proofs::certified(r.checks);
}

/// Appends a row after the certificate's policy decides whether it is required; only a failing
/// required row keeps its hint.
void append_policy_row(proofs::Check c, proofs::CertifyResult& r) {
  std::vector<proofs::Check> row{std::move(c)};
  proofs::apply_policy(row, r.policy);
  if (!row[0].required || row[0].holds) row[0].hint = {};
  append_row(row[0], r);
}

}  // namespace

CertifyResult run_certify(const config::Config& cfg, const proofs::CertifyOptions& opts) {
  const config::MarginsConfig mc = read_margins(cfg);
  analysis::MarginGate gate;
  gate.controller = mc.controller;
  gate.params = mc.params;
  gate.thresholds = mc.thresholds;
  gate.evidence = mc.evidence;
  const bool has_reach = cfg.reach.IsDefined() && !cfg.reach.IsNull() && !cfg.fig3;
  std::optional<config::ReachConfig> rc;
  if (has_reach) rc = config::read_reach(cfg);
  const bool reach_rows = rc && rc->certify;
  // A policy token naming R rows that will not exist would require nothing: bad input.
  const std::vector<std::string>& tokens = opts.require ? *opts.require : cfg.certify.policy.require;
  for (const std::string& t : tokens)
    if (analysis::is_reach_token(t) && !reach_rows)
      throw InputError(opts.require ? "--require" : "certify.require", t,
                       has_reach ? "names a reachable-tube row, but reach.certify is false"
                                 : "names a reachable-tube row, but the file has no reach: section");
  analysis::CertifyWithMargins out = analysis::certify_with_margins(cfg, cfg.certify, opts, gate);
  if (reach_rows) {
    const config::RunSpec& run = cfg.run(rc->run);
    out.reach = analysis::reach_study(cfg.loop_for(run), rc->study);
    const bool default_policy = !opts.require && cfg.certify.policy.require == proofs::Policy{}.require;
    add_reach_rows(*out.reach, run.label, default_policy, out.result);
  }
  if (mc.motors) add_producible_row(*mc.motors, cfg.loop.plant.u_max, out.result);
  add_attitude_band_row(cfg.certify.box_lambda1, cfg.metrics.settle_band, out.result);
  return out;
}

void add_producible_row(const analysis::MotorsParams& motors, const Vec3d& u_max, proofs::CertifyResult& r) {
  proofs::Check c;
  c.id = "S.producible";
  c.channel = "all";
  c.form = proofs::CheckForm::kSound;
  c.ref = "the torque limit (9) against the rotors: the attainable moment set of motors: (analysis/attainable_moments.h)";
  c.latex = R"(s^{*}=\max\{s: s\,[-u_{\max},u_{\max}]\subseteq\mathcal A\}\ge1)";
  c.evidence = proofs::CheckEvidence::kComputed;
  try {
    const analysis::AttainableSet a = analysis::attainable_moments(motors, u_max);
    c.value = a.box_scale;
    c.margin = a.box_scale - 1.0;
    c.holds = a.box_scale >= 1.0;
    c.note = fmt::format("the rotors produce {:.3g} of the u_max box [{:.4g}, {:.4g}, {:.4g}] N·m at hover (largest "
                         "scale s* of the box inside the attainable set){}",
                         a.box_scale, u_max[0], u_max[1], u_max[2],
                         c.holds ? "" : " — the certificate's torque limit is NOT producible by the airframe: every row "
                                        "above assumes torques it cannot make");
    if (!c.holds)
      c.hint.text = fmt::format("lower plant.u_max to at most [{:.4g}, {:.4g}, {:.4g}] N·m (s* × u_max, what the rotors "
                                "produce), or state the real rotors (motors.thrust_max, motors.arm_length)",
                                a.box_scale * u_max[0], a.box_scale * u_max[1], a.box_scale * u_max[2]);
  } catch (const NumericalError& e) {
    c.value = c.margin = std::numeric_limits<double>::quiet_NaN();
    c.evidence = proofs::CheckEvidence::kNotApplicable;
    c.note = std::string("not applicable: the attainable moment set is degenerate: ") + e.what();
  }
  append_policy_row(c, r);
}

void add_attitude_band_row(double lambda1_bound, double band, proofs::CertifyResult& r) {
  append_policy_row(proofs::attitude_band_row(r.checks, lambda1_bound, band), r);
}

void add_reach_rows(const analysis::ReachStudyResult& st, const std::string& run_label, bool default_policy,
                    proofs::CertifyResult& r) {
  static const char* const kChannel[3] = {"p", "q", "r"};
  std::vector<proofs::Check> rows;
  for (const analysis::ReachRow& row : st.rows) {
    proofs::Check c;
    const std::size_t br = row.id.find('[');
    c.id = row.id.substr(0, br);
    c.channel = br == std::string::npos ? "all" : kChannel[row.id[br + 1] - '0'];
    c.form = proofs::CheckForm::kTube;
    c.value = row.value;
    c.margin = std::isfinite(row.limit) && std::isfinite(row.value) ? row.limit - row.value
                                                                      : std::numeric_limits<double>::quiet_NaN();
    c.holds = row.holds;
    c.ref = "reachable tube of the run '" + run_label + "' for every start and disturbance of reach: (docs/proofs/reach.md)";
    c.note = row.claim + "; " + row.note;
    if (std::isfinite(row.attack))
      c.note += fmt::format("; best attack in the class {:.4g} (ratio_to_attack {:.3g}): the truth lies in [attack, value]",
                            row.attack, row.ratio_to_attack);
    // a tube row is proved, refuted or undecided; undecided says nothing either way
    c.evidence = row.evidence == analysis::ReachVerdict::kProved    ? proofs::CheckEvidence::kProved
                 : row.evidence == analysis::ReachVerdict::kRefuted ? proofs::CheckEvidence::kRefuted
                                                                    : proofs::CheckEvidence::kNotApplicable;
    rows.push_back(c);
  }
  if (default_policy) {
    for (proofs::Check& c : rows) c.required = c.id == "R.peak_error" || c.id == "R.settle" || c.id == "R.attitude_domain";
  } else {
    // The policy's own tokens, left to right, on the R rows alone (their form "tube" is matched by
    // no form token: only all, none and R tokens touch them).
    proofs::apply_policy(rows, r.policy);
  }
  for (const proofs::Check& c : rows) append_row(c, r);
  r.runs_note += "; reachable tube on the run '" + run_label + "' (" + std::string(analysis::to_string(st.status)) + ")";
}

}  // namespace quadcert::studies
