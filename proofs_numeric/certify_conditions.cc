#include "proofs_numeric/certify_conditions.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/validate.h"
#include "proofs_numeric/certify_rows.h"
#include "proofs_numeric/certify_scope.h"
#include "proofs_numeric/sym2.h"

namespace quadcert::proofs {

using certify_rows::g4;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kRefT1 = "Theorem 1, eq. (27)";
const char* const kLatexH1 = R"(h_1=\min\{2c_1-k_1^2\omega_1-b_1^2\omega_b,\;2c_3-k_3^2\omega_3\}>0)";
const char* const kLatexH2 =
    R"(h_2=2^{\frac{m+n}{2n}}\min\{c_2-k_2\tfrac{n}{m+n}d_{31}^{-m/n},\;c_4-k_4\tfrac{n}{m+n}d_{32}^{-m/n}\}>0)";
const char* const kRefT2s = "Theorem 2, sound replacement of (34)/(44) (docs/proofs/theorem2.md)";

/// One empty row per (id, channel, form) certify can emit: the set a policy token is matched against.
std::vector<Check> every_check() {
  std::vector<Check> out;
  for (const std::string& id : known_check_ids())
    for (const char* ch : {"p", "q", "r", "all"})
      for (const char* form : {"printed", "optimised", "sound"}) {
        Check c;
        c.id = id;
        c.channel = ch;
        c.form = *parse_check_form(form);
        out.push_back(c);
      }
  return out;
}
}  // namespace

CertifyParams resolve_certify_params(const CertifyParams& params, const CertifyOptions& opts) {
  CertifyParams s = params;
  throw_if_any(s.validate("certify"));
  if (opts.require) {
    if (opts.require->empty())
      throw InputError("--require", "", "is empty (it would require no check and certify anything); use \"none\" "
                                        "to require nothing on purpose");
    s.policy.require = *opts.require;
    throw_if_any(s.policy.validate("--require"));
  }
  // Every token of the policy must name a check: validated before any computation (exit 2 at once).
  std::vector<Check> probe = every_check();
  for (const std::string& t : s.policy.require) {
    const std::string tok = (!t.empty() && t[0] == '-') ? t.substr(1) : t;
    if (tok == "printed" || tok == "optimised" || tok == "sound" || tok == "all" || tok == "none") continue;
    apply_policy(probe, Policy{{tok}});
    if (std::none_of(probe.begin(), probe.end(), [](const Check& c) { return c.required; }))
      throw InputError(opts.require ? "--require" : "certify.require", t,
                       "names no check (forms printed/optimised/sound, all, none, or ids such as T1s.direct, T2.Pi:q, "
                       "T2s.*)");
  }
  if (opts.samples > 0) {
    s.direct.samples = opts.samples;
    s.direct.starts = std::min(s.direct.starts, opts.samples);
  }
  return s;
}

CertifiedRuns select_certified_runs(const controllers::Scenario& cfg, const CertifyParams& s) {
  CertifiedRuns out;
  for (std::size_t i = 0; i < cfg.runs.size(); ++i) {
    const auto& r = cfg.runs[i];
    if ((s.run.empty() && (r.controller == controllers::ControllerKind::kFacm ||
                           r.controller == controllers::ControllerKind::kFdoacm)) ||
        (!s.run.empty() && controllers::to_string(r.controller) == s.run)) {
      out.t1 = static_cast<int>(i);
      break;
    }
  }
  if (out.t1 < 0) {
    if (!s.run.empty()) throw InputError("certify.run", s.run, "names no run of the file");
    out.synth1.controller = controllers::ControllerKind::kFacm;
    out.synth1.dhat = controllers::DisturbanceEstimate::kKnown;
    out.synth1.label = "FACM (for Theorem 1)";
  }
  for (std::size_t i = 0; i < cfg.runs.size(); ++i) {
    const auto& r = cfg.runs[i];
    if (r.controller == controllers::ControllerKind::kFdoacm && r.dhat == controllers::DisturbanceEstimate::kObserver) {
      out.t2 = static_cast<int>(i);
      break;
    }
  }
  if (out.t2 < 0) {
    out.synth2.controller = controllers::ControllerKind::kFdoacm;
    out.synth2.dhat = controllers::DisturbanceEstimate::kObserver;
    out.synth2.label = "FDOACM (for Theorem 2)";
  }
  return out;
}

