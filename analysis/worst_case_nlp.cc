#include "analysis/worst_case_nlp.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <cmath>

#include "analysis/class_tnlp.h"
#include "analysis/ipopt_app.h"

namespace quadcert::analysis {
namespace {

class WorstCaseNlp : public ClassTnlp {
 public:
  WorstCaseNlp(Rk4Adjoint& adj, const Eigen::VectorXd& z0, StartResult& out)
      : ClassTnlp(adj.disturbance_class()), adj_(adj), z0_(z0), out_(out), sense_(objective_sense(adj.objective().kind)) {}

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = z0_[i];
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    const auto ev = forward(n, x);
    if (!ev.ok) return false;
    obj_value = -sense_ * ev.smooth;
    return std::isfinite(obj_value);
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override {
    if (!forward(n, x).ok) return false;  // the forward run is cached: the next call is the adjoint only
    const auto t0 = detail::Clock::now();
    const auto ev = adj_.evaluate(Eigen::Map<const Eigen::VectorXd>(x, n), true);
    out_.grad_seconds += detail::seconds_since(t0);
    ++out_.gradients;
    if (!ev.ok) return false;
    for (Ipopt::Index i = 0; i < n; ++i) {
      grad_f[i] = -sense_ * ev.gradient[i];
      if (!std::isfinite(grad_f[i])) return false;
    }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index, Ipopt::Number obj_value, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (mode == Ipopt::RegularMode) out_.progress.push_back(-sense_ * obj_value);
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    (void)status;  // the ApplicationReturnStatus of OptimizeTNLP is reported instead
    final_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    have_final_ = true;
  }

  bool have_final() const { return have_final_; }
  const Eigen::VectorXd& final_point() const { return final_; }

 private:
  DiscreteEvaluation forward(Ipopt::Index n, const Ipopt::Number* x) {
    const long before = adj_.simulations();
    const auto t0 = detail::Clock::now();
    auto ev = adj_.evaluate(Eigen::Map<const Eigen::VectorXd>(x, n), false);
    if (adj_.simulations() != before) {
      out_.sim_seconds += detail::seconds_since(t0);
      ++out_.simulations;
    }
    return ev;
  }

