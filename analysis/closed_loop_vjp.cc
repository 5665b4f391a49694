#include "analysis/closed_loop_vjp.h"
#include "common/check.h"

#include <cmath>

namespace quadcert::analysis {
namespace {

using controllers::AuxSign;
using controllers::ClosedLoopParams;
using controllers::ControllerKind;
using controllers::DisturbanceEstimate;
namespace slot = controllers::slot;

// ∂|v|/∂v as the AD scalars take it (|0|' = +1).
inline double dabs(double v) { return v < 0.0 ? -1.0 : 1.0; }

// sig^a(v) = |v|^a sign(v) (model/math.h) and its derivative a|v|^a/|v| (0 at v = 0).
inline void sig_d(double v, double a, double& s, double& ds) {
  if (v == 0.0) {
    s = 0.0;
    ds = 0.0;
    return;
  }
  const double m = std::abs(v);
  const double p = std::pow(m, a);
  s = p * sign(v);
  ds = a * p / m;
}

// The K2/K4 term of (12)–(13) (controllers/aux_system.h) and its derivative in λ (its sign
// factor is a constant for AD): |λ|^α sign(e) (kError) or sig^α(λ) (kSelf).
inline void power_term_d(bool self_sign, double lambda, double a, double e, double& P, double& dP) {
  if (self_sign) {
    sig_d(lambda, a, P, dP);
    return;
  }
  if (lambda == 0.0) {
    P = 0.0;
    dP = 0.0;
    return;
  }
  const double m = std::abs(lambda);
  const double p = std::pow(m, a);
  const double s = sign(e);
  P = p * s;
  dP = a * p / m * dabs(lambda) * s;
}

// sig_and_dsig (model/math.h): s = sig^a(v), ds = a·max(|v|, ε)^{a−1}, and their derivatives in v.
inline void sig_and_dsig_d(double v, double a, double eps, double& s, double& ds, double& s_v, double& ds_v) {
  const double m = std::abs(v);
  if (m < eps) {
    if (m == 0.0) {
      s = 0.0;
      s_v = 0.0;
    } else {
      const double p = std::pow(m, a);
      s = p * sign(v);
      s_v = a * p / m;
    }
    ds = a * std::pow(eps, a - 1.0);
    ds_v = 0.0;
    return;
  }
  const double pa = std::pow(m, a);
  s = pa * sign(v);
  ds = a * pa / m;
  s_v = ds;
  ds_v = (a - 1.0) * ds / m * dabs(v);
}

// The gyroscopic term B(x2) of (8) for inertia J: its coefficients.
struct BCoef {
  double c0, c1, c2;
  explicit BCoef(const Vec3d& J)
      : c0((J[1] - J[2]) / J[0]), c1((J[2] - J[0]) / J[1]), c2((J[0] - J[1]) / J[2]) {}
  // x2b += (∂B/∂x2)ᵀ bb
  void add_transpose(const double* x2, const double* bb, double* x2b) const {
    x2b[1] += c0 * x2[2] * bb[0];
    x2b[2] += c0 * x2[1] * bb[0];
    x2b[0] += c1 * x2[2] * bb[1];
    x2b[2] += c1 * x2[0] * bb[1];
    x2b[0] += c2 * x2[1] * bb[2];
    x2b[1] += c2 * x2[0] * bb[2];
  }
};

}  // namespace

bool closed_loop_vjp_supported(const ClosedLoopParams& p) { return p.controller != ControllerKind::kCcfntsm; }

void closed_loop_vjp(const ClosedLoopParams& p, const model::ReferenceSample& ref, const double* x, const Vec3d& d,
                     const double* abar, const Vec3d* seed, ObjectiveKind kind, double* out) {
  QUADCERT_DEMAND(closed_loop_vjp_supported(p), "the adjoint exists for this controller");
  const controllers::FacmGains& g = p.gains;
  const double a = g.alpha();
  const bool aux = p.has_aux();
  const bool obs = p.dhat == DisturbanceEstimate::kObserver;
  const bool filt = p.command_filter.enabled;
  const bool self_sign = g.aux_sign == AuxSign::kSelf;
  const Vec3d& J = p.plant.J;
  const Vec3d Jp = p.perturbation.plant_J(J);
  const Vec3d& eff = p.perturbation.effectiveness;
  const BCoef BJ(J), BJp(Jp);

  const double* x1 = x + slot::kX1;
  const double* x2 = x + slot::kX2;
  const double zero3[3] = {0.0, 0.0, 0.0};
  const double* l1 = aux ? x + slot::kLambda1 : zero3;
  const double* l2 = aux ? x + slot::kLambda2 : zero3;
  const double* xh = x + slot::kXhat2;
  const double* dh = x + slot::kDhat;
  const double* xf = x + slot::kX2df;
  const double* xfd = x + slot::kX2dfDot;

  // ---------------- forward: the values of control_law and plant_part ----------------
  double e1[3], l1dot[3] = {0, 0, 0}, dP1[3] = {0, 0, 0}, se1[3], dse1[3], se1_v[3], dse1_v[3], w[3];
  for (int j = 0; j < 3; ++j) {
    e1[j] = x1[j] - ref.x1d[j] - l1[j];
    if (aux) {
      double P;
      power_term_d(self_sign, l1[j], a, e1[j], P, dP1[j]);
      l1dot[j] = -g.K1[j] * l1[j] - g.K2[j] * P + g.b1[j] * l2[j];
    }
    sig_and_dsig_d(e1[j], a, g.guard_eps, se1[j], dse1[j], se1_v[j], dse1_v[j]);
    w[j] = ref.x1d_d[j] - g.C1[j] * e1[j] - g.C2[j] * se1[j];
  }
  const double sphi = std::sin(x1[0]), cphi = std::cos(x1[0]);
  const double sth = std::sin(x1[1]), cth = std::cos(x1[1]);
  const double tth = sth / cth;
  const double A01 = sphi * tth, A02 = cphi * tth, A21 = sphi / cth, A22 = cphi / cth;
  const double N12 = sphi * cth, N22 = cphi * cth;  // A^{-1} = [[1, 0, −sθ], [0, cφ, N12], [0, −sφ, N22]]
  const double x1dot[3] = {x2[0] + A01 * x2[1] + A02 * x2[2], cphi * x2[1] - sphi * x2[2], A21 * x2[1] + A22 * x2[2]};
  double e1dot[3], wdot[3];
  for (int j = 0; j < 3; ++j) {
    e1dot[j] = x1dot[j] - ref.x1d_d[j] - l1dot[j];
    wdot[j] = ref.x1d_dd[j] - g.C1[j] * e1dot[j] - g.C2[j] * dse1[j] * e1dot[j];
  }
  const double dphi = x1dot[0], dth = x1dot[1];
  // \dot{A^{-1}} (model::A_inv_dot): nonzero entries M02, M11, M12, M21, M22
  const double M02 = -cth * dth, M11 = -sphi * dphi, M12 = cphi * cth * dphi - sphi * sth * dth, M21 = -cphi * dphi,
               M22 = -sphi * cth * dphi - cphi * sth * dth;
  double x2d[3], x2d_dot[3];
  if (filt) {
    for (int j = 0; j < 3; ++j) {
      x2d[j] = xf[j];
      x2d_dot[j] = xfd[j];
    }
  } else {
    x2d[0] = w[0] - sth * w[2];
    x2d[1] = cphi * w[1] + N12 * w[2];
    x2d[2] = -sphi * w[1] + N22 * w[2];
    x2d_dot[0] = M02 * w[2] + wdot[0] - sth * wdot[2];
    x2d_dot[1] = M11 * w[1] + M12 * w[2] + cphi * wdot[1] + N12 * wdot[2];
    x2d_dot[2] = M21 * w[1] + M22 * w[2] - sphi * wdot[1] + N22 * wdot[2];
  }
  double dse2[3], dP2[3] = {0, 0, 0}, inside[3];
  for (int j = 0; j < 3; ++j) {
    const double e2 = x2[j] - x2d[j] - l2[j];
    double se2;
    sig_d(e2, a, se2, dse2[j]);
    if (aux) {
      double P;
      power_term_d(self_sign, l2[j], a, e2, P, dP2[j]);
    }
    // u_j only for the branch of sat(u_j) (9); its value is not needed otherwise
    const double dhat_j = p.dhat == DisturbanceEstimate::kKnown ? d[j] : (obs ? dh[j] : 0.0);
    const double bj = j == 0 ? BJ.c0 * x2[1] * x2[2] : (j == 1 ? BJ.c1 * x2[0] * x2[2] : BJ.c2 * x2[0] * x2[1]);
    const double u = J[j] * (-bj - dhat_j + x2d_dot[j] - g.C3[j] * e2 - g.C4[j] * se2);
    const double lim = p.plant.u_max[j];
    inside[j] = (u > lim || u < -lim) ? 0.0 : 1.0;
  }

  // ---------------- reverse: adjoints of every intermediate, last assignment first ----------------
  double x1b[3] = {0, 0, 0}, x2b[3] = {0, 0, 0}, l1b[3] = {0, 0, 0}, l2b[3] = {0, 0, 0}, xhb[3] = {0, 0, 0},
         dhb[3] = {0, 0, 0}, xfb[3] = {0, 0, 0}, xfdb[3] = {0, 0, 0}, db[3] = {0, 0, 0};
  double u1b[3], ub[3] = {0, 0, 0}, x1dotb[3], l1dotb[3] = {0, 0, 0};
  // plant (7)–(8): ẋ1 = A(x1)x2 (computed by the law), ẋ2 = B_{Jp}(x2) + k∘u1/Jp + d
  const double* a2 = abar + slot::kX2;
  for (int j = 0; j < 3; ++j) {
    x1dotb[j] = abar[slot::kX1 + j];
    db[j] += a2[j];
    u1b[j] = eff[j] / Jp[j] * a2[j];
  }
  BJp.add_transpose(x2, a2, x2b);
  // FDO (30)–(31): ẋ̂2 = B(x2) + u1/J + d̂ + A1 √|z1| tanh(k z1), d̂̇ = A2 tanh(k z1) (or ·√|z1|)
  if (obs) {
    double mab[3];
    for (int j = 0; j < 3; ++j) {
      const double z1 = x2[j] - xh[j];
      const double th = std::tanh(p.fdo.k[j] * z1);
      const double root = z1 == 0.0 ? 0.0 : std::sqrt(std::abs(z1));
      const double droot = z1 == 0.0 ? 0.0 : 0.5 / root * dabs(z1);
      const double axh = abar[slot::kXhat2 + j], adh = abar[slot::kDhat + j];
      mab[j] = axh;
      dhb[j] += axh;
      double rtb = p.fdo.A1[j] * axh, thb = 0.0;
      if (p.fdo.sqrt_in_dhat)
        rtb += p.fdo.A2[j] * adh;
      else
        thb += p.fdo.A2[j] * adh;
      thb += rtb * root;
      const double z1b = thb * p.fdo.k[j] * (1.0 - th * th) + rtb * th * droot;
      x2b[j] += z1b;
      xhb[j] -= z1b;
      u1b[j] += mab[j] / J[j];
    }
    BJ.add_transpose(x2, mab, x2b);
  }
  // auxiliary system: λ̇1 (12) is a state derivative; λ̇2 (13) = −K3 λ2 − K4 P(λ2, e2) + (u1 − u)/J
  if (aux)
    for (int j = 0; j < 3; ++j) {
      l1dotb[j] += abar[slot::kLambda1 + j];
      const double al2 = abar[slot::kLambda2 + j];
      l2b[j] += (-g.K3[j] - g.K4[j] * dP2[j]) * al2;
      u1b[j] += al2 / J[j];
      ub[j] -= al2 / J[j];
    }
  // the objective's signal r (worst_case_objective.h)
  if (seed) {
    const Vec3d& s = *seed;
    switch (kind) {
      case ObjectiveKind::kPeakError:
      case ObjectiveKind::kIse:
        for (int j = 0; j < 3; ++j) x1b[j] += s[j];
        break;
      case ObjectiveKind::kPeakObserverError:
        for (int j = 0; j < 3; ++j) {
          db[j] += s[j];
          dhb[j] -= s[j];  // r reads the d̂ slot even without an observer (it then stays constant)
        }
        break;
      case ObjectiveKind::kTimeSaturated:
      case ObjectiveKind::kMinSaturationMargin:
        for (int j = 0; j < 3; ++j) ub[j] += s[j];
        break;
    }
  }
  // u1 = sat(u) (9)
  for (int j = 0; j < 3; ++j) ub[j] += inside[j] * u1b[j];
  // torque law (16): u = J∘(−B(x2) − d̂ + ẋ2d − C3 e2 − C4 sig^α(e2)), e2 = x2 − x2d − λ2
  double bb[3], x2db[3], x2ddotb[3];
  for (int j = 0; j < 3; ++j) {
    const double tb = J[j] * ub[j];
    bb[j] = -tb;
    if (p.dhat == DisturbanceEstimate::kKnown) db[j] -= tb;
    if (obs) dhb[j] -= tb;
    x2ddotb[j] = tb;
    const double e2b = -tb * (g.C3[j] + g.C4[j] * dse2[j]);
    x2b[j] += e2b;
    x2db[j] = -e2b;
    if (aux) l2b[j] -= e2b;
  }
  BJ.add_transpose(x2, bb, x2b);
  // command filter: ẋ2d,f' = ω²(x2d − x2d,f) − 2ζω ẋ2d,f, and x2d, ẋ2d := x2d,f, ẋ2d,f
  double nb[3], gb[3];  // adjoints of the analytic x2d and ẋ2d
  if (filt) {
    const double om = p.command_filter.omega, ze = p.command_filter.zeta;
    for (int j = 0; j < 3; ++j) {
      const double af = abar[slot::kX2dfDot + j];
      xfb[j] += x2db[j] - (om * om) * af;
      xfdb[j] += x2ddotb[j] + abar[slot::kX2df + j] - (2.0 * ze * om) * af;
      nb[j] = (om * om) * af;
      gb[j] = 0.0;
    }
  } else {
    for (int j = 0; j < 3; ++j) {
      nb[j] = x2db[j];
      gb[j] = x2ddotb[j];
    }
  }
  // virtual control (14): x2d = A^{-1} w, ẋ2d = \dot{A^{-1}} w + A^{-1} ẇ
  double sphib = 0, cphib = 0, sthb = 0, cthb = 0;
  double wb[3], wdotb[3];
  wb[0] = nb[0];
  wb[1] = cphi * nb[1] - sphi * nb[2] + M11 * gb[1] + M21 * gb[2];
  wb[2] = -sth * nb[0] + N12 * nb[1] + N22 * nb[2] + M02 * gb[0] + M12 * gb[1] + M22 * gb[2];
  wdotb[0] = gb[0];
  wdotb[1] = cphi * gb[1] - sphi * gb[2];
  wdotb[2] = -sth * gb[0] + N12 * gb[1] + N22 * gb[2];
  {
    // A^{-1}'s entries
    const double Nb02 = nb[0] * w[2] + gb[0] * wdot[2], Nb11 = nb[1] * w[1] + gb[1] * wdot[1],
                 Nb12 = nb[1] * w[2] + gb[1] * wdot[2], Nb21 = nb[2] * w[1] + gb[2] * wdot[1],
                 Nb22 = nb[2] * w[2] + gb[2] * wdot[2];
    sthb -= Nb02;
    cphib += Nb11 + cth * Nb22;
    sphib += cth * Nb12 - Nb21;
    cthb += sphi * Nb12 + cphi * Nb22;
    // \dot{A^{-1}}'s entries
    const double Mb02 = gb[0] * w[2], Mb11 = gb[1] * w[1], Mb12 = gb[1] * w[2], Mb21 = gb[2] * w[1],
                 Mb22 = gb[2] * w[2];
    x1dotb[0] += -sphi * Mb11 + cphi * cth * Mb12 - cphi * Mb21 - sphi * cth * Mb22;
    x1dotb[1] += -cth * Mb02 - sphi * sth * Mb12 - cphi * sth * Mb22;
    cthb += -dth * Mb02 + cphi * dphi * Mb12 - sphi * dphi * Mb22;
    sphib += -dphi * Mb11 - sth * dth * Mb12 - cth * dphi * Mb22;
    cphib += cth * dphi * Mb12 - dphi * Mb21 - sth * dth * Mb22;
    sthb += -sphi * dth * Mb12 - cphi * dth * Mb22;
  }
  // ẇ = ẍ1d − C1 ė1 − C2 dsig(e1) ė1, ė1 = ẋ1 − ẋ1d − λ̇1
  double dse1b[3];
  for (int j = 0; j < 3; ++j) {
    const double e1dotb = -(g.C1[j] + g.C2[j] * dse1[j]) * wdotb[j];
    dse1b[j] = -g.C2[j] * e1dot[j] * wdotb[j];
    x1dotb[j] += e1dotb;
    l1dotb[j] -= e1dotb;
  }
  // ẋ1 = A(x1) x2 (7)
  {
    x2b[0] += x1dotb[0];
    x2b[1] += A01 * x1dotb[0] + cphi * x1dotb[1] + A21 * x1dotb[2];
    x2b[2] += A02 * x1dotb[0] - sphi * x1dotb[1] + A22 * x1dotb[2];
    const double Ab01 = x1dotb[0] * x2[1], Ab02 = x1dotb[0] * x2[2], Ab11 = x1dotb[1] * x2[1],
                 Ab12 = x1dotb[1] * x2[2], Ab21 = x1dotb[2] * x2[1], Ab22 = x1dotb[2] * x2[2];
    sphib += tth * Ab01 - Ab12 + Ab21 / cth;
    cphib += tth * Ab02 + Ab11 + Ab22 / cth;
    const double tthb = sphi * Ab01 + cphi * Ab02;
    cthb -= A21 / cth * Ab21 + A22 / cth * Ab22;
    // tan θ = sin θ / cos θ
    sthb += tthb / cth;
    cthb -= tth / cth * tthb;
  }
  // λ̇1 = −K1 λ1 − K2 P(λ1, e1) + b1 λ2 (12)
  if (aux)
    for (int j = 0; j < 3; ++j) {
      l1b[j] += (-g.K1[j] - g.K2[j] * dP1[j]) * l1dotb[j];
      l2b[j] += g.b1[j] * l1dotb[j];
    }
  // w = ẋ1d − C1 e1 − C2 sig^α(e1), e1 = x1 − x1d − λ1
  for (int j = 0; j < 3; ++j) {
    const double e1b = -g.C1[j] * wb[j] - g.C2[j] * wb[j] * se1_v[j] + dse1b[j] * dse1_v[j];
    x1b[j] += e1b;
    if (aux) l1b[j] -= e1b;
  }
  // the Euler trigonometry
  x1b[0] += cphi * sphib - sphi * cphib;
  x1b[1] += cth * sthb - sth * cthb;

  for (int j = 0; j < 3; ++j) {
    out[slot::kX1 + j] = x1b[j];
    out[slot::kX2 + j] = x2b[j];
    out[slot::kLambda1 + j] = l1b[j];
    out[slot::kLambda2 + j] = l2b[j];
    out[slot::kXhat2 + j] = xhb[j];
    out[slot::kDhat + j] = dhb[j];
    out[slot::kX2df + j] = xfb[j];
    out[slot::kX2dfDot + j] = xfdb[j];
    out[controllers::kStateDim + j] = db[j];
  }
}

}  // namespace quadcert::analysis
