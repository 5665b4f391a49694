#include "analysis/reach_engine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include <Eigen/Dense>

#include "common/interruption.h"
#include "common/validate.h"

namespace quadcert::analysis {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A double strictly below / above x (x finite); ±∞ stays.
double strictly_below(double x) { return std::isfinite(x) ? std::nextafter(x - 1e-13 * std::fabs(x), -kInf) : x; }
double strictly_above(double x) { return std::isfinite(x) ? std::nextafter(x + 1e-13 * std::fabs(x), kInf) : x; }

bool valid(const Interval& a) { return a.lo <= a.hi; }  // false for NaN ends

/// a widened outward by a relative 1e-12 (and an absolute 1e-300): a closed neighbourhood of a.
Interval widen(const Interval& a) {
  const double m = 1e-12 * std::max(std::fabs(a.lo), std::fabs(a.hi)) + 1e-300;
  return {std::nextafter(a.lo - m, -kInf), std::nextafter(a.hi + m, kInf)};
}

/// a ∩ b; `ok` is cleared when it is empty.
Interval meet(const Interval& a, const Interval& b, bool& ok) {
  const double lo = std::max(a.lo, b.lo), hi = std::min(a.hi, b.hi);
  if (!(lo <= hi)) {
    ok = false;
    return a;
  }
  return {lo, hi};
}

/// The next a-priori candidate: P grown by `inflation` of its growth beyond X on each side, plus an
/// absolute margin `floor` scaled to the component's magnitude, so that a component that does not
/// move still has an interior. Not rigorous and need not be: a candidate counts only after the
/// strict containment check. The margin grows tenfold per failed attempt (see apriori()): at a
/// non-Lipschitz point such as |λ|^α at λ = 0 the field over a box of radius r is ~r^α ≫ r, so
/// a box of ulps never contains its own image, one of radius 1e-9 does.
Interval inflate(const Interval& P, const Interval& X, double inflation, double floor) {
  const double grow = inflation * (std::max(P.hi - X.hi, 0.0) + std::max(X.lo - P.lo, 0.0)) +
                      floor * std::max({std::fabs(P.lo), std::fabs(P.hi), 1.0});
  return {std::nextafter(P.lo - grow, -kInf), std::nextafter(P.hi + grow, kInf)};
}

/// Evaluates the system's inclusion function and counts the calls.
class Field {
 public:
  Field(const ReachSystem& sys, std::int64_t& count) : sys_(sys), count_(count), dx_(sys.dim) {}
  const IBox& operator()(const Interval& t, const IBox& x) {
    for (Interval& v : dx_) v = Interval::entire();
    sys_.f(t, x, sys_.W, dx_);
    ++count_;
    for (Interval& v : dx_)
      if (!valid(v)) v = Interval::entire();  // a NaN end encloses nothing: treat as unknown
    return dx_;
  }

 private:
  const ReachSystem& sys_;
  std::int64_t& count_;
  IBox dx_;
};

/// The outcome of one substep.
struct Substep {
  bool ok = false;
  int component = -1;  ///< the state without an a-priori box when !ok
  IBox over, end;
};

/// One validated substep [t, t_next] from the box X (reach_engine.h, steps 1–3).
class Stepper {
 public:
  Stepper(const ReachSystem& sys, const ReachParams& p, std::int64_t& evals) : sys_(sys), p_(p), field_(sys, evals) {}

  Substep step(double t, double t_next, const IBox& X) {
    Substep out;
    const Interval tt(t, t_next);
    const Interval h = Interval(t_next) - Interval(t);  // encloses the exact length
    const Interval sweep(0.0, h.hi);
    IBox B;
    if (!apriori(tt, sweep, X, B, out.component)) return out;
    // Enclosures of the same solutions always intersect; an empty intersection can only come from
    // a field that is not an inclusion function (or from rounding that touched both ends): the
    // substep is then refused, never recorded (the grid loop halves it, then stops undecided).
    out.ok = faces(tt, h, sweep, X, B, out.over, out.end, out.component);
    for (int r = 0; r < p_.refinements && out.ok; ++r) {
      IBox over2, end2;
      out.ok = faces(tt, h, sweep, X, out.over, over2, end2, out.component);
      for (int i = 0; i < sys_.dim && out.ok; ++i) {
        out.over[i] = meet(out.over[i], over2[i], out.ok);
        out.end[i] = meet(out.end[i], end2[i], out.ok);
        if (!out.ok) out.component = i;
      }
    }
    return out;
  }

