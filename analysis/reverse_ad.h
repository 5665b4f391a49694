// A minimal reverse-mode automatic differentiation tape for the templated closed-loop right-hand
// side: one recorded evaluation of f plus one backward sweep over the tape give the
// vector–Jacobian product w̄ᵀ ∂f/∂(x, d) for any w̄ — the product the discrete adjoint of RK4
// needs (analysis/adjoint.h) — at a cost independent of the number of inputs.
//
// Why written here: Eigen's AutoDiffScalar is forward mode only (one derivative vector of
// width n per intermediate: an n-fold cost), and no reverse-mode AD library (CppAD, ADOL-C,
// CoDiPack) is installed in the Debian 12 environment the project builds on.
//
// The tape is a list of nodes, one per elementary operation whose result depends on an input:
//   v_k = φ_k(v_{a_k}, v_{b_k}),  with the local partials ∂φ_k/∂v_a and ∂φ_k/∂v_b stored.
// The backward sweep, for k = last … first: v̄_a += ∂φ_k/∂v_a · v̄_k, v̄_b += ∂φ_k/∂v_b · v̄_k
// (the chain rule in reverse order). A constant or unused operand points to the node itself with
// partial 0, so the sweep has no branches; node 0 stands for every constant (index 0 = "a constant").
// Operations on constants only are evaluated as plain doubles (no node).
//
// Non-smooth functions take the derivative of the branch taken, as Eigen's AutoDiffScalar does
// (docs/worst_case.md): |x|' = sign(x) with |0|' = +1; comparisons (saturation, sign) have
// derivative 0.
//
// Not thread-safe: one tape per thread (thread_local), active between Tape::Scope's construction
// and destruction.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace quadcert::analysis::rev {

struct Node {
  int a, b;          // operand indices (0: the sink)
  double da, db;     // local partials
};

class Tape {
 public:
  Tape() = default;
  Tape(const Tape&) = delete;
  Tape& operator=(const Tape&) = delete;
  /// Clears the tape (keeps its memory) and leaves only the sink.
  void reset() {
    n_ = 0;
    push(0, 0.0, 0, 0.0);  // the sink
  }
  // Inline and branch-light: the taped RHS pushes a few hundred nodes per stage (the profile of
  // BM_Gradient showed an out-of-line std::vector::emplace_back taking a quarter of the time).
  // An operand 0 (a constant, or none) is redirected to the new node itself: the sweep then adds
  // 0·v̄_k to v̄_k, which it has already read, instead of chaining every such add through the one
  // memory word of the sink (a store-to-load dependency that made the sweep a third of the cost).
  [[gnu::always_inline]] inline int push(int a, double da, int b, double db) {
    if (n_ == nodes_.size()) [[unlikely]]
      nodes_.resize(std::max<std::size_t>(1024, 2 * nodes_.size()));
    const int k = static_cast<int>(n_++);
    nodes_[static_cast<std::size_t>(k)] = {a == 0 ? k : a, b == 0 ? k : b, da, db};
    return k;
  }
  int size() const { return static_cast<int>(n_); }
  /// Backward sweep: adj must have size() entries, seeded at the outputs; on return adj[i] holds
  /// the adjoint of input node i (intermediate entries are consumed and may change afterwards).
  void sweep(std::vector<double>& adj) const {
    double* g = adj.data();
    const Node* nd = nodes_.data();
    for (std::size_t k = n_ - 1; k > 0; --k) {
      const Node& n = nd[k];
      const double gk = g[k];
      g[n.a] += n.da * gk;  // no test for gk == 0: a multiply is cheaper than a mispredicted branch
      g[n.b] += n.db * gk;
    }
  }
  static Tape*& current() {
    thread_local Tape* t = nullptr;
    return t;
  }

 private:
  std::vector<Node> nodes_;  // capacity; the first n_ are the tape
  std::size_t n_ = 0;
};

/// A scalar on the current tape: its value and its node (0: a constant).
struct Var {
  double v = 0.0;
  int i = 0;
  Var() = default;
  Var(double value) : v(value) {}  // NOLINT: implicit, as a double literal in the templated code
  Var(double value, int index) : v(value), i(index) {}

  /// A new independent input (a node with no operands).
  static Var input(double value) { return Var(value, Tape::current()->push(0, 0.0, 0, 0.0)); }

  Var& operator+=(const Var& o) { return *this = *this + o; }
  Var& operator-=(const Var& o) { return *this = *this - o; }
  Var& operator*=(const Var& o) { return *this = *this * o; }
  Var& operator/=(const Var& o) { return *this = *this / o; }

  [[gnu::always_inline]] friend inline Var unary(double v, const Var& x, double dx) {
    if (x.i == 0) return Var(v);
    return Var(v, Tape::current()->push(x.i, dx, 0, 0.0));
  }
  [[gnu::always_inline]] friend inline Var binary(double v, const Var& x, double dx, const Var& y, double dy) {
    if (x.i == 0 && y.i == 0) return Var(v);
    return Var(v, Tape::current()->push(x.i, dx, y.i, dy));
  }

