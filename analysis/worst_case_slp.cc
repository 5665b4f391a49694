#include "analysis/worst_case_slp.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <cmath>

#include "analysis/class_tnlp.h"
#include "analysis/ipopt_app.h"

namespace quadcert::analysis {
namespace {

// The LP over the class: minimise −(c/‖c‖∞)ᵀ y subject to the bounds and rate constraints of the
// class (the same rows as WorstCaseNlp), Hessian exactly zero.
class ClassLp : public ClassTnlp {
 public:
  ClassLp(const DisturbanceClass& cls, Eigen::VectorXd c) : ClassTnlp(cls), c_(std::move(c)) {}
  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool,
                          Ipopt::Number*) override {
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = 0.0;  // the zero disturbance: inside the class
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = 0;
    for (Ipopt::Index i = 0; i < n; ++i) f -= c_[i] * x[i];
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number* g) override {
    for (Ipopt::Index i = 0; i < n; ++i) g[i] = -c_[i];
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number, Ipopt::Index, const Ipopt::Number*, bool,
              Ipopt::Index, Ipopt::Index*, Ipopt::Index*, Ipopt::Number*) override {
    return true;  // the Hessian of an LP's Lagrangian is zero: no entries
  }
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    y_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  }
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
  Eigen::VectorXd y_;

 private:
  Eigen::VectorXd c_;
};

}  // namespace

bool class_lp(const DisturbanceClass& cls, const Eigen::VectorXd& c, Eigen::VectorXd& y, std::string& status,
              const IpoptOptions& ipopt_options, std::string* message) {
  auto tell = [&](const std::string& m) { if (message) *message = m; };
  const double cmax = c.size() ? c.cwiseAbs().maxCoeff() : 0.0;
  if (!(cmax > 0) || !std::isfinite(cmax)) {  // a zero (or non-finite) gradient: nothing to climb
    status = cmax == 0 ? "ZERO_GRADIENT" : "NONFINITE_GRADIENT";
    tell(cmax == 0 ? "The gradient is zero: the objective does not depend on the disturbance here, nothing to climb."
                   : "The gradient is not finite.");
    return false;
  }
  Ipopt::SmartPtr<ClassLp> lp = new ClassLp(cls, c / cmax);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = ipopt_app::quiet_app();
  std::string bad;
  auto str = [&](const char* k, const char* v) { if (!app->Options()->SetStringValue(k, v)) bad += std::string(" ") + k + "=" + v; };
  auto num = [&](const char* k, double v) { if (!app->Options()->SetNumericValue(k, v)) bad += std::string(" ") + k + "=" + format_value(v); };
  auto integer = [&](const char* k, int v) { if (!app->Options()->SetIntegerValue(k, v)) bad += std::string(" ") + k + "=" + std::to_string(v); };
  str("linear_solver", "mumps");
  str("jac_c_constant", "yes");
  str("jac_d_constant", "yes");
  str("hessian_constant", "yes");
  str("mehrotra_algorithm", "yes");  // Mehrotra's predictor-corrector: the LP setting of Ipopt
  str("sb", "yes");
  integer("print_level", 0);
  integer("max_iter", 200);
  num("tol", 1e-9);
  num("bound_relax_factor", 0.0);
  bad += ipopt_app::apply_user_options(*app, ipopt_options);  // the user's options apply to the LP solves too
  if (!bad.empty()) {
    status = "Invalid_Option";
    tell("Ipopt rejected LP option(s):" + bad);
    return false;
  }
  if (const Ipopt::ApplicationReturnStatus init = app->Initialize(""); init != Ipopt::Solve_Succeeded) {
    status = ipopt_status_name(init);
    tell("Ipopt failed to initialise: " + ipopt_status_message(init));
    return false;
  }
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(lp);
  status = ipopt_status_name(st);
  tell(ipopt_status_message(st));
  if (!ipopt_status_succeeded(st)) return false;
  y = repair(cls, lp->y_);  // removes Ipopt's 1e-9 residue on the rate rows
  return true;
}

