#include "proofs_numeric/box_prover.h"

#include "common/check.h"
#include "common/interruption.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "common/validate.h"

namespace quadcert::proofs {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Node {
  IBox box;
  double upper;  ///< sup F(box)
  int depth;
  long seq;      ///< insertion order: the deterministic tie-break
  std::vector<Interval> grad;  ///< gradient enclosure on box (empty without one)
};
struct ByUpper {
  bool operator()(const Node& a, const Node& b) const {
    if (a.upper != b.upper) return a.upper < b.upper;  // largest upper on top
    return a.seq > b.seq;                              // then the oldest
  }
};

IBox degenerate(std::span<const double> y) {
  IBox b;
  b.reserve(y.size());
  for (double v : y) b.emplace_back(v);
  return b;
}
std::vector<double> midpoint(const IBox& b) {
  std::vector<double> m(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) m[i] = b[i].mid();
  return m;
}

/// The evaluation of one box: F (natural form ∩ centred form) and the constraint status.
struct Eval {
  Interval F;
  bool outside = false;  ///< inf G_i > 0 for some i: box ∩ S = ∅
  std::vector<Interval> grad;
};

class Engine {
 public:
  Engine(const ProverProblem& p, const IBox& box) : p_(p), w0_(box.size()) {
    for (std::size_t i = 0; i < box.size(); ++i) w0_[i] = box[i].width() > 0 ? box[i].width() : 1.0;
  }

  Eval eval(const IBox& X) const {
    Eval e;
    for (const IntervalFn& g : p_.constraints)
      if (g(X).lo > 0.0) {
        e.outside = true;
        return e;
      }
    e.F = p_.f(X);
    if (p_.gradient) {
      e.grad.assign(X.size(), Interval(0.0));
      p_.gradient(X, e.grad);
      bool finite = true;
      for (const Interval& gi : e.grad) finite = finite && std::isfinite(gi.lo) && std::isfinite(gi.hi);
      if (finite) {
        const std::vector<double> m = midpoint(X);
        Interval Fc = p_.f(degenerate(m));
        for (std::size_t i = 0; i < X.size(); ++i) Fc += e.grad[i] * (X[i] - Interval(m[i]));
        e.F = {std::max(e.F.lo, Fc.lo), std::min(e.F.hi, Fc.hi)};
        if (e.F.lo > e.F.hi) e.F = Fc;  // cannot happen for true enclosures; keep the sound one
      }
    }
    return e;
  }

  /// A verified value at a point: inf F([y, y]) if y ∈ S (sup G_i([y, y]) <= 0), else −∞.
  double verified_lower(std::span<const double> y) const {
    const IBox d = degenerate(y);
    for (const IntervalFn& g : p_.constraints)
      if (g(d).hi > 0.0) return -kInf;
    return p_.f(d).lo;
  }

  /// The coordinate to bisect (−1: none can be, the box is degenerate).
  int split_coordinate(const IBox& X, const std::vector<Interval>& grad) const {
    int best = -1;
    double score = -1;
    const bool smear = !grad.empty() && std::all_of(grad.begin(), grad.end(), [](const Interval& g) {
      return std::isfinite(g.lo) && std::isfinite(g.hi);
    });
    for (std::size_t i = 0; i < X.size(); ++i) {
      const double w = X[i].width();
      if (!(w > 0)) continue;
      const double mid = X[i].mid();
      if (!(mid > X[i].lo && mid < X[i].hi)) continue;  // cannot be split in doubles
      const double s = smear ? std::max(std::abs(grad[i].lo), std::abs(grad[i].hi)) * w + 1e-300 * w / w0_[i]
                             : w / w0_[i];
      if (s > score) {
        score = s;
        best = static_cast<int>(i);
      }
    }
    return best;
  }

 private:
  const ProverProblem& p_;
  std::vector<double> w0_;
};

void check_box(const IBox& box, std::span<const std::vector<double>> seeds) {
  Problems out;
  if (box.empty()) out.push_back({"prover.box", "", "needs at least one coordinate"});
  for (std::size_t i = 0; i < box.size(); ++i)
    if (!std::isfinite(box[i].lo) || !std::isfinite(box[i].hi))
      out.push_back({fmt::format("prover.box[{}]", i), box[i].str(), "must be finite"});
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    bool in = seeds[k].size() == box.size();
    for (std::size_t i = 0; in && i < box.size(); ++i) in = box[i].contains(seeds[k][i]);
    if (!in) out.push_back({fmt::format("prover.seeds[{}]", k), "", "must be a point of the box"});
  }
  throw_if_any(out);
}
}  // namespace

