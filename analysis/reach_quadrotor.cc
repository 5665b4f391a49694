#include "analysis/reach_quadrotor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <fmt/format.h>

#include "common/validate.h"

namespace quadcert::analysis {

namespace {
using I = Interval;
using V3 = std::array<I, 3>;
using M3 = std::array<std::array<I, 3>, 3>;

V3 mul(const M3& a, const V3& v) {
  V3 out;
  for (int i = 0; i < 3; ++i) out[i] = a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2];
  return out;
}

/// The trigonometry of A(x1), A⁻¹(x1) and d/dt A⁻¹ (model/plant.h), on intervals.
struct Trig {
  I sphi, cphi, sth, cth, tth;
  explicit Trig(const V3& x1)
      : sphi(proofs::sin(x1[0])), cphi(proofs::cos(x1[0])), sth(proofs::sin(x1[1])), cth(proofs::cos(x1[1])),
        tth(sth / cth) {}
  M3 A() const {
    return {{{I(1.0), sphi * tth, cphi * tth}, {I(0.0), cphi, -sphi}, {I(0.0), sphi / cth, cphi / cth}}};
  }
  M3 A_inv() const {
    return {{{I(1.0), I(0.0), -sth}, {I(0.0), cphi, sphi * cth}, {I(0.0), -sphi, cphi * cth}}};
  }
  M3 A_inv_dot(const V3& x1dot) const {
    const I dphi = x1dot[0], dth = x1dot[1];
    return {{{I(0.0), I(0.0), -cth * dth},
             {I(0.0), -sphi * dphi, cphi * cth * dphi - sphi * sth * dth},
             {I(0.0), -cphi * dphi, -sphi * cth * dphi - cphi * sth * dth}}};
  }
};

/// Constants of the guarded sig^α that the law differentiates (controllers/ndi.h, model/math.h).
struct Guard {
  double alpha, eps;
  I eps_alpha;      ///< ε^α
  I slope0;         ///< α ε^{α−1}: σ_ε' on |e| < ε
  I offset;         ///< (1 − α) ε^α = sig^α(e) − σ_ε(e) on |e| >= ε
  Guard(double a, double e)
      : alpha(a), eps(e), eps_alpha(proofs::pow_abs(I(e), a)),
        slope0(I(a) * proofs::exp(I(a - 1.0) * proofs::log(I(e)))), offset((I(1.0) - I(a)) * eps_alpha) {}
  /// σ_ε at one point (an enclosure).
  I sigma_point(double e) const {
    if (std::fabs(e) < eps) return slope0 * I(e);
    const I s = proofs::sig_pow(I(e), alpha);
    return e > 0 ? s - offset : s + offset;
  }
  /// σ_ε over E (σ_ε is increasing).
  I sigma(const I& E) const { return {sigma_point(E.lo).lo, sigma_point(E.hi).hi}; }
  /// sig^α(e) − σ_ε(e) over E: sign(e)·[0, (1 − α)ε^α] (reach.md §4).
  I delta(const I& E) const {
    const double c = offset.hi;
    if (E.lo > 0.0) return {0.0, c};
    if (E.hi < 0.0) return {-c, 0.0};
    return {E.lo == 0.0 ? 0.0 : -c, E.hi == 0.0 ? 0.0 : c};
  }
  /// The law's guarded derivative α max(|e|, ε)^{α−1} over E.
  I dsig(const I& E) const {
    const I m = proofs::max(proofs::abs(E), I(eps));
    return I(alpha) * proofs::exp(I(alpha - 1.0) * proofs::log(m));
  }
};

/// u − sat(u) over U (non-decreasing in u, so the ends map to the ends).
I deadzone(const I& U, double umax) {
  auto lower = [&](double u) { return u > umax ? (I(u) - I(umax)).lo : (u < -umax ? (I(u) + I(umax)).lo : 0.0); };
  auto upper = [&](double u) { return u > umax ? (I(u) - I(umax)).hi : (u < -umax ? (I(u) + I(umax)).hi : 0.0); };
  return {lower(U.lo), upper(U.hi)};
}

/// Everything one evaluation of the loop computes on a tube box.
struct LoopEval {
  V3 e1, l1, et2, l2, d;
  V3 z2;  ///< d − d̂ (0 for d̂ known, d for d̂ = 0, the observer's tube otherwise)
  V3 x1, x2, x1dot, e2, u, l1dot, l2dot, dhat, e1dot, et2dot;
};

I aux_term(const controllers::FacmGains& g, const I& lambda, const I& e) {
  return g.aux_sign == controllers::AuxSign::kError ? proofs::pow_abs(lambda, g.alpha()) * proofs::sign(e)
                                                    : proofs::sig_pow(lambda, g.alpha());
}

void evaluate(const controllers::ClosedLoopParams& p, const ObserverErrorBound* obs, const I& t, std::span<const I> x,
              LoopEval& o) {
  using namespace reach_slot;
  const controllers::FacmGains& g = p.gains;
  const bool aux = p.has_aux();
  const Guard guard(g.alpha(), g.guard_eps);
  const ReferenceEnclosure ref = reference_enclosure(p.reference, t);
  for (int j = 0; j < 3; ++j) {
    o.e1[j] = x[kE1 + j];
    o.l1[j] = aux ? x[kLambda1 + j] : I(0.0);
    o.et2[j] = x[kE2 + j];
    o.l2[j] = aux ? x[kLambda2 + j] : I(0.0);
    o.d[j] = x[kD + j];
    o.x1[j] = ref.x1d[j] + o.l1[j] + o.e1[j];
    switch (p.dhat) {
      case controllers::DisturbanceEstimate::kKnown: o.z2[j] = I(0.0); break;  // d − d: exactly 0
      case controllers::DisturbanceEstimate::kZero: o.z2[j] = o.d[j]; break;
      case controllers::DisturbanceEstimate::kObserver: o.z2[j] = obs->over(j, t.lo, t.hi); break;
    }
    o.dhat[j] = p.dhat == controllers::DisturbanceEstimate::kZero ? I(0.0) : o.d[j] - o.z2[j];
  }
  const Trig trig(o.x1);
  const M3 A = trig.A(), Ainv = trig.A_inv();
  V3 wg, wc, sig_e1, delta, l2e2;
  for (int j = 0; j < 3; ++j) {
    sig_e1[j] = proofs::sig_pow(o.e1[j], guard.alpha);
    delta[j] = guard.delta(o.e1[j]);
    wg[j] = ref.x1d_d[j] - I(g.C1[j]) * o.e1[j] - I(g.C2[j]) * guard.sigma(o.e1[j]);
    wc[j] = ref.x1d_d[j] - I(g.C1[j]) * o.e1[j] - I(g.C2[j]) * sig_e1[j];
    l2e2[j] = o.l2[j] + o.et2[j];
  }
  const V3 x2dg = mul(Ainv, wg), Al2e2 = mul(A, l2e2);
  V3 c2delta;
  for (int j = 0; j < 3; ++j) {
    o.x2[j] = x2dg[j] + l2e2[j];
    o.x1dot[j] = wg[j] + Al2e2[j];  // A(x1) x2 with A A⁻¹ = I cancelled exactly
    c2delta[j] = I(g.C2[j]) * delta[j];
  }
  const V3 Ainv_c2delta = mul(Ainv, c2delta);
  for (int j = 0; j < 3; ++j) {
    o.e2[j] = o.et2[j] + Ainv_c2delta[j];
    o.l1dot[j] = aux ? -I(g.K1[j]) * o.l1[j] - I(g.K2[j]) * aux_term(g, o.l1[j], o.e1[j]) + I(g.b1[j]) * o.l2[j] : I(0.0);
    // ė1 = w̃ − ẋ1d − λ̇1 + A(λ2 + ẽ2), with w̃ − ẋ1d = −C1 e1 − C2 σ_ε(e1) written out (one e1 term).
    o.e1dot[j] = -I(g.C1[j]) * o.e1[j] - I(g.C2[j]) * guard.sigma(o.e1[j]) - o.l1dot[j] + Al2e2[j];
  }
  // The law's ẋ2d (ndi.h): \dot{A⁻¹} w + A⁻¹ ẇ, ẇ = ẍ1d − C1 ė1 − C2 dsig(e1) ė1.
  const M3 Ainv_dot = trig.A_inv_dot(o.x1dot);
  V3 wdot;
  for (int j = 0; j < 3; ++j)
    wdot[j] = ref.x1d_dd[j] - (I(g.C1[j]) + I(g.C2[j]) * guard.dsig(o.e1[j])) * o.e1dot[j];
  const V3 nu_a = mul(Ainv_dot, wc), nu_b = mul(Ainv, wdot), mismatch = mul(Ainv_dot, c2delta);
  const Vec3d& J = p.plant.J;
  const I bx = I((J[1] - J[2]) / J[0]), by = I((J[2] - J[0]) / J[1]), bz = I((J[0] - J[1]) / J[2]);
  const V3 B{bx * o.x2[1] * o.x2[2], by * o.x2[0] * o.x2[2], bz * o.x2[0] * o.x2[1]};
  for (int j = 0; j < 3; ++j) {
    const I sig_e2 = proofs::sig_pow(o.e2[j], guard.alpha);
    const I nu = nu_a[j] + nu_b[j];
    o.u[j] = I(J[j]) * (-B[j] - o.dhat[j] + nu - I(g.C3[j]) * o.e2[j] - I(g.C4[j]) * sig_e2);
    const I G_du = -deadzone(o.u[j], p.plant.u_max[j]) / I(J[j]);  // G Δu, Δu = sat(u) − u
    const I z2 = o.z2[j];
    if (aux) {
      o.l2dot[j] = -I(g.K3[j]) * o.l2[j] - I(g.K4[j]) * aux_term(g, o.l2[j], o.e2[j]) + G_du;
      // λ̇2's G Δu cancels the plant's: only the K3, K4 terms of λ̇2 remain.
      o.et2dot[j] = -I(g.C3[j]) * o.e2[j] - I(g.C4[j]) * sig_e2 + z2 + I(g.K3[j]) * o.l2[j] +
                    I(g.K4[j]) * aux_term(g, o.l2[j], o.e2[j]) - mismatch[j];
    } else {
      o.l2dot[j] = I(0.0);
      o.et2dot[j] = -I(g.C3[j]) * o.e2[j] - I(g.C4[j]) * sig_e2 + z2 + G_du - mismatch[j];
    }
  }
}
}  // namespace

