#include "analysis/tune_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "analysis/ipopt_app.h"
#include "analysis/ipopt_options.h"
#include "common/check.h"
#include "common/process_for.h"
#include "analysis/roa_sampling.h"  // sobol_design

namespace quadcert::analysis::tune {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double worst_of(const std::vector<double>& g) {
  double w = std::numeric_limits<double>::infinity();
  for (double v : g) w = std::isfinite(v) ? std::min(w, v) : -std::numeric_limits<double>::infinity();
  return g.empty() ? 0.0 : w;
}

/// Ipopt's view of a SmoothProblem: the dense Jacobian, one AD evaluation per new point (f, ∇f, g
/// and ∂g/∂y all come from it).
class SmoothNlp : public Ipopt::TNLP {
 public:
  SmoothNlp(const SmoothProblem& p, std::vector<double> y0) : p_(p), y0_(std::move(y0)) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = p_.n;
    m = p_.m;
    nnz_jac_g = p_.n * p_.m;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      x_l[i] = p_.lo[static_cast<std::size_t>(i)];
      x_u[i] = p_.hi[static_cast<std::size_t>(i)];
    }
    for (Ipopt::Index r = 0; r < m; ++r) {
      g_l[r] = 0.0;
      g_u[r] = 2e19;  // Ipopt's +infinity (nlp_upper_bound_inf = 1e19)
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = y0_[static_cast<std::size_t>(i)];
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& v) override {
    if (!update(n, x, new_x)) return false;
    v = f_;
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad) override {
    if (!update(n, x, new_x)) return false;
    for (Ipopt::Index i = 0; i < n; ++i) grad[i] = df_[static_cast<std::size_t>(i)];
    return true;
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override {
    if (!update(n, x, new_x)) return false;
    for (Ipopt::Index r = 0; r < m; ++r) g[r] = g_[static_cast<std::size_t>(r)];
    return true;
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index, Ipopt::Index* iRow,
                  Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (Ipopt::Index r = 0, k = 0; r < m; ++r)
        for (Ipopt::Index c = 0; c < n; ++c, ++k) {
          iRow[k] = r;
          jCol[k] = c;
        }
      return true;
    }
    if (!update(n, x, new_x)) return false;
    for (Ipopt::Index k = 0; k < n * m; ++k) values[k] = jac_[static_cast<std::size_t>(k)];
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    final_.assign(x, x + n);
  }

  const std::vector<double>& final_point() const { return final_; }
  int evaluations() const { return evaluations_; }

 private:
  bool update(Ipopt::Index n, const Ipopt::Number* x, bool new_x) {
    if (!new_x && have_ && std::equal(x, x + n, at_.begin())) return ok_;
    at_.assign(x, x + n);
    have_ = true;
    ++evaluations_;
    std::vector<AD> y(static_cast<std::size_t>(n));
    for (Ipopt::Index i = 0; i < n; ++i)
      y[static_cast<std::size_t>(i)] = AD(x[i], static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(i));
    AD f;
    std::vector<AD> g(static_cast<std::size_t>(p_.m));
    p_.eval_ad(y, f, g);
    ok_ = std::isfinite(f.value());
    f_ = f.value();
    df_.assign(static_cast<std::size_t>(n), 0.0);
    if (f.derivatives().size() == n)
      for (Ipopt::Index i = 0; i < n; ++i) df_[static_cast<std::size_t>(i)] = f.derivatives()[i];
    g_.resize(g.size());
    jac_.assign(static_cast<std::size_t>(n) * g.size(), 0.0);
    for (std::size_t r = 0; r < g.size(); ++r) {
      g_[r] = g[r].value();
      ok_ = ok_ && std::isfinite(g_[r]);
      if (g[r].derivatives().size() == n)
        for (Ipopt::Index i = 0; i < n; ++i) jac_[r * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)] = g[r].derivatives()[i];
    }
    for (double v : df_) ok_ = ok_ && std::isfinite(v);
    for (double v : jac_) ok_ = ok_ && std::isfinite(v);
    return ok_;
  }

  const SmoothProblem& p_;
  std::vector<double> y0_, at_, final_;
  bool have_ = false, ok_ = false;
  double f_ = 0;
  std::vector<double> df_, g_, jac_;
  int evaluations_ = 0;
};

void evaluate_at(const SmoothProblem& p, SmoothSolution& s) {
  std::vector<double> g(static_cast<std::size_t>(p.m));
  double f = kNaN;
  p.eval(s.y, f, g);
  s.f = f;
  s.worst_g = worst_of(g);
  s.feasible = std::isfinite(f) && s.worst_g >= -kFeasibilityTol;
}

}  // namespace

