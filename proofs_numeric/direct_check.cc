#include "proofs_numeric/direct_check.h"

#include "common/interruption.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <random>

#include "common/validate.h"

namespace quadcert::proofs {

Problems Box::validate(const std::string& prefix) const {
  Problems out;
  if (names.empty()) out.push_back({prefix, "", "the box needs at least one coordinate"});
  if (lo.size() != names.size() || hi.size() != names.size())
    out.push_back({prefix, "", "lo, hi and names must have the same length"});
  for (std::size_t i = 0; i < std::min({names.size(), lo.size(), hi.size()}); ++i) {
    const std::string f = prefix + "." + names[i];
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i]) || lo[i] > hi[i])
      out.push_back({f, fmt::format("[{}, {}]", lo[i], hi[i]), "must be finite with lo <= hi"});
    if (i < log_scale.size() && log_scale[i] && (lo[i] != -hi[i] || hi[i] <= log_min))
      out.push_back({f, fmt::format("[{}, {}]", lo[i], hi[i]), "a log-scaled coordinate must be [-h, h], h > log_min"});
  }
  return out;
}

Problems DirectCheckParams::validate(const std::string& prefix) const {
  Problems out;
  if (samples < 1) out.push_back({prefix + ".samples", std::to_string(samples), "must be >= 1"});
  if (restarts < 0 || restarts > 100) out.push_back({prefix + ".restarts", std::to_string(restarts), "must be in [0, 100]"});
  if (starts < 0 || starts > samples) out.push_back({prefix + ".starts", std::to_string(starts), "must be in [0, samples]"});
  if (max_iter < 1) out.push_back({prefix + ".max_iter", std::to_string(max_iter), "must be >= 1"});
  check_positive(out, prefix + ".tolerance", tolerance);
  return out;
}

std::string DirectCheckResult::where(const std::vector<std::string>& names) const {
  std::string s;
  for (std::size_t i = 0; i < argmax.size() && i < names.size(); ++i) {
    if (i) s += ", ";
    s += fmt::format("{}={:.6g}", names[i], argmax[i]);
  }
  return s;
}

std::string ipopt_status_text(int status) {
  using namespace Ipopt;
  switch (static_cast<ApplicationReturnStatus>(status)) {
    case Solve_Succeeded: return "solved";
    case Solved_To_Acceptable_Level: return "solved to acceptable level";
    case Infeasible_Problem_Detected: return "infeasible problem detected";
    case Search_Direction_Becomes_Too_Small: return "search direction became too small";
    case Diverging_Iterates: return "diverging iterates";
    case User_Requested_Stop: return "stopped by the user callback";
    case Feasible_Point_Found: return "feasible point found";
    case Maximum_Iterations_Exceeded: return "maximum iterations exceeded";
    case Restoration_Failed: return "restoration phase failed";
    case Error_In_Step_Computation: return "error in step computation";
    case Maximum_CpuTime_Exceeded: return "maximum CPU time exceeded";
    case Not_Enough_Degrees_Of_Freedom: return "not enough degrees of freedom";
    case Invalid_Problem_Definition: return "invalid problem definition";
    case Invalid_Option: return "invalid option";
    case Invalid_Number_Detected: return "invalid number (NaN/Inf) detected";
    case Unrecoverable_Exception: return "unrecoverable exception";
    case NonIpopt_Exception_Thrown: return "non-Ipopt exception thrown";
    case Insufficient_Memory: return "insufficient memory";
    case Internal_Error: return "internal error";
  }
  return fmt::format("unknown status {}", status);
}

namespace {

/// Hard failures: Ipopt could not run the problem at all (the others still return an iterate
/// inside the box, which is a valid lower bound of the supremum).
bool hard_failure(Ipopt::ApplicationReturnStatus s) {
  using namespace Ipopt;
  return s == Invalid_Problem_Definition || s == Invalid_Option || s == Invalid_Number_Detected ||
         s == Unrecoverable_Exception || s == NonIpopt_Exception_Thrown || s == Insufficient_Memory ||
         s == Internal_Error || s == Not_Enough_Degrees_Of_Freedom;
}

/// min −f(y) s.t. lo <= y <= hi, g(y) >= 0 (optional), central-difference gradients.
class ViolationNlp : public Ipopt::TNLP {
 public:
  ViolationNlp(const Objective& f, const Objective& g, const Box& box, std::vector<double> start)
      : f_(f), g_(g), box_(box), start_(std::move(start)), best_x_(start_), best_f_(f(start_)) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<Ipopt::Index>(box_.size());
    m = g_ ? 1 : 0;
    nnz_jac = g_ ? n : 0;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      xl[i] = box_.lo[i];
      xu[i] = box_.hi[i];
    }
    if (m == 1) {
      gl[0] = 0.0;
      gu[0] = 2e19;  // Ipopt's +infinity
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*, Ipopt::Index,
                          bool, Ipopt::Number*) override {
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = start_[i];
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj) override {
    const double v = f_(vec(n, x));
    if (!std::isfinite(v)) return false;
    obj = -v;
    note(n, x, v);
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    return gradient(f_, n, x, grad, -1.0);
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    if (m == 0) return true;
    g[0] = g_(vec(n, x));
    return std::isfinite(g[0]);
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Index, Ipopt::Index* iRow,
                  Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (m == 0) return true;
    if (values == nullptr) {
      for (Ipopt::Index i = 0; i < n; ++i) {
        iRow[i] = 0;
        jCol[i] = i;
      }
      return true;
    }
    return gradient(g_, n, x, values, 1.0);
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    // Re-evaluate the returned point after clamping to the box (it is a box point either way).
    std::vector<double> y = vec(n, x);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = std::clamp(y[i], box_.lo[i], box_.hi[i]);
    const double v = f_(y);
    if (feasible(y) && std::isfinite(v) && v > best_f_) {
      best_f_ = v;
      best_x_ = y;
    }
  }

