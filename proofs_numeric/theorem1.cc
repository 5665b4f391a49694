#include "proofs_numeric/theorem1.h"

#include <algorithm>
#include <cmath>

#include "controllers/ndi.h"
#include "common/validate.h"
#include "common/nelder_mead.h"

namespace quadcert::proofs {

using controllers::Record;

ChannelGains ChannelGains::of(const controllers::FacmGains& g, int j) {
  return {g.C1[j], g.C2[j], g.C3[j], g.C4[j], g.K1[j], g.K2[j], g.K3[j], g.K4[j], g.b1[j]};
}

Problems T1Constants::validate(std::string_view prefix) const {
  Problems out;
  check_positive(out, join_field(prefix, "w1"), w1);
  check_positive(out, join_field(prefix, "wb"), wb);
  check_positive(out, join_field(prefix, "w3"), w3);
  check_positive(out, join_field(prefix, "d31"), d31);
  check_positive(out, join_field(prefix, "d32"), d32);
  check_positive(out, join_field(prefix, "wc"), wc);
  check_positive(out, join_field(prefix, "wl"), wl);
  check_positive(out, join_field(prefix, "wz"), wz);
  return out;
}

namespace {
/// The Lemma-3 entries c2 − k2 n/(m+n) d31^{−m/n}, c4 − k4 n/(m+n) d32^{−m/n} of (23)–(26).
void lemma3_entries(const ChannelGains& g, int m, int n, const T1Constants& k, T1Coefficients& c) {
  const double mn = static_cast<double>(m) / n, w = static_cast<double>(n) / (m + n);
  c.h2_e1 = g.c2 - g.k2 * w * std::pow(k.d31, -mn);
  c.h2_e2 = g.c4 - g.k4 * w * std::pow(k.d32, -mn);
}
/// The Lemma-3 residual terms k2 m/(m+n) d31 |λ1|^{(m+n)/n} + k4 m/(m+n) d32 |λ2|^{(m+n)/n}.
double lemma3_residual(const ChannelGains& g, int m, int n, const T1Constants& k, double l1, double l2) {
  const double w = static_cast<double>(m) / (m + n), p = static_cast<double>(m + n) / n;
  return g.k2 * w * k.d31 * std::pow(std::abs(l1), p) + g.k4 * w * k.d32 * std::pow(std::abs(l2), p);
}
}  // namespace

T1Coefficients t1_printed_coefficients(const ChannelGains& g, int m, int n, const T1Constants& k) {
  T1Coefficients c;
  c.h1_e1 = 2 * g.c1 - g.k1 * g.k1 * k.w1 - g.b1 * g.b1 * k.wb;
  c.h1_e2 = 2 * g.c3 - g.k3 * g.k3 * k.w3;
  lemma3_entries(g, m, n, k, c);
  c.h1 = std::min(c.h1_e1, c.h1_e2);
  c.h2 = std::pow(2.0, t1_exponent(m, n)) * std::min(c.h2_e1, c.h2_e2);
  return c;
}

double t1_printed_xi(const ChannelGains& g, int m, int n, const T1Constants& k, double l1, double l2) {
  return l1 * l1 / (2 * k.w1) + l2 * l2 * (1 / (2 * k.wb) + 1 / (2 * k.w3)) + lemma3_residual(g, m, n, k, l1, l2);
}

T1Coefficients t1_sound_coefficients(const ChannelGains& g, int m, int n, const T1Constants& k, double a,
                                     bool with_z) {
  T1Coefficients c;
  c.h1_e1 = 2 * g.c1 - g.k1 * g.k1 * k.w1 - g.b1 * g.b1 * k.wb - a * k.wc - a * k.wl;
  c.h1_e2 = 2 * g.c3 - g.k3 * g.k3 * k.w3 - a / k.wc - (with_z ? k.wz : 0.0);
  lemma3_entries(g, m, n, k, c);
  c.h1 = std::min(c.h1_e1, c.h1_e2);
  c.h2 = std::pow(2.0, t1_exponent(m, n)) * std::min(c.h2_e1, c.h2_e2);
  return c;
}

double t1_sound_xi(const ChannelGains& g, int m, int n, const T1Constants& k, double a, bool with_z, double l1,
                   double l2, double z) {
  return l1 * l1 / (2 * k.w1) + l2 * l2 * (1 / (2 * k.wb) + 1 / (2 * k.w3) + a / (2 * k.wl)) +
         (with_z ? z * z / (2 * k.wz) : 0.0) + lemma3_residual(g, m, n, k, l1, l2);
}

double a_norm(double theta) { return std::sqrt(1.0 + std::abs(std::sin(theta))) / std::abs(std::cos(theta)); }

controllers::ClosedLoopParams t1_analysis_loop(const controllers::ClosedLoopParams& loop) {
  controllers::ClosedLoopParams p = loop;
  p.controller = controllers::ControllerKind::kFacm;
  p.dhat = controllers::DisturbanceEstimate::kObserver;  // d̂ is read from the observer slot: d − z
  p.command_filter.enabled = false;
  p.sampled.enabled = false;
  return p;
}

T1Point t1_true_field(const controllers::ClosedLoopParams& p, double t, const Vec3d& x1, const Vec3d& e2,
                      const Vec3d& l1, const Vec3d& l2, const Vec3d& z) {
  namespace c = controllers;
  const model::ReferenceSample ref = model::evaluate(p.reference, t);
  // x2d of (14) does not depend on x2 (only its derivative does): get it first, then x2.
  c::NdiTerms<double> first;
  c::virtual_control(p.gains, x1, Vec3d::Zero().eval(), l1, l2, true, ref, first);
  const Vec3d x2 = first.x2d + l2 + e2;
  c::NdiTerms<double> terms;
  c::virtual_control(p.gains, x1, x2, l1, l2, true, ref, terms);
  c::State s{};
  c::State sdot{};
  for (int j = 0; j < 3; ++j) {
    s[c::slot::kX1 + j] = x1[j];
    s[c::slot::kX2 + j] = x2[j];
    s[c::slot::kLambda1 + j] = l1[j];
    s[c::slot::kLambda2 + j] = l2[j];
    s[c::slot::kXhat2 + j] = x2[j];
    s[c::slot::kDhat + j] = -z[j];  // true d = 0 below, so d − d̂ = z
  }
  c::closed_loop_rhs<double>(p, ref, s.data(), Vec3d::Zero().eval(), sdot.data());
  T1Point out;
  out.e1 = terms.e1;
  out.e2 = x2 - terms.x2d - l2;
  out.lambda1 = l1;
  out.lambda2 = l2;
  out.z = z;
  for (int j = 0; j < 3; ++j) {
    out.e1_dot[j] = sdot[c::slot::kX1 + j] - ref.x1d_d[j] - sdot[c::slot::kLambda1 + j];
    out.e2_dot[j] = sdot[c::slot::kX2 + j] - terms.x2d_dot[j] - sdot[c::slot::kLambda2 + j];
  }
  return out;
}

double sup_over(const std::vector<Record>& records, const std::function<double(const Record&)>& xi) {
  double s = 0.0;
  for (const Record& r : records) s = std::max(s, xi(r));
  return s;
}

double time_in_for_good(const std::vector<Record>& records, const std::function<double(const Record&)>& value,
                        double level) {
  if (records.empty()) return NAN;
  if (value(records.back()) > level) return NAN;
  for (std::size_t i = records.size(); i-- > 0;)
    if (value(records[i]) > level) return records[i + 1 < records.size() ? i + 1 : i].t;
  return records.front().t;
}

namespace {
/// The searched constants are e^x with |x| <= ln 1e4: a weight outside [1e-4, 1e4] only moves a
/// term between the e-coefficients and Ξ by more than eight orders of magnitude, and when the run
/// never saturates (λ ≡ 0, Δ = 0) the objective would otherwise push the weights to 0 or ∞.
double bounded_exp(double x) { return std::exp(std::clamp(x, -std::log(1e4), std::log(1e4))); }

/// The records whose magnitude vector mags(r) is not dominated by another's: every Ξ here is
/// increasing in each |λ|, |z|, so its supremum over the records is attained on this set.
std::vector<Record> pareto_reduce(const std::vector<Record>& records,
                                  const std::function<std::vector<double>(const Record&)>& mags) {
  std::vector<std::pair<std::vector<double>, std::size_t>> pts;
  pts.reserve(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) pts.push_back({mags(records[i]), i});
  auto total = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s;
  };
  std::sort(pts.begin(), pts.end(), [&](const auto& a, const auto& b) { return total(a.first) > total(b.first); });
  std::vector<std::size_t> kept;
  std::vector<Record> out;
  for (std::size_t p = 0; p < pts.size(); ++p) {
    const std::vector<double>& v = pts[p].first;
    bool dominated = false;
    for (std::size_t k : kept) {
      const std::vector<double>& w = pts[k].first;
      bool all = true;
      for (std::size_t d = 0; d < v.size() && all; ++d) all = w[d] >= v[d];
      if (all) {
        dominated = true;
        break;
      }
    }
    if (!dominated) {
      kept.push_back(p);
      out.push_back(records[pts[p].second]);
    }
  }
  return out;
}

double objective(const T1Coefficients& c, double delta, double v, double theta, double V0, double T_max,
                 PracticalBound& b) {
  if (!(c.h1 > 0 && c.h2 > 0)) return 1e6 - std::min(c.h1, c.h2);
  b = lemma4_bound(c.h1, c.h2, v, delta, theta, V0);
  if (!b.applicable) return 1e6;
  return delta > 0 ? b.residual * std::max(1.0, b.time_formula / T_max) : b.time_formula;
}
}  // namespace

