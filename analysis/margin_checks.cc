#include "analysis/margin_checks.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <cstdio>
#include <limits>

#include "common/validate.h"

namespace quadcert::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A number for a note: 4 significant digits (the JSON row carries the full value).
std::string g4(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string kind_names() {
  std::string s;
  for (int i = 0; i < kMarginKinds; ++i) s += (s.empty() ? "" : ", ") + std::string(to_string(static_cast<MarginKind>(i)));
  return s;
}

std::string spec_text(const MarginSpec& s) {
  std::string t;
  if (s.error_enabled) t = "|x1 - x1d| <= " + g4(s.error_bound) + " rad from " + g4(s.error_after) + " s";
  if (s.settle_enabled)
    t += (t.empty() ? "" : ", ") + std::string("settled within ") + g4(s.settle_band) + " rad by " + g4(s.settle_by) + " s";
  return t + ", no divergence beyond " + g4(s.divergence_bound) + " rad";
}

bool is_form_or_keyword(const std::string& t) {
  return t == "printed" || t == "optimised" || t == "sound" || t == "all" || t == "none";
}

}  // namespace

bool MarginThresholds::any() const {
  return std::any_of(value.begin(), value.end(), [](const std::optional<double>& v) { return v.has_value(); });
}

std::vector<MarginKind> MarginThresholds::kinds() const {
  std::vector<MarginKind> out;
  for (int i = 0; i < kMarginKinds; ++i)
    if (value[static_cast<std::size_t>(i)]) out.push_back(static_cast<MarginKind>(i));
  return out;
}

bool smaller_is_better(MarginKind k) {
  switch (k) {
    case MarginKind::kTorqueLimit:
    case MarginKind::kEffectivenessLo:
    case MarginKind::kInertiaXLo:
    case MarginKind::kInertiaYLo:
    case MarginKind::kInertiaZLo:
    case MarginKind::kInertiaJointLo: return true;
    default: return false;
  }
}

BisectionParams margin_scan(MarginKind k, const MarginsParams& mp) {
  // as compute_margins (analysis/margins.cc) builds it
  BisectionParams b = default_scan(k);
  b.scan_points = mp.scan_points;
  b.rtol = mp.rtol;
  if (b.start == 0.0) b.atol = 1e-3 * b.first * mp.rtol;
  if (const auto& o = mp.scan[static_cast<std::size_t>(k)]) b = *o;
  return b;
}

Problems MarginThresholds::validate(const MarginsParams& mp, std::string_view prefix) const {
  Problems out;
  for (int i = 0; i < kMarginKinds; ++i) {
    const auto& v = value[static_cast<std::size_t>(i)];
    if (!v) continue;
    const MarginKind k = static_cast<MarginKind>(i);
    const BisectionParams b = margin_scan(k, mp);
    const double lo = std::min(b.start, b.limit), hi = std::max(b.start, b.limit);
    if (!(std::isfinite(*v) && *v >= lo && *v <= hi))
      out.push_back({join_field(prefix, to_string(k)), format_value(*v),
                     "must lie in [" + g4(lo) + ", " + g4(hi) + "]: the scan of margin " + std::string(to_string(k)) +
                         " runs from the file's value " + g4(b.start) + " to its limit " + g4(b.limit) +
                         ", a threshold outside cannot be decided"});
  }
  return out;
}