  const std::vector<double>& best_x() const { return best_x_; }
  double best_f() const { return best_f_; }

 private:
  std::vector<double> vec(Ipopt::Index n, const Ipopt::Number* x) const { return std::vector<double>(x, x + n); }
  bool feasible(const std::vector<double>& y) const { return !g_ || g_(y) >= 0.0; }
  void note(Ipopt::Index n, const Ipopt::Number* x, double v) {
    if (v <= best_f_) return;
    std::vector<double> y = vec(n, x);
    for (std::size_t i = 0; i < y.size(); ++i)
      if (y[i] < box_.lo[i] || y[i] > box_.hi[i]) return;
    if (!feasible(y)) return;
    best_f_ = v;
    best_x_ = std::move(y);
  }
  /// Central differences with step h_i = 1e-6 (1 + |y_i|) (≈ cube root of machine epsilon
  /// times the scale, the usual optimum for central differences), one-sided at the bounds.
  bool gradient(const Objective& fn, Ipopt::Index n, const Ipopt::Number* x, Ipopt::Number* out, double sign) {
    std::vector<double> y = vec(n, x);
    for (Ipopt::Index i = 0; i < n; ++i) {
      if (box_.lo[i] == box_.hi[i]) {
        out[i] = 0.0;
        continue;
      }
      const double h = 1e-6 * (1.0 + std::abs(y[i]));
      const double up = std::min(y[i] + h, box_.hi[i]);
      const double dn = std::max(y[i] - h, box_.lo[i]);
      const double keep = y[i];
      y[i] = up;
      const double fu = fn(y);
      y[i] = dn;
      const double fd = fn(y);
      y[i] = keep;
      if (!std::isfinite(fu) || !std::isfinite(fd) || up == dn) return false;
      out[i] = sign * (fu - fd) / (up - dn);
    }
    return true;
  }
  const Objective& f_;
  const Objective& g_;
  const Box& box_;
  std::vector<double> start_;
  std::vector<double> best_x_;
  double best_f_;
};

void set_option(Ipopt::IpoptApplication& app, const std::string& name, const std::string& value) {
  if (!app.Options()->SetStringValue(name, value))
    throw NumericalError(fmt::format("Ipopt rejected option {} = {}", name, value));
}
void set_option(Ipopt::IpoptApplication& app, const std::string& name, double value) {
  if (!app.Options()->SetNumericValue(name, value))
    throw NumericalError(fmt::format("Ipopt rejected option {} = {}", name, value));
}
void set_option(Ipopt::IpoptApplication& app, const std::string& name, int value) {
  if (!app.Options()->SetIntegerValue(name, value))
    throw NumericalError(fmt::format("Ipopt rejected option {} = {}", name, value));
}

}  // namespace