 private:
  /// Step 1: B = B̃ ∩ Inv with X + [0,h]·F(tt, B, W) ⊂ int B̃ (strictly, in every component).
  bool apriori(const Interval& tt, const Interval& sweep, const IBox& X, IBox& B, int& failed) {
    const int n = sys_.dim;
    IBox Bt(n), P(n);
    const IBox& F0 = field_(tt, X);
    double floor = 1e-12;
    for (int i = 0; i < n; ++i) Bt[i] = inflate(X[i] + sweep * F0[i], X[i], p_.apriori_inflation, floor);
    B.assign(n, Interval());
    for (int it = 0; it < p_.apriori_iterations; ++it, floor *= 10.0) {
      bool ok = true;
      for (int i = 0; i < n; ++i) B[i] = sys_.invariant.empty() ? Bt[i] : meet(Bt[i], sys_.invariant[i], ok);
      if (!ok) break;  // the candidate left the invariant box entirely: no enclosure this way
      const IBox& F = field_(tt, B);
      bool inside = true;
      failed = -1;
      for (int i = 0; i < n; ++i) {
        P[i] = X[i] + sweep * F[i];
        if (!(P[i].lo > Bt[i].lo && P[i].hi < Bt[i].hi)) {
          inside = false;
          if (failed < 0) failed = i;
        }
      }
      if (inside) return true;
      for (int i = 0; i < n; ++i) Bt[i] = inflate(hull(Bt[i], P[i]), X[i], p_.apriori_inflation, floor * 10.0);
    }
    if (failed < 0) failed = 0;
    return false;
  }

  /// Steps 2–3 with the enclosure B of the substep: the barrier slopes of each face, then the end
  /// and over-step boxes.
  bool faces(const Interval& tt, const Interval& h, const Interval& sweep, const IBox& X, const IBox& B, IBox& over,
             IBox& end, int& component) {
    const int n = sys_.dim;
    over.assign(n, Interval());
    end.assign(n, Interval());
    IBox Bf = B;
    const IBox FB = field_(tt, B);  // copy: the face evaluations reuse the field's buffer
    for (int i = 0; i < n; ++i) {
      // f_i over B with x_i restricted to R ∩ B_i (the face's sweep).
      auto range_of_fi = [&](const Interval& R) {
        // R starts at X_i's face, which lies in B_i, so R ∩ B_i is not empty; were it, meet()
        // keeps R, a superset, and the bound stays valid.
        bool ok = true;
        Bf[i] = meet(R, B[i], ok);
        const Interval fi = field_(tt, Bf)[i];
        Bf[i] = B[i];
        return fi;
      };
      const double lo_slope = slope(X[i].lo, sweep, FB[i].lo, range_of_fi, /*lower=*/true);
      const double hi_slope = slope(X[i].hi, sweep, FB[i].hi, range_of_fi, /*lower=*/false);
      const double lo_end = (Interval(X[i].lo) + h * Interval(lo_slope)).lo;
      const double hi_end = (Interval(X[i].hi) + h * Interval(hi_slope)).hi;
      Interval e_raw, o_raw;  // built by fields: the constructor asserts lo <= hi
      e_raw.lo = lo_end;
      e_raw.hi = hi_end;
      o_raw.lo = std::min(X[i].lo, lo_end);
      o_raw.hi = std::max(X[i].hi, hi_end);
      bool ok = e_raw.lo <= e_raw.hi && o_raw.lo <= o_raw.hi;
      Interval e = ok ? meet(e_raw, B[i], ok) : B[i];
      Interval o = ok ? meet(o_raw, B[i], ok) : B[i];
      if (ok && !sys_.invariant.empty()) {
        e = meet(e, sys_.invariant[i], ok);
        o = meet(o, sys_.invariant[i], ok);
      }
      if (!ok) {
        component = i;
        return false;
      }
      end[i] = e;
      over[i] = o;
    }
    return true;
  }

  /// A slope a of the barrier through the face value x0: lower side a < inf f_i over the face's
  /// sweep R(a) = hull(x0, x0 + [0,h]a) (upper side: a > sup). `whole` is the bound of f_i over all
  /// of B_i, the fallback that is always valid.
  template <class RangeOf>
  double slope(double x0, const Interval& sweep, double whole, RangeOf&& range_of_fi, bool lower) {
    auto bound = [&](const Interval& R) { return lower ? range_of_fi(R).lo : range_of_fi(R).hi; };
    auto loosen = [&](double v) { return lower ? strictly_below(v) : strictly_above(v); };
    double c = loosen(bound(Interval(x0)));  // a guess only: validated below
    for (int it = 0; it < p_.face_iterations && std::isfinite(c); ++it) {
      // The sweep, widened by a few ulps: the bound then holds on a neighbourhood of every value
      // the barrier takes, which is what the barrier argument needs when f jumps (sign, sat —
      // reach.md §2: no continuity of f is assumed).
      const Interval R = widen(Interval(x0) + sweep * Interval(std::min(c, 0.0), std::max(c, 0.0)));
      const double v = bound(R);
      if (lower ? v > c : v < c) return c;
      c = loosen(v);
    }
    return loosen(whole);
  }