StartResult run_slp_start(Rk4Adjoint& adj, const Eigen::VectorXd& z0, int max_iter, double tol, int index,
                          std::string kind, const IpoptOptions& ipopt_options) {
  // Sequential linear programming (Frank–Wolfe with backtracking), for the sense s = ±1:
  //   at z_k: (peak objectives, PeakMethod::kTarget) aim Σ at the current peak (t*, j*, sign);
  //           g = s ∇Σ(z_k) by the adjoint; y = argmax_{y ∈ class} gᵀy (an LP, Ipopt);
  //           z_{k+1} = z_k + α (y − z_k) for the first α ∈ {1, ½, ¼, ⅛} with s Σ(z_{k+1}) > s Σ(z_k);
  //   stop when no α improves, when the gain is below tol·|Σ|, or after max_iter iterations.
  // With the target re-aimed at each iterate, E(z_{k+1}) ≥ Σ_target(z_{k+1}) > Σ_target(z_k) = E(z_k):
  // the true peak grows monotonically.
  const auto wall0 = detail::Clock::now();
  StartResult out;
  out.index = index;
  out.kind = std::move(kind);
  const DisturbanceClass& cls = adj.disturbance_class();
  const double sense = objective_sense(adj.objective().kind);
  const bool peak = adj.objective().kind == ObjectiveKind::kPeakError || adj.objective().kind == ObjectiveKind::kPeakObserverError;
  const bool target = peak && adj.objective().peak_method == PeakMethod::kTarget;
  const double user_beta = adj.configured_beta();
  auto timed = [&](const Eigen::VectorXd& z, bool grad) {
    const long s0 = adj.simulations();
    const auto t0 = detail::Clock::now();
    auto ev = adj.evaluate(z, grad);
    const double dt = detail::seconds_since(t0);
    if (adj.simulations() != s0) {
      ++out.simulations;
      if (!grad) out.sim_seconds += dt;
    }
    if (grad) {
      ++out.gradients;
      out.grad_seconds += dt;
    }
    return ev;
  };
  auto aim = [&](const DiscreteEvaluation& ev) {
    if (!target || ev.argmax < 0) return;
    const Vec3d& r = adj.signals()[static_cast<std::size_t>(ev.argmax)];
    int j = 0;
    for (int c = 1; c < 3; ++c)
      if (std::abs(r[c]) > std::abs(r[j])) j = c;
    adj.set_target(ev.argmax, j, r[j] >= 0 ? 1.0 : -1.0);
    if (std::isnan(out.target_time)) {
      out.target_time = adj.times()[static_cast<std::size_t>(ev.argmax)];
      out.target_channel = j;
    }
  };
  adj.set_target(-1, 0, 1.0);
  Eigen::VectorXd z = repair(cls, z0);
  auto ev = timed(z, false);
  if (!ev.ok) {
    out.status = "START_POINT_FAILED";
    out.status_message = "The start point failed to simulate: " + ev.message;
    out.wall_s = detail::seconds_since(wall0);
    return out;
  }
  out.start_exact = ev.exact;
  ObjectiveParams rule = adj.objective();
  rule.beta = user_beta;
  adj.set_beta(rule.beta_for(rule.scale_of(ev.exact)));
  std::string lp_status = "NO_LP", lp_message = "no LP was solved.";
  out.status = "SLP_MAXITER";
  out.status_message = "SLP reached its iteration limit (worst_case.max_iter) while still improving; the point is not a local optimum.";
  for (int it = 0; it < max_iter; ++it) {
    aim(ev);
    const auto cur = timed(z, true);  // cached forward run + one adjoint sweep
    if (!cur.ok) {
      out.status = "SLP_GRADIENT_FAILED";
      out.status_message = "SLP stopped: the adjoint gradient failed: " + cur.message;
      break;
    }
    if (it == 0) out.progress.push_back(cur.smooth);
    Eigen::VectorXd y;
    if (!class_lp(cls, sense * cur.gradient, y, lp_status, ipopt_options, &lp_message)) {
      out.status = "SLP_STOPPED";
      out.status_message = "SLP stopped: Ipopt's LP over the class failed (" + lp_status + ": " + lp_message +
                           "); the point is not a local optimum.";
      break;
    }
    bool moved = false;
    for (double alpha : {1.0, 0.5, 0.25, 0.125}) {
      const Eigen::VectorXd zt = repair(cls, z + alpha * (y - z));
      const auto et = timed(zt, false);
      if (et.ok && sense * et.smooth > sense * cur.smooth) {
        z = zt;
        ev = et;
        moved = true;
        out.progress.push_back(et.smooth);
        break;
      }
    }
    ++out.iterations;
    if (!moved) {
      out.status = "SLP_CONVERGED";  // no step along the LP direction improves: a local maximum
      out.status_message = "SLP converged: no step towards the LP's vertex improves the objective (a local optimum over the class).";
      out.succeeded = true;
      break;
    }
    if (std::abs(out.progress.back() - out.progress[out.progress.size() - 2]) <= tol * std::abs(out.progress.back())) {
      out.status = "SLP_CONVERGED";
      out.status_message = "SLP converged: the last step gained less than tol relative to the objective.";
      out.succeeded = true;
      break;
    }
  }
  // The final point: E (the true objective on the grid), Σ as Ipopt last saw it.
  adj.set_target(-1, 0, 1.0);
  const auto fin = timed(z, false);
  if (fin.ok) {
    out.ok = true;
    out.z = z;
    out.exact = fin.exact;
    out.smooth = out.progress.empty() ? fin.smooth : out.progress.back();
  } else {
    out.succeeded = false;
    out.status_message += " The final point failed to simulate: " + fin.message;
  }
  if (lp_status != "NO_LP" && out.status != "SLP_STOPPED") out.status_message += " Last LP: " + lp_status + ".";
  out.wall_s = detail::seconds_since(wall0);
  return out;
}

}  // namespace quadcert::analysis