proofs::Check margin_check(const MarginResult& r, double tau, const MarginSpec& spec, const std::string& run_label,
                           const BisectionParams& scan) {
  const EdgeResult& e = r.edge;
  const std::string name(to_string(r.kind));
  const std::string unit(margin_unit(r.kind));
  const std::string u = unit == "1" ? "" : " " + unit;
  const bool down = smaller_is_better(r.kind);
  proofs::Check c;
  c.id = "M." + name;
  c.channel = "all";
  c.form = proofs::CheckForm::kMargin;
  c.ref = "ANALYSIS.md §E: margin by scan + bisection (analysis/margins.h)";
  c.latex = std::string("v^*_{\\mathrm{") + name + "}} " + (down ? "\\le" : "\\ge") + " \\tau = " + g4(tau);
  c.evidence = proofs::CheckEvidence::kSimulated;
  c.value = e.status == EdgeStatus::kNominalFails ? kNaN : e.value;
  c.margin = down ? tau - c.value : c.value - tau;
  c.holds = std::isfinite(c.margin) && c.margin >= 0;
  std::string n = name + " (" + std::string(margin_description(r.kind)) + ") on the run '" + run_label + "', spec " +
                  spec_text(spec) + ": ";
  switch (e.status) {
    case EdgeStatus::kNominalFails:
      if (e.message.rfind("not applicable", 0) == 0) c.evidence = proofs::CheckEvidence::kNotApplicable;
      n += "no margin: " + e.message;
      break;
    case EdgeStatus::kNoEdge:
      n += "v* >= " + g4(e.value) + u + " (no edge up to the scan's limit; the value is a bound)";
      break;
    case EdgeStatus::kFound:
    case EdgeStatus::kNonMonotone:
      n += "v* = " + g4(e.value) + u + ", bracket [" + g4(e.passing) + ", " + g4(e.failing) + "]" + u + ", tolerance " +
           g4(e.tolerance) + u;
      if (e.status == EdgeStatus::kNonMonotone)
        n += "; NON-MONOTONE: the spec passes again beyond the first failing value (the first edge is reported)";
      break;
  }
  n += "; " + std::to_string(e.evaluations) + " simulations (scan of " + std::to_string(scan.scan_points) + " points); threshold " +
       g4(tau) + u + (down ? ": smaller is better, margin = threshold - v*" : ": larger is better, margin = v* - threshold");
  if (!c.holds && (e.status == EdgeStatus::kFound || e.status == EdgeStatus::kNonMonotone)) {
    const bool inside = down ? (tau > e.failing && tau < e.passing) : (tau > e.passing && tau < e.failing);
    n += inside ? "; FAILS: the threshold lies inside the bisection bracket (undecided at this tolerance, graded fails)"
                : "; FAILS: the spec fails before the threshold is reached";
  } else if (!c.holds) {
    n += "; FAILS";
  }
  c.note = n;
  if (!c.holds) c.hint = margin_hint(r.kind, c.value, tau, unit);
  return c;
}

proofs::Check proved_margin_check(const MarginResult& r, double tau, const MarginSpec& spec, const std::string& run_label,
                                  const BisectionParams& scan) {
  proofs::Check c = margin_check(r, tau, spec, run_label, scan);  // id, form, latex; the simulated side for the note
  const std::string unit(margin_unit(r.kind));
  const std::string u = unit == "1" ? "" : " " + unit;
  const bool down = smaller_is_better(r.kind);
  c.ref = "margin proved by bisection over reachable tubes (analysis/margin_proof.h, docs/proofs/reach.md)";
  const std::string simulated_note = c.note;
  c.hint = {};
  if (!r.proved) {  // compute_margins was not asked for the proved side: an internal error of the caller
    c.evidence = proofs::CheckEvidence::kNotApplicable;  // no proof either way
    c.value = c.margin = kNaN;
    c.holds = false;
    c.note = "no proved edge was computed";
    return c;
  }
  const ProvedEdge& p = *r.proved;
  const bool is_decided = decided(p.status);
  // an undecided bisection proves nothing either way: not_applicable, the note gives the status
  c.evidence = is_decided ? proofs::CheckEvidence::kProved : proofs::CheckEvidence::kNotApplicable;
  c.value = is_decided ? p.edge : kNaN;
  c.margin = down ? tau - c.value : c.value - tau;
  c.holds = is_decided && std::isfinite(c.margin) && c.margin >= 0;
  c.note = fmt::format("PROVED edge v* = {}{} for every disturbance of the class and every start of reach.start ({}, {} tubes, "
                       "{:.1f} s): {}; {}. Simulated side: {}",
                       g4(p.edge), u, to_string(p.status), p.proofs.size(), p.seconds, p.message, p.class_note, simulated_note);
  if (!c.holds) {
    c.hint = margin_hint(r.kind, c.value, tau, unit);
    c.hint.text = fmt::format("the proved v* = {}{} must reach the threshold {}{}; the simulated side gives {}{} (a proved edge "
                              "is at most what the tube can enclose: a finer reach.step or a smaller start box can raise it)",
                              g4(c.value), u, g4(tau), u, g4(r.edge.value), u);
  }
  return c;
}