  const ReachSystem& sys_;
  const ReachParams& p_;
  Field field_;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void hull_into(IBox& acc, const IBox& b) {
  if (acc.empty()) {
    acc = b;
    return;
  }
  for (std::size_t i = 0; i < acc.size(); ++i) acc[i] = hull(acc[i], b[i]);
}

void check_box(Problems& out, std::string_view field, const IBox& box, int dim, const ReachSystem& sys) {
  if (static_cast<int>(box.size()) != dim) {
    out.push_back({std::string(field), std::to_string(box.size()) + " entries",
                   "must have " + std::to_string(dim) + " entries"});
    return;
  }
  for (int i = 0; i < dim; ++i) {
    const Interval& b = box[i];
    const std::string f = index_field(field, i) + (sys.names.empty() ? "" : " (" + sys.name(i) + ")");
    if (!std::isfinite(b.lo) || !std::isfinite(b.hi) || !(b.lo <= b.hi))
      out.push_back({f, fmt::format("[{}, {}]", b.lo, b.hi), "must be finite with lower <= upper"});
  }
}
}  // namespace

std::string_view to_string(ReachStatus s) { return s == ReachStatus::kComplete ? "complete" : "undecided"; }

std::string ReachSystem::name(int i) const {
  if (i >= 0 && i < static_cast<int>(names.size())) return names[i];
  return "x" + std::to_string(i);
}

Problems ReachSystem::validate(std::string_view prefix) const {
  Problems out;
  if (dim <= 0) out.push_back({join_field(prefix, "dim"), std::to_string(dim), "must be > 0"});
  if (!f) out.push_back({join_field(prefix, "f"), "", "must be set"});
  if (!names.empty() && static_cast<int>(names.size()) != dim)
    out.push_back({join_field(prefix, "names"), std::to_string(names.size()), "must have one name per state"});
  for (std::size_t j = 0; j < W.size(); ++j)
    if (!std::isfinite(W[j].lo) || !std::isfinite(W[j].hi) || !(W[j].lo <= W[j].hi))
      out.push_back({index_field(join_field(prefix, "W"), static_cast<int>(j)),
                     fmt::format("[{}, {}]", W[j].lo, W[j].hi), "must be finite with lower <= upper"});
  if (!invariant.empty() && dim > 0) {
    if (static_cast<int>(invariant.size()) != dim) {
      out.push_back({join_field(prefix, "invariant"), std::to_string(invariant.size()) + " entries",
                     "must be empty or have one interval per state"});
    } else {
      for (int i = 0; i < dim; ++i)
        if (!(invariant[i].lo <= invariant[i].hi))
          out.push_back({index_field(join_field(prefix, "invariant"), i), invariant[i].str(), "must have lower <= upper"});
    }
  }
  return out;
}

Problems ReachParams::validate(int dim, std::string_view prefix) const {
  Problems out;
  check_finite(out, join_field(prefix, "t0"), t0);
  if (!(std::isfinite(T) && T > t0))
    out.push_back({join_field(prefix, "T"), fmt::format("{}", T), fmt::format("must be finite and > t0 = {}", t0)});
  check_positive(out, join_field(prefix, "h"), h);
  if (max_halvings < 0 || max_halvings > 40)
    out.push_back({join_field(prefix, "max_halvings"), std::to_string(max_halvings), "must be in [0, 40]"});
  if (apriori_iterations < 1)
    out.push_back({join_field(prefix, "apriori_iterations"), std::to_string(apriori_iterations), "must be >= 1"});
  check_positive(out, join_field(prefix, "apriori_inflation"), apriori_inflation);
  if (face_iterations < 0)
    out.push_back({join_field(prefix, "face_iterations"), std::to_string(face_iterations), "must be >= 0"});
  if (refinements < 0) out.push_back({join_field(prefix, "refinements"), std::to_string(refinements), "must be >= 0"});
  if (!max_width.empty() && static_cast<int>(max_width.size()) != dim)
    out.push_back({join_field(prefix, "max_width"), std::to_string(max_width.size()) + " entries",
                   "must be empty or have one width per state"});
  for (std::size_t i = 0; i < max_width.size(); ++i)
    if (!(max_width[i] > 0.0))
      out.push_back({index_field(join_field(prefix, "max_width"), static_cast<int>(i)), fmt::format("{}", max_width[i]),
                     "must be > 0"});
  if (!(time_limit_s > 0.0))
    out.push_back({join_field(prefix, "time_limit_s"), fmt::format("{}", time_limit_s), "must be > 0"});
  if (record_every < 1) out.push_back({join_field(prefix, "record_every"), std::to_string(record_every), "must be >= 1"});
  return out;
}

namespace {
/// Every input problem of a reach()/reach_affine() call (thrown together).
void check_inputs(const ReachSystem& sys, const IBox& X0, const ReachParams& p) {
  Problems problems = sys.validate();
  Problems more = p.validate(sys.dim);
  problems.insert(problems.end(), more.begin(), more.end());
  if (sys.dim > 0) check_box(problems, "reach.X0", X0, sys.dim, sys);
  if (problems.empty() && !sys.invariant.empty())
    for (int i = 0; i < sys.dim; ++i)
      if (X0[i].lo < sys.invariant[i].lo || X0[i].hi > sys.invariant[i].hi)
        problems.push_back({index_field("reach.X0", i) + " (" + sys.name(i) + ")", X0[i].str(),
                            "must lie in the invariant box " + sys.invariant[i].str()});
  throw_if_any(problems);
}

/// The grid loop shared by both methods: substeps (halved when the a-priori box fails, grown back
/// after a success), the blow-up and time checks, the recorded groups. `advance(t, t_next)`
/// returns the substep's boxes and, when ok, has moved the method's own state to t_next.
template <class Advance>
void run_grid(const ReachSystem& sys, const ReachParams& p, const IBox& X0, ReachResult& res, Advance&& advance) {
  res.t_reached = p.t0;
  const auto wall0 = std::chrono::steady_clock::now();
  IBox X = X0;
  const auto grid = [&](std::int64_t k) { return std::min(p.T, p.t0 + static_cast<double>(k) * p.h); };
  const double h_min = p.h / std::ldexp(1.0, p.max_halvings);
  double h_sub = p.h;
  IBox group_over, over;  // the hull of the recorded group's steps; of the current grid step's substeps
  double group_t0 = p.t0;
  int in_group = 0;
  auto stop = [&](double t, int component, std::string why) {
    res.status = ReachStatus::kUndecided;
    res.failed_component = component;
    res.message = fmt::format("undecided at t = {:.6g} s{}: {}", t,
                              component >= 0 ? " in " + sys.name(component) : std::string(), why);
    hull_into(group_over, over);
    if (!group_over.empty()) res.steps.push_back({group_t0, res.t_reached, group_over, X});
  };
  for (std::int64_t k = 0; grid(k) < p.T; ++k) {
    const double t_grid = grid(k + 1);
    double t = grid(k);
    over.clear();
    while (t < t_grid) {
      const double t_next = std::min(t_grid, t + h_sub);
      Substep s = advance(t, t_next);
      if (!s.ok) {
        if (h_sub / 2.0 < h_min)
          return stop(t, s.component,
                      fmt::format("no a-priori enclosure with a step of {:.3g} s (the field grows too fast there)", h_sub));
        h_sub /= 2.0;
        continue;
      }
      for (int i = 0; i < sys.dim; ++i) {
        const double w = s.end[i].width(), wo = s.over[i].width();
        const double limit = p.max_width.empty() ? kInf : p.max_width[i];
        if (!std::isfinite(wo) || !(w <= limit) || !(wo <= limit))
          return stop(t, i, fmt::format("the enclosure's width {:.3g} exceeds max_width {:.3g}", std::max(w, wo), limit));
      }
      X = std::move(s.end);
      hull_into(over, s.over);
      ++res.substeps;
      t = t_next;
      res.t_reached = t;
      if (h_sub < p.h) h_sub = std::min(p.h, 2.0 * h_sub);  // grow back after a success
      interruption_point();
      if (seconds_since(wall0) > p.time_limit_s)
        return stop(t, -1, fmt::format("the time limit of {:.3g} s ran out", p.time_limit_s));
    }
    hull_into(group_over, over);
    over.clear();
    if (++in_group == p.record_every || t_grid >= p.T) {
      res.steps.push_back({group_t0, t_grid, std::move(group_over), X});
      group_over.clear();
      group_t0 = t_grid;
      in_group = 0;
    }
  }
}

using Matrix = Eigen::MatrixXd;
/// A row-major n×n interval matrix.
struct IMatrix {
  int n = 0;
  std::vector<Interval> a;
  explicit IMatrix(int n_, Interval fill = Interval(0.0)) : n(n_), a(static_cast<std::size_t>(n_ * n_), fill) {}
  Interval& operator()(int i, int j) { return a[static_cast<std::size_t>(i * n + j)]; }
  const Interval& operator()(int i, int j) const { return a[static_cast<std::size_t>(i * n + j)]; }
};
IMatrix identity(int n) {
  IMatrix m(n);
  for (int i = 0; i < n; ++i) m(i, i) = Interval(1.0);
  return m;
}
IMatrix operator*(const IMatrix& x, const IMatrix& y) {
  IMatrix out(x.n);
  for (int i = 0; i < x.n; ++i)
    for (int k = 0; k < x.n; ++k) {
      const Interval& xik = x(i, k);
      if (xik.lo == 0.0 && xik.hi == 0.0) continue;
      for (int j = 0; j < x.n; ++j) out(i, j) += xik * y(k, j);
    }
  return out;
}
IMatrix operator*(const IMatrix& x, const Matrix& y) {
  IMatrix out(x.n);
  for (int i = 0; i < x.n; ++i)
    for (int k = 0; k < x.n; ++k)
      for (int j = 0; j < x.n; ++j) out(i, j) += x(i, k) * Interval(y(k, j));
  return out;
}
IBox operator*(const IMatrix& x, const IBox& v) {
  IBox out(static_cast<std::size_t>(x.n), Interval(0.0));
  for (int i = 0; i < x.n; ++i)
    for (int j = 0; j < x.n; ++j) out[i] += x(i, j) * v[j];
  return out;
}
IBox times(const Matrix& q, const IBox& v) {
  const int n = static_cast<int>(v.size());
  IBox out(static_cast<std::size_t>(n), Interval(0.0));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) out[i] += Interval(q(i, j)) * v[j];
  return out;
}

/// An enclosure of Q⁻¹ for an invertible float matrix Q: with M a float approximate inverse (Qᵀ
/// when Q is nearly orthogonal, else LU) and E = I − MQ (enclosed), β = ‖E‖∞ < 1 gives
/// Q⁻¹ = (I − E)⁻¹M ∈ (I + Δ)M, |Δ_ij| <= β/(1 − β) (the Neumann series; an entry is bounded by
/// the ∞-norm). Returns false when β >= 1/2.
bool inverse_enclosure(const Matrix& Q, IMatrix& out, bool orthogonal = true) {
  const int n = static_cast<int>(Q.rows());
  const Matrix Mf = orthogonal ? Matrix(Q.transpose()) : Matrix(Q.partialPivLu().inverse());
  if (!Mf.allFinite()) return false;
  IMatrix E = identity(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) E(i, j) -= Interval(Mf(i, k)) * Interval(Q(k, j));  // (MQ)_ij
  double beta = 0.0;
  for (int i = 0; i < n; ++i) {
    Interval row(0.0);
    for (int j = 0; j < n; ++j) row += proofs::abs(E(i, j));
    beta = std::max(beta, row.hi);
  }
  if (!(beta < 0.5)) return false;
  const double gamma = (Interval(beta) / (Interval(1.0) - Interval(beta))).hi;
  IMatrix IpD(n, Interval(-gamma, gamma));
  for (int i = 0; i < n; ++i) IpD(i, i) += Interval(1.0);
  out = IpD * Mf;
  return true;
}

/// An a-priori enclosure Φ_B of Φ(s), s ∈ [0, h], for Φ' = J̄(s)Φ, Φ(0) = I, J̄(s) ∈ J: first the
/// Picard iteration Φ_B ← I + [0,h]·J·Φ_B until its image lies strictly inside (the first-exit
/// argument of the state's a-priori box, reach.md §2, for the linear matrix equation), entrywise;
/// else Grönwall's Φ_B = I + [−β, β], β = e^{h‖J‖∞} − 1. False when neither is finite.
bool variational_apriori(const IMatrix& J, const Interval& sweep, IMatrix& PhiB) {
  const int n = J.n;
  IMatrix cand = identity(n);
  for (int it = 0; it < 10; ++it) {
    IMatrix img = J * cand;
    for (Interval& v : img.a) v = sweep * v;
    for (int i = 0; i < n; ++i) img(i, i) += Interval(1.0);
    bool inside = it > 0;
    for (std::size_t e = 0; e < img.a.size() && inside; ++e)
      inside = img.a[e].lo > cand.a[e].lo && img.a[e].hi < cand.a[e].hi;
    if (inside) {
      PhiB = img;  // contained in cand, hence itself an enclosure
      return true;
    }
    // The next candidate is the image itself, widened (not its hull with the old candidate: an
    // entry that is already inside must not keep growing, or the entries it feeds never settle).
    for (std::size_t e = 0; e < img.a.size(); ++e) {
      const Interval v = it == 0 ? hull(img.a[e], cand.a[e]) : img.a[e];
      const double grow = 0.25 * v.width() + 1e-15 * std::max(1.0, std::max(std::fabs(v.lo), std::fabs(v.hi)));
      cand.a[e] = Interval(std::nextafter(v.lo - grow, -kInf), std::nextafter(v.hi + grow, kInf));
    }
  }
  Interval norm(0.0);
  for (int i = 0; i < n; ++i) {
    Interval row(0.0);
    for (int j = 0; j < n; ++j) row += proofs::abs(J(i, j));
    norm = proofs::max(norm, row);
  }
  const double beta = (proofs::exp(Interval(sweep.hi) * Interval(norm.hi)) - Interval(1.0)).hi;
  if (!std::isfinite(beta)) return false;
  PhiB = IMatrix(n, Interval(-beta, beta));
  for (int i = 0; i < n; ++i) PhiB(i, i) += Interval(1.0);
  return true;
}

/// Evaluates the Jacobian enclosure into J (NaN ends become "unknown").
void sys_jacobian(const IntervalJacobian& jac, const Interval& t, const IBox& x, const IBox& w, IMatrix& J) {
  for (Interval& v : J.a) v = Interval::entire();
  jac(t, x, w, J.a);
  for (Interval& v : J.a)
    if (!valid(v)) v = Interval::entire();
}
}  // namespace

