#include "proofs_numeric/theorem2.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace quadcert::proofs {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Off-diagonal magnitude β(r) = ½(ℓ(r)) + 2ϑ as an affine function on a piece.
struct Affine {
  double c0, c1;  ///< c0 + c1 r
  double at(double r) const { return c0 + c1 * r; }
};

/// The affine pieces of (Π11(r), β(r)) on [0, 1]: printed one piece; sound split where
/// P11 + (a1² − 4a2) r changes sign.
struct Piece {
  double lo, hi;
  Affine pi11, beta;
};
std::vector<Piece> pieces(const T2Channel& c, double P11, bool sound) {
  const Affine pi11{-2 * c.a1 * c.vartheta, c.a1 * (P11 - 2 * c.a2)};
  if (!sound) return {{0.0, 1.0, pi11, Affine{0.5 * P11 + 2 * c.vartheta, 0.5 * (c.a1 * c.a1 + 4 * c.a2)}}};
  const double s = c.a1 * c.a1 - 4 * c.a2;  // ℓ(r) = P11 + s r
  const Affine pos{0.5 * P11 + 2 * c.vartheta, 0.5 * s}, neg{-0.5 * P11 + 2 * c.vartheta, -0.5 * s};
  double r_sw = (s != 0) ? -P11 / s : -1.0;
  if (!(r_sw > 0 && r_sw < 1)) return {{0.0, 1.0, pi11, P11 + s * 0.5 >= 0 ? pos : neg}};
  const bool pos_first = P11 >= 0;
  return {{0.0, r_sw, pi11, pos_first ? pos : neg}, {r_sw, 1.0, pi11, pos_first ? neg : pos}};
}

/// {r ∈ (lo, hi): a1 Π11(r) − β(r)² > 0} for one piece (a concave quadratic in r).
RInterval piece_interval(double a1, const Piece& p) {
  const double A = -p.beta.c1 * p.beta.c1;
  const double B = a1 * p.pi11.c1 - 2 * p.beta.c0 * p.beta.c1;
  const double C = a1 * p.pi11.c0 - p.beta.c0 * p.beta.c0;
  double lo, hi;
  if (A == 0) {
    if (B == 0) {
      if (C > 0) {
        lo = -kInf;
        hi = kInf;
      } else {
        return {};
      }
    } else if (B > 0) {
      lo = -C / B;
      hi = kInf;
    } else {
      lo = -kInf;
      hi = -C / B;
    }
  } else {
    const double disc = B * B - 4 * A * C;
    if (disc <= 0) return {};
    const double sq = std::sqrt(disc);
    // stable roots
    const double q = -0.5 * (B + (B >= 0 ? sq : -sq));
    double r1 = q / A, r2 = (q != 0) ? C / q : r1;
    lo = std::min(r1, r2);
    hi = std::max(r1, r2);
  }
  lo = std::max(lo, p.lo);
  hi = std::min(hi, p.hi);
  if (!(lo < hi)) return {};
  return {false, lo, hi};
}
}  // namespace

Sym2 t2_P(double a1, double P11) { return {P11, -a1, 2.0}; }

Sym2 t2_Pi(const T2Channel& c, double P11, double r, bool sound) {
  const double pi11 = c.a1 * r * P11 - 2 * c.a1 * c.a2 * r - 2 * c.a1 * c.vartheta;
  const double off = sound ? std::abs(P11 + (c.a1 * c.a1 - 4 * c.a2) * r) + 4 * c.vartheta
                           : P11 + c.a1 * c.a1 * r + 4 * c.a2 * r + 4 * c.vartheta;
  return {pi11, -0.5 * off, c.a1};
}

RInterval t2_pd_interval(const T2Channel& c, double P11, bool sound) {
  RInterval out;
  for (const Piece& p : pieces(c, P11, sound)) {
    const RInterval i = piece_interval(c.a1, p);
    if (i.empty) continue;
    if (out.empty) {
      out = i;
    } else {  // pieces are adjacent; the PD set is an interval on each, merge touching ones
      out.lo = std::min(out.lo, i.lo);
      out.hi = std::max(out.hi, i.hi);
    }
  }
  return out;
}