proofs::Hint margin_hint(MarginKind kind, double value, double tau, const std::string& unit) {
  // No derivative is computed for a simulated margin (each parameter would cost two more scans of
  // bisections); the hint says what the row needs and what usually moves it, and that it is not
  // computed; every margin row, M.input_delay included, gets one (no hint is null).
  const std::string u = unit == "1" ? "" : " " + unit;
  std::string moves;
  switch (kind) {
    case MarginKind::kInputDelay:
    case MarginKind::kSamplingPeriod:
      moves = "a lower loop bandwidth usually buys delay and sampling tolerance (smaller C1, C3, or a smaller "
              "observer.k), at the price of slower tracking";
      break;
    case MarginKind::kDisturbance:
    case MarginKind::kManoeuvre:
    case MarginKind::kTorqueLimit:
      moves = "more torque authority (plant.u_max, within what motors: produce) or stiffer gains (C1, C3, observer.k) "
              "usually raise it";
      break;
    default:
      moves = "gains with more robustness to the plant's parameters (typically a faster observer, observer.k) usually "
              "widen it";
      break;
  }
  proofs::Hint h;
  h.margin_unit = unit;
  h.text = fmt::format("the measured v* = {}{} must reach the threshold {}{}; no derivative is computed for a simulated "
                       "margin ({}); re-run quadcert margins after a change to see the new v*",
                       g4(value), u, g4(tau), u, moves);
  return h;
}

bool is_margin_token(const std::string& token) {
  const std::string t = (!token.empty() && token[0] == '-') ? token.substr(1) : token;
  return t.rfind("M.", 0) == 0;
}

bool is_reach_token(const std::string& token) {
  const std::string t = (!token.empty() && token[0] == '-') ? token.substr(1) : token;
  return t.rfind("R.", 0) == 0;
}

const std::vector<std::string>& reach_row_families() {
  static const std::vector<std::string> f{"R.peak_error", "R.settle", "R.attitude_domain", "R.torque", "R.observer"};
  return f;
}

Problems validate_policy_tokens(const std::vector<std::string>& tokens, const MarginThresholds& th,
                                const std::string& field, const std::string& thresholds_field) {
  Problems out = proofs::Policy{tokens}.validate(field);
  if (!out.empty()) return out;
  // rows of every check proofs::certify can emit, to test the other tokens against (as certify does)
  std::vector<proofs::Check> probe;
  for (const std::string& id : proofs::known_check_ids())
    for (const char* ch : {"p", "q", "r", "all"})
      for (const char* form : {"printed", "optimised", "sound"}) {
        proofs::Check c;
        c.id = id;
        c.channel = ch;
        c.form = *proofs::parse_check_form(form);
        probe.push_back(c);
      }
  std::vector<std::string> with;  // the M rows that would exist
  for (const MarginKind k : th.kinds()) with.push_back("M." + std::string(to_string(k)));
  const std::string have = with.empty() ? "none" : [&] {
    std::string s;
    for (const auto& w : with) s += (s.empty() ? "" : ", ") + w;
    return s;
  }();
  for (const std::string& t : tokens) {
    const std::string tok = (!t.empty() && t[0] == '-') ? t.substr(1) : t;
    if (is_form_or_keyword(tok)) continue;
    if (is_reach_token(tok)) {
      std::string id = tok, channel;
      if (const auto colon = tok.find(':'); colon != std::string::npos) {
        id = tok.substr(0, colon);
        channel = tok.substr(colon + 1);
      }
      const auto& fam = reach_row_families();
      const bool prefix = !id.empty() && id.back() == '*';
      const std::string stem = prefix ? id.substr(0, id.size() - 1) : id;
      const bool known = prefix ? std::any_of(fam.begin(), fam.end(), [&](const std::string& f) { return f.rfind(stem, 0) == 0; })
                                : std::find(fam.begin(), fam.end(), id) != fam.end();
      if (!known)
        out.push_back({field, t, "names no reachable-tube row (R.peak_error, R.settle, R.attitude_domain, R.torque, R.observer, R.*)"});
      else if (!channel.empty() && channel != "p" && channel != "q" && channel != "r" && channel != "all")
        out.push_back({field, t, "a reachable-tube row's channel is p, q, r or all"});
      continue;
    }
    if (is_margin_token(tok)) {
      std::string id = tok, channel;
      if (const auto colon = tok.find(':'); colon != std::string::npos) {
        id = tok.substr(0, colon);
        channel = tok.substr(colon + 1);
      }
      if (!channel.empty() && channel != "all") {
        out.push_back({field, t, "margin rows have channel all only (M.<margin> or M.<margin>:all)"});
        continue;
      }
      if (!id.empty() && id.back() == '*') {
        const std::string prefix = id.substr(0, id.size() - 1);
        if (std::none_of(with.begin(), with.end(), [&](const std::string& w) { return w.rfind(prefix, 0) == 0; }))
          out.push_back({field, t,
                         "names no margin row: no margin with a threshold matches (rows with a threshold in " +
                             thresholds_field + ": " + have + ")"});
        continue;
      }
      const std::string name = id.substr(2);
      bool known = false;
      for (int i = 0; i < kMarginKinds; ++i) known = known || to_string(static_cast<MarginKind>(i)) == name;
      if (!known) {
        out.push_back({field, t, "names no margin (margins: " + kind_names() + ")"});
        continue;
      }
      if (std::find(with.begin(), with.end(), id) == with.end())
        out.push_back({field, t,
                       "has no threshold: a margin row needs " + join_field(thresholds_field, name) +
                           " (the value the margin must reach; rows with a threshold: " + have + ")"});
      continue;
    }
    proofs::apply_policy(probe, proofs::Policy{{tok}});
    if (std::none_of(probe.begin(), probe.end(), [](const proofs::Check& c) { return c.required; }))
      out.push_back({field, t,
                     "names no check (forms printed/optimised/sound, all, none, ids such as T1s.direct, T2.Pi:q, "
                     "T2s.*, or margin rows M.<margin> with a threshold)"});
  }
  return out;
}