ReachResult reach(const ReachSystem& sys, const IBox& X0, const ReachParams& p) {
  check_inputs(sys, X0, p);
  ReachResult res;
  Stepper stepper(sys, p, res.field_evaluations);
  IBox X = X0;
  run_grid(sys, p, X0, res, [&](double t, double t_next) {
    Substep s = stepper.step(t, t_next, X);
    if (s.ok) X = s.end;
    return s;
  });
  return res;
}

IBox AffineSet::hull() const {
  const int n = static_cast<int>(c.size());
  IBox out = times(Q, R);
  for (int i = 0; i < n; ++i) out[i] = Interval(c[i]) + out[i];
  return out;
}

AffineSet AffineSet::from_box(const IBox& X) {
  AffineSet s;
  const int n = static_cast<int>(X.size());
  s.c.resize(n);
  s.R.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    s.c[i] = X[i].mid();
    s.R[i] = X[i] - Interval(s.c[i]);
  }
  s.Q = Matrix::Identity(n, n);
  return s;
}

bool affine_map(AffineSet& s, const IBox& C, std::span<const Interval> A_rowmajor, bool parallelepiped) {
  const int n = static_cast<int>(s.c.size());
  IMatrix A(n);
  A.a.assign(A_rowmajor.begin(), A_rowmajor.end());
  const IMatrix AQ = A * s.Q;
  // New frame: c' = mid C, Q' = the orthonormal factor of mid(AQ)·diag(rad R) with its columns
  // sorted by length (Lohner's QR with sorting): the frame follows the directions in which the set
  // is long, so a thin set stays thin (without the sorting, a zero-width direction that the flow
  // shears would turn the frame away from the set).
  Eigen::VectorXd c2(n);
  Matrix M(n, n);
  for (int i = 0; i < n; ++i) {
    c2[i] = C[i].mid();
    for (int j = 0; j < n; ++j) M(i, j) = AQ(i, j).mid() * (0.5 * s.R[j].width() + 1e-300);
  }
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) order[j] = j;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return M.col(a).norm() > M.col(b).norm(); });
  Matrix Msorted(n, n);
  for (int j = 0; j < n; ++j) Msorted.col(j) = M.col(order[j]);
  // First choice: the parallelepiped frame Q' = mid(AQ) itself (Lohner's method A): P·AQ ≈ I,
  // so a linear flow maps R onto itself without wrapping. It is kept while well conditioned
  // (κ∞ < 1e3); a flow that flattens the set makes it ill-conditioned, and the orthonormal frame
  // takes over.
  Matrix Q2(n, n);
  IMatrix P(n);
  bool framed = false;
  if (parallelepiped) {
    Matrix Pm(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) Pm(i, j) = AQ(i, j).mid();
    // Normalise every column so the condition number measures shape, not scale; the columns of
    // directions in which the set is (nearly) flat carry nothing of it — a fast stable mode
    // squeezes them together and would trip the condition test — so they are replaced by an
    // orthonormal completion of the others.
    double wmax = 0.0;
    for (int j = 0; j < n; ++j) wmax = std::max(wmax, s.R[j].width());
    std::vector<int> thick, flat;
    for (int j = 0; j < n; ++j) {
      const double nj = Pm.col(j).norm();
      if (nj > 0.0 && std::isfinite(nj)) Pm.col(j) /= nj;
      (s.R[j].width() > 1e-9 * wmax && nj > 0.0 ? thick : flat).push_back(j);
    }
    if (!flat.empty() && !thick.empty()) {
      Matrix T(n, static_cast<int>(thick.size()));
      for (std::size_t k = 0; k < thick.size(); ++k) T.col(static_cast<int>(k)) = Pm.col(thick[k]);
      const Matrix full = Eigen::HouseholderQR<Matrix>(T).householderQ() * Matrix::Identity(n, n);
      for (std::size_t k = 0; k < flat.size(); ++k) Pm.col(flat[k]) = full.col(static_cast<int>(thick.size() + k));
    }
    const Matrix inv = Pm.partialPivLu().inverse();
    const double kappa = Pm.lpNorm<Eigen::Infinity>() * inv.lpNorm<Eigen::Infinity>();
    if (std::isfinite(kappa) && kappa < 1e3 && inverse_enclosure(Pm, P, /*orthogonal=*/false)) {
      Q2 = Pm;
      framed = true;
    }
  }
  if (!framed) {
    Q2 = Eigen::HouseholderQR<Matrix>(Msorted).householderQ() * Matrix::Identity(n, n);
    if (!inverse_enclosure(Q2, P)) return false;
  }
  // R' = P(C − c') + (P·AQ)·R.
  IBox Cm = C;
  for (int i = 0; i < n; ++i) Cm[i] = Cm[i] - Interval(c2[i]);
  const IBox part1 = P * Cm, part2 = (P * AQ) * s.R;
  for (int i = 0; i < n; ++i) s.R[i] = part1[i] + part2[i];
  s.c = c2;
  s.Q = Q2;
  return true;
}