T1Optimum optimise_t1_printed(const ChannelGains& g, int m, int n, const std::vector<Record>& records, int j,
                              double theta, double V0, double T_max) {
  const double v = t1_exponent(m, n);
  auto unpack = [](const std::vector<double>& x) {
    T1Constants k;
    k.w1 = bounded_exp(x[0]);
    k.wb = bounded_exp(x[1]);
    k.w3 = bounded_exp(x[2]);
    k.d31 = bounded_exp(x[3]);
    k.d32 = bounded_exp(x[4]);
    return k;
  };
  const std::vector<Record> front = pareto_reduce(
      records, [j](const Record& r) { return std::vector<double>{std::abs(r.lambda1[j]), std::abs(r.lambda2[j])}; });
  auto eval = [&](const T1Constants& k, T1Optimum& o) {
    o.constants = k;
    o.coefficients = t1_printed_coefficients(g, m, n, k);
    o.delta = sup_over(front, [&](const Record& r) { return t1_printed_xi(g, m, n, k, r.lambda1[j], r.lambda2[j]); });
    o.bound = PracticalBound{};
    o.objective = objective(o.coefficients, o.delta, v, theta, V0, T_max, o.bound);
  };
  const auto res = nelder_mead(
      [&](const std::vector<double>& x) {
        T1Optimum o;
        eval(unpack(x), o);
        return o.objective;
      },
      std::vector<double>(5, 0.0));
  T1Optimum best;
  eval(unpack(res.x), best);
  best.evals = res.evals;
  return best;
}

