#include "analysis/roa_certified.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/validate.h"

namespace quadcert::analysis::roa {

std::string_view to_string(CertifiedStatus s) {
  switch (s) {
    case CertifiedStatus::kCertified: return "certified";
    case CertifiedStatus::kNotApplicable: return "not_applicable";
    case CertifiedStatus::kSoundnessFailure: return "SOUNDNESS_FAILURE";
  }
  return "?";
}

Problems CertifiedParams::validate(int dim, std::string_view prefix) const {
  Problems out;
  if (static_cast<int>(equilibrium.size()) != dim)
    out.push_back({join_field(prefix, "equilibrium"), std::to_string(equilibrium.size()) + " entries",
                   "must have " + std::to_string(dim) + " entries"});
  if (!Q.empty() && static_cast<int>(Q.size()) != dim * dim)
    out.push_back({join_field(prefix, "Q"), std::to_string(Q.size()) + " entries",
                   "must be empty or have " + std::to_string(dim * dim) + " entries"});
  check_positive(out, join_field(prefix, "ball_radius"), ball_radius);
  if (rays <= 0) out.push_back({join_field(prefix, "rays"), std::to_string(rays), "must be > 0"});
  check_positive(out, join_field(prefix, "ds"), ds);
  check_positive(out, join_field(prefix, "s_max"), s_max);
  if (starts < 0) out.push_back({join_field(prefix, "starts"), std::to_string(starts), "must be >= 0"});
  if (max_iter <= 0) out.push_back({join_field(prefix, "max_iter"), std::to_string(max_iter), "must be > 0"});
  check_positive(out, join_field(prefix, "tol"), tol);
  if (confirm_samples < 0)
    out.push_back({join_field(prefix, "confirm_samples"), std::to_string(confirm_samples), "must be >= 0"});
  if (jobs <= 0) out.push_back({join_field(prefix, "jobs"), std::to_string(jobs), "must be > 0"});
  const Problems more = trajectory.validate(join_field(prefix, "trajectory"));
  out.insert(out.end(), more.begin(), more.end());
  return out;
}

Eigen::MatrixXd lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  const Eigen::Index n = A.rows();
  // vec(AᵀP) = (I ⊗ Aᵀ) vec P,  vec(PA) = (Aᵀ ⊗ I) vec P  (column-major vec)
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index k = 0; k < n; ++k) {
        K(i * n + j, i * n + k) += A(k, j);  // (I ⊗ Aᵀ): block i, entry (j, k) = Aᵀ(j, k)
        K(i * n + j, k * n + j) += A(k, i);  // (Aᵀ ⊗ I): block (i, k) = Aᵀ(i, k) I
      }
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(Q.data(), n * n);
  const Eigen::VectorXd v = K.partialPivLu().solve(-q);
  Eigen::MatrixXd P = Eigen::Map<const Eigen::MatrixXd>(v.data(), n, n);
  return 0.5 * (P + P.transpose());
}

namespace {

struct Lyap {
  const OdeSystem* sys;
  double t0;
  Eigen::MatrixXd P;
  Eigen::VectorXd xs;
  mutable Eigen::VectorXd f, fp, fm, xp;
  double V(const Eigen::VectorXd& x) const { return (x - xs).dot(P * (x - xs)); }
  double Vdot(const Eigen::VectorXd& x) const {
    sys->rhs(t0, x.data(), nullptr, f.data());
    return 2.0 * (x - xs).dot(P * f);
  }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& x) const {
    const Eigen::Index n = x.size();
    Eigen::MatrixXd J(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
      xp = x;
      xp[i] += h;
      sys->rhs(t0, xp.data(), nullptr, fp.data());
      xp[i] = x[i] - h;
      sys->rhs(t0, xp.data(), nullptr, fm.data());
      J.col(i) = (fp - fm) / (2 * h);
    }
    return J;
  }
  Eigen::VectorXd grad_Vdot(const Eigen::VectorXd& x) const {
    sys->rhs(t0, x.data(), nullptr, f.data());
    return 2.0 * P * f + 2.0 * jacobian(x).transpose() * (P * (x - xs));
  }
};