SmoothSolution solve_smooth(const SmoothProblem& p, const std::vector<double>& y0, const SolveParams& s) {
  QUADCERT_DEMAND(static_cast<int>(p.lo.size()) == p.n && static_cast<int>(p.hi.size()) == p.n, "one bound pair per variable");
  QUADCERT_DEMAND(static_cast<int>(y0.size()) == p.n, "one start value per variable");
  std::vector<double> start(y0);
  for (std::size_t i = 0; i < start.size(); ++i) start[i] = std::clamp(start[i], p.lo[i], p.hi[i]);

  SmoothSolution out;
  out.y = start;
  Ipopt::SmartPtr<SmoothNlp> nlp = new SmoothNlp(p, start);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = ipopt_app::quiet_app();
  bool options_ok = true;
  options_ok &= app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  options_ok &= app->Options()->SetStringValue("linear_solver", "mumps");  // the only one in Debian's Ipopt
  options_ok &= app->Options()->SetStringValue("sb", "yes");
  options_ok &= app->Options()->SetIntegerValue("print_level", 0);
  options_ok &= app->Options()->SetIntegerValue("max_iter", s.max_iter);
  options_ok &= app->Options()->SetNumericValue("tol", s.tol);
  options_ok &= app->Options()->SetNumericValue("bound_relax_factor", 0.0);  // stay in the gain bounds
  options_ok &= app->Options()->SetStringValue("mu_strategy", "adaptive");
  QUADCERT_DEMAND(options_ok, "Ipopt accepts every option set here");
  if (const auto init = app->Initialize(""); init != Ipopt::Solve_Succeeded) {
    out.status = ipopt_status_name(init);
    evaluate_at(p, out);
    return out;
  }
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats))
    out.iterations = stats->IterationCount();
  out.status = ipopt_status_name(st);
  out.evaluations = nlp->evaluations();
  if (!nlp->final_point().empty()) out.y = nlp->final_point();
  for (std::size_t i = 0; i < out.y.size(); ++i) out.y[i] = std::clamp(out.y[i], p.lo[i], p.hi[i]);
  evaluate_at(p, out);
  return out;
}

std::vector<SmoothSolution> solve_multistart(const SmoothProblem& p, const std::vector<std::vector<double>>& starts,
                                             const SolveParams& s, int jobs) {
  std::vector<SmoothSolution> out(starts.size());
  process_for(
      static_cast<long>(starts.size()), jobs,
      [&](long i) { out[static_cast<std::size_t>(i)] = solve_smooth(p, starts[static_cast<std::size_t>(i)], s); },
      [&](long i, wire::Writer& w) {
        const auto& r = out[static_cast<std::size_t>(i)];
        w.vec(r.y);
        w.d(r.f);
        w.d(r.worst_g);
        w.b(r.feasible);
        w.s(r.status);
        w.l(r.iterations);
        w.l(r.evaluations);
      },
      [&](long i, wire::Reader& rd) {
        auto& r = out[static_cast<std::size_t>(i)];
        r.y = rd.vec();
        r.f = rd.d();
        r.worst_g = rd.d();
        r.feasible = rd.b();
        r.status = rd.s();
        r.iterations = static_cast<int>(rd.l());
        r.evaluations = static_cast<int>(rd.l());
      },
      static_cast<long>(starts.size()));
  return out;
}

SmoothSolution random_search(const SmoothProblem& p, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SmoothSolution best;
  best.status = "random_search";
  best.f = kNaN;
  best.worst_g = -std::numeric_limits<double>::infinity();
  SmoothSolution cur;
  cur.y.resize(static_cast<std::size_t>(p.n));
  for (int k = 0; k < count; ++k) {
    for (std::size_t i = 0; i < cur.y.size(); ++i) cur.y[i] = p.lo[i] + (p.hi[i] - p.lo[i]) * u(rng);
    evaluate_at(p, cur);
    const bool better = cur.feasible ? (!best.feasible || cur.f < best.f) : (!best.feasible && cur.worst_g > best.worst_g);
    if (better) {
      best.y = cur.y;
      best.f = cur.f;
      best.worst_g = cur.worst_g;
      best.feasible = cur.feasible;
    }
  }
  best.evaluations = count;
  if (!best.feasible) best.f = kNaN;
  return best;
}

std::vector<std::vector<double>> tune_starts(const SmoothProblem& p, const std::vector<double>& y_file, int count,
                                             std::uint64_t seed) {
  std::vector<std::vector<double>> starts;
  if (count <= 0) return starts;
  starts.push_back(y_file);
  if (count == 1) return starts;
  const std::vector<double> u = roa::sobol_design(count - 1, p.n, seed);
  for (int k = 0; k < count - 1; ++k) {
    std::vector<double> y(static_cast<std::size_t>(p.n));
    for (int i = 0; i < p.n; ++i) {
      const auto si = static_cast<std::size_t>(i);
      y[si] = p.lo[si] + (p.hi[si] - p.lo[si]) * u[static_cast<std::size_t>(k) * static_cast<std::size_t>(p.n) + si];
    }
    starts.push_back(std::move(y));
  }
  return starts;
}

}  // namespace quadcert::analysis::tune