T1Coefficients t1_sound_joint(const controllers::FacmGains& g, const T1Constants& k, double a, bool with_z) {
  T1Coefficients joint;
  for (int j = 0; j < 3; ++j) {
    const T1Coefficients c = t1_sound_coefficients(ChannelGains::of(g, j), g.m, g.n, k, a, with_z);
    if (j == 0 || c.h1 < joint.h1) {
      joint.h1 = c.h1;
      joint.h1_e1 = c.h1_e1;
      joint.h1_e2 = c.h1_e2;
    }
    if (j == 0 || c.h2 < joint.h2) {
      joint.h2 = c.h2;
      joint.h2_e1 = c.h2_e1;
      joint.h2_e2 = c.h2_e2;
    }
  }
  return joint;
}

double t1_sound_delta(const controllers::FacmGains& g, const T1Constants& k, double a, bool with_z,
                      const std::vector<Record>& records) {
  return sup_over(records, [&](const Record& r) {
    double s = 0.0;
    for (int j = 0; j < 3; ++j)
      s += t1_sound_xi(ChannelGains::of(g, j), g.m, g.n, k, a, with_z, r.lambda1[j], r.lambda2[j], r.d[j] - r.dhat[j]);
    return s;
  });
}

T1Optimum optimise_t1_sound(const controllers::FacmGains& g, double a, bool with_z, const std::vector<Record>& records,
                            double theta, double V0, double T_max) {
  const double v = t1_exponent(g.m, g.n);
  auto unpack = [](const std::vector<double>& x) {
    T1Constants k;
    k.w1 = bounded_exp(x[0]);
    k.wb = bounded_exp(x[1]);
    k.w3 = bounded_exp(x[2]);
    k.wc = bounded_exp(x[3]);
    k.wl = bounded_exp(x[4]);
    k.wz = bounded_exp(x[5]);
    k.d31 = bounded_exp(x[6]);
    k.d32 = bounded_exp(x[7]);
    return k;
  };
  const std::vector<Record> front = pareto_reduce(records, [](const Record& r) {
    std::vector<double> v;
    for (int j = 0; j < 3; ++j) {
      v.push_back(std::abs(r.lambda1[j]));
      v.push_back(std::abs(r.lambda2[j]));
      v.push_back(std::abs(r.d[j] - r.dhat[j]));
    }
    return v;
  });
  auto eval = [&](const T1Constants& k, T1Optimum& o) {
    o.constants = k;
    o.coefficients = t1_sound_joint(g, k, a, with_z);
    o.delta = t1_sound_delta(g, k, a, with_z, front);
    o.bound = PracticalBound{};
    o.objective = objective(o.coefficients, o.delta, v, theta, V0, T_max, o.bound);
  };
  // Start from weights that make h1 > 0 for moderate gains (ω1 = 1/k1², the e1-entry's budget).
  std::vector<double> x0(8, 0.0);
  x0[0] = std::log(1.0 / std::max(1.0, g.K1.maxCoeff() * g.K1.maxCoeff()));
  const auto res = nelder_mead(
      [&](const std::vector<double>& x) {
        T1Optimum o;
        eval(unpack(x), o);
        return o.objective;
      },
      x0);
  T1Optimum best;
  eval(unpack(res.x), best);
  best.evals = res.evals;
  return best;
}

}  // namespace quadcert::proofs