//   min_x V(x)  s.t.  g0 = V̇(x) >= 0,  g1 = |x − x*|² >= r0²
class LevelNlp : public Ipopt::TNLP {
 public:
  LevelNlp(const Lyap& l, Eigen::VectorXd x0, double r0) : l_(l), x0_(std::move(x0)), r0_(r0) {}
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<Ipopt::Index>(x0_.size());
    m = 2;
    nnz_jac = 2 * n;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      xl[i] = -1e19;
      xu[i] = 1e19;
    }
    gl[0] = 0.0;
    gu[0] = 1e19;
    gl[1] = r0_ * r0_;
    gu[1] = 1e19;
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*, Ipopt::Index,
                          bool, Ipopt::Number*) override {
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = x0_[i];
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj) override {
    obj = l_.V(Eigen::Map<const Eigen::VectorXd>(x, n));
    return std::isfinite(obj);
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    const Eigen::VectorXd e = Eigen::Map<const Eigen::VectorXd>(x, n) - l_.xs;
    Eigen::Map<Eigen::VectorXd>(g, n) = 2.0 * l_.P * e;
    return true;
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    const Eigen::VectorXd xv = Eigen::Map<const Eigen::VectorXd>(x, n);
    g[0] = l_.Vdot(xv);
    g[1] = (xv - l_.xs).squaredNorm();
    return std::isfinite(g[0]);
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* iRow,
                  Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (!values) {
      for (Ipopt::Index i = 0; i < n; ++i) {
        iRow[i] = 0;
        jCol[i] = i;
        iRow[n + i] = 1;
        jCol[n + i] = i;
      }
      return true;
    }
    const Eigen::VectorXd xv = Eigen::Map<const Eigen::VectorXd>(x, n);
    const Eigen::VectorXd gd = l_.grad_Vdot(xv);
    for (Ipopt::Index i = 0; i < n; ++i) {
      values[i] = gd[i];
      values[n + i] = 2.0 * (xv[i] - l_.xs[i]);
    }
    return gd.allFinite();
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_final = Eigen::Map<const Eigen::VectorXd>(x, n);
  }
  Eigen::VectorXd x_final;

 private:
  const Lyap& l_;
  Eigen::VectorXd x0_;
  double r0_;
};

// A counterexample of V̇ < 0 found on a ray: at s along the ray (V = s²), the point x.
struct Cand {
  double s;
  Eigen::VectorXd x;
};

// 1. rays: from the ball of radius ball_radius outwards in steps of ds up to the best s so far, the
// first point of each ray where V̇ < 0 fails; the sampled level is the smallest such s².
std::vector<Cand> sample_level_on_rays(const Lyap& l, const Eigen::MatrixXd& Lt_inv, const CertifiedParams& p, int n,
                                       CertifiedResult& r) {
  std::vector<Cand> cands;
  double s_best = p.s_max;
  {
    std::vector<double> u;
    int have = 0, tried = 0;
    const int batch = std::max(64, 4 * p.rays);
    Eigen::VectorXd x(n);
    while (have < p.rays && tried < 1000 * p.rays) {
      u = sobol_design(tried + batch, n, p.seed ^ 0x5bd1e995u);
      for (int i = tried; i < tried + batch && have < p.rays; ++i) {
        Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(u.data() + static_cast<std::ptrdiff_t>(i) * n, n);
        v = 2.0 * v.array() - 1.0;
        const double len = v.norm();
        if (len > 1.0 || len < 1e-3) continue;
        ++have;
        const Eigen::VectorXd d = Lt_inv * (v / len);
        const double s0 = p.ball_radius / d.norm();
        for (double s = s0; s <= s_best; s += p.ds) {
          x = l.xs + s * d;
          const double vd = l.Vdot(x);
          if (!(vd < 0)) {  // V̇ >= 0 or not finite: a counterexample on this ray
            cands.push_back({s, x});
            s_best = std::min(s_best, s);
            break;
          }
        }
      }
      tried += batch;
    }
  }
  r.level_sampled = s_best * s_best;
  r.level = r.level_sampled;
  r.limited_by_search = cands.empty();
  if (!cands.empty()) {
    const auto it = std::min_element(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.s < b.s; });
    r.counterexample.assign(it->x.data(), it->x.data() + n);
  }
  return cands;
}