CertifyWithMargins certify_with_margins(const controllers::Scenario& scenario, const proofs::CertifyParams& params,
                                        const proofs::CertifyOptions& opts, const MarginGate& gate) {
  if (opts.require && opts.require->empty())
    throw InputError("--require", "", "is empty (it would require no check and certify anything); use \"none\" "
                                      "to require nothing on purpose");
  const std::vector<std::string> tokens = opts.require ? *opts.require : params.policy.require;
  const std::string field = opts.require ? "--require" : "certify.require";
  // every problem at once, before any computation
  Problems pr = validate_policy_tokens(tokens, gate.thresholds, field, gate.thresholds_field);
  const std::vector<MarginKind> kinds = gate.thresholds.kinds();
  if (!kinds.empty()) {
    const Problems more = gate.params.validate("margins"), th = gate.thresholds.validate(gate.params, gate.thresholds_field);
    pr.insert(pr.end(), more.begin(), more.end());
    pr.insert(pr.end(), th.begin(), th.end());
  }
  throw_if_any(pr);
  const controllers::RunSpec* run = nullptr;
  if (!kinds.empty()) {
    try {
      run = &scenario.run(gate.controller);
    } catch (const InputError&) {
      throw InputError("margins.controller", gate.controller, "is not a run of this parameter file");
    }
  }

  // the theorems' rows on the policy without its M tokens (they name rows certify does not make)
  std::vector<std::string> rest;
  for (const std::string& t : tokens)
    if (!is_margin_token(t) && !is_reach_token(t)) rest.push_back(t);
  if (rest.empty()) rest.push_back("none");
  proofs::CertifyParams p = params;
  proofs::CertifyOptions o = opts;
  if (o.require) o.require = rest;
  else p.policy.require = rest;
  CertifyWithMargins out;
  out.result = proofs::certify(scenario, p, o);

  if (!kinds.empty()) {
    MarginsParams mp = gate.params;
    mp.margins = kinds;
    if (gate.evidence != proofs::CheckEvidence::kProved) mp.proved.reset();  // the proved side only when the rows use it
    else if (!mp.proved)
      throw InputError("margins.evidence", "proved", "needs the proved side's settings (MarginsParams::proved, from reach:)");
    const controllers::ClosedLoopParams loop = scenario.loop_for(*run);
    out.margins = compute_margins(loop, scenario.simulation_for(*run), mp);
    for (const MarginResult& m : out.margins->margins) {
      const double tau = *gate.thresholds.value[static_cast<std::size_t>(m.kind)];
      out.result.checks.push_back(gate.evidence == proofs::CheckEvidence::kProved
                                      ? proved_margin_check(m, tau, mp.spec, run->label, margin_scan(m.kind, mp))
                                      : margin_check(m, tau, mp.spec, run->label, margin_scan(m.kind, mp)));
    }
  }
  // the whole policy on all rows: the non-M tokens mark the theorems' rows as before (an M token
  // matches M rows only), so certify's own verdict on them, and its summary, stand
  proofs::CertifyResult& r = out.result;
  r.policy.require = tokens;
  proofs::apply_policy(r.checks, r.policy);
  r.certified = proofs::certified(r.checks);
  for (const proofs::Check& c : r.checks)
    if (c.id.rfind("M.", 0) == 0 && c.required && !c.holds)
      r.failed_summary += (r.failed_summary.empty() ? "" : ", ") + c.id + "[" + c.channel + "]";
  if (run) r.runs_note += "; margins on the run '" + run->label + "'";
  return out;
}

}  // namespace quadcert::analysis
