#include "analysis/reach_observer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <future>
#include <limits>
#include <stdexcept>

#include "common/interruption.h"
#include "common/validate.h"
#include "proofs_numeric/theorem2.h"

namespace quadcert::analysis {

namespace {
using I = Interval;

/// Throws InputError with every problem of the observer's settings and the class, and for the
/// printed (46) variant, which the bounds do not cover.
void validate_observer(const controllers::FdoParams& fdo, const ReachDisturbanceClass& cls) {
  Problems problems = fdo.validate();
  const Problems more = cls.validate();
  problems.insert(problems.end(), more.begin(), more.end());
  if (fdo.sqrt_in_dhat)
    problems.push_back({"observer.sqrt_in_dhat", "true", "the reachable tube covers the FDO (31) as printed in §3"});
  throw_if_any(problems);
}
}  // namespace

Problems ReachDisturbanceClass::validate(std::string_view prefix) const {
  Problems out;
  check_nonnegative(out, join_field(prefix, "D"), D);
  check_nonnegative(out, join_field(prefix, "L"), L);
  check_nonnegative(out, join_field(prefix, "steps.height"), step_height);
  for (std::size_t s = 0; s < step_times.size(); ++s) {
    const std::string f = join_field(prefix, fmt::format("steps.times[{}]", s));
    if (!std::isfinite(step_times[s])) out.push_back({f, fmt::format("{}", step_times[s]), "must be finite"});
    else if (s > 0 && !(step_times[s] > step_times[s - 1]))
      out.push_back({f, fmt::format("{}", step_times[s]), fmt::format("must be greater than the time before it ({})", step_times[s - 1])});
  }
  return out;
}

std::vector<double> ReachDisturbanceClass::steps_in(double t0, double t1) const {
  std::vector<double> out;
  for (double t : step_times)
    if (t > t0 && t < t1) out.push_back(t);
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
  validate_observer(fdo, cls);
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

Interval ObserverTubeBound::z1_over(int j, double t_lo, double t_hi) const {
  const IBox b = tubes_[static_cast<std::size_t>(j)].hull_over(t_lo, t_hi);
  return b.empty() ? Interval::entire() : b[0];
}

Interval ObserverLevelBound::z1_over(int j, double t_lo, double /*t_hi*/) const {
  const ObserverLevelChannel& c = ch_[static_cast<std::size_t>(j)];
  if (!c.proved || c.t.empty() || t_lo < c.t.front()) return Interval::entire();
  const auto it = std::upper_bound(c.t.begin(), c.t.end(), t_lo);
  const double level = c.level[static_cast<std::size_t>(it - c.t.begin()) - 1];
  // V = P11|z1| − 2a1 z2 sig^{1/2}(z1) + 2z2² = ζᵀPζ, ζ = (sig^{1/2}(z1), z2): |ζ1|² <= c P22/det P.
  const I detP = I(2.0) * I(c.P11) - proofs::sqr(I(c.a1));
  const double b = (I(2.0) * I(level) / detP).hi;
  return I(-b, b);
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
  validate_observer(fdo, cls);
  std::array<ObserverLevelChannel, 3> out;
  for (int j = 0; j < 3; ++j) {
    ObserverLevelChannel& o = out[static_cast<std::size_t>(j)];
    const proofs::T2Channel c{fdo.A1[j], fdo.A2[j], fdo.k[j], cls.L[j]};
    const proofs::T2Sound so = proofs::t2_optimise_sound(c, 0.0, 100.0 * c.a1 * c.a1);
    o.a1 = c.a1;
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
    o.level.push_back(std::max(o.V0, o.levels.c_res));
    for (const proofs::T2EnvelopePoint& e : proofs::t2_level_envelope(o.levels, o.V0))
      if (e.t > 0.0 && std::isfinite(e.t)) {
        const double tk = t0 + e.t;
        o.t.push_back(std::nextafter(tk, std::numeric_limits<double>::infinity()));  // t0 + T_k rounded up
        o.z2.push_back(std::min(o.z2.back(), z2_on_level(c.a1, o.P11, e.level)));
        o.level.push_back(e.level);
      }
    o.message = fmt::format("|d − d̂| <= {:.4g} rad/s² from t0, <= {:.4g} from t0 + {:.4g} s (c_res = {:.4g}, P11 = {:.4g})",
                            o.z2.front(), o.z2.back(), o.t.back() - t0, o.levels.c_res, o.P11);
  }
  return ObserverLevelBound(std::move(out));
}

Problems ObserverCellParams::validate(std::string_view prefix) const {
  Problems out;
  if (cells < 2 || cells > 2000)
    out.push_back({join_field(prefix, "cells"), std::to_string(cells), "must be a whole number in [2, 2000]"});
  check_positive(out, join_field(prefix, "tau"), tau);
  if (substeps < 1) out.push_back({join_field(prefix, "substeps"), std::to_string(substeps), "must be a whole number >= 1"});
  if (max_periods < 0) out.push_back({join_field(prefix, "max_periods"), std::to_string(max_periods), "must be a whole number >= 0"});
  if (max_grids < 1) out.push_back({join_field(prefix, "max_grids"), std::to_string(max_grids), "must be a whole number >= 1"});
  if (!(shrink > 0.0 && shrink < 1.0)) out.push_back({join_field(prefix, "shrink"), fmt::format("{}", shrink), "must be in (0, 1)"});
  check_positive(out, join_field(prefix, "time_limit"), time_limit);
  return out;
}

Interval ObserverCellBound::over(int j, double t_lo, double t_hi) const {
  return from_cells(j, t_lo, t_hi, levels_.over(j, t_lo, t_hi), &ObserverCellPhase::z2, &ObserverCellChannel::tail);
}

Interval ObserverCellBound::z1_over(int j, double t_lo, double t_hi) const {
  return from_cells(j, t_lo, t_hi, levels_.z1_over(j, t_lo, t_hi), &ObserverCellPhase::z1, &ObserverCellChannel::tail_z1);
}

Interval ObserverCellBound::from_cells(int j, double t_lo, double t_hi, const Interval& z, Interval ObserverCellPhase::*phase,
                                       Interval ObserverCellChannel::*tail) const {
  const ObserverCellChannel& c = cells_[static_cast<std::size_t>(j)];
  // The phases are contiguous on [from, end]; the tail holds on [tail_from, ∞), tail_from <= end.
  // Their spans are sums of doubles: a query is matched with every phase within kSlack of it, so
  // that a rounding of T_m never leaves an instant uncovered.
  constexpr double kSlack = 1e-12;
  if (!std::isfinite(c.from) || t_lo < c.from - kSlack) return z;
  const double end = c.phases.empty() ? c.from : c.phases.back().t_hi;
  const Interval& tl = c.*tail;
  Interval cell;
  bool any = false;
  auto it = std::lower_bound(c.phases.begin(), c.phases.end(), t_lo - kSlack,
                             [](const ObserverCellPhase& ph, double t) { return ph.t_hi < t; });
  for (; it != c.phases.end() && it->t_lo <= t_hi + kSlack; ++it) {
    cell = any ? hull(cell, (*it).*phase) : (*it).*phase;
    any = true;
  }
  if (t_hi + kSlack >= end) {
    cell = any ? hull(cell, tl) : tl;
    any = true;
  }
  if (any && t_lo >= c.tail_from) {
    const double lo = std::max(cell.lo, tl.lo), hi = std::min(cell.hi, tl.hi);
    if (lo <= hi) cell = Interval(lo, hi);  // both contain the error at t: an empty meet cannot happen
  }
  if (!any) return z;
  const double lo = std::max(z.lo, cell.lo), hi = std::min(z.hi, cell.hi);
  return lo <= hi ? Interval(lo, hi) : z;
}

namespace {

/// The cell iteration of one channel from the box g0 = [−z1m, z1m] × [−z2m, z2m], valid from t_star.
/// `start` (optional): every error at t_star lies in this box (z1, z2), so S_0 is the level set's
/// cells that meet it instead of all of them; S_{m+1} ⊆ S_m then need not hold at first, and the
/// tail and the regridding wait until it does (from then on it holds by induction: the successor
/// map is monotone in the set).
ObserverCellChannel cell_iteration(const ObserverErrorChannel& ch, double L, double z1m, double z2m, double t_star,
                                   double P11, double c_level, const ObserverCellParams& p,
                                   const std::array<Interval, 2>* start = nullptr) {
  const auto wall0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };
  ObserverCellChannel out;
  out.from = t_star;
  out.tail_from = t_star;
  out.tail = I(-z2m, z2m);
  out.tail_z1 = I(-z1m, z1m);
  ReachSystem sys;
  sys.dim = 2;
  sys.f = [ch](const Interval& t, std::span<const Interval> z, std::span<const Interval> w, std::span<Interval> dz) {
    ch.rhs(t, z, w, dz);
  };
  sys.W = {I(-L, L)};
  ReachParams rp;
  rp.t0 = 0.0;
  rp.T = p.tau;
  rp.h = p.tau / p.substeps;
  rp.record_every = p.substeps;
  const int N = p.cells;
  std::array<double, 2> glo{-z1m, -z2m}, ghi{z1m, z2m};
  double t = t_star;
  std::string stop = "the grid budget";
  for (int grid = 0; grid < p.max_grids; ++grid) {
    ++out.grids;
    // Cell boundaries: b[a][i] = lo + i·w (the last one exactly hi), shared by neighbours, so the
    // cells cover the grid with no gap.
    std::array<std::vector<double>, 2> b;
    for (int a = 0; a < 2; ++a) {
      b[a].resize(static_cast<std::size_t>(N) + 1);
      const double w = (ghi[a] - glo[a]) / N;
      for (int i = 0; i <= N; ++i) b[a][static_cast<std::size_t>(i)] = glo[a] + i * w;
      b[a][static_cast<std::size_t>(N)] = ghi[a];
    }
    auto index_range = [&](int a, const Interval& v, int& i0, int& i1) {
      const std::vector<double>& e = b[a];
      // first cell whose upper edge is >= v.lo, last whose lower edge is <= v.hi
      i0 = static_cast<int>(std::lower_bound(e.begin() + 1, e.end(), v.lo) - (e.begin() + 1));
      i1 = static_cast<int>(std::upper_bound(e.begin(), e.end() - 1, v.hi) - e.begin()) - 1;
      i0 = std::clamp(i0, 0, N - 1);
      i1 = std::clamp(i1, 0, N - 1);
    };
    struct Image {
      bool done = false, ok = false;
      int i0 = 0, i1 = -1, j0 = 0, j1 = -1;  // cells of G met by E(C) ∩ G
      Interval z1over, z2over;
    };
    std::vector<Image> img(static_cast<std::size_t>(N) * static_cast<std::size_t>(N));
    // Every error lies in {V <= c} from T* on: a cell whose V is above c everywhere holds none.
    std::vector<char> in_level(img.size(), 0);
    for (int i = 0; i < N; ++i)
      for (int k = 0; k < N; ++k) {
        const I z1(b[0][static_cast<std::size_t>(i)], b[0][static_cast<std::size_t>(i) + 1]);
        const I z2(b[1][static_cast<std::size_t>(k)], b[1][static_cast<std::size_t>(k) + 1]);
        const I V = I(P11) * proofs::abs(z1) - I(2.0 * ch.A1) * z2 * proofs::sig_pow(z1, 0.5) + I(2.0) * proofs::sqr(z2);
        in_level[static_cast<std::size_t>(i) * static_cast<std::size_t>(N) + static_cast<std::size_t>(k)] = V.lo <= c_level;
      }
    std::vector<char> S = in_level, next(img.size(), 0);
    // From the start box (first grid only): S_0 = the cells of the level set that meet it.
    bool monotone = !(start != nullptr && grid == 0);
    if (!monotone) {
      int i0, i1, k0, k1;
      index_range(0, (*start)[0], i0, i1);
      index_range(1, (*start)[1], k0, k1);
      for (int i = 0; i < N; ++i)
        for (int k = 0; k < N; ++k)
          if (i < i0 || i > i1 || k < k0 || k > k1) S[static_cast<std::size_t>(i) * static_cast<std::size_t>(N) + static_cast<std::size_t>(k)] = 0;
    }
    bool invariant = false, failed = false;
    while (out.periods < p.max_periods) {
      if (seconds() > p.time_limit) {
        stop = "the time limit";
        failed = true;
        break;
      }
      std::fill(next.begin(), next.end(), 0);
      Interval z1span, z2span;
      bool first = true;
      for (int i = 0; i < N && !failed; ++i)
        for (int k = 0; k < N; ++k) {
          const std::size_t c = static_cast<std::size_t>(i) * static_cast<std::size_t>(N) + static_cast<std::size_t>(k);
          if (!S[c]) continue;
          Image& im = img[c];
          if (!im.done) {
            im.done = true;
            const IBox X0 = {I(b[0][static_cast<std::size_t>(i)], b[0][static_cast<std::size_t>(i) + 1]),
                             I(b[1][static_cast<std::size_t>(k)], b[1][static_cast<std::size_t>(k) + 1])};
            const ReachResult r = reach(sys, X0, rp);
            ++out.cell_tubes;
            if (r.status == ReachStatus::kComplete && !r.steps.empty()) {
              const IBox& E = r.steps.back().end;
              const IBox H = r.hull_over(0.0, p.tau);
              const double l1 = std::max(E[0].lo, glo[0]), h1 = std::min(E[0].hi, ghi[0]);
              const double l2 = std::max(E[1].lo, glo[1]), h2 = std::min(E[1].hi, ghi[1]);
              // E(C) ∩ G is empty only for a cell that holds no error (every error is in G at
              // T_{m+1}); such a cell has no successor.
              if (l1 <= h1 && l2 <= h2) {
                index_range(0, I(l1, h1), im.i0, im.i1);
                index_range(1, I(l2, h2), im.j0, im.j1);
              }
              im.z1over = H[0];
              im.z2over = H[1];
              im.ok = true;
            }
          }
          if (!im.ok) {
            failed = true;
            stop = "a cell's tube that did not complete";
            break;
          }
          for (int a = im.i0; a <= im.i1; ++a)
            for (int q = im.j0; q <= im.j1; ++q) {
              const std::size_t n = static_cast<std::size_t>(a) * static_cast<std::size_t>(N) + static_cast<std::size_t>(q);
              next[n] = in_level[n];
            }
          z1span = first ? im.z1over : hull(z1span, im.z1over);
          z2span = first ? im.z2over : hull(z2span, im.z2over);
          first = false;
        }
      if (failed || first) break;
      // S_0 is every cell of G in the level set, so S_1 ⊆ S_0 and by induction S_{m+1} ⊆ S_m: each union is
      // invariant, and the bound of the latest period holds from it on (the tail).
      const Interval z2g(std::max(z2span.lo, -z2m), std::min(z2span.hi, z2m));
      const Interval z1g(std::max(z1span.lo, -z1m), std::min(z1span.hi, z1m));
      out.phases.push_back({t, t + p.tau, z2g, z1g});
      if (!monotone) {  // from a start box: invariant once S_{m+1} ⊆ S_m
        monotone = true;
        for (std::size_t c = 0; c < S.size() && monotone; ++c) monotone = !(next[c] && !S[c]);
      }
      if (monotone) {
        out.tail_from = t;
        out.tail = z2g;
        out.tail_z1 = z1g;
      }
      ++out.periods;
      const bool stable = next == S;
      S.swap(next);
      t += p.tau;
      if (stable) {
        invariant = true;
        break;
      }
      if (!monotone) continue;
      int lo0 = N, hi0 = -1, lo1 = N, hi1 = -1;
      for (int i = 0; i < N; ++i)
        for (int k = 0; k < N; ++k)
          if (S[static_cast<std::size_t>(i) * static_cast<std::size_t>(N) + static_cast<std::size_t>(k)])
            lo0 = std::min(lo0, i), hi0 = std::max(hi0, i), lo1 = std::min(lo1, k), hi1 = std::max(hi1, k);
      if (hi0 - lo0 + 1 <= p.shrink * N || hi1 - lo1 + 1 <= p.shrink * N) {
        invariant = true;  // regrid now
        break;
      }
    }
    if (!invariant) {
      if (!failed) stop = "the period budget";
      break;
    }
    // The hull of the invariant union: the next, finer grid.
    std::array<int, 2> lo{N, N}, hi{-1, -1};
    for (int i = 0; i < N; ++i)
      for (int k = 0; k < N; ++k)
        if (S[static_cast<std::size_t>(i) * static_cast<std::size_t>(N) + static_cast<std::size_t>(k)]) {
          lo[0] = std::min(lo[0], i), hi[0] = std::max(hi[0], i);
          lo[1] = std::min(lo[1], k), hi[1] = std::max(hi[1], k);
        }
    const std::array<double, 2> nlo{b[0][static_cast<std::size_t>(lo[0])], b[1][static_cast<std::size_t>(lo[1])]};
    const std::array<double, 2> nhi{b[0][static_cast<std::size_t>(hi[0]) + 1], b[1][static_cast<std::size_t>(hi[1]) + 1]};
    const bool smaller = nhi[0] - nlo[0] < ghi[0] - glo[0] || nhi[1] - nlo[1] < ghi[1] - glo[1];
    glo = nlo;
    ghi = nhi;
    if (!smaller) {
      stop = "a stable set that spans its grid";
      break;
    }
  }
  out.message = fmt::format("|d − d̂| ∈ [{:.4g}, {:.4g}] rad/s² from t = {:.4g} s ({} grids of {}², {} periods of {:.3g} s, "
                            "{} cell tubes; stopped by {})",
                            out.tail.lo, out.tail.hi, out.tail_from, out.grids, N, out.periods, p.tau, out.cell_tubes, stop);
  return out;
}

}  // namespace

ObserverCellBound observer_cell_bound(const controllers::FdoParams& fdo, const ReachDisturbanceClass& cls,
                                      const std::array<Interval, 3>& z1_box, const std::array<Interval, 3>& z2_box,
                                      double t0, const ObserverCellParams& p, bool cells_from_start) {
  throw_if_any(p.validate());
  ObserverLevelBound levels = observer_level_bound(fdo, cls, z1_box, z2_box, t0);
  // The channels are independent: one thread each (the result does not depend on the order).
  // Each worker stops at its interruption points once the caller's scope asks to (the caller
  // polls it while waiting), and the caller then throws Interrupted as a single thread would.
  std::atomic<bool> stop{false};
  std::array<std::future<ObserverCellChannel>, 3> work;
  for (int j = 0; j < 3; ++j) {
    const ObserverLevelChannel& lc = levels.channels()[static_cast<std::size_t>(j)];
    work[static_cast<std::size_t>(j)] = std::async(std::launch::async, [&lc, &fdo, &cls, &p, &stop, j, &z1_box, &z2_box,
                                                                        cells_from_start] {
      const InterruptionScope scope([&stop] { return stop.load(); });
      if (!lc.proved || lc.t.empty()) {
        ObserverCellChannel cc;
        cc.message = "not run: " + lc.message;
        return cc;
      }
      // On {V <= c}: |z1| <= 2c/det P and |z2| <= (c P11/det P)^{1/2}, rounded up. From the start:
      // c = max(V0, c_res), invariant from t0, and the errors at t0 in the start box; else the
      // last level, from its time.
      const double c = cells_from_start ? lc.level.front() : lc.level.back();
      const I detP = I(2.0) * I(lc.P11) - proofs::sqr(I(fdo.A1[j]));
      const double z1m = (I(2.0) * I(c) / detP).hi;
      const double z2m = cells_from_start ? lc.z2.front() : lc.z2.back();
      const ObserverErrorChannel ch{fdo.A1[j], fdo.A2[j], fdo.k[j]};
      if (cells_from_start) {
        const std::array<Interval, 2> box{z1_box[static_cast<std::size_t>(j)], z2_box[static_cast<std::size_t>(j)]};
        return cell_iteration(ch, cls.L[j], z1m, z2m, lc.t.front(), lc.P11, c, p, &box);
      }
      return cell_iteration(ch, cls.L[j], z1m, z2m, lc.t.back(), lc.P11, c, p);
    });
  }
  for (auto& w : work)
    while (w.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready)
      if (interruption_requested()) stop = true;
  if (stop) throw Interrupted{};
  std::array<ObserverCellChannel, 3> cells;
  for (int j = 0; j < 3; ++j) cells[static_cast<std::size_t>(j)] = work[static_cast<std::size_t>(j)].get();
  return ObserverCellBound(std::move(levels), std::move(cells));
}

SteppedObserverBound::SteppedObserverBound(std::vector<double> from,
                                           std::vector<std::shared_ptr<const ObserverErrorBound>> segments)
    : from_(std::move(from)), segments_(std::move(segments)) {
  if (from_.empty() || from_.size() != segments_.size())
    throw std::logic_error("SteppedObserverBound: one start time per segment, at least one (a bug)");
  for (std::size_t k = 0; k < segments_.size(); ++k)
    if (!segments_[k] || (k > 0 && !(from_[k] > from_[k - 1])))
      throw std::logic_error("SteppedObserverBound: segments must exist and start in increasing order (a bug)");
}

template <class F>
Interval SteppedObserverBound::hull_of(double t_lo, double t_hi, F&& part) const {
  if (t_lo < from_.front()) return Interval::entire();
  Interval out;
  bool any = false;
  for (std::size_t k = 0; k < segments_.size(); ++k) {
    const double a = from_[k], b = k + 1 < from_.size() ? from_[k + 1] : std::numeric_limits<double>::infinity();
    const double lo = std::max(t_lo, a), hi = std::min(t_hi, b);  // closed at both ends
    if (lo > hi) continue;
    const Interval z = part(*segments_[k], lo, hi);
    out = any ? hull(out, z) : z;
    any = true;
  }
  return any ? out : Interval::entire();
}

Interval SteppedObserverBound::over(int j, double t_lo, double t_hi) const {
  return hull_of(t_lo, t_hi, [j](const ObserverErrorBound& b, double lo, double hi) { return b.over(j, lo, hi); });
}

Interval SteppedObserverBound::z1_over(int j, double t_lo, double t_hi) const {
  return hull_of(t_lo, t_hi, [j](const ObserverErrorBound& b, double lo, double hi) { return b.z1_over(j, lo, hi); });
}

}  // namespace quadcert::analysis