ReferenceEnclosure reference_enclosure(const model::ReferenceParams& p, const Interval& t) {
  if (p.sampled)
    throw InputError("reference.kind", "log", "a sampled reference is not supported by the reachable tube yet");
  ReferenceEnclosure r;
  for (int j = 0; j < 3; ++j) {
    const model::ReferenceChannel& c = p.channel[static_cast<std::size_t>(j)];
    switch (c.kind) {
      case model::ReferenceKind::kSinusoid: {
        const I a = I(p.scale) * I(c.amplitude), w = I(c.omega);
        const I arg = w * t + I(c.phase);
        const I sn = proofs::sin(arg), cs = proofs::cos(arg);
        r.x1d[j] = a * sn + I(c.offset);
        r.x1d_d[j] = a * w * cs;
        r.x1d_dd[j] = -(a * w * w * sn);
        break;
      }
      case model::ReferenceKind::kConstant:
        r.x1d[j] = I(c.offset);
        r.x1d_d[j] = I(0.0);
        r.x1d_dd[j] = I(0.0);
        break;
      case model::ReferenceKind::kSmoothStep: {
        // s = clamp((t − t0)/T, 0, 1); the quintic and its derivatives vanish at both ends, so
        // the clamped s gives the held values outside the ramp (model/reference.cc).
        const I h = I(p.scale) * (I(c.to) - I(c.from)), T = I(c.duration);
        const I s = proofs::min(proofs::max((t - I(c.start)) / T, I(0.0)), I(1.0));
        const I s2 = proofs::sqr(s), s3 = s2 * s, one_minus = I(1.0) - s;
        r.x1d[j] = I(c.from) + h * (I(10.0) * s3 - I(15.0) * s3 * s + I(6.0) * s3 * s2);
        r.x1d_d[j] = h * I(30.0) * s2 * proofs::sqr(one_minus) / T;
        r.x1d_dd[j] = h * I(60.0) * s * one_minus * (I(1.0) - I(2.0) * s) / (T * T);
        break;
      }
    }
  }
  return r;
}