std::string_view evidence_name(Evidence e) {
  switch (e) {
    case Evidence::kProved:
      return "proved";
    case Evidence::kRefuted:
      return "refuted";
    case Evidence::kUndecided:
      return "undecided";
  }
  return "undecided";
}

Problems ProverParams::validate(std::string_view prefix) const {
  Problems out;
  const std::string p(prefix);
  if (max_boxes < 1) out.push_back({p + ".max_boxes", std::to_string(max_boxes), "must be >= 1"});
  if (max_depth < 1 || max_depth > 2000) out.push_back({p + ".max_depth", std::to_string(max_depth), "must be in [1, 2000]"});
  return out;
}

Problems MaxParams::validate(std::string_view prefix) const {
  Problems out;
  const std::string p(prefix);
  if (max_boxes < 1) out.push_back({p + ".max_boxes", std::to_string(max_boxes), "must be >= 1"});
  if (max_depth < 1 || max_depth > 2000) out.push_back({p + ".max_depth", std::to_string(max_depth), "must be in [1, 2000]"});
  if (!(abs_tol >= 0)) out.push_back({p + ".abs_tol", fmt::format("{}", abs_tol), "must be >= 0"});
  if (!(rel_tol >= 0)) out.push_back({p + ".rel_tol", fmt::format("{}", rel_tol), "must be >= 0"});
  return out;
}

ProverResult prove_nonpositive(const ProverProblem& problem, const IBox& box, const ProverParams& params) {
  throw_if_any(params.validate("prover"));
  check_box(box, params.seeds);
  QUADCERT_DEMAND(problem.f, "the prover is given an objective");
  const Engine eng(problem, box);
  ProverResult out;
  auto refute = [&](std::vector<double> y, double lo, const char* where) {
    out.evidence = Evidence::kRefuted;
    out.point = std::move(y);
    out.point_lower = lo;
    out.message = fmt::format("refuted: f >= {:.6g} > 0 (interval arithmetic) at a point of the set ({}), {} boxes", lo,
                              where, out.boxes);
    return out;
  };
  for (const auto& s : params.seeds) {
    const double lo = eng.verified_lower(s);
    if (lo > 0) return refute(s, lo, "a seed point");
  }
  const double vol0 = volume(box);
  std::priority_queue<Node, std::vector<Node>, ByUpper> queue;
  std::vector<Node> stuck;  // boxes at max_depth or unsplittable, still undecided
  long seq = 0;
  {
    const Eval e = eng.eval(box);
    ++out.boxes;
    if (e.outside) {
      out.evidence = Evidence::kProved;
      out.message = "proved: the set is empty (a constraint is positive on the whole box)";
      return out;
    }
    queue.push({box, e.F.hi, 0, seq++, e.grad});
  }
  while (!queue.empty()) {
    interruption_point();
    Node n = queue.top();
    queue.pop();
    if (n.upper <= 0.0) {  // certified (only pushed when evaluated)
      out.proved_upper = std::max(out.proved_upper, n.upper);
      continue;
    }
    const std::vector<double> m = midpoint(n.box);
    const double lo = eng.verified_lower(m);
    ++out.boxes;
    if (lo > 0) return refute(m, lo, "midpoint of a box");
    if (out.boxes >= params.max_boxes) {
      queue.push(n);
      break;
    }
    const int i = n.depth < params.max_depth ? eng.split_coordinate(n.box, n.grad) : -1;
    if (i < 0) {
      stuck.push_back(n);
      continue;
    }
    const double c = n.box[static_cast<std::size_t>(i)].mid();
    for (int side = 0; side < 2; ++side) {
      IBox child = n.box;
      child[static_cast<std::size_t>(i)] = side == 0 ? Interval(n.box[i].lo, c) : Interval(c, n.box[i].hi);
      const Eval e = eng.eval(child);
      ++out.boxes;
      out.depth = std::max(out.depth, n.depth + 1);
      if (e.outside) continue;
      if (e.F.hi <= 0.0) {
        out.proved_upper = std::max(out.proved_upper, e.F.hi);
        continue;
      }
      queue.push({std::move(child), e.F.hi, n.depth + 1, seq++, e.grad});
    }
  }
  if (queue.empty() && stuck.empty()) {
    out.evidence = Evidence::kProved;
    out.message = fmt::format("proved: every box certified (sup F <= 0) or outside the set, {} boxes, depth {}",
                              out.boxes, out.depth);
    return out;
  }
  double vol = 0;
  out.worst_upper = -kInf;
  auto consider = [&](const Node& n) {
    vol += volume(n.box);
    if (n.upper > out.worst_upper) {
      out.worst_upper = n.upper;
      out.worst_box = n.box;
    }
  };
  while (!queue.empty()) {
    interruption_point();
    consider(queue.top());
    queue.pop();
  }
  for (const Node& n : stuck) consider(n);
  out.undecided_fraction = vol0 > 0 ? vol / vol0 : 1.0;
  out.evidence = Evidence::kUndecided;
  out.message = fmt::format(
      "undecided within the budget ({} boxes, depth {}): {:.3g} of the volume left, largest sup F = {:.6g}{}", out.boxes,
      out.depth, out.undecided_fraction, out.worst_upper, stuck.empty() ? "" : ", some boxes at the depth limit");
  return out;
}

