#include "proofs_numeric/theorem2_proof.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/validate.h"
#include "proofs_numeric/theorem2_field.h"

namespace quadcert::proofs {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The box that contains {V <= c} in (w, z2) coordinates: |Ψ_i| <= (c (P⁻¹)_ii)^{1/2},
/// (P⁻¹)_11 = 2/det P, (P⁻¹)_22 = P11/det P, enlarged by 1e-6 relative against rounding.
IBox level_box(double a1, double P11, double c) {
  const double det = 2 * P11 - a1 * a1;
  const double wmax = std::sqrt(2 * c / det) * (1 + 1e-6), zmax = std::sqrt(c * P11 / det) * (1 + 1e-6);
  return {Interval(0.0, wmax), Interval(-zmax, zmax)};
}

void check_channel(const T2Channel& c, double P11) {
  Problems out;
  check_positive(out, "t2.a1", c.a1);
  check_positive(out, "t2.a2", c.a2);
  check_positive(out, "t2.k", c.k);
  if (!(c.vartheta >= 0)) out.push_back({"t2.vartheta", fmt::format("{}", c.vartheta), "must be >= 0"});
  if (!(2 * P11 > c.a1 * c.a1))
    out.push_back({"t2.P11", fmt::format("{}", P11), fmt::format("P ≻ 0 needs 2·P11 > a1² = {}", c.a1 * c.a1)});
  throw_if_any(out);
}

struct SlabBound {
  MaxResult m;
  bool proved() const { return !m.empty && m.upper < 0; }
};
SlabBound slab_bound(const T2Channel& c, double P11, double c_lo, double c_hi, const MaxParams& mp, bool centred) {
  ProverProblem p;
  p.f = [&c, P11](std::span<const Interval> y) { return t2_Vdot_sup_w(c, P11, y[0], y[1]); };
  if (centred)
    p.gradient = [&c, P11](std::span<const Interval> y, std::span<Interval> g) {
      t2_Vdot_sup_w_grad(c, P11, y[0], y[1], g[0], g[1]);
    };
  p.constraints = {
      [&c, P11, c_lo](std::span<const Interval> y) { return Interval(c_lo) - t2_V_w(c.a1, P11, y[0], y[1]); },
      [&c, P11, c_hi](std::span<const Interval> y) { return t2_V_w(c.a1, P11, y[0], y[1]) - Interval(c_hi); }};
  return {bound_maximum(p, level_box(c.a1, P11, c_hi), mp)};
}
}  // namespace

T2DecreaseProof t2_prove_sound_decrease(const T2Channel& c, const T2Sound& s, double z1_max, double z2_max,
                                        const ProverParams& params) {
  check_channel(c, s.P11);
  Problems bad;
  check_positive(bad, "t2.z1_max", z1_max);
  check_positive(bad, "t2.z2_max", z2_max);
  if (!s.ok) bad.push_back({"t2.sound", "", "the sound constants are not valid: " + s.why});
  throw_if_any(bad);
  T2DecreaseProof out;
  out.z1_max = z1_max;
  out.z2_max = z2_max;
  const double P11 = s.P11, gamma = s.gamma, Vb = s.V_b;
  ProverProblem p;
  p.f = [&c, P11, gamma](std::span<const Interval> y) {
    const Interval V = t2_V_w(c.a1, P11, y[0], y[1]);
    return t2_Vdot_sup_w(c, P11, y[0], y[1]) + Interval(gamma) * sqrt(max(V, Interval(0.0)));
  };
  p.constraints = {[&c, P11, Vb](std::span<const Interval> y) { return Interval(Vb) - t2_V_w(c.a1, P11, y[0], y[1]); }};
  const IBox box{Interval(0.0, sqrt(Interval(z1_max)).hi), Interval(-z2_max, z2_max)};
  out.prover = prove_nonpositive(p, box, params);
  out.message = fmt::format("sup_ḋ V̇ + γV^½ <= 0 on 0 < |z1| <= {}, |z2| <= {}, V >= V_b = {:.6g} (γ = {:.4g}): {}",
                            z1_max, z2_max, Vb, gamma, out.prover.message);
  if (out.prover.evidence == Evidence::kRefuted)
    out.message += fmt::format(" at z1 = {:.6g}, z2 = {:.6g}", out.prover.point[0] * out.prover.point[0],
                               out.prover.point[1]);
  return out;
}

Problems T2LevelParams::validate(std::string_view prefix) const {
  Problems out;
  const std::string p(prefix);
  check_positive(out, p + ".c_max", c_max);
  if (!(ratio > 0 && ratio < 1)) out.push_back({p + ".ratio", fmt::format("{}", ratio), "must be in (0, 1)"});
  if (!(c_floor >= 0 && c_floor < c_max)) out.push_back({p + ".c_floor", fmt::format("{}", c_floor), "must be in [0, c_max)"});
  if (split_rounds < 0 || split_rounds > 1000)
    out.push_back({p + ".split_rounds", std::to_string(split_rounds), "must be in [0, 1000]"});
  if (refine_steps < 0 || refine_steps > 60)
    out.push_back({p + ".refine_steps", std::to_string(refine_steps), "must be in [0, 60]"});
  const Problems m = max.validate(p + ".max");
  out.insert(out.end(), m.begin(), m.end());
  return out;
}