double t2_min_eig_on(const T2Channel& c, double P11, double lo, double hi, bool sound) {
  double m = std::min(t2_Pi(c, P11, lo, sound).lambda_min(), t2_Pi(c, P11, hi, sound).lambda_min());
  for (const Piece& p : pieces(c, P11, sound))
    if (p.lo > lo && p.lo < hi) m = std::min(m, t2_Pi(c, P11, p.lo, sound).lambda_min());
  return m;
}

T2Printed t2_analyse_printed(const T2Channel& c, double P11_min, double P11_max) {
  T2Printed out;
  const double floor = 0.5 * c.a1 * c.a1 * (1 + 1e-9) + 1e-12;
  const double lo = std::max(P11_min, floor), hi = std::max(P11_max, lo * (1 + 1e-6));
  double best_fail = kInf;
  auto consider = [&](double P11) {
    const RInterval r = t2_pd_interval(c, P11, false);
    const double fail = r.empty ? 1.0 : r.lo + (1.0 - r.hi);
    if (fail < best_fail) {
      best_fail = fail;
      out.P11 = P11;
      out.r = r;
    }
  };
  const int N = 4000;
  for (int i = 0; i <= N; ++i) consider(lo * std::pow(hi / lo, static_cast<double>(i) / N));
  // refine around the best grid point
  for (int pass = 0; pass < 3; ++pass) {
    const double f = std::pow(hi / lo, 2.0 / N) , centre = out.P11;
    for (int i = -200; i <= 200; ++i) consider(std::clamp(centre * std::pow(f, i / 200.0), lo, hi));
  }
  out.det_at_0 = -2 * c.a1 * c.a1 * c.vartheta - std::pow(0.5 * out.P11 + 2 * c.vartheta, 2);
  out.holds_on_all = !out.r.empty && out.r.lo <= 0.0 && out.r.hi >= 1.0;
  if (out.r.empty) {
    out.z1_lo = kInf;
    out.z1_hi = kInf;
    out.why = "Π is never positive definite: β = ½(P11 + a1²r + 4a2r + 4ϑ) >= ½(P11 + a1²r) and "
              "(P11 + a1²r)² >= 4a1²rP11, so det Π <= −2a1²a2 r − 2a1²ϑ < 0 for every P11 and r > 0";
    return out;
  }
  out.z1_lo = std::atanh(out.r.lo) / c.k;
  out.z1_hi = out.r.hi >= 1.0 ? kInf : std::atanh(out.r.hi) / c.k;
  // λmin(Π(r)) is concave on (lo, hi): golden-section search for its maximiser.
  double a = out.r.lo, b = std::min(out.r.hi, 1.0);
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  for (int it = 0; it < 200; ++it) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    if (t2_Pi(c, out.P11, x1, false).lambda_min() < t2_Pi(c, out.P11, x2, false).lambda_min())
      a = x1;
    else
      b = x2;
  }
  out.r_ref = 0.5 * (a + b);
  out.pi_ref = t2_Pi(c, out.P11, out.r_ref, false).lambda_min();
  out.why = "as r → 0, det Π(r) → −(P11/2 + 2ϑ)² < 0 for every P11, so Π ≻ 0 cannot hold on all of (0, 1); "
            "it holds only for r in the interval found, i.e. away from z1 = 0";
  return out;
}