// 2. Ipopt from the best candidates (this thread only): lowers the level to a (near-)counterexample
// it finds.
void refine_level_with_ipopt(const Lyap& l, std::vector<Cand>& cands, const CertifiedParams& p, int n,
                             CertifiedResult& r) {
  r.level_ipopt = std::numeric_limits<double>::infinity();
  std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.s < b.s; });
  for (int k = 0; k < std::min<int>(p.starts, static_cast<int>(cands.size())); ++k) {
    Ipopt::SmartPtr<LevelNlp> nlp = new LevelNlp(l, cands[static_cast<std::size_t>(k)].x, p.ball_radius);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
    bool ok = app->Options()->SetIntegerValue("print_level", 0);
    ok &= app->Options()->SetStringValue("sb", "yes");
    ok &= app->Options()->SetStringValue("hessian_approximation", "limited-memory");
    ok &= app->Options()->SetStringValue("linear_solver", "mumps");
    ok &= app->Options()->SetIntegerValue("max_iter", p.max_iter);
    ok &= app->Options()->SetNumericValue("tol", p.tol);
    if (!ok || app->Initialize("") != Ipopt::Solve_Succeeded) {
      r.message = "Ipopt rejected an option or failed to initialise; level from sampling only. ";
      break;
    }
    const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
    if (st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level) ++r.ipopt_solved;
    if (nlp->x_final.size() != n || !nlp->x_final.allFinite()) continue;
    // a (near-)counterexample: within 1e-8 of both constraints (smaller c is the safe side)
    const Eigen::VectorXd& xf = nlp->x_final;
    const double vd = l.Vdot(xf), e2 = (xf - l.xs).squaredNorm();
    const double scale = 1.0 + (2.0 * r.P * (xf - l.xs)).norm() * l.f.norm();
    if (vd >= -1e-8 * scale && e2 >= p.ball_radius * p.ball_radius * (1 - 1e-8)) {
      const double v = l.V(xf);
      r.level_ipopt = std::min(r.level_ipopt, v);
      if (v < r.level) {
        r.level = v;
        r.counterexample.assign(xf.data(), xf.data() + n);
        r.limited_by_search = false;
      }
    }
  }
}

// The measure of the certified set, and the prover's verdict on it (when there is a prover).
void measure_and_prove(const CertifiedParams& p, int n, CertifiedResult& r) {
  // measure of {V <= c}
  r.measure = std::pow(std::numbers::pi, 0.5 * n) / std::tgamma(0.5 * n + 1) * std::pow(r.level, 0.5 * n) /
              std::sqrt(r.P.determinant());
  if (p.prover) {
    std::string detail;
    if (p.prover(r.P, r.equilibrium, r.level, p.ball_radius, detail)) r.evidence = proofs::CheckEvidence::kProved;
    r.proof_detail = detail;
  }
}

