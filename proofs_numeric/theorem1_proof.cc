#include "proofs_numeric/theorem1_proof.h"

#include <fmt/format.h>

#include <cmath>
#include <thread>
#include <vector>

#include "controllers/aux_system.h"
#include "model/math.h"
#include "model/plant.h"
#include "common/validate.h"

namespace quadcert::proofs {

Problems T1ProofParams::validate(std::string_view prefix) const {
  Problems out;
  if (!(eta > 0 && eta < 0.5))
    out.push_back({join_field(prefix, "eta"), fmt::format("{}", eta), "must be in (0, 0.5)"});
  if (max_boxes < 1) out.push_back({join_field(prefix, "max_boxes"), std::to_string(max_boxes), "must be >= 1"});
  if (max_depth < 1 || max_depth > 2000)
    out.push_back({join_field(prefix, "max_depth"), std::to_string(max_depth), "must be in [1, 2000]"});
  return out;
}

namespace {

/// |x|^{q} on an interval that excludes 0, q < 0 (decreasing in |x|); entire() if 0 ∈ x.
Interval pow_abs_negative(const Interval& x, double q) {
  if (x.contains_zero()) return Interval::entire();
  return exp(Interval(q) * log(abs(x)));
}

/// The coefficients of G_j − ε (step (v)), each enclosed in interval arithmetic.
struct ChannelCoefficients {
  Interval e1sq, e1p, e2sq, e2p, l1sq, l2sq, zsq, l1p, l2p;
  // the z-part e2·z − z²/(2ωz) in the sheared coordinate w = z − s·e2 (s = 0: w = z):
  //   ze2·e2² + zx·e2·w + zsq·w²,  ze2 = s + zsq·s², zx = 1 + 2·zsq·s (s = ωz: ze2 = ωz/2, zx = 0)
  Interval ze2, zx;
  double shear = 0;
  double k1, k2, k3, k4, b1, alpha, p;
  bool self_sign, with_z;
};

ChannelCoefficients coefficients(const T1ProofInput& in, int j, double eta, double shear) {
  const auto& g = in.gains;
  const auto& k = in.constants;
  const double alpha = g.alpha(), p = 1.0 + alpha, v = 0.5 * p;
  const Interval half(0.5), a(in.a), h1(in.h1), keep = Interval(1.0) - Interval(eta);
  // h2 2^{-v}: the joint h2 = 2^v min(...), so h2 2^{-v} is that min; enclose pow(2, −v) outward.
  const Interval h2_scaled = Interval(in.h2) * exp(Interval(-v) * log(Interval(2.0)));
  const Interval mw = Interval(static_cast<double>(g.m)) / Interval(static_cast<double>(g.m + g.n));
  ChannelCoefficients c;
  // e1²: −c1 (Φ) + (a/2)(ωc + ωl) (steps ii–iii) + (1 − η)h1/2
  c.e1sq = -Interval(g.C1[j]) + half * a * (Interval(k.wc) + Interval(k.wl)) + keep * h1 * half;
  c.e1p = -Interval(g.C2[j]) + h2_scaled;
  // e2²: −c3 (Φ) + a/(2ωc) + (1 − η)h1/2
  c.e2sq = -Interval(g.C3[j]) + a / (Interval(2.0) * Interval(k.wc)) + keep * h1 * half;
  c.e2p = -Interval(g.C4[j]) + h2_scaled;
  // −Ξ_j (t1_sound_xi) plus the coupling's a/(2ωl)λ2² of step (iii)
  c.l1sq = -(Interval(1.0) / (Interval(2.0) * Interval(k.w1)));
  c.l2sq = a / (Interval(2.0) * Interval(k.wl)) -
           (Interval(1.0) / (Interval(2.0) * Interval(k.wb)) + Interval(1.0) / (Interval(2.0) * Interval(k.w3)) +
            a / (Interval(2.0) * Interval(k.wl)));
  c.zsq = in.with_z ? -(Interval(1.0) / (Interval(2.0) * Interval(k.wz))) : Interval(0.0);
  c.shear = in.with_z ? shear : 0.0;
  c.ze2 = in.with_z ? Interval(c.shear) + c.zsq * sqr(Interval(c.shear)) : Interval(0.0);
  c.zx = in.with_z ? Interval(1.0) + Interval(2.0) * c.zsq * Interval(c.shear) : Interval(0.0);
  c.l1p = -(Interval(g.K2[j]) * mw * Interval(k.d31));
  c.l2p = -(Interval(g.K4[j]) * mw * Interval(k.d32));
  c.k1 = g.K1[j];
  c.k2 = g.K2[j];
  c.k3 = g.K3[j];
  c.k4 = g.K4[j];
  c.b1 = g.b1[j];
  c.alpha = alpha;
  c.p = p;
  c.self_sign = g.aux_sign == controllers::AuxSign::kSelf;
  c.with_z = in.with_z;
  return c;
}

/// The smooth part S of G_j − ε (every term but the |λ|^α ones) and its gradient (bounded on
/// bounded boxes).
Interval smooth_part(const ChannelCoefficients& c, double eps, std::span<const Interval> y, std::span<Interval> grad) {
  const Interval &e1 = y[0], &e2 = y[1], &l1 = y[2], &l2 = y[3], &z = y[4];
  const Interval k1(c.k1), k3(c.k3), b1(c.b1);
  Interval f = c.e1sq * sqr(e1) + c.e1p * pow_abs(e1, c.p) + k1 * e1 * l1 - b1 * e1 * l2;
  f += (c.e2sq + c.ze2) * sqr(e2) + c.e2p * pow_abs(e2, c.p) + k3 * e2 * l2;
  f += c.l1sq * sqr(l1) + c.l2sq * sqr(l2) + c.l1p * pow_abs(l1, c.p) + c.l2p * pow_abs(l2, c.p);
  if (c.with_z) f += c.zx * e2 * z + c.zsq * sqr(z);
  f -= Interval(eps);
  if (!grad.empty()) {
    const Interval two(2.0), pp(c.p);
    grad[0] = two * c.e1sq * e1 + c.e1p * pp * sig_pow(e1, c.alpha) + k1 * l1 - b1 * l2;
    grad[1] = two * (c.e2sq + c.ze2) * e2 + c.e2p * pp * sig_pow(e2, c.alpha) + k3 * l2 +
              (c.with_z ? c.zx * z : Interval(0.0));
    grad[2] = k1 * e1 + two * c.l1sq * l1 + c.l1p * pp * sig_pow(l1, c.alpha);
    grad[3] = -b1 * e1 + k3 * e2 + two * c.l2sq * l2 + c.l2p * pp * sig_pow(l2, c.alpha);
    grad[4] = c.with_z ? c.zx * e2 + two * c.zsq * z : Interval(0.0);
  }
  return f;
}

/// The non-smooth part N: K2|λ1|^α sign(e1)·e1 = K2|λ1|^α|e1| and K4|λ2|^α|e2| (AuxSign::kError),
/// or K2 e1 sig^α(λ1), K4 e2 sig^α(λ2) (kSelf), of (12)–(14), (17). Its λ-derivative
/// α|λ|^{α−1}(…) is unbounded at λ = 0 (entire() there).
Interval nonsmooth_part(const ChannelCoefficients& c, std::span<const Interval> y, std::span<Interval> grad) {
  const Interval &e1 = y[0], &e2 = y[1], &l1 = y[2], &l2 = y[3];
  const Interval k2(c.k2), k4(c.k4);
  const Interval l1a = pow_abs(l1, c.alpha), l2a = pow_abs(l2, c.alpha);
  const Interval f = c.self_sign ? k2 * e1 * sig_pow(l1, c.alpha) + k4 * e2 * sig_pow(l2, c.alpha)
                                 : k2 * l1a * abs(e1) + k4 * l2a * abs(e2);
  if (!grad.empty()) {
    const Interval al(c.alpha);
    // d|λ|^α/dλ = α|λ|^{α−1} sign λ; d sig^α(λ)/dλ = α|λ|^{α−1}
    const Interval d1 = al * pow_abs_negative(l1, c.alpha - 1.0), d2 = al * pow_abs_negative(l2, c.alpha - 1.0);
    grad[0] = c.self_sign ? k2 * sig_pow(l1, c.alpha) : k2 * l1a * sign(e1);
    grad[1] = c.self_sign ? k4 * sig_pow(l2, c.alpha) : k4 * l2a * sign(e2);
    grad[2] = c.self_sign ? k2 * e1 * d1 : k2 * d1 * sign(l1) * abs(e1);
    grad[3] = c.self_sign ? k4 * e2 * d2 : k4 * d2 * sign(l2) * abs(e2);
    grad[4] = Interval(0.0);
  }
  return f;
}

/// G_j − ε on a box: the natural form S(X) + N(X) intersected with the mixed form
/// S(m) + Σ_i ∇_iS(X)(X_i − m_i) + N(X) (centred on the smooth part only, so a box with λ = 0 still
/// gets the O(w²) form for S). Both contain {G_j(y) − ε : y ∈ X}.
Interval excess(const ChannelCoefficients& c, double eps, std::span<const Interval> y, std::span<Interval> grad) {
  Interval gs[5], gn[5];
  const Interval S = smooth_part(c, eps, y, gs);
  const Interval N = nonsmooth_part(c, y, grad.empty() ? std::span<Interval>() : std::span<Interval>(gn));
  Interval F = S + N;
  Interval m[5];
  bool point = true;
  for (std::size_t i = 0; i < 5; ++i) {
    m[i] = Interval(y[i].mid());
    point = point && y[i].width() == 0;
  }
  if (!point) {
    Interval Fc = smooth_part(c, eps, m, {}) + N;
    for (std::size_t i = 0; i < 5; ++i) Fc += gs[i] * (y[i] - m[i]);
    if (std::isfinite(Fc.lo) && std::isfinite(Fc.hi)) F = {std::max(F.lo, Fc.lo), std::min(F.hi, Fc.hi)};
  }
  if (!grad.empty())
    for (std::size_t i = 0; i < 5; ++i) grad[i] = gs[i] + gn[i];
  return F;
}

void check_input(const T1ProofInput& in) {
  Problems out;
  throw_if_any(in.gains.validate("t1_proof.gains"));
  throw_if_any(in.constants.validate("t1_proof.constants"));
  check_positive(out, "t1_proof.a", in.a);
  check_positive(out, "t1_proof.h1", in.h1);
  if (!(in.h2 >= 0)) out.push_back({"t1_proof.h2", fmt::format("{}", in.h2), "must be >= 0"});
  check_positive(out, "t1_proof.v_target", in.v_target);
  if (!(in.c_top >= in.v_target && std::isfinite(in.c_top)))
    out.push_back({"t1_proof.c_top", fmt::format("{}", in.c_top), fmt::format("must be finite and >= v_target = {}", in.v_target)});
  if (!(in.lambda1 >= 0 && std::isfinite(in.lambda1)))
    out.push_back({"t1_proof.lambda1", fmt::format("{}", in.lambda1), "must be finite and >= 0"});
  if (!(in.lambda2 >= 0 && std::isfinite(in.lambda2)))
    out.push_back({"t1_proof.lambda2", fmt::format("{}", in.lambda2), "must be finite and >= 0"});
  for (int j = 0; j < 3; ++j)
    if (!(in.z[j] >= 0 && std::isfinite(in.z[j])))
      out.push_back({fmt::format("t1_proof.z[{}]", j), fmt::format("{}", in.z[j]), "must be finite and >= 0"});
  throw_if_any(out);
}

}  // namespace

Interval t1_channel_excess(const T1ProofInput& in, int j, double eta, double eps, std::span<const Interval> y,
                           std::span<Interval> grad, double shear) {
  return excess(coefficients(in, j, eta, shear), eps, y, grad);
}

T1ProofResult t1_prove_sound(const T1ProofInput& in, const T1ProofParams& params) {
  throw_if_any(params.validate("certify.t1_proof"));
  check_input(in);
  T1ProofResult r;
  r.eps = params.eta * in.h1 * in.v_target / 6.0;
  r.h1_proved = (1.0 - 1.5 * params.eta) * in.h1;
  const double e_max = std::sqrt(2.0 * in.c_top) * (1 + 1e-12);
  ProverParams pp;
  pp.max_boxes = params.max_boxes;
  pp.max_depth = params.max_depth;
  // Channels with the same coefficients and box have the same proof: prove each distinct one once,
  // the distinct ones on their own threads (the prover is deterministic and shares nothing).
  std::array<ChannelCoefficients, 3> coef{};
  std::array<IBox, 3> box{};
  std::array<int, 3> same_as{0, 1, 2};
  for (int j = 0; j < 3; ++j) {
    // z is searched as w = z − ωz·e2 (the line where e2·z − z²/(2ωz) is largest is w = 0, so the
    // boxes align with it); the box of w covers |z| <= z̄ on |e2| <= e_max, the constraints cut it.
    const double shear = in.with_z ? in.constants.wz : 0.0;
    coef[j] = coefficients(in, j, params.eta, shear);
    T1ChannelBox& b = r.boxes[static_cast<std::size_t>(j)];
    b = {e_max, e_max, in.lambda1, in.lambda2, in.with_z ? in.z[j] : 0.0};
    // G_j(−y) = G_j(y) (every term is even under y → −y): e1 >= 0 suffices
    const Interval wbox = Interval(b.z) + Interval(shear) * Interval(b.e2);  // outward
    box[j] = {Interval(0.0, b.e1), Interval(-b.e2, b.e2), Interval(-b.lambda1, b.lambda1),
              Interval(-b.lambda2, b.lambda2), Interval(-wbox.hi, wbox.hi)};
    for (int i = 0; i < j; ++i) {
      const auto& gi = in.gains;
      const bool gains_equal = gi.C1[i] == gi.C1[j] && gi.C2[i] == gi.C2[j] && gi.C3[i] == gi.C3[j] &&
                               gi.C4[i] == gi.C4[j] && gi.K1[i] == gi.K1[j] && gi.K2[i] == gi.K2[j] &&
                               gi.K3[i] == gi.K3[j] && gi.K4[i] == gi.K4[j] && gi.b1[i] == gi.b1[j];
      if (same_as[i] == i && gains_equal && r.boxes[i].z == b.z) {
        same_as[j] = i;
        break;
      }
    }
  }
  std::vector<std::thread> workers;
  for (int j = 0; j < 3; ++j) {
    if (same_as[j] != j) continue;
    workers.emplace_back([&, j] {
      ProverProblem prob;
      const ChannelCoefficients& c = coef[j];
      const double eps = r.eps;
      prob.f = [&c, eps](std::span<const Interval> y) { return excess(c, eps, y, {}); };
      prob.gradient = [&c, eps](std::span<const Interval> y, std::span<Interval> g) { excess(c, eps, y, g); };
      if (c.shear != 0) {
        const double zb = r.boxes[static_cast<std::size_t>(j)].z;
        // z = w + s·e2 within [−z̄, z̄]
        prob.constraints = {
            [&c, zb](std::span<const Interval> y) { return y[4] + Interval(c.shear) * y[1] - Interval(zb); },
            [&c, zb](std::span<const Interval> y) { return -(y[4] + Interval(c.shear) * y[1]) - Interval(zb); }};
      }
      r.channels[static_cast<std::size_t>(j)] = prove_nonpositive(prob, box[j], pp);
    });
  }
  for (auto& w : workers) w.join();
  int proved = 0;
  bool refuted = false;
  std::string worst;
  for (int j = 0; j < 3; ++j) {
    if (same_as[j] != j) r.channels[static_cast<std::size_t>(j)] = r.channels[static_cast<std::size_t>(same_as[j])];
    else r.boxes_evaluated += r.channels[static_cast<std::size_t>(j)].boxes;
    const ProverResult& pr = r.channels[static_cast<std::size_t>(j)];
    if (pr.evidence == Evidence::kProved) ++proved;
    if (pr.evidence == Evidence::kRefuted) refuted = true;
    if (pr.evidence != Evidence::kProved && worst.empty())
      worst = fmt::format("channel {}: {}", kChannel[j], pr.message);
  }
  int distinct = 0;
  for (int j = 0; j < 3; ++j) distinct += same_as[j] == j;
  r.evidence = proved == 3 ? Evidence::kProved : (refuted ? Evidence::kRefuted : Evidence::kUndecided);
  const std::string set = fmt::format(
      "{:.4g} <= V <= {:.4g}, |θ| <= θ̄ (‖A‖ <= {:.4g}), |λ1_j| <= {:.4g}, |λ2_j| <= {:.4g}{}", in.v_target, in.c_top,
      in.a, in.lambda1, in.lambda2,
      in.with_z ? fmt::format(", |z| <= ({:.4g}, {:.4g}, {:.4g})", in.z[0], in.z[1], in.z[2]) : std::string());
  r.message = fmt::format("V̇ <= −h1ᵖV − h2V^v + Ξ^s with h1ᵖ = (1 − 1.5η)h1 = {:.6g} (η = {}) on {}: {} ({} boxes in "
                          "{} distinct 5-D channel proofs, ε = {:.3g}){}",
                          r.h1_proved, params.eta, set, evidence_name(r.evidence), r.boxes_evaluated, distinct, r.eps,
                          worst.empty() ? std::string() : "; " + worst);
  return r;
}

double t1_identity_residual(const controllers::FacmGains& g, const Vec3d& x1, const T1Point& q) {
  const double al = g.alpha();
  double phi_sum = 0, phi_abs = 0;
  for (int j = 0; j < 3; ++j) {
    const double e1 = q.e1[j], e2 = q.e2[j], l1 = q.lambda1[j], l2 = q.lambda2[j];
    const double aux1 = controllers::aux_power_term(g, l1, e1), aux2 = controllers::aux_power_term(g, l2, e2);
    const double r1 = -g.C1[j] * e1 - g.C2[j] * sig(e1, al) + g.K1[j] * l1 + g.K2[j] * aux1 - g.b1[j] * l2;
    const double e2d = -g.C3[j] * e2 - g.C4[j] * sig(e2, al) + g.K3[j] * l2 + g.K4[j] * aux2;
    const double phi = e1 * r1 + e2 * e2d + e2 * q.z[j];
    phi_sum += phi;
    phi_abs += std::abs(phi);
  }
  const double coupling = q.e1.dot(model::A(x1) * (q.e2 + q.lambda2));
  double vdot = 0;
  for (int j = 0; j < 3; ++j) vdot += q.e1[j] * q.e1_dot[j] + q.e2[j] * q.e2_dot[j];
  const double scale = std::abs(vdot) + phi_abs + std::abs(coupling);
  return scale == 0 ? 0.0 : std::abs(vdot - phi_sum - coupling) / scale;
}

}  // namespace quadcert::proofs