void t1_gain_rows(std::vector<Check>& out, CheckForm form, int j, const controllers::FacmGains& g,
                  const T1Constants& k, const std::string& extra_note) {
  const std::string ch = kChannel[j];
  const T1Coefficients co = t1_printed_coefficients(ChannelGains::of(g, j), g.m, g.n, k);
  const double v = t1_exponent(g.m, g.n);
  out.push_back({"T1.h1", ch, form, co.h1, co.h1, co.h1 > 0, false, kRefT1,
                 fmt::format("min{{2c1 − k1²ω1 − b1²ωb, 2c3 − k3²ω3}} = min{{{}, {}}} with {}{}", g4(co.h1_e1),
                             g4(co.h1_e2), certify_rows::constants_text(k, false), extra_note),
                 kLatexH1});
  out.push_back({"T1.h2", ch, form, co.h2, co.h2, co.h2 > 0, false, kRefT1,
                 fmt::format("2^v·min{{{}, {}}}, v = (m+n)/(2n) = {}", g4(co.h2_e1), g4(co.h2_e2), g4(v)), kLatexH2});
}

void a1_rate_row(std::vector<Check>& out, int j, double vartheta, const std::vector<model::DisturbanceJump>& jumps,
                 const std::string& kind) {
  std::string jn;
  double worst = 0;
  for (const auto& jp : jumps)
    if (std::abs(jp.size[j]) > 0) {
      jn += fmt::format("{}{} at t = {} s", jn.empty() ? "" : ", ", g4(jp.size[j]), g4(jp.time));
      worst = std::max(worst, std::abs(jp.size[j]));
    }
  const bool ok = jn.empty();
  out.push_back({"A1.rate_bound", kChannel[j], CheckForm::kPrinted, vartheta, ok ? 0.0 : -worst, ok, false, "Assumption 1",
                 ok ? fmt::format("|ḋ| <= ϑ = {} rad/s³ (analytic, {})", g4(vartheta), kind)
                    : fmt::format("ϑ = {} rad/s³ between jumps, but d jumps by {}: |ḋ| is unbounded, "
                                  "Assumption 1 fails (Theorem 2 applies only between jumps)",
                                  g4(vartheta), jn),
                 R"(|\dot d_j|\le\vartheta_j)"});
}

void t2_printed_gain_rows(std::vector<Check>& out, const std::string& ch, const T2Channel& c, const T2Printed& pr,
                          const std::string& variant) {
  const Sym2 P = t2_P(c.a1, pr.P11);
  out.push_back({"T2.P", ch, CheckForm::kPrinted, P.lambda_min(), P.lambda_min(), P.positive_definite(), false,
                 "Theorem 2, eq. (35)",
                 fmt::format("P11 = {} (best for Π), 2P11 − a1² = {}", g4(pr.P11), g4(2 * pr.P11 - c.a1 * c.a1)),
                 R"(P=\begin{bmatrix}P_{11}&-a_1\\-a_1&2\end{bmatrix}\succ0\iff 2P_{11}>a_1^2)"});
  const double inf_eig = t2_min_eig_on(c, pr.P11, 0.0, 1.0, false);
  Check pi{"T2.Pi", ch, CheckForm::kPrinted, inf_eig, inf_eig, pr.holds_on_all && inf_eig > 0, false, "Theorem 2, eq. (34)", "",
           R"(\Pi(r)\succ0\ \ \forall r\in(0,1),\ r=\tanh(k|z_1|))"};
  if (pr.r.empty)
    pi.note = pr.why;
  else
    pi.note = fmt::format("inf over r∈(0,1) of λmin(Π) = {} (det Π → {} as r → 0); best P11 = {}: Π ≻ 0 only for "
                          "r ∈ ({}, {}), i.e. {} <= |z1| < {} rad/s; {}",
                          g4(inf_eig), g4(pr.det_at_0), g4(pr.P11), g4(pr.r.lo), g4(pr.r.hi), g4(pr.z1_lo),
                          g4(pr.z1_hi), pr.why);
  pi.note += variant;
  out.push_back(pi);
}

void t2_sound_gain_rows(std::vector<Check>& out, const std::string& ch, const T2Channel& c, const T2Sound& so,
                        const CertifyParams& s, const std::string& variant) {
  const Sym2 Ps = t2_P(c.a1, so.P11);
  out.push_back({"T2s.P", ch, CheckForm::kSound, Ps.lambda_min(), Ps.lambda_min(), Ps.positive_definite() && so.P11 > 0, false,
                 kRefT2s, fmt::format("P11 = {}", g4(so.P11)), R"(2P_{11}>a_1^2)"});
  out.push_back(
      {"T2s.Pi", ch, CheckForm::kSound, so.pi0, so.pi0, so.pi0 > 0, false, kRefT2s,
       so.pi0 > 0 ? fmt::format("min over r∈[r0, 1] of λmin(Π_s(r)) with r0 = {} (|z1| >= δ = {} rad/s){}", g4(so.r0),
                                g4(so.delta), variant)
                  : so.why + variant,
       R"(\min_{r\in[r_0,1]}\lambda_{\min}(\Pi_s(r))>0,\ \Pi_s\text{ with }|P_{11}+(a_1^2-4a_2)r|+4\vartheta)"});
  out.push_back({"T2s.residual", ch, CheckForm::kSound, so.z2_bound, s.z2_target > 0 ? s.z2_target - so.z2_bound : kNaN,
                 so.V_b > 0 && so.pi0 > 0 && (s.z2_target == 0 || so.z2_bound <= s.z2_target), false, kRefT2s,
                 fmt::format("ultimate |d − d̂| <= {} rad/s² (target {}), |z1| <= {} rad/s; V_b = {}, ρ = {}, "
                             "γ = {}; objective: smallest |z2| bound among (P11, r0) with γ >= γ_max/10{}",
                             g4(so.z2_bound), s.z2_target > 0 ? g4(s.z2_target) : std::string("none"),
                             g4(so.z1_bound), g4(so.V_b), g4(so.rho), g4(so.gamma), so.ok ? "" : "; " + so.why),
                 R"(V_b=\delta\,(P_{11}+2a_1\rho+2\rho^2),\ |z_2|\le\sqrt{V_b\,P_{11}/\det P})"});
}