QuadrotorReachLoop::QuadrotorReachLoop(const controllers::ClosedLoopParams& p, const ReachDisturbanceClass& cls,
                                       std::shared_ptr<const ObserverErrorBound> observer)
    : p_(p), cls_(cls), observer_(std::move(observer)) {
  Problems problems = p.validate();
  const Problems more = cls.validate();
  problems.insert(problems.end(), more.begin(), more.end());
  using controllers::ControllerKind;
  if (p.controller == ControllerKind::kCcfntsm)
    problems.push_back({"controller.kind", "ccfntsm",
                        "the reachable tube supports ndi, facm and fdoacm (docs/proofs/reach.md §5)"});
  if (p.dhat == controllers::DisturbanceEstimate::kObserver && p.controller != ControllerKind::kCcfntsm) {
    if (p.fdo.sqrt_in_dhat)
      problems.push_back({"observer.sqrt_in_dhat", "true", "the reachable tube covers the FDO (31) as printed in §3"});
    if (!observer_ && problems.empty())
      throw std::invalid_argument("QuadrotorReachLoop: an FDO loop needs a bound on the observer's error");
  }
  if (p.command_filter.enabled)
    problems.push_back({"controller.command_filter.enabled", "true", "the reachable tube needs the analytic ẋ2d"});
  if (p.sampled.enabled)
    problems.push_back({"simulation.sampled.enabled", "true", "the reachable tube covers continuous control only"});
  const controllers::PlantPerturbation none;
  if (p.perturbation.effectiveness != none.effectiveness || p.perturbation.inertia_factor != none.inertia_factor ||
      p.perturbation.input_delay != 0.0)
    problems.push_back({"perturbation", "", "the reachable tube covers the nominal plant only"});
  if (p.reference.sampled)
    problems.push_back({"reference.kind", "log", "a sampled reference is not supported by the reachable tube yet"});
  throw_if_any(problems);
}