  // Exact shortcuts that keep the tape short (Eigen's 3×3 products with the 0 and 1 entries of
  // A(x1) and friends): x + 0 = x, x·0 = 0, x·1 = x — no node, and the same derivative.
  friend Var operator+(const Var& x, const Var& y) {
    if (y.i == 0 && y.v == 0.0) return x;
    if (x.i == 0 && x.v == 0.0) return y;
    return binary(x.v + y.v, x, 1.0, y, 1.0);
  }
  friend Var operator-(const Var& x, const Var& y) {
    if (y.i == 0 && y.v == 0.0) return x;
    return binary(x.v - y.v, x, 1.0, y, -1.0);
  }
  friend Var operator*(const Var& x, const Var& y) {
    if ((x.i == 0 && x.v == 0.0) || (y.i == 0 && y.v == 0.0)) return Var(x.v * y.v);
    if (y.i == 0 && y.v == 1.0) return x;
    if (x.i == 0 && x.v == 1.0) return y;
    return binary(x.v * y.v, x, y.v, y, x.v);
  }
  friend Var operator/(const Var& x, const Var& y) {
    const double q = x.v / y.v;
    return binary(q, x, 1.0 / y.v, y, -q / y.v);
  }
  friend Var operator+(const Var& x, double c) { return unary(x.v + c, x, 1.0); }
  friend Var operator+(double c, const Var& x) { return unary(c + x.v, x, 1.0); }
  friend Var operator-(const Var& x, double c) { return unary(x.v - c, x, 1.0); }
  friend Var operator-(double c, const Var& x) { return unary(c - x.v, x, -1.0); }
  friend Var operator*(const Var& x, double c) { return unary(x.v * c, x, c); }
  friend Var operator*(double c, const Var& x) { return unary(c * x.v, x, c); }
  friend Var operator/(const Var& x, double c) { return unary(x.v / c, x, 1.0 / c); }
  friend Var operator/(double c, const Var& x) {
    const double q = c / x.v;
    return unary(q, x, -q / x.v);
  }
  friend Var operator-(const Var& x) { return unary(-x.v, x, -1.0); }
  friend Var operator+(const Var& x) { return x; }

  friend bool operator<(const Var& x, const Var& y) { return x.v < y.v; }
  friend bool operator>(const Var& x, const Var& y) { return x.v > y.v; }
  friend bool operator<=(const Var& x, const Var& y) { return x.v <= y.v; }
  friend bool operator>=(const Var& x, const Var& y) { return x.v >= y.v; }
  friend bool operator==(const Var& x, const Var& y) { return x.v == y.v; }
  friend bool operator!=(const Var& x, const Var& y) { return x.v != y.v; }

  friend Var sin(const Var& x) { return unary(std::sin(x.v), x, x.i ? std::cos(x.v) : 0.0); }
  friend Var cos(const Var& x) { return unary(std::cos(x.v), x, x.i ? -std::sin(x.v) : 0.0); }
  friend Var tan(const Var& x) {
    const double t = std::tan(x.v);
    return unary(t, x, 1.0 + t * t);
  }
  friend Var tanh(const Var& x) {
    const double t = std::tanh(x.v);
    return unary(t, x, 1.0 - t * t);
  }
  friend Var exp(const Var& x) {
    const double e = std::exp(x.v);
    return unary(e, x, e);
  }
  friend Var log(const Var& x) { return unary(std::log(x.v), x, 1.0 / x.v); }
  friend Var sqrt(const Var& x) {
    const double s = std::sqrt(x.v);
    return unary(s, x, 0.5 / s);
  }
  friend Var abs(const Var& x) { return unary(std::abs(x.v), x, x.v < 0 ? -1.0 : 1.0); }
  friend Var abs2(const Var& x) { return x * x; }
  /// x^a for a constant exponent; the derivative a·x^a / x (one pow), a·x^{a−1} at x = 0.
  friend Var pow(const Var& x, double a) {
    const double p = std::pow(x.v, a);
    if (x.i == 0) return Var(p);
    const double d = x.v != 0.0 ? a * p / x.v : a * std::pow(x.v, a - 1.0);
    return unary(p, x, d);
  }
  friend bool isfinite(const Var& x) { return std::isfinite(x.v); }
  friend const Var& conj(const Var& x) { return x; }
  friend const Var& real(const Var& x) { return x; }
  friend Var imag(const Var&) { return Var(0.0); }
};

/// Makes `tape` the current tape of this thread (reset) for the scope's lifetime.
class Scope {
 public:
  explicit Scope(Tape& tape) : prev_(Tape::current()) {
    tape.reset();
    Tape::current() = &tape;
  }
  ~Scope() { Tape::current() = prev_; }
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  Tape* prev_;
};

}  // namespace quadcert::analysis::rev

namespace Eigen {
template <>
struct NumTraits<quadcert::analysis::rev::Var> : NumTraits<double> {
  using Real = quadcert::analysis::rev::Var;
  using NonInteger = quadcert::analysis::rev::Var;
  using Literal = quadcert::analysis::rev::Var;
  using Nested = quadcert::analysis::rev::Var;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 3, MulCost = 3 };
};
}  // namespace Eigen