bool box_step(const ReachSystem& sys, const ReachParams& p, double t, double t_next, const IBox& X, IBox& over, IBox& end,
              std::int64_t& evals, int& component) {
  Stepper stepper(sys, p, evals);
  Substep s = stepper.step(t, t_next, X);
  component = s.component;
  if (!s.ok) return false;
  over = std::move(s.over);
  end = std::move(s.end);
  return true;
}

ReachResult reach_with(const ReachSystem& sys, const IBox& X0, const ReachParams& p, const ReachAdvance& advance) {
  check_inputs(sys, X0, p);
  ReachResult res;
  run_grid(sys, p, X0, res, [&](double t, double t_next) {
    Substep s;
    s.ok = advance(t, t_next, s.over, s.end, s.component, res.field_evaluations);
    return s;
  });
  return res;
}

ReachResult reach_affine(const ReachSystem& sys, const IntervalJacobian& jac, const IBox& X0, const ReachParams& p) {
  if (!jac) throw InputError("reach.jacobian", "", "must be set for the affine method");
  check_inputs(sys, X0, p);
  const int n = sys.dim;
  AffineSet set = AffineSet::from_box(X0);
  IMatrix J(n);
  return reach_with(sys, X0, p, [&](double t, double t_next, IBox& over, IBox& end, int& component, std::int64_t& evals) {
    IBox cbox(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) cbox[i] = Interval(set.c[i]);
    // All solutions from the hull (the over-step box B, and a box end) and the centre's solutions.
    IBox all_over, all_end, c_over, c_end;
    if (!box_step(sys, p, t, t_next, set.hull(), all_over, all_end, evals, component)) return false;
    if (!box_step(sys, p, t, t_next, cbox, c_over, c_end, evals, component)) return false;
    // Φ = ∂x(t_next)/∂x(t) along any segment of solutions in B solves Φ' = J̄Φ, Φ(0) = I with
    // J̄(s) ∈ J(B); an a-priori enclosure Φ_B of Φ over the step, then Φ(h) ∈ I + h·J(B)·Φ_B
    // (the mean value of the integral).
    const Interval tt(t, t_next), h = Interval(t_next) - Interval(t);
    sys_jacobian(jac, tt, all_over, sys.W, J);
    component = 0;
    IMatrix PhiB(n);
    if (!variational_apriori(J, Interval(0.0, h.hi), PhiB)) return false;
    IMatrix Phi = J * PhiB;
    for (Interval& v : Phi.a) v = h * v;
    for (int i = 0; i < n; ++i) Phi(i, i) += Interval(1.0);
    const IBox spread = (PhiB * set.Q) * set.R;  // x(t) − c_w(t) over the step, before the map
    if (!affine_map(set, c_end, Phi.a)) return false;
    // The boxes: end = hull(c' + Q'R') ∩ the box step's end; over = B ∩ (centre's over + Φ_B·Q·R).
    const IBox hull2 = set.hull();
    end.resize(static_cast<std::size_t>(n));
    over.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      bool ok = true;
      end[i] = meet(hull2[i], all_end[i], ok);
      over[i] = meet(c_over[i] + spread[i], all_over[i], ok);
      if (!ok) {  // enclosures of the same solutions intersect: refuse the substep, as in Stepper::step
        component = i;
        return false;
      }
    }
    component = -1;
    return true;
  });
}