DirectCheckResult maximise_violation(const Objective& f, const Box& box, const DirectCheckParams& p,
                                     const Objective& constraint) {
  {
    Problems ps = box.validate("direct_check.box");
    const Problems pp = p.validate("direct_check");
    ps.insert(ps.end(), pp.begin(), pp.end());
    throw_if_any(ps);
  }
  DirectCheckResult r;
  const std::size_t n = box.size();
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  struct Sample {
    double f;
    std::vector<double> y;
  };
  std::vector<Sample> best;  // the `starts` worst samples, kept sorted (largest f first)
  const std::size_t keep = static_cast<std::size_t>(std::max(p.starts, 1));
  r.worst = -INFINITY;
  std::vector<double> y(n);
  for (int s = 0; s < p.samples; ++s) {
    interruption_point();
    for (std::size_t i = 0; i < n; ++i) {
      const double u = unit(rng);
      if (i < box.log_scale.size() && box.log_scale[i]) {
        const double mag = std::exp(std::log(box.log_min) + u * (std::log(box.hi[i]) - std::log(box.log_min)));
        y[i] = unit(rng) < 0.5 ? -mag : mag;
      } else {
        y[i] = box.lo[i] + u * (box.hi[i] - box.lo[i]);
      }
    }
    if (constraint && !(constraint(y) >= 0.0)) continue;
    const double v = f(y);
    ++r.samples;
    if (!std::isfinite(v)) {
      r.status = DirectStatus::kNumericalFailure;
      DirectCheckResult tmp;
      tmp.argmax = y;
      r.message = fmt::format("the violation is not finite at {}", tmp.where(box.names));
      r.argmax = y;
      return r;
    }
    if (v > r.worst) {
      r.worst = v;
      r.argmax = y;
    }
    if (best.size() < keep || v > best.back().f) {
      best.push_back({v, y});
      std::sort(best.begin(), best.end(), [](const Sample& a, const Sample& b) { return a.f > b.f; });
      if (best.size() > keep) best.pop_back();
    }
  }
  if (r.samples == 0) {
    r.status = DirectStatus::kVacuous;
    r.worst = 0.0;
    r.message = fmt::format("none of {} samples satisfied the constraint: nothing to check", p.samples);
    return r;
  }
  r.worst_sampled = r.worst;
  std::map<std::string, int> statuses;
  if (p.starts > 0) {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    set_option(*app, "linear_solver", std::string("mumps"));
    set_option(*app, "hessian_approximation", std::string("limited-memory"));
    set_option(*app, "sb", std::string("yes"));
    set_option(*app, "print_level", 0);
    set_option(*app, "max_iter", p.max_iter);
    set_option(*app, "tol", 1e-10);
    set_option(*app, "bound_relax_factor", 0.0);  // iterates stay inside the box
    set_option(*app, "honor_original_bounds", std::string("yes"));
    set_option(*app, "mu_strategy", std::string("adaptive"));
    // The quasi-Newton update as extra rows of one augmented system: one MUMPS solve per step
    // instead of Sherman–Morrison's 2m + 1 (m = 6 pairs). The same search direction up to
    // round-off; MUMPS's fixed cost per call dominates on these ≤ 12-variable problems, and
    // `quadcert certify` of paper_s2.yaml without its tube fell from 19.1 s to 14.7 s.
    set_option(*app, "limited_memory_aug_solver", std::string("extended"));
    // Initialize("") reads no options file: Initialize() would read ./ipopt.opt, and a stray one
    // in the user's working directory would silently change the certificate.
    const Ipopt::ApplicationReturnStatus init = app->Initialize("");
    if (init != Ipopt::Solve_Succeeded)
      throw NumericalError("Ipopt could not be initialised: " + ipopt_status_text(init));
    auto run_from = [&](const std::vector<double>& y0) {
      Ipopt::SmartPtr<ViolationNlp> nlp = new ViolationNlp(f, constraint, box, y0);
      const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
      ++r.ipopt_runs;
      ++statuses[ipopt_status_text(st)];
      if (hard_failure(st)) ++r.ipopt_failures;
      const bool conv = st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level;
      if (!conv && !hard_failure(st)) ++r.ipopt_unconverged;
      if (nlp->best_f() > r.worst) {
        r.worst = nlp->best_f();
        r.argmax = nlp->best_x();
      }
      return std::pair<double, bool>{nlp->best_f(), conv};
    };
    for (const Sample& s : best) run_from(s.y);
    // Restart from the best point until a restart from it converges without moving the value
    // (the two runs agree); a start stopped at the iteration limit is not a maximum.
    const auto agree = [](double a, double b) { return std::abs(a - b) <= 1e-6 + 1e-3 * std::abs(a); };
    for (int k = 0; k < p.restarts && !r.agreed && !r.argmax.empty(); ++k) {
      const double before = r.worst;
      const auto [again, conv] = run_from(r.argmax);
      r.agreed = conv && agree(before, again);
    }
  }
  std::string st;
  for (const auto& [k, v] : statuses) st += fmt::format("{}{}× {}", st.empty() ? "" : ", ", v, k);
  r.message = fmt::format("{} samples, {} Ipopt runs ({}); {}", r.samples, r.ipopt_runs, st.empty() ? "none" : st,
                          r.ipopt_runs == 0 ? "no local maximisation"
                          : r.agreed
                              ? "the maximum is confirmed by a restart from it (two runs agree)"
                              : fmt::format("NOT CONFIRMED: no two runs agreed on the maximum ({} of {} runs stopped "
                                            "unconverged): the true maximum may be closer to 0 than reported",
                                            r.ipopt_unconverged, r.ipopt_runs));
  if (r.ipopt_runs > 0 && r.ipopt_failures == r.ipopt_runs) {
    r.status = DirectStatus::kNumericalFailure;
    r.message = "every Ipopt start failed: " + r.message;
    return r;
  }
  r.status = r.worst > p.tolerance ? DirectStatus::kViolated : DirectStatus::kHolds;
  return r;
}

}  // namespace quadcert::proofs