void confirm_by_sampling(const OdeSystem& sys, const Lyap& l, const Eigen::MatrixXd& Lt_inv, const CertifiedParams& p,
                         int n, CertifiedResult& r) {
  // 3. confirmation: uniform in {V <= c}
  if (p.confirm_samples > 0) {
    std::vector<double> pts;
    pts.reserve(static_cast<std::size_t>(p.confirm_samples) * static_cast<std::size_t>(n));
    int tried = 0, have = 0;
    const double sc = std::sqrt(r.level);
    while (have < p.confirm_samples && tried < 1000 * p.confirm_samples) {
      const int batch = std::max(256, 2 * (p.confirm_samples - have) * (1 << std::min(n, 10)));
      const std::vector<double> u = sobol_design(tried + batch, n, p.seed);
      for (int i = tried; i < tried + batch && have < p.confirm_samples; ++i) {
        Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(u.data() + static_cast<std::ptrdiff_t>(i) * n, n);
        v = 2.0 * v.array() - 1.0;
        if (v.norm() > 1.0) continue;
        const Eigen::VectorXd x = l.xs + sc * (Lt_inv * v);
        pts.insert(pts.end(), x.data(), x.data() + n);
        ++have;
      }
      tried += batch;
    }
    SampledParams sp;
    sp.samples = have;
    sp.seed = p.seed;
    sp.jobs = p.jobs;
    sp.trajectory = p.trajectory;
    const SampledResult cr = classify_points(sys, std::move(pts), sp);
    r.confirm_runs = have;
    r.confirm_counts = cr.counts;
    for (std::size_t i = 0; i < cr.outcome.size(); ++i)
      if (cr.outcome[i] != Outcome::kConverged) {
        r.first_failure.assign(cr.points.begin() + static_cast<std::ptrdiff_t>(i) * n,
                               cr.points.begin() + static_cast<std::ptrdiff_t>(i + 1) * n);
        break;
      }
  }
}

// The status and message: a soundness failure when a confirmation run did not converge.
void state_verdict(CertifiedResult& r) {
  const long failures = r.confirm_runs - r.confirm_counts[static_cast<std::size_t>(Outcome::kConverged)];
  if (failures > 0) {
    r.status = CertifiedStatus::kSoundnessFailure;
    r.message += "SOUNDNESS FAILURE: " + std::to_string(failures) + " of " + std::to_string(r.confirm_runs) +
                 " samples inside the certified set {V <= " + format_value(r.level) + "} did not converge";
  } else {
    r.status = CertifiedStatus::kCertified;
    r.message += "level c = " + format_value(r.level) + " (evidence " + std::string(proofs::to_string(r.evidence)) + "); " +
                 std::to_string(r.confirm_runs) + " confirmation runs all converged" +
                 (r.limited_by_search ? "; no counterexample up to s_max: c is the search limit" : "");
  }
}

}  // namespace

CertifiedResult certified_estimate(const OdeSystem& sys, const CertifiedParams& p) {
  const int n = sys.dim();
  Problems problems = p.validate(n);
  if (sys.sample_dim() != n)
    problems.push_back({"roa.certified", std::to_string(sys.sample_dim()),
                        "the certified estimate needs sample coordinates = the full state (dim " + std::to_string(n) + ")"});
  throw_if_any(problems);
  const auto start = std::chrono::steady_clock::now();
  CertifiedResult r;
  Lyap l{&sys, sys.t0(), {}, Eigen::Map<const Eigen::VectorXd>(p.equilibrium.data(), n), Eigen::VectorXd(n),
         Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  r.equilibrium = l.xs;
  r.A = l.jacobian(l.xs);
  const Eigen::MatrixXd Q = p.Q.empty() ? Eigen::MatrixXd::Identity(n, n)
                                        : Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(p.Q.data(), n, n).eval();
  auto finish = [&]() {
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  const double max_re = r.A.eigenvalues().real().maxCoeff();
  if (!(max_re < 0)) {
    r.message = "the linearisation at x* is not Hurwitz (max Re λ = " + format_value(max_re) + "): no quadratic V";
    return finish();
  }
  r.P = lyapunov(r.A, Q);
  l.P = r.P;
  const Eigen::LLT<Eigen::MatrixXd> llt(r.P);
  if (llt.info() != Eigen::Success) {
    r.message = "P of the Lyapunov equation is not positive definite (Q not positive definite?)";
    return finish();
  }
  const Eigen::MatrixXd Lt_inv = llt.matrixL().transpose().toDenseMatrix().inverse();  // d = L⁻ᵀ u: V(s d) = s²|u|²

  std::vector<Cand> cands = sample_level_on_rays(l, Lt_inv, p, n, r);
  refine_level_with_ipopt(l, cands, p, n, r);
  measure_and_prove(p, n, r);
  confirm_by_sampling(sys, l, Lt_inv, p, n, r);
  state_verdict(r);
  return finish();
}

}  // namespace quadcert::analysis::roa
