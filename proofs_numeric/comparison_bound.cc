#include "proofs_numeric/comparison_bound.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "common/validate.h"

namespace quadcert::proofs {

namespace {
/// D(v) = h1 v + h2 v^ν − Δ enclosed at the point v.
Interval D(const ComparisonOde& o, double v) {
  const Interval V(v);
  return Interval(o.h1) * V + Interval(o.h2) * pow_abs(V, o.nu) - Interval(o.delta);
}
}  // namespace

Problems ComparisonOde::validate(std::string_view prefix) const {
  Problems out;
  const std::string p(prefix);
  check_positive(out, p + ".h1", h1);
  if (!(h2 >= 0) || !std::isfinite(h2)) out.push_back({p + ".h2", fmt::format("{}", h2), "must be finite and >= 0"});
  if (!(nu > 0 && nu < 1)) out.push_back({p + ".nu", fmt::format("{}", nu), "must be in (0, 1)"});
  if (!(delta >= 0) || !std::isfinite(delta)) out.push_back({p + ".delta", fmt::format("{}", delta), "must be finite and >= 0"});
  return out;
}

Problems ComparisonParams::validate(std::string_view prefix) const {
  Problems out;
  const std::string p(prefix);
  if (pieces < 1 || pieces > 10000000) out.push_back({p + ".pieces", std::to_string(pieces), "must be in [1, 1e7]"});
  if (max_pieces < pieces || max_pieces > 10000000)
    out.push_back({p + ".max_pieces", std::to_string(max_pieces), "must be in [pieces, 1e7]"});
  if (!(rel_tol > 0 && rel_tol < 1)) out.push_back({p + ".rel_tol", fmt::format("{}", rel_tol), "must be in (0, 1)"});
  return out;
}

ComparisonBound comparison_time(const ComparisonOde& ode, double V0, double target, const ComparisonParams& params) {
  Problems bad = ode.validate("comparison");
  const Problems pb = params.validate("comparison");
  bad.insert(bad.end(), pb.begin(), pb.end());
  if (!(V0 >= 0) || !std::isfinite(V0)) bad.push_back({"comparison.V0", fmt::format("{}", V0), "must be finite and >= 0"});
  if (!(target >= 0) || !std::isfinite(target))
    bad.push_back({"comparison.target", fmt::format("{}", target), "must be finite and >= 0"});
  throw_if_any(bad);
  ComparisonBound out;
  out.target = target;
  out.pieces = params.pieces;
  // v_eq: the root of D (increasing), bracketed by bisection on verified signs.
  {
    double lo = 0, hi = std::max(1.0, ode.delta / ode.h1);  // D(Δ/h1) >= 0
    while (D(ode, hi).lo < 0) hi *= 2;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
      const double m = 0.5 * (lo + hi);
      (D(ode, m).lo >= 0 ? hi : lo) = m;
    }
    out.v_eq = ode.delta > 0 ? hi : 0.0;
  }
  if (V0 <= target) {
    out.evidence = Evidence::kProved;
    out.message = "V0 <= target: the bound is 0";
    return out;
  }
  const bool to_zero = target == 0.0;
  if (to_zero && !(ode.delta == 0 && ode.h2 > 0)) {
    out.message = "the comparison solution reaches 0 only when Δ = 0 and h2 > 0";
    return out;
  }
  if (!to_zero && !(D(ode, target).lo > 0)) {
    out.message = fmt::format("target {:.6g} is not above the equilibrium level v_eq ≈ {:.6g}: never reached", target,
                              out.v_eq);
    return out;
  }
  // In s = ln v: T = ∫ ds · E(v), E(v) = v/D(v) = 1/(h1 + h2 v^{ν−1} − Δ/v); on each piece
  // [u_i, u_{i+1}] the integral lies in ln(u_{i+1}/u_i) · E([u_i, u_{i+1}]) (interval enclosure of E).
  Interval upper_tail(0.0), lower_tail(0.0), upper(0.0), lower(0.0);
  double start = target;
  if (to_zero) {  // tail [0, u1]: h2 v^ν <= D(v) <= (h1 u1^{1−ν} + h2) v^ν, so
    // u1^{1−ν}/((1−ν)(h1 u1^{1−ν} + h2)) <= ∫_0^{u1} dv/D <= u1^{1−ν}/(h2(1−ν)); u1 makes the upper ≈ 1e-6 s
    // (not below 1e-300).
    start = std::min(V0, std::max(1e-300, std::pow(1e-6 * ode.h2 * (1 - ode.nu), 1 / (1 - ode.nu))));
    const Interval u1p = pow_abs(Interval(start), 1 - ode.nu), one_nu = Interval(1.0) - Interval(ode.nu);
    upper_tail = u1p / (Interval(ode.h2) * one_nu);
    lower_tail = u1p / (one_nu * (Interval(ode.h1) * u1p + Interval(ode.h2)));
  }
  // Pieces [a, b] of [start, V0]; each gets the tighter of two valid enclosures of ∫_a^b dv/D:
  // ln(b/a)·E([a, b]) (E = v/D(v) enclosed on the piece) and [(b − a)/D(b), (b − a)/D(a)]
  // (D increasing). Start with `pieces` of equal length in ln v, then bisect (geometrically)
  // the piece with the largest gap until the total gap is <= rel_tol·upper or max_pieces.
  struct Piece {
    double a, b;
    Interval I;  // enclosure of the piece's integral
  };
  const Interval H1(ode.h1), H2(ode.h2), Dl(ode.delta);
  std::optional<std::string> failure;
  auto enclose = [&](double a, double b) {
    const Interval Vp(a, b), ds = log(Interval(b)) - log(Interval(a));
    const Interval den = H1 + H2 / pow_abs(Vp, 1 - ode.nu) - Dl / Vp;  // D(v)/v on the piece
    Interval I = Interval::entire();
    if (den.lo > 0) {
      const Interval E = Interval(1.0) / den;
      I = {(Interval(std::max(0.0, ds.lo)) * Interval(E.lo)).lo, (Interval(ds.hi) * Interval(E.hi)).hi};
    }
    const Interval Da = D(ode, a), Db = D(ode, b), dv = Interval(b) - Interval(a);
    if (Da.lo > 0) I.hi = std::min(I.hi, (dv / Interval(Da.lo)).hi);
    if (Db.hi > 0) I.lo = std::max(I.lo, (dv / Interval(Db.hi)).lo);
    if (!std::isfinite(I.hi)) failure = fmt::format("no finite enclosure on [{:.6g}, {:.6g}]", a, b);
    return Piece{a, b, {std::max(0.0, I.lo), I.hi}};
  };
  auto gap_less = [](const Piece& x, const Piece& y) { return x.I.width() < y.I.width(); };
  std::vector<Piece> heap;
  const double L = std::log(V0 / start);
  double u = start;
  for (int i = 0; i < params.pieces; ++i) {
    const double un = (i + 1 == params.pieces) ? V0 : std::min(V0, start * std::exp(L * (i + 1) / params.pieces));
    if (!(un > u)) continue;
    heap.push_back(enclose(u, un));
    u = un;
  }
  std::make_heap(heap.begin(), heap.end(), gap_less);
  auto total = [&]() {
    Interval t = upper_tail + Interval(0.0);
    Interval lo = lower_tail;
    for (const Piece& p : heap) {
      t += Interval(p.I.hi);
      lo += Interval(p.I.lo);
    }
    return Interval(lo.lo, std::max(lo.lo, t.hi));
  };
  Interval T = total();
  while (!failure && static_cast<int>(heap.size()) < params.max_pieces && T.width() > params.rel_tol * T.hi) {
    // split the 64 widest pieces, then re-sum (the sum is recomputed exactly, not updated)
    for (int k = 0; k < 64 && static_cast<int>(heap.size()) < params.max_pieces; ++k) {
      std::pop_heap(heap.begin(), heap.end(), gap_less);
      const Piece p = heap.back();
      heap.pop_back();
      const double m = std::sqrt(p.a) * std::sqrt(p.b);
      if (!(m > p.a && m < p.b)) {  // cannot be split in doubles
        heap.push_back(p);
        std::push_heap(heap.begin(), heap.end(), gap_less);
        break;
      }
      heap.push_back(enclose(p.a, m));
      std::push_heap(heap.begin(), heap.end(), gap_less);
      heap.push_back(enclose(m, p.b));
      std::push_heap(heap.begin(), heap.end(), gap_less);
    }
    T = total();
  }
  if (failure) {
    out.message = "target " + fmt::format("{:.6g}", target) + " too close to v_eq: " + *failure;
    return out;
  }
  out.pieces = static_cast<int>(heap.size());
  upper = Interval(T.hi);
  lower = Interval(T.lo);
  out.time_upper = upper.hi;
  out.time_lower = lower.lo;
  out.evidence = Evidence::kProved;
  out.message = fmt::format(
      "comparison ODE v̇ = −{:.4g}v − {:.4g}v^{:.4g} + {:.4g} from V0 = {:.6g}: v <= {:.6g} after T in [{:.6g}, {:.6g}] s "
      "({} pieces, adaptive, outward rounding)",
      ode.h1, ode.h2, ode.nu, ode.delta, V0, target, out.time_lower, out.time_upper, out.pieces);
  return out;
}