T2Sound t2_sound(const T2Channel& c, double P11, double r0) {
  T2Sound s;
  s.P11 = P11;
  s.r0 = r0;
  const Sym2 P = t2_P(c.a1, P11);
  if (!P.positive_definite()) {
    s.why = "P is not positive definite (needs 2·P11 > a1²)";
    return s;
  }
  if (!(r0 > 0 && r0 < 1)) {
    s.why = "r0 must lie in (0, 1)";
    return s;
  }
  s.pi0 = t2_min_eig_on(c, P11, r0, 1.0, true);
  if (!(s.pi0 > 0)) {
    s.why = "Π_s(r) is not positive definite on all of [r0, 1]";
    return s;
  }
  const double lmin = P.lambda_min(), lmax = P.lambda_max();
  s.delta = std::atanh(r0) / c.k;
  // docs/proofs/theorem2.md, step 4: V̇ <= −π0|Ψ|²/|z1|^{1/2} <= −π0|Ψ| <= −(π0/λmax(P)^{1/2}) V^{1/2}
  // (|z1|^{1/2} <= |Ψ| and V <= λmax(P)|Ψ|²). The paper's chain (42)–(43) instead bounds
  // |z1|^{1/2} <= V^{1/2}/λmin(P)^{1/2}, which gives the (λmax/λmin)^{1/2}-times smaller
  // π0 λmin(P)^{1/2}/λmax(P); both are sound, this one is the sharper.
  (void)lmin;
  s.gamma = s.pi0 / std::sqrt(lmax);
  const double gg = s.gamma * std::sqrt(lmax);
  const double cs = 2 * c.a1 * c.vartheta + c.a1 * r0 * std::max(0.0, 2 * c.a2 - P11);
  const double cx = std::max(std::abs(P11), std::abs(P11 + (c.a1 * c.a1 - 4 * c.a2) * r0)) + 4 * c.vartheta;
  s.rho = ((cx + gg) + std::sqrt((cx + gg) * (cx + gg) + 4 * c.a1 * (cs + gg))) / (2 * c.a1);
  // V is a convex quadratic form in (sig^{1/2}(z1), z2): its max on the rectangle is at a corner.
  s.V_b = s.delta * (P11 + 2 * c.a1 * s.rho + 2 * s.rho * s.rho);
  s.z2_bound = std::sqrt(s.V_b * P11 / P.det());
  s.z1_bound = 2 * s.V_b / P.det();
  s.ok = true;
  return s;
}

T2Sound t2_optimise_sound(const T2Channel& c, double P11_min, double P11_max) {
  const double floor = 0.5 * c.a1 * c.a1 * (1 + 1e-9) + 1e-12;
  const double lo = std::max(P11_min, floor), hi = std::max(P11_max, lo * (1 + 1e-6));
  std::vector<T2Sound> all;
  const int NP = 300, NR = 300;
  double gamma_max = 0;
  for (int i = 0; i <= NP; ++i) {
    const double P11 = lo * std::pow(hi / lo, static_cast<double>(i) / NP);
    const RInterval ri = t2_pd_interval(c, P11, true);
    if (ri.empty || ri.hi < 1.0) continue;  // the band must reach r = 1 (large |z1|)
    const double r_lo = std::max(ri.lo, 1e-12);
    for (int k = 1; k < NR; ++k) {
      // r0 between r_lo and 1, denser near r_lo (small r0 values matter most)
      const double r0 = r_lo + (1.0 - r_lo) * std::pow(static_cast<double>(k) / NR, 3.0);
      const T2Sound s = t2_sound(c, P11, r0);
      if (!s.ok) continue;
      all.push_back(s);
      gamma_max = std::max(gamma_max, s.gamma);
    }
  }
  T2Sound best;
  bool have = false;
  for (const T2Sound& s : all)
    if (s.gamma >= 0.1 * gamma_max && (!have || s.z2_bound < best.z2_bound)) {
      best = s;
      have = true;
    }
  if (have) return best;
  T2Sound none;
  none.why = "Π_s(r) is positive definite up to r = 1 for no P11 in the searched range";
  return none;
}

double t2_V(double a1, double P11, double z1, double z2) {
  const double s = (z1 >= 0 ? 1.0 : -1.0) * std::sqrt(std::abs(z1));
  return P11 * std::abs(z1) - 2 * a1 * z2 * s + 2 * z2 * z2;
}