void QuadrotorReachLoop::rhs(const Interval& t, std::span<const Interval> x, std::span<const Interval> w,
                             std::span<Interval> dx) const {
  using namespace reach_slot;
  LoopEval o;
  evaluate(p_, observer_.get(), t, x, o);
  const bool aux = p_.has_aux();
  for (int j = 0; j < 3; ++j) {
    dx[kE1 + j] = o.e1dot[j];
    dx[kLambda1 + j] = aux ? o.l1dot[j] : I(0.0);
    dx[kE2 + j] = o.et2dot[j];
    dx[kLambda2 + j] = aux ? o.l2dot[j] : I(0.0);
    dx[kD + j] = w[j];
  }
}

ReachSystem QuadrotorReachLoop::system() const {
  ReachSystem s;
  s.dim = kReachLoopDim;
  s.f = [this](const Interval& t, std::span<const Interval> x, std::span<const Interval> w, std::span<Interval> dx) {
    rhs(t, x, w, dx);
  };
  for (int j = 0; j < 3; ++j) s.W.push_back(I(-cls_.L[j], cls_.L[j]));
  s.invariant.assign(kReachLoopDim, Interval::entire());
  for (int j = 0; j < 3; ++j) s.invariant[reach_slot::kD + j] = I(-cls_.D[j], cls_.D[j]);
  static const char* const kAxis[3] = {"p", "q", "r"};
  for (const char* base : {"e1", "lambda1", "e2tilde", "lambda2", "d"})
    for (int j = 0; j < 3; ++j) s.names.push_back(fmt::format("{}_{}", base, kAxis[j]));
  return s;
}