MaxResult bound_maximum(const ProverProblem& problem, const IBox& box, const MaxParams& params) {
  throw_if_any(params.validate("prover"));
  check_box(box, {});
  QUADCERT_DEMAND(problem.f, "the prover is given an objective");
  const Engine eng(problem, box);
  MaxResult out;
  out.lower = -kInf;
  std::priority_queue<Node, std::vector<Node>, ByUpper> queue;
  double stuck_upper = -kInf;
  IBox stuck_box;
  long seq = 0;
  auto add = [&](IBox b, int depth) {
    const Eval e = eng.eval(b);
    ++out.boxes;
    if (e.outside || e.F.hi < out.lower) return;
    queue.push({std::move(b), e.F.hi, depth, seq++, e.grad});
  };
  add(box, 0);
  while (!queue.empty()) {
    interruption_point();
    const Node& top = queue.top();
    const double U = std::max(top.upper, stuck_upper);
    if (U - out.lower <= params.abs_tol + params.rel_tol * std::abs(U)) {
      out.converged = true;
      break;
    }
    if (out.boxes >= params.max_boxes) break;
    Node n = top;
    queue.pop();
    if (n.upper < out.lower) continue;
    const std::vector<double> m = midpoint(n.box);
    const double lo = eng.verified_lower(m);
    ++out.boxes;
    if (lo > out.lower) {
      out.lower = lo;
      out.argmax = m;
    }
    const int i = n.depth < params.max_depth ? eng.split_coordinate(n.box, n.grad) : -1;
    if (i < 0) {
      if (n.upper > stuck_upper) {
        stuck_upper = n.upper;
        stuck_box = n.box;
      }
      continue;
    }
    const double c = n.box[static_cast<std::size_t>(i)].mid();
    IBox left = n.box, right = n.box;
    left[static_cast<std::size_t>(i)] = Interval(n.box[i].lo, c);
    right[static_cast<std::size_t>(i)] = Interval(c, n.box[i].hi);
    add(std::move(left), n.depth + 1);
    add(std::move(right), n.depth + 1);
  }
  if (queue.empty() && stuck_upper == -kInf) {
    if (out.lower == -kInf) {
      out.empty = true;
      out.upper = -kInf;
      out.message = fmt::format("the set is empty on the box ({} boxes)", out.boxes);
      return out;
    }
    out.upper = out.lower;  // every box pruned below the verified value: cannot happen with
    out.converged = true;   // exact pruning unless the max was hit exactly; keep it sound
  } else {
    out.upper = queue.empty() ? stuck_upper : std::max(queue.top().upper, stuck_upper);
    out.worst_box = (!queue.empty() && queue.top().upper >= stuck_upper) ? queue.top().box : stuck_box;
  }
  out.message = fmt::format("max f in [{:.6g}, {:.6g}] ({}; {} boxes)", out.lower, out.upper,
                            out.converged ? "tolerance met" : "budget used", out.boxes);
  return out;
}

}  // namespace quadcert::proofs
