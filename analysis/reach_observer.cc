#include "analysis/reach_observer.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "model/validate.h"
#include "proofs_numeric/theorem2.h"

namespace quadcert::analysis {

namespace {
using I = Interval;
}  // namespace

Problems ReachDisturbanceClass::validate(std::string_view prefix) const {
  Problems out;
  check_nonnegative(out, join_field(prefix, "D"), D);
  check_nonnegative(out, join_field(prefix, "L"), L);
  return out;
}

namespace {
/// g(z) = |z|^{1/2} tanh(kz) at one point (an enclosure); g is odd and increasing.
I g_point(double z, double k) {
  const I s = proofs::pow_abs(I(z), 0.5), th = proofs::tanh(I(k) * I(z));
  return s * th;
}
}  // namespace

void ObserverErrorChannel::rhs(const Interval& /*t*/, std::span<const Interval> z, std::span<const Interval> w,
                               std::span<Interval> dz) const {
  const I g(g_point(z[0].lo, k).lo, g_point(z[0].hi, k).hi);
  dz[0] = -(I(A1) * g) + z[1];
  dz[1] = w[0] - I(A2) * proofs::tanh(I(k) * z[0]);
}

void ObserverErrorChannel::jacobian(const Interval& /*t*/, std::span<const Interval> z, std::span<const Interval> /*w*/,
                                    std::span<Interval> J) const {
  // g'(z) = ½ tanh(k|z|)/|z|^{1/2} + k |z|^{1/2} sech²(kz), even; on |z| ∈ [m, M]:
  //   ½ tanh(k|z|)/|z|^{1/2} ∈ [½ tanh(km)/√M, ½ min(tanh(kM)/√m, k√M)]   (tanh x <= x)
  //   k |z|^{1/2} sech²(kz)  ∈ [k√m sech²(kM), k√M sech²(km)]            (sech² decreasing on |z|)
  const I mag = proofs::abs(z[0]);
  const double m = mag.lo, M = mag.hi;
  const I sm = proofs::sqrt(I(m)), sM = proofs::sqrt(I(M));
  const I th = proofs::tanh(I(k) * mag);                       // [tanh km, tanh kM]
  const I sech2 = I(1.0) - proofs::sqr(th);                    // [sech² kM, sech² km]
  const double t1_lo = m == 0.0 ? 0.0 : (I(0.5) * I(th.lo) / sM).lo;
  double t1_hi = (I(0.5) * I(k) * sM).hi;
  if (m > 0.0) t1_hi = std::min(t1_hi, (I(0.5) * I(th.hi) / sm).hi);
  const I t2 = I(k) * I((sm * I(sech2.lo)).lo, (sM * I(sech2.hi)).hi);
  const I gprime = I(t1_lo, t1_hi) + t2;
  J[0] = -(I(A1) * gprime);
  J[1] = I(1.0);
  J[2] = -(I(A2) * I(k) * sech2);
  J[3] = I(0.0);
}

void ObserverErrorChannel::rhs_point(double z1, double z2, double ddot, double& dz1, double& dz2) const {
  const double th = std::tanh(k * z1);
  dz1 = -A1 * std::sqrt(std::fabs(z1)) * th + z2;
  dz2 = ddot - A2 * th;
}

ObserverTubes observer_error_tubes(const controllers::FdoParams& fdo, const ReachDisturbanceClass& cls,
                                   const std::array<Interval, 3>& z1_box, const std::array<Interval, 3>& z2_box,
                                   const ReachParams& p) {
  Problems problems = fdo.validate();
  const Problems more = cls.validate();
  problems.insert(problems.end(), more.begin(), more.end());
  if (fdo.sqrt_in_dhat)
    problems.push_back({"observer.sqrt_in_dhat", "true", "the reachable tube covers the FDO (31) as printed in §3"});
  throw_if_any(problems);
  ObserverTubes out;
  static const char* const kAxis[3] = {"p", "q", "r"};
  for (int j = 0; j < 3; ++j) {
    const ObserverErrorChannel ch{fdo.A1[j], fdo.A2[j], fdo.k[j]};
    ReachSystem s;
    s.dim = 2;
    s.f = [ch](const Interval& t, std::span<const Interval> z, std::span<const Interval> w, std::span<Interval> dz) {
      ch.rhs(t, z, w, dz);
    };
    s.W = {I(-cls.L[j], cls.L[j])};
    s.names = {fmt::format("z1_{}", kAxis[j]), fmt::format("z2_{}", kAxis[j])};
    const IntervalJacobian jac = [ch](const Interval& t, std::span<const Interval> z, std::span<const Interval> w,
                                      std::span<Interval> J) { ch.jacobian(t, z, w, J); };
    out[static_cast<std::size_t>(j)] = reach_affine(s, jac, {z1_box[j], z2_box[j]}, p);
  }
  return out;
}

Interval ObserverTubeBound::over(int j, double t_lo, double t_hi) const {
  const IBox b = tubes_[static_cast<std::size_t>(j)].hull_over(t_lo, t_hi);
  return b.empty() ? Interval::entire() : b[1];
}

Interval ObserverLevelBound::over(int j, double t_lo, double /*t_hi*/) const {
  // The step function is nonincreasing, so its value at the span's start bounds the whole span:
  // the last t[k] <= t_lo (V <= c_k for every t >= t[k] ⊇ the span).
  const ObserverLevelChannel& c = ch_[static_cast<std::size_t>(j)];
  if (!c.proved || c.t.empty() || t_lo < c.t.front()) return Interval::entire();
  const auto it = std::upper_bound(c.t.begin(), c.t.end(), t_lo);
  const double b = c.z2[static_cast<std::size_t>(it - c.t.begin()) - 1];
  return I(-b, b);
}

namespace {

/// Upper bound of V_FDO (35) = P11|z1| − 2a1 z2 sig^{1/2}(z1) + 2z2² over a box, outward rounded.
double v_fdo_upper(double a1, double P11, const I& z1, const I& z2) {
  const I V = I(P11) * proofs::abs(z1) - I(2.0 * a1) * z2 * proofs::sig_pow(z1, 0.5) + I(2.0) * proofs::sqr(z2);
  return V.hi;
}

/// |z2| <= (c P11/det P)^{1/2} on {V <= c}, det P = 2P11 − a1² (the ellipse's extreme), rounded up.
double z2_on_level(double a1, double P11, double c) {
  const I detP = I(2.0) * I(P11) - proofs::sqr(I(a1));
  return proofs::sqrt(I(c) * I(P11) / detP).hi;
}

}  // namespace

ObserverLevelBound observer_level_bound(const controllers::FdoParams& fdo, const ReachDisturbanceClass& cls,
                                        const std::array<Interval, 3>& z1_box, const std::array<Interval, 3>& z2_box,
                                        double t0) {
  Problems problems = fdo.validate();
  const Problems more = cls.validate();
  problems.insert(problems.end(), more.begin(), more.end());
  if (fdo.sqrt_in_dhat)
    problems.push_back({"observer.sqrt_in_dhat", "true", "the reachable tube covers the FDO (31) as printed in §3"});
  throw_if_any(problems);
  std::array<ObserverLevelChannel, 3> out;
  for (int j = 0; j < 3; ++j) {
    ObserverLevelChannel& o = out[static_cast<std::size_t>(j)];
    const proofs::T2Channel c{fdo.A1[j], fdo.A2[j], fdo.k[j], cls.L[j]};
    const proofs::T2Sound so = proofs::t2_optimise_sound(c, 0.0, 100.0 * c.a1 * c.a1);
    o.P11 = so.ok ? so.P11 : c.a1 * c.a1;  // any P11 > a1²/2 makes P ≻ 0; the proof decides
    o.V0 = v_fdo_upper(c.a1, o.P11, z1_box[j], z2_box[j]);
    const double c_max = std::max(o.V0, so.ok ? 4.0 * so.V_b : o.V0);
    if (!(c_max > 0.0) || !std::isfinite(c_max)) {
      o.message = fmt::format("no level to start from (V0 = {})", o.V0);
      continue;
    }
    o.levels = proofs::t2_level_set_bounds(c, o.P11, proofs::T2LevelParams{.c_max = c_max});
    o.proved = o.levels.evidence == proofs::Evidence::kProved;
    if (!o.proved) {
      o.message = "Theorem 2's level sets not proved: " + o.levels.message;
      continue;
    }
    // Start: V(t0) <= V0 and {V <= c} is invariant for c in [c_res, c_max] (V̇ < 0 there), so
    // V <= max(V0, c_res) for all t >= t0; then the slab boundaries below V0, each from its time.
    o.t.push_back(t0);
    o.z2.push_back(z2_on_level(c.a1, o.P11, std::max(o.V0, o.levels.c_res)));
    for (const proofs::T2EnvelopePoint& e : proofs::t2_level_envelope(o.levels, o.V0))
      if (e.t > 0.0 && std::isfinite(e.t)) {
        const double tk = t0 + e.t;
        o.t.push_back(std::nextafter(tk, std::numeric_limits<double>::infinity()));  // t0 + T_k rounded up
        o.z2.push_back(std::min(o.z2.back(), z2_on_level(c.a1, o.P11, e.level)));
      }
    o.message = fmt::format("|d − d̂| <= {:.4g} rad/s² from t0, <= {:.4g} from t0 + {:.4g} s (c_res = {:.4g}, P11 = {:.4g})",
                            o.z2.front(), o.z2.back(), o.t.back() - t0, o.levels.c_res, o.P11);
  }
  return ObserverLevelBound(std::move(out));
}

}  // namespace quadcert::analysis