std::array<double, kReachLoopDim> QuadrotorReachLoop::to_error(double t, const controllers::State& x,
                                                               const Vec3d& d) const {
  using namespace reach_slot;
  const bool aux = p_.has_aux();
  const model::ReferenceSample ref = model::evaluate(p_.reference, t);
  const Guard guard(p_.gains.alpha(), p_.gains.guard_eps);
  std::array<double, kReachLoopDim> z{};
  Vec3d x1, l1, l2, e1, wg;
  for (int j = 0; j < 3; ++j) {
    x1[j] = x[controllers::slot::kX1 + j];
    l1[j] = aux ? x[controllers::slot::kLambda1 + j] : 0.0;
    l2[j] = aux ? x[controllers::slot::kLambda2 + j] : 0.0;
    e1[j] = x1[j] - ref.x1d[j] - l1[j];
    wg[j] = ref.x1d_d[j] - p_.gains.C1[j] * e1[j] - p_.gains.C2[j] * guard.sigma_point(e1[j]).mid();
  }
  const Vec3d x2dg = model::A_inv(x1) * wg;
  for (int j = 0; j < 3; ++j) {
    z[kE1 + j] = e1[j];
    z[kLambda1 + j] = l1[j];
    z[kE2 + j] = x[controllers::slot::kX2 + j] - x2dg[j] - l2[j];
    z[kLambda2 + j] = l2[j];
    z[kD + j] = d[j];
  }
  return z;
}

IBox QuadrotorReachLoop::error_box(double t, const std::array<Interval, 3>& x1_box,
                                   const std::array<Interval, 3>& x2_box, const std::array<Interval, 3>& lambda1_box,
                                   const std::array<Interval, 3>& lambda2_box,
                                   const std::array<Interval, 3>& d_box) const {
  using namespace reach_slot;
  const bool aux = p_.has_aux();
  const ReferenceEnclosure ref = reference_enclosure(p_.reference, I(t));
  const Guard guard(p_.gains.alpha(), p_.gains.guard_eps);
  IBox z(kReachLoopDim);
  V3 wg, l1, l2;
  for (int j = 0; j < 3; ++j) {
    l1[j] = aux ? lambda1_box[j] : I(0.0);
    l2[j] = aux ? lambda2_box[j] : I(0.0);
    z[kE1 + j] = x1_box[j] - ref.x1d[j] - l1[j];
    wg[j] = ref.x1d_d[j] - I(p_.gains.C1[j]) * z[kE1 + j] - I(p_.gains.C2[j]) * guard.sigma(z[kE1 + j]);
  }
  const V3 x2dg = mul(Trig(x1_box).A_inv(), wg);
  for (int j = 0; j < 3; ++j) {
    z[kLambda1 + j] = l1[j];
    z[kE2 + j] = x2_box[j] - x2dg[j] - l2[j];
    z[kLambda2 + j] = l2[j];
    z[kD + j] = d_box[j];
  }
  return z;
}

ReachLoopSignals QuadrotorReachLoop::signals(const Interval& t, std::span<const Interval> x) const {
  LoopEval o;
  evaluate(p_, observer_.get(), t, x, o);
  ReachLoopSignals s;
  for (int j = 0; j < 3; ++j) {
    s.attitude_error[j] = o.e1[j] + o.l1[j];
    s.x1[j] = o.x1[j];
    s.x2[j] = o.x2[j];
    s.u[j] = o.u[j];
    s.e2[j] = o.e2[j];
  }
  return s;
}

}  // namespace quadcert::analysis