std::vector<EnvelopePoint> comparison_envelope(const ComparisonOde& ode, double V0, const std::vector<double>& levels,
                                               const ComparisonParams& params) {
  std::vector<EnvelopePoint> out;
  for (double c : levels) {
    if (!(c >= 0) || !std::isfinite(c)) continue;
    const ComparisonBound b = comparison_time(ode, V0, c, params);
    if (b.evidence == Evidence::kProved) out.push_back({b.time_upper, c});
  }
  return out;
}

ComparisonBound exponential_phase_time(const ComparisonOde& ode, double theta, double V0, double target) {
  Problems bad = ode.validate("comparison");
  if (!(theta > 0 && theta < 1)) bad.push_back({"comparison.theta", fmt::format("{}", theta), "must be in (0, 1)"});
  check_positive(bad, "comparison.target", target);
  if (!(V0 >= 0) || !std::isfinite(V0)) bad.push_back({"comparison.V0", fmt::format("{}", V0), "must be finite and >= 0"});
  throw_if_any(bad);
  ComparisonBound out;
  out.target = target;
  const Interval Vth = Interval(ode.delta) / ((Interval(1.0) - Interval(theta)) * Interval(ode.h1));
  out.v_eq = Vth.hi;
  if (target < Vth.hi) {
    out.message = fmt::format("target {:.6g} is below V_θ = Δ/((1−θ)h1) = {:.6g}: the exponential phase does not reach it",
                              target, Vth.hi);
    return out;
  }
  out.evidence = Evidence::kProved;
  if (V0 <= target) {
    out.message = "V0 <= target: the bound is 0";
    return out;
  }
  // ln(V0/target) enclosed: the log of the quotient's upper end, widened by kLibmUlps ulps.
  const double ratio = (Interval(V0) / Interval(target)).hi;
  double ln = std::log(ratio);
  for (int i = 0; i < kLibmUlps; ++i) ln = std::nextafter(ln, 1e300);
  out.time_upper = (Interval(ln) / (Interval(theta) * Interval(ode.h1))).hi;
  out.time_lower = 0.0;  // no lower bound is claimed for this phase
  out.message = fmt::format("exponential phase V̇ <= −θh1V above V_θ = {:.6g}: T <= ln(V0/v_t)/(θh1) = {:.6g} s",
                            Vth.hi, out.time_upper);
  return out;
}

}  // namespace quadcert::proofs