IBox ReachResult::hull_over(double t_lo, double t_hi) const {
  IBox out;
  if (steps.empty() || t_lo < steps.front().t_lo || t_hi > steps.back().t_hi) return out;
  auto it = std::lower_bound(steps.begin(), steps.end(), t_lo, [](const ReachStep& s, double v) { return s.t_hi < v; });
  for (; it != steps.end() && it->t_lo <= t_hi; ++it) hull_into(out, it->over);
  return out;
}

IBox ReachResult::at(double t) const {
  auto it = std::lower_bound(steps.begin(), steps.end(), t, [](const ReachStep& s, double v) { return s.t_hi < v; });
  IBox out;
  for (; it != steps.end() && it->t_lo <= t; ++it)
    if (t <= it->t_hi) hull_into(out, it->over);
  return out;
}

bool ReachResult::contains(double t, std::span<const double> x, int* component) const {
  const IBox box = at(t);
  if (component) *component = -1;
  if (box.empty()) return false;
  if (box.size() != x.size())
    throw std::invalid_argument("ReachResult::contains: the point has " + std::to_string(x.size()) + " entries, the tube " +
                                std::to_string(box.size()));
  for (std::size_t i = 0; i < box.size(); ++i)
    if (!box[i].contains(x[i])) {
      if (component) *component = static_cast<int>(i);
      return false;
    }
  return true;
}

