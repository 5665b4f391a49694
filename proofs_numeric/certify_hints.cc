#include "proofs_numeric/certify_hints.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "model/disturbance.h"
#include "proofs_numeric/theorem2.h"

namespace quadcert::proofs {

namespace {

std::string g3(double v) { return fmt::format("{:.3g}", v); }

/// d = 0 counts as "does not move the margin" below this relative size (of m/p): a derivative
/// made of round-off only (the parameter does not enter the row, e.g. another channel's gain).
constexpr double kZeroDerivative = 1e-9;

double central(const std::function<double(double)>& m, double p, double h) {
  return (m(p + h) - m(p - h)) / (2 * h);
}

const char* kCh[3] = {"p", "q", "r"};

}  // namespace

Hint compute_hint(const Check& row, const std::string& margin_unit, const std::string& what,
                  const std::vector<HintParameter>& params, double rel_step) {
  Hint h;
  h.margin_unit = margin_unit;
  struct Scored {
    HintTerm t;
    double effect;
    bool one_sided;    ///< the margin has a kink at the parameter's value (a tie in a minimum)
    double backward;   ///< (m(p) − m(p−h))/h, when one_sided
  };
  std::vector<Scored> all;
  std::vector<std::string> lowering_only;  // kinked parameters that only lower the margin
  const double m0 = std::isfinite(row.margin) ? std::abs(row.margin) : 0.0;
  for (const HintParameter& p : params) {
    const double scale = std::max(std::abs(p.value), kHintStepFloor);
    const double step = rel_step * scale;
    const double mp = p.margin(p.value);
    HintTerm t{p.name, p.unit, p.value, step, central(p.margin, p.value, step), central(p.margin, p.value, 2 * step)};
    if (!std::isfinite(t.derivative)) continue;
    // A margin that is a minimum of terms (h1 over channels, λmin) has a kink where two terms
    // tie: there the central difference is the mean of the one-sided slopes, and "raising p"
    // moves the margin by the forward slope only. Kink: the one-sided slopes differ by more than
    // 1% (for a smooth margin they differ by ~h·|m''|, far less at h = 1e-4·p).
    const double fwd = (p.margin(p.value + step) - mp) / step, bwd = (mp - p.margin(p.value - step)) / step;
    const bool kink = std::abs(fwd - bwd) > 1e-2 * std::max(std::abs(fwd), std::abs(bwd));
    if (kink) {
      t.derivative = fwd;
      t.derivative_2h = (p.margin(p.value + 2 * step) - mp) / (2 * step);
    }
    const double floor = kZeroDerivative * std::max(m0, std::abs(mp));
    const double effect = std::abs(t.derivative) * scale;
    if (effect <= floor || effect == 0) {
      if (kink && std::abs(bwd) * scale > floor) lowering_only.push_back(p.name);
      continue;  // round-off is not an effect
    }
    all.push_back({t, effect, kink, bwd});
  }
  std::stable_sort(all.begin(), all.end(), [](const Scored& a, const Scored& b) { return a.effect > b.effect; });
  const std::string state = row.vacuous ? "is vacuous" : "fails";
  h.text = fmt::format("{}[{}] {}: margin = {}", row.id, row.channel, state, what);
  if (all.empty()) {
    if (lowering_only.empty()) {
      h.text += "; no parameter of its formula moves it at first order";
    } else {
      std::string names;
      for (const auto& n : lowering_only) names += (names.empty() ? "" : ", ") + n;
      h.text += fmt::format("; no single parameter raises it: it is a minimum of tied terms, and each of {} only "
                            "lowers it when lowered — raise them together",
                            names);
    }
    return h;
  }
  for (std::size_t i = 0; i < all.size() && i < 2; ++i) {
    const HintTerm& t = all[i].t;
    h.terms.push_back(t);
    const std::string kink_note =
        all[i].one_sided ? fmt::format("; the margin is a minimum with a tie here: lowering it changes the margin by {:+.3g} per unit", all[i].backward) : "";
    h.text += fmt::format("; {}raising {} (now {}{}) {} it: {:+.3g} {} per {} ({} difference, step {}; "
                          "step 2h gives {:+.3g})",
                          i == 0 ? "" : "next, ", t.parameter, g3(t.value), t.unit.empty() || t.unit == "1" ? "" : " " + t.unit,
                          t.derivative > 0 ? "raises" : "lowers", t.derivative, margin_unit,
                          t.unit.empty() || t.unit == "1" ? "unit" : t.unit, all[i].one_sided ? "forward" : "central",
                          g3(t.step), t.derivative_2h) +
              kink_note;
  }
  return h;
}

namespace {

int channel_index(const std::string& ch) {
  for (int j = 0; j < 3; ++j)
    if (ch == kCh[j]) return j;
  return -1;
}

/// The loop with one entry of a Vec3d member changed.
using Loop = controllers::ClosedLoopParams;
HintParameter vec_param(const std::string& key, const std::string& unit, int j,
                        const std::function<Vec3d&(Loop&)>& get, const std::function<double(const Loop&)>& margin,
                        const Loop& base) {
  Loop copy = base;
  HintParameter p{fmt::format("{}[{}]", key, kCh[j]), unit, get(copy)[j], nullptr};
  p.margin = [=](double x) {
    controllers::ClosedLoopParams l = base;
    get(l)[j] = x;
    return margin(l);
  };
  return p;
}

Hint authority_hint(const Check& row, int j, const HintContext& ctx) {
  const controllers::ClosedLoopParams& base = *ctx.loop1;
  // the row's computation (certify.cc, S.authority): m = u_max − J (D + max|ẍ1d| + max|B(x2)|)
  const auto margin = [&ctx, j](const controllers::ClosedLoopParams& l) {
    const Vec3d D = model::Disturbance(l.disturbance).magnitude_bound(ctx.t0, ctx.t0 + ctx.horizon);
    return l.plant.u_max[j] - l.plant.J[j] * (D[j] + ctx.xdd_max[j] + ctx.b_max[j]);
  };
  std::vector<HintParameter> ps;
  ps.push_back(vec_param("plant.u_max", "N·m", j, [](Loop& l) -> Vec3d& { return l.plant.u_max; }, margin, base));
  HintParameter sc{"disturbance.scale", "1", base.disturbance.scale, nullptr};
  sc.margin = [=](double x) {
    controllers::ClosedLoopParams l = base;
    l.disturbance.scale = x;
    return margin(l);
  };
  ps.push_back(sc);
  return compute_hint(row, "N·m",
                      fmt::format("u_max − J·(D + max|ẍ1d| + max|B(x2)|) with the class bound D of the scaled "
                                  "disturbance (max|ẍ1d| = {} and max|B(x2)| = {} rad/s² held at the runs' values)",
                                  g3(ctx.xdd_max[j]), g3(ctx.b_max[j])),
                      ps);
}

Hint t1s_hint(const Check& row, const HintContext& ctx) {
  const bool h1 = row.id == "T1s.h1";
  const auto margin = [&ctx, h1](const controllers::ClosedLoopParams& l) {
    const T1Coefficients co = t1_sound_joint(l.gains, ctx.t1s_constants, ctx.t1s_a, ctx.t1s_with_z);
    return h1 ? co.h1 : co.h2;
  };
  std::vector<HintParameter> ps;
  using L = controllers::ClosedLoopParams;
  const std::vector<std::pair<std::string, std::function<Vec3d&(L&)>>> gains{
      {"controller.C1", [](L& l) -> Vec3d& { return l.gains.C1; }}, {"controller.C2", [](L& l) -> Vec3d& { return l.gains.C2; }},
      {"controller.C3", [](L& l) -> Vec3d& { return l.gains.C3; }}, {"controller.C4", [](L& l) -> Vec3d& { return l.gains.C4; }},
      {"controller.K1", [](L& l) -> Vec3d& { return l.gains.K1; }}, {"controller.K2", [](L& l) -> Vec3d& { return l.gains.K2; }},
      {"controller.K3", [](L& l) -> Vec3d& { return l.gains.K3; }}, {"controller.K4", [](L& l) -> Vec3d& { return l.gains.K4; }},
      {"controller.b1", [](L& l) -> Vec3d& { return l.gains.b1; }}};
  for (const auto& [key, get] : gains)
    for (int j = 0; j < 3; ++j)
      ps.push_back(vec_param(key, key == "controller.b1" ? "1" : "1/s", j, get, margin, *ctx.loop1));
  return compute_hint(row, h1 ? "1/s" : "(h2's unit)",
                      fmt::format("{} of the sound Theorem 1 (the constants ω, d31, d32 found for the run held fixed)",
                                  h1 ? "h1" : "h2"),
                      ps);
}

Hint t2s_hint(const Check& row, int j, const HintContext& ctx) {
  const std::string id = row.id;
  const bool residual_target = id == "T2s.residual" && ctx.z2_target > 0;
  const auto margin = [&ctx, j, id, residual_target](const controllers::ClosedLoopParams& l) {
    const Vec3d vt = model::Disturbance(l.disturbance).rate_bound(ctx.t0, ctx.t0 + ctx.horizon);
    const T2Channel c{l.fdo.A1[j], l.fdo.A2[j], l.fdo.k[j], vt[j]};
    const T2Sound so = t2_optimise_sound(c, ctx.p11_min, ctx.p11_max_factor * c.a1 * c.a1);
    if (id == "T2s.P") return t2_P(c.a1, so.P11).lambda_min();
    if (residual_target) return ctx.z2_target - so.z2_bound;
    return so.pi0;  // T2s.Pi, and the premise of T2s.residual without a target
  };
  using L = controllers::ClosedLoopParams;
  std::vector<HintParameter> ps{
      vec_param("observer.A1", "1/s", j, [](L& l) -> Vec3d& { return l.fdo.A1; }, margin, *ctx.loop2),
      vec_param("observer.A2", "1/s²", j, [](L& l) -> Vec3d& { return l.fdo.A2; }, margin, *ctx.loop2),
      vec_param("observer.k", "1", j, [](L& l) -> Vec3d& { return l.fdo.k; }, margin, *ctx.loop2)};
  HintParameter sc{"disturbance.scale", "1", ctx.loop2->disturbance.scale, nullptr};
  sc.margin = [=](double x) {
    controllers::ClosedLoopParams l = *ctx.loop2;
    l.disturbance.scale = x;
    return margin(l);
  };
  ps.push_back(sc);
  const std::string what = id == "T2s.P"     ? "λmin(P) at the optimised P11"
                           : residual_target ? "the target certify.z2_target minus the guaranteed residual |d − d̂|"
                                             : "π0 = min λmin(Π_s(r)) at the optimised (P11, r0)";
  return compute_hint(row, residual_target ? "rad/s²" : "1", what + " (re-optimised over (P11, r0) at each step)", ps);
}

}  // namespace

Hint hint_for(const Check& row, const HintContext& ctx) {
  const int j = channel_index(row.channel);
  if (row.id == "S.authority" && j >= 0) return authority_hint(row, j, ctx);
  if (row.id == "T1s.h1" || row.id == "T1s.h2") return t1s_hint(row, ctx);
  if ((row.id == "T2s.P" || row.id == "T2s.Pi" || row.id == "T2s.residual") && j >= 0) return t2s_hint(row, j, ctx);
  // no derivative to give: the text says so, and what would move the row (never a worse start)
  Hint h;
  h.text = fmt::format("{}[{}]: no gain hint is computed for this row; its note says what fails ({})", row.id,
                       row.channel, row.evidence == CheckEvidence::kNotApplicable ? "a premise is missing or refuted: fix that row first"
                                : row.evidence == CheckEvidence::kRefuted      ? "a point or a run violates it"
                                                                 : "the bound against its limit");
  return h;
}

}  // namespace quadcert::proofs