double t2_Vdot(const T2Channel& c, double P11, double z1, double z2, double d_dot) {
  // (32)–(33): ż1 = −a1|z1|^{1/2} tanh(k z1) + z2,  ż2 = −a2 tanh(k z1) + ḋ.
  const double az = std::abs(z1), sq = std::sqrt(az), sg = z1 > 0 ? 1.0 : (z1 < 0 ? -1.0 : 0.0);
  const double th = std::tanh(c.k * z1);
  const double z1d = -c.a1 * sq * th + z2;
  const double z2d = -c.a2 * th + d_dot;
  // V = P11|z1| − 2a1 z2 sig^{1/2}(z1) + 2z2²;  d|z1|/dt = sign(z1) ż1,
  // d sig^{1/2}(z1)/dt = ½|z1|^{−1/2} ż1.
  return P11 * sg * z1d - 2 * c.a1 * z2d * sg * sq - c.a1 * z2 * z1d / sq + 4 * z2 * z2d;
}

double t2_time_bound(double a1, double P11, double pi, double V0, bool printed_form) {
  const Sym2 P = t2_P(a1, P11);
  if (!(pi > 0) || !P.positive_definite()) return std::numeric_limits<double>::quiet_NaN();
  const double f = printed_form ? P.lambda_min() : std::sqrt(P.lambda_min());
  return 2 * P.lambda_max() / (pi * f) * std::sqrt(V0);
}

double t2_simulated_entry(const T2Channel& c, double P11, double z1, double z2, double d_dot, double level,
                          double t_max, double h) {
  return t2_simulate(c, P11, z1, z2, d_dot, level, t_max, h, 0).entry;
}

T2SimulatedRun t2_simulate(const T2Channel& c, double P11, double z1, double z2, double d_dot, double level,
                           double t_max, double h, std::size_t max_points) {
  // RK4 on (32)–(33); the entry time is the first step end after which V stays <= level up to
  // t_max (NaN when V > level at t_max).
  auto rhs = [&](double a, double b, double& da, double& db) {
    const double th = std::tanh(c.k * a);
    da = -c.a1 * std::sqrt(std::abs(a)) * th + b;
    db = -c.a2 * th + d_dot;
  };
  T2SimulatedRun out;
  const double V_start = t2_V(c.a1, P11, z1, z2);
  double t = 0.0, entry = V_start <= level ? 0.0 : NAN;
  // recording: buckets of `per` steps, each keeping its largest V
  const double n_steps = h > 0 ? std::ceil(t_max / h) : 0.0;
  const long per = max_points > 0 ? std::max(1L, static_cast<long>(std::ceil(n_steps / static_cast<double>(max_points))))
                                  : 0L;
  if (max_points > 0) {
    out.t.push_back(0.0);
    out.V.push_back(V_start);
  }
  long in_bucket = 0;
  double b_t = 0, b_V = -INFINITY;
  while (t < t_max) {
    double k1a, k1b, k2a, k2b, k3a, k3b, k4a, k4b;
    rhs(z1, z2, k1a, k1b);
    rhs(z1 + 0.5 * h * k1a, z2 + 0.5 * h * k1b, k2a, k2b);
    rhs(z1 + 0.5 * h * k2a, z2 + 0.5 * h * k2b, k3a, k3b);
    rhs(z1 + h * k3a, z2 + h * k3b, k4a, k4b);
    z1 += h / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
    z2 += h / 6 * (k1b + 2 * k2b + 2 * k3b + k4b);
    t += h;
    if (!std::isfinite(z1) || !std::isfinite(z2)) {
      out.entry = NAN;
      return out;
    }
    const double V = t2_V(c.a1, P11, z1, z2);
    const bool in = V <= level;
    if (in && std::isnan(entry)) entry = t;
    if (!in) entry = NAN;
    if (per > 0) {
      if (V > b_V) {
        b_V = V;
        b_t = t;
      }
      if (++in_bucket == per) {
        out.t.push_back(b_t);
        out.V.push_back(b_V);
        in_bucket = 0;
        b_V = -INFINITY;
      }
    }
  }
  if (per > 0 && in_bucket > 0) {
    out.t.push_back(b_t);
    out.V.push_back(b_V);
  }
  out.entry = entry;
  return out;
}

double t2_sound_time(const T2Sound& s, double V0) {
  if (!s.ok) return std::numeric_limits<double>::quiet_NaN();
  if (V0 <= s.V_b) return 0.0;
  return 2 * (std::sqrt(V0) - std::sqrt(s.V_b)) / s.gamma;
}

}  // namespace quadcert::proofs