ReachResult reach_split(const ReachSystem& sys, const IBox& X0, std::span<const int> parts, const ReachParams& p) {
  if (static_cast<int>(parts.size()) != sys.dim)
    throw InputError("reach.split", std::to_string(parts.size()) + " entries", "must have one count per state");
  std::int64_t pieces = 1;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i] < 1 || parts[i] > 1024)
      throw InputError(index_field("reach.split", static_cast<int>(i)), std::to_string(parts[i]), "must be in [1, 1024]");
    pieces *= parts[i];
    if (pieces > (1 << 20)) throw InputError("reach.split", std::to_string(pieces) + " pieces", "must be <= 2^20");
  }
  ReachResult all;
  all.t_reached = p.T;
  for (std::int64_t piece = 0; piece < pieces; ++piece) {
    IBox box = X0;
    std::int64_t rest = piece;
    for (int i = 0; i < sys.dim; ++i) {
      const int k = static_cast<int>(rest % parts[i]);
      rest /= parts[i];
      if (parts[i] == 1) continue;
      const double w = (X0[i].hi - X0[i].lo) / parts[i];
      // Neighbouring pieces share their boundary value, so the pieces cover X0 exactly.
      const double lo = k == 0 ? X0[i].lo : X0[i].lo + k * w;
      const double hi = k == parts[i] - 1 ? X0[i].hi : X0[i].lo + (k + 1) * w;
      box[i] = Interval(lo, std::max(lo, hi));
    }
    ReachResult r = reach(sys, box, p);
    all.substeps += r.substeps;
    all.field_evaluations += r.field_evaluations;
    if (piece == 0) {
      all.steps = std::move(r.steps);
    } else {
      const std::size_t n = std::min(all.steps.size(), r.steps.size());
      all.steps.resize(n);
      for (std::size_t s = 0; s < n; ++s) {
        hull_into(all.steps[s].over, r.steps[s].over);
        hull_into(all.steps[s].end, r.steps[s].end);
        all.steps[s].t_hi = std::min(all.steps[s].t_hi, r.steps[s].t_hi);
      }
    }
    if (r.status != ReachStatus::kComplete && r.t_reached < all.t_reached) {
      all.status = r.status;
      all.failed_component = r.failed_component;
      all.t_reached = r.t_reached;
      all.message = fmt::format("piece {} of {}: {}", piece + 1, pieces, r.message);
    }
  }
  if (all.status != ReachStatus::kComplete) {
    // Keep only the steps every piece covered.
    while (!all.steps.empty() && all.steps.back().t_hi > all.t_reached) all.steps.pop_back();
  }
  return all;
}

}  // namespace quadcert::analysis