  Rk4Adjoint& adj_;
  Eigen::VectorXd z0_;
  StartResult& out_;
  double sense_;
  Eigen::VectorXd final_;
  bool have_final_ = false;
};

}  // namespace

StartResult run_ipopt_start(Rk4Adjoint& adj, const Eigen::VectorXd& z0, int max_iter, double tol, int index,
                            std::string kind, const IpoptOptions& ipopt_options) {
  const auto wall0 = detail::Clock::now();
  StartResult out;
  out.index = index;
  out.kind = std::move(kind);
  const long sims0 = adj.simulations();
  const double user_beta = adj.configured_beta();
  const auto ev0 = adj.evaluate(z0, false);
  out.simulations += adj.simulations() - sims0;
  if (!ev0.ok) {
    out.status = "START_POINT_FAILED";
    out.status_message = "The start point failed to simulate: " + ev0.message;
    out.wall_s = detail::seconds_since(wall0);
    return out;
  }
  out.start_exact = ev0.exact;
  // β of the soft maximum relative to the start point's value (ObjectiveParams::sharpness); the
  // same rule for every start, whichever process runs it. beta_for() returns a β that is already
  // set as is, so the rule starts from the configured β, not from the previous start's (that made
  // every start after the first in one process depend on the one before: --jobs 1 and 2 disagreed)
  ObjectiveParams rule = adj.objective();
  rule.beta = user_beta;
  adj.set_beta(rule.beta_for(rule.scale_of(ev0.exact)));
  // Aim a targeted peak objective at the start point's peak (its time, channel and sign).
  const bool peak = adj.objective().kind == ObjectiveKind::kPeakError || adj.objective().kind == ObjectiveKind::kPeakObserverError;
  if (peak && adj.objective().peak_method == PeakMethod::kTarget && ev0.argmax >= 0 &&
      static_cast<std::size_t>(ev0.argmax) < adj.signals().size()) {
    const Vec3d& r = adj.signals()[static_cast<std::size_t>(ev0.argmax)];
    int j = 0;
    for (int c = 1; c < 3; ++c)
      if (std::abs(r[c]) > std::abs(r[j])) j = c;
    adj.set_target(ev0.argmax, j, r[j] >= 0 ? 1.0 : -1.0);
    out.target_time = adj.times()[static_cast<std::size_t>(ev0.argmax)];
    out.target_channel = j;
  } else {
    adj.set_target(-1, 0, 1.0);
  }
  // ∇Σ at the start (the cached run plus one adjoint sweep): the objective is scaled so that its
  // largest partial derivative is 1 — Ipopt's first L-BFGS step (B0 = I) then moves a knot by
  // O(1) rad/s², and its barrier terms neither swamp nor vanish against the objective.
  const auto t_g = detail::Clock::now();
  const auto ev0s = adj.evaluate(z0, true);
  out.grad_seconds += detail::seconds_since(t_g);
  ++out.gradients;
  const double gmax = ev0s.gradient.size() ? ev0s.gradient.cwiseAbs().maxCoeff() : 0.0;
  const double obj_scale = gmax > 0 && std::isfinite(gmax) ? 1.0 / gmax : 1.0 / std::max(std::abs(ev0s.smooth), 1e-12);

  Ipopt::SmartPtr<WorstCaseNlp> nlp = new WorstCaseNlp(adj, z0, out);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = ipopt_app::quiet_app();
  std::string bad;
  auto str = [&](const char* k, const char* v) { if (!app->Options()->SetStringValue(k, v)) bad += std::string(" ") + k + "=" + v; };
  auto num = [&](const char* k, double v) { if (!app->Options()->SetNumericValue(k, v)) bad += std::string(" ") + k + "=" + format_value(v); };
  auto integer = [&](const char* k, int v) { if (!app->Options()->SetIntegerValue(k, v)) bad += std::string(" ") + k + "=" + std::to_string(v); };
  str("hessian_approximation", "limited-memory");
  str("linear_solver", "mumps");  // the only linear solver in Debian's Ipopt build
  str("jac_c_constant", "yes");
  str("jac_d_constant", "yes");
  str("sb", "yes");
  integer("print_level", 0);
  integer("max_iter", max_iter);
  num("tol", tol);
  num("bound_relax_factor", 0.0);  // never leave the class, not even by 1e-8
  num("obj_scaling_factor", obj_scale);
  str("mu_strategy", "adaptive");
  num("mu_init", 1e-4);
  bad += ipopt_app::apply_user_options(*app, ipopt_options);
  if (!bad.empty()) {
    out.status = "Invalid_Option";
    out.status_message = "Ipopt rejected option(s):" + bad;
    out.wall_s = detail::seconds_since(wall0);
    return out;
  }
  if (const Ipopt::ApplicationReturnStatus init = app->Initialize(""); init != Ipopt::Solve_Succeeded) {
    out.status = ipopt_status_name(init);
    out.status_message = "Ipopt failed to initialise: " + ipopt_status_message(init);
    out.wall_s = detail::seconds_since(wall0);
    return out;
  }
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats))
    out.iterations = stats->IterationCount();
  out.status = ipopt_status_name(st);
  out.status_message = ipopt_status_message(st);
  out.succeeded = ipopt_status_succeeded(st);
  if (nlp->have_final()) {
    // Ipopt's iterates satisfy the bounds exactly (bound_relax_factor = 0) and the linear rate
    // constraints up to its tolerance; repair() removes that residue (identity when feasible).
    const Eigen::VectorXd z = repair(adj.disturbance_class(), nlp->final_point());
    const long s1 = adj.simulations();
    const auto ev = adj.evaluate(z, false);
    out.simulations += adj.simulations() - s1;
    if (ev.ok) {
      out.ok = true;
      out.z = z;
      out.exact = ev.exact;
      out.smooth = ev.smooth;
    } else {
      out.succeeded = false;
      out.status_message += " The final point failed to simulate: " + ev.message;
    }
  } else {
    out.succeeded = false;
    out.status_message += " Ipopt returned no final point.";
  }
  out.wall_s = detail::seconds_since(wall0);
  return out;
}

}  // namespace quadcert::analysis