T2LevelResult t2_level_set_bounds(const T2Channel& c, double P11, const T2LevelParams& params) {
  check_channel(c, P11);
  throw_if_any(params.validate("t2_levels"));
  T2LevelResult out;
  out.P11 = P11;
  out.c_max = params.c_max;
  const double floor = params.c_floor > 0 ? params.c_floor : params.c_max * 1e-6;
  auto record = [&](double lo, double hi, const SlabBound& b) {
    out.slabs.push_back({lo, hi, b.m.upper, b.m.lower, b.m.boxes});
  };
  double c_top = params.c_max;
  double failed_lo = kNaN;  // the lower end of the first slab that was not proved
  SlabBound first_fail;
  while (c_top > floor) {
    const double c_lo = std::max(floor, c_top * params.ratio);
    const SlabBound b = slab_bound(c, P11, c_lo, c_top, params.max, params.centred);
    out.boxes += b.m.boxes;
    if (!b.proved()) {
      failed_lo = c_lo;
      first_fail = b;
      break;
    }
    record(c_lo, c_top, b);
    c_top = c_lo;
  }
  if (!std::isnan(failed_lo)) {  // refine: the smallest c in [failed_lo, c_top] with [c, c_top] proved
    double lo = failed_lo, hi = c_top;
    SlabBound best;
    bool have = false;
    for (int i = 0; i < params.refine_steps; ++i) {
      const double mid = std::sqrt(lo * hi);
      const SlabBound b = slab_bound(c, P11, mid, c_top, params.max, params.centred);
      out.boxes += b.m.boxes;
      if (b.proved()) {
        hi = mid;
        best = b;
        have = true;
      } else {
        lo = mid;
      }
    }
    if (have) {
      record(hi, c_top, best);
      c_top = hi;
    }
  }
  out.c_res = c_top;
  // Sharpen the time bound: split the slab with the largest share ΔV_k/w_k of the time into two
  // (at the geometric mean) and bound both halves; each half's max V̇ is <= the whole slab's.
  for (int round = 0; round < params.split_rounds && !out.slabs.empty(); ++round) {
    std::size_t worst = 0;
    double share = -1;
    for (std::size_t k = 0; k < out.slabs.size(); ++k) {
      const double t = (out.slabs[k].c_hi - out.slabs[k].c_lo) / -out.slabs[k].vdot_upper;
      if (t > share) {
        share = t;
        worst = k;
      }
    }
    const T2Slab whole = out.slabs[worst];
    const double mid = std::sqrt(whole.c_lo * whole.c_hi);
    if (!(mid > whole.c_lo && mid < whole.c_hi)) break;
    const SlabBound lo = slab_bound(c, P11, whole.c_lo, mid, params.max, params.centred);
    const SlabBound hi = slab_bound(c, P11, mid, whole.c_hi, params.max, params.centred);
    out.boxes += lo.m.boxes + hi.m.boxes;
    // keep the whole slab's bound where a half is not better (both are rigorous)
    const double ulo = lo.proved() ? std::min(lo.m.upper, whole.vdot_upper) : whole.vdot_upper;
    const double uhi = hi.proved() ? std::min(hi.m.upper, whole.vdot_upper) : whole.vdot_upper;
    out.slabs[worst] = {mid, whole.c_hi, uhi, hi.m.lower, hi.m.boxes};
    out.slabs.insert(out.slabs.begin() + static_cast<std::ptrdiff_t>(worst) + 1,
                     T2Slab{whole.c_lo, mid, ulo, lo.m.lower, lo.m.boxes});
  }
  const double det = 2 * P11 - c.a1 * c.a1;
  out.z2_bound = std::sqrt(out.c_res * P11 / det) * (1 + 1e-12);
  out.z1_bound = 2 * out.c_res / det * (1 + 1e-12);
  if (out.slabs.empty()) {
    const bool refuted = !std::isnan(failed_lo) && first_fail.m.lower >= 0;
    out.evidence = refuted ? Evidence::kRefuted : Evidence::kUndecided;
    out.time_bound = kNaN;
    out.message = fmt::format("V̇ < 0 not proved on the top slab {{{:.4g} <= V <= {:.4g}}}: max V̇ in [{:.4g}, {:.4g}]{}",
                              failed_lo, params.c_max, first_fail.m.lower, first_fail.m.upper,
                              refuted ? " (V̇ >= 0 verified at a point: refuted)" : "");
    return out;
  }
  out.evidence = Evidence::kProved;
  out.time_bound = t2_level_time(out, out.c_max, out.c_res);
  out.message = fmt::format(
      "proved V̇ < 0 on {{{:.4g} <= V <= {:.4g}}} ({} slabs, {} boxes): residual |d − d̂| <= {:.4g}, |z1| <= {:.3g}; "
      "T(V0 = {:.4g} → {:.4g}) <= {:.4g} s",
      out.c_res, out.c_max, out.slabs.size(), out.boxes, out.z2_bound, out.z1_bound, out.c_max, out.c_res,
      out.time_bound);
  return out;
}

double t2_level_time(const T2LevelResult& r, double V0, double level) {
  if (r.slabs.empty() || !(level >= r.c_res) || !(V0 <= r.c_max)) return kNaN;
  if (V0 <= level) return 0.0;
  Interval T(0.0);
  for (const T2Slab& s : r.slabs) {
    const double a = std::max(s.c_lo, level), b = std::min(s.c_hi, V0);
    if (!(b > a)) continue;
    T += (Interval(b) - Interval(a)) / Interval(-s.vdot_upper);
  }
  return T.hi;
}

std::vector<T2EnvelopePoint> t2_level_envelope(const T2LevelResult& r, double V0) {
  std::vector<T2EnvelopePoint> out;
  if (r.slabs.empty() || !(V0 <= r.c_max)) return out;
  out.push_back({0.0, V0});
  for (const T2Slab& s : r.slabs)
    if (s.c_lo < V0) out.push_back({t2_level_time(r, V0, s.c_lo), s.c_lo});
  return out;
}

std::vector<double> t2_prover_point(double z1, double z2) {
  return {std::sqrt(std::abs(z1)), z1 < 0 ? -z2 : z2};
}

}  // namespace quadcert::proofs