ConditionsResult certify_conditions(const controllers::Scenario& cfg, const CertifyParams& params,
                                    const CertifyOptions& opts) {
  const CertifyParams s = resolve_certify_params(params, opts);
  const CertifiedRuns runs = select_certified_runs(cfg, s);
  const controllers::RunSpec& run1 = runs.t1 >= 0 ? cfg.runs[static_cast<std::size_t>(runs.t1)] : runs.synth1;
  const controllers::RunSpec& run2 = runs.t2 >= 0 ? cfg.runs[static_cast<std::size_t>(runs.t2)] : runs.synth2;
  const controllers::ClosedLoopParams loop1 = cfg.loop_for(run1), loop2 = cfg.loop_for(run2);
  const double t0 = cfg.simulation.t0, horizon = cfg.simulation.horizon;
  std::vector<Check> checks;
  // the same rows, in the same order, as certify's (certify.cc)
  T1Constants printed;
  printed.d31 = s.d31;
  printed.d32 = s.d32;
  for (int j = 0; j < 3; ++j) t1_gain_rows(checks, CheckForm::kPrinted, j, loop1.gains, printed, fmt::format(" (gains: {})", run1.label));
  {
    std::vector<std::string> sampled_runs, filter_runs, other_law_runs;
    for (const auto* lp : {&loop1, &loop2}) {
      if (lp == &loop2 && runs.t2 == runs.t1 && runs.t1 >= 0) continue;
      const std::string& label = lp == &loop1 ? run1.label : run2.label;
      if (lp->sampled.enabled) sampled_runs.push_back(label);
      if (lp->command_filter.enabled) filter_runs.push_back(label);
    }
    if (runs.t1 < 0)
      for (const auto& r : cfg.runs) other_law_runs.push_back(r.label);
    scope_rows(checks, sampled_runs, filter_runs, other_law_runs);
  }
  const model::Disturbance dist(cfg.loop.disturbance);
  const Vec3d vartheta = dist.rate_bound(t0, t0 + horizon);
  const auto jumps = dist.jumps(t0, t0 + horizon);
  const std::string variant = loop2.fdo.sqrt_in_dhat ? "; NOTE observer.sqrt_in_dhat is on: (32)–(33) are not its "
                                                       "error system, these rows are for the printed (31)"
                                                     : "";
  for (int j = 0; j < 3; ++j) {
    const std::string ch = kChannel[j];
    a1_rate_row(checks, j, vartheta[j], jumps, std::string(model::to_string(cfg.loop.disturbance.kind)));
    const T2Channel c{loop2.fdo.A1[j], loop2.fdo.A2[j], loop2.fdo.k[j], vartheta[j]};
    const double p11_max = s.p11_max_factor * c.a1 * c.a1;
    t2_printed_gain_rows(checks, ch, c, t2_analyse_printed(c, s.p11_min, p11_max), variant);
    t2_sound_gain_rows(checks, ch, c, t2_optimise_sound(c, s.p11_min, p11_max), s, variant);
    checks.back().note += "; premise T2s.direct not checked (conditions on the gains only)";
  }
  apply_policy(checks, s.policy);
  ConditionsResult out;
  out.checks = checks;
  out.hold = certified(checks);
  out.policy = s.policy;
  // the required rows of a full certificate that these rows do not include
  std::vector<Check> full = every_check();
  apply_policy(full, s.policy);
  for (const Check& k : full) {
    if (!k.required) continue;
    const bool present = std::any_of(checks.begin(), checks.end(), [&](const Check& c) { return c.id == k.id; });
    if (!present && std::find(out.not_evaluated.begin(), out.not_evaluated.end(), k.id) == out.not_evaluated.end())
      out.not_evaluated.push_back(k.id);
  }
  return out;
}

}  // namespace quadcert::proofs
