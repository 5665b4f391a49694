#include "analysis/worst_case.h"

#include <IpIpoptApplication.hpp>
#include <IpRegOptions.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cerrno>
#include <limits>
#include <stdexcept>

#include "model/validate.h"

namespace quadcert::analysis {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// SplitMix64: independent, reproducible seeds for start s / sample i of stream `stream`.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream, std::uint64_t i) {
  std::uint64_t x = seed * 0x9E3779B97F4A7C15ULL ^ (stream + 0x632BE59BD9B4E019ULL) ^ (i * 0xD1B54A32D192ED03ULL);
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// The member of the class that start / sample i begins from: even i bang-bang, odd i random walk.
Eigen::VectorXd class_sample(const DisturbanceClass& cls, std::uint64_t seed, std::uint64_t stream, std::uint64_t i) {
  std::mt19937_64 rng(mix_seed(seed, stream, i));
  return i % 2 == 0 ? cls.bang_bang(rng) : cls.random_walk(rng);
}
constexpr std::uint64_t kStartStream = 1, kRandomStream = 2;

// An Ipopt application that prints nothing: no console journal at all (print_level only takes
// effect in Initialize(), while OptionsList reports a rejected Set*Value — "Tried to set Option:
// ..." — through the application's journalist at once, on stdout).
Ipopt::SmartPtr<Ipopt::IpoptApplication> quiet_app() {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(/*create_console_out=*/false);
  app->Options()->SetIntegerValue("print_level", 0);
  return app;
}

// Parses the whole text as an integer / a finite number.
bool parse_int(const std::string& v, long& out) {
  if (v.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtol(v.c_str(), &end, 10);
  return *end == '\0' && errno == 0 && out >= std::numeric_limits<int>::min() && out <= std::numeric_limits<int>::max();
}
bool parse_number(const std::string& v, double& out) {
  if (v.empty()) return false;
  char* end = nullptr;
  out = std::strtod(v.c_str(), &end);
  return *end == '\0' && std::isfinite(out);
}

std::string bound_text(const Ipopt::RegisteredOption& o) {
  const bool num = o.Type() == Ipopt::OT_Number;
  std::string lo = "-inf", hi = "+inf", l = "[", r = "]";
  if (o.HasLower()) {
    lo = num ? format_value(o.LowerNumber()) : std::to_string(o.LowerInteger());
    if (num && o.LowerStrict()) l = "(";
  } else {
    l = "(";
  }
  if (o.HasUpper()) {
    hi = num ? format_value(o.UpperNumber()) : std::to_string(o.UpperInteger());
    if (num && o.UpperStrict()) r = ")";
  } else {
    r = ")";
  }
  return l + lo + ", " + hi + r;
}

// Checks one user option against the registry of `app` and sets it there (with its registered
// type). Returns "" or the rule it breaks.
std::string set_user_option(Ipopt::IpoptApplication& app, const std::string& name, const std::string& value) {
  const Ipopt::SmartPtr<const Ipopt::RegisteredOption> o = app.RegOptions()->GetOption(name);
  if (!Ipopt::IsValid(o)) return "is not an Ipopt option (Ipopt 3.11 has no option of this name)";
  if (o->RegisteringCategory() == "Output" || name == "sb")
    return "is an Ipopt output option: quadcert suppresses Ipopt's output (nothing on stdout), so it cannot be honoured";
  if (name == "max_iter" || name == "tol")
    return "is set by worst_case." + name + " (per start: Ipopt iterations for method nlp, SLP iterations for slp); set that instead";
  if (name == "linear_solver" && value != "mumps") return "must be mumps (the only linear solver in Debian's Ipopt build)";
  if (name == "hessian_approximation" && value != "limited-memory")
    return "must be limited-memory (the worst-case NLP provides no exact Hessian)";
  switch (o->Type()) {
    case Ipopt::OT_Integer: {
      long v = 0;
      if (!parse_int(value, v)) return "must be an integer (Ipopt registers it as an integer option)";
      if (!o->IsValidIntegerSetting(static_cast<Ipopt::Index>(v))) return "must be an integer in " + bound_text(*o);
      if (!app.Options()->SetIntegerValue(name, static_cast<Ipopt::Index>(v))) return "was rejected by Ipopt's SetIntegerValue";
      return "";
    }
    case Ipopt::OT_Number: {
      double v = 0;
      if (!parse_number(value, v)) return "must be a finite number (Ipopt registers it as a numeric option)";
      if (!o->IsValidNumberSetting(v)) return "must be a number in " + bound_text(*o);
      if (!app.Options()->SetNumericValue(name, v)) return "was rejected by Ipopt's SetNumericValue";
      return "";
    }
    case Ipopt::OT_String: {
      if (!o->IsValidStringSetting(value)) {
        std::string list;
        for (const auto& e : o->GetValidStrings()) list += (list.empty() ? "" : ", ") + e.value_;
        return "must be one of: " + list;
      }
      if (!app.Options()->SetStringValue(name, value)) return "was rejected by Ipopt's SetStringValue";
      return "";
    }
    default: return "has a type Ipopt does not document";
  }
}

// Applies the user's options after the built-in ones; returns " name=value (rule)" per rejection
// (validate() has refused them already: this is the belt to its braces).
std::string apply_user_options(Ipopt::IpoptApplication& app, const std::vector<std::pair<std::string, std::string>>& opts) {
  std::string bad;
  for (const auto& [k, v] : opts)
    if (const std::string rule = set_user_option(app, k, v); !rule.empty()) bad += " " + k + "=" + v + " (" + rule + ")";
  return bad;
}

// The NLP Ipopt solves for one start:
//
//   minimise_z   f(z) = −s · Σ(z)                 (s = objective_sense: +1 maximise, −1 minimise)
//   subject to   −D_j  ≤ c_{j,i} ≤ D_j            i = 0..N−1, j ∈ {p, q, r}   (|d_j| ≤ D_j)
//                −ϑ_j Δt ≤ c_{j,i+1} − c_{j,i} ≤ ϑ_j Δt   i = 0..N−2           (|ḋ_j| ≤ ϑ_j)
//                −H̄_j ≤ H_{s,j} ≤ H̄_j            s = 0..S−1                    (steps, if any)
//
// where Σ(z) is the smoothed objective of the RK4-discretised closed loop driven by the
// piecewise-linear disturbance with knots c and steps H (analysis/adjoint.h). ∇f comes from the
// discrete adjoint; the constraints are linear with constant Jacobian; the Hessian of the
// Lagrangian is approximated by L-BFGS (limited-memory).
// The part of every Ipopt problem over the disturbance class that only the class decides: the
// variables (knots, step heights) with their bounds |c| ≤ D, and the rate rows
// −ϑΔt ≤ c_{j,i+1} − c_{j,i} ≤ ϑΔt — linear, with the constant Jacobian (+1, −1) per row.
class ClassTnlp : public Ipopt::TNLP {
 public:
  explicit ClassTnlp(const DisturbanceClass& cls) : cls_(cls) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = cls_.size();
    m = cls_.num_constraints();
    nnz_jac_g = 2 * m;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    const Eigen::VectorXd lo = cls_.lower(), hi = cls_.upper();
    for (Ipopt::Index i = 0; i < n; ++i) {
      x_l[i] = lo[i];
      x_u[i] = hi[i];
    }
    for (Ipopt::Index r = 0; r < m; ++r) {
      g_l[r] = -cls_.constraint_bound(r);
      g_u[r] = cls_.constraint_bound(r);
    }
    return true;
  }

  bool get_constraints_linearity(Ipopt::Index m, LinearityType* const_types) override {
    for (Ipopt::Index r = 0; r < m; ++r) const_types[r] = LINEAR;
    return true;
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    const Eigen::VectorXd c = cls_.constraints(Eigen::Map<const Eigen::VectorXd>(x, n));
    for (Ipopt::Index r = 0; r < m; ++r) g[r] = c[r];
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index m, Ipopt::Index, Ipopt::Index* iRow,
                  Ipopt::Index* jCol, Ipopt::Number* values) override {
    const int N = cls_.knots();
    if (values == nullptr) {
      for (Ipopt::Index r = 0; r < m; ++r) {
        const int j = r / (N - 1), i = r % (N - 1);
        iRow[2 * r] = r;
        jCol[2 * r] = cls_.knot_index(j, i + 1);
        iRow[2 * r + 1] = r;
        jCol[2 * r + 1] = cls_.knot_index(j, i);
      }
    } else {
      for (Ipopt::Index r = 0; r < m; ++r) {
        values[2 * r] = 1.0;
        values[2 * r + 1] = -1.0;
      }
    }
    return true;
  }

 protected:
  const DisturbanceClass& cls_;
};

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
    const auto t0 = Clock::now();
    const auto ev = adj_.evaluate(Eigen::Map<const Eigen::VectorXd>(x, n), true);
    out_.grad_seconds += seconds_since(t0);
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
    const auto t0 = Clock::now();
    auto ev = adj_.evaluate(Eigen::Map<const Eigen::VectorXd>(x, n), false);
    if (adj_.simulations() != before) {
      out_.sim_seconds += seconds_since(t0);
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

// ---- serialisation of results from the worker processes ------------------------------------
struct Writer {
  std::string buf;
  void raw(const void* p, std::size_t n) { buf.append(static_cast<const char*>(p), n); }
  void d(double v) { raw(&v, sizeof v); }
  void l(long v) { raw(&v, sizeof v); }
  void s(const std::string& v) { l(static_cast<long>(v.size())); buf += v; }
  void vec(const std::vector<double>& v) { l(static_cast<long>(v.size())); if (!v.empty()) raw(v.data(), v.size() * sizeof(double)); }
  void vec(const Eigen::VectorXd& v) { l(v.size()); if (v.size()) raw(v.data(), static_cast<std::size_t>(v.size()) * sizeof(double)); }
};
struct Reader {
  const std::string& b;
  std::size_t pos = 0;
  void raw(void* p, std::size_t n) {
    if (pos + n > b.size()) throw std::runtime_error("truncated result from a worker process");
    std::memcpy(p, b.data() + pos, n);
    pos += n;
  }
  double d() { double v; raw(&v, sizeof v); return v; }
  long l() { long v; raw(&v, sizeof v); return v; }
  std::string s() { const long n = l(); std::string v(static_cast<std::size_t>(n), '\0'); if (n) raw(v.data(), static_cast<std::size_t>(n)); return v; }
  std::vector<double> vec() { const long n = l(); std::vector<double> v(static_cast<std::size_t>(n)); if (n) raw(v.data(), v.size() * sizeof(double)); return v; }
  Eigen::VectorXd evec() { const auto v = vec(); return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())); }
};

std::string encode(const StartResult& r) {
  Writer w;
  w.l(r.index); w.s(r.kind); w.l(r.sample); w.l(r.ok ? 1 : 0); w.s(r.status); w.l(r.iterations); w.l(r.simulations);
  w.l(r.gradients); w.d(r.start_exact); w.d(r.exact); w.d(r.smooth); w.d(r.sim_seconds); w.d(r.grad_seconds);
  w.d(r.wall_s); w.vec(r.z); w.vec(r.progress); w.d(r.target_time); w.l(r.target_channel);
  w.l(r.succeeded ? 1 : 0); w.s(r.status_message);
  return w.buf;
}
StartResult decode_start(const std::string& b) {
  Reader rd{b};
  StartResult r;
  r.index = static_cast<int>(rd.l()); r.kind = rd.s(); r.sample = rd.l(); r.ok = rd.l() != 0; r.status = rd.s();
  r.iterations = static_cast<int>(rd.l()); r.simulations = rd.l(); r.gradients = rd.l(); r.start_exact = rd.d();
  r.exact = rd.d(); r.smooth = rd.d(); r.sim_seconds = rd.d(); r.grad_seconds = rd.d(); r.wall_s = rd.d();
  r.z = rd.evec(); r.progress = rd.vec(); r.target_time = rd.d(); r.target_channel = static_cast<int>(rd.l());
  r.succeeded = rd.l() != 0; r.status_message = rd.s();
  return r;
}

bool write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) { if (errno == EINTR) continue; return false; }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

}  // namespace

std::vector<std::string> process_map(int n, int jobs, const std::function<std::string(int)>& task) {
  std::vector<std::string> out(static_cast<std::size_t>(n));
  const int w = std::min(jobs, n);
  if (w <= 1) {
    for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = task(i);
    return out;
  }
  std::fflush(nullptr);
  std::vector<int> fds;
  std::vector<pid_t> pids;
  for (int k = 0; k < w; ++k) {
    int p[2];
    if (::pipe(p) != 0) throw NumericalError(std::string("pipe() failed: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) throw NumericalError(std::string("fork() failed: ") + std::strerror(errno));
    if (pid == 0) {
      ::close(p[0]);
      for (int i = k; i < n; i += w) {
        std::string r;
        char tag = 1;
        try {
          r = task(i);
        } catch (const std::exception& e) {
          tag = 0;
          r = e.what();
        }
        const std::uint64_t len = r.size();
        if (!write_all(p[1], &tag, 1) || !write_all(p[1], reinterpret_cast<const char*>(&len), sizeof len) ||
            !write_all(p[1], r.data(), r.size()))
          ::_exit(2);
      }
      ::close(p[1]);
      ::_exit(0);
    }
    ::close(p[1]);
    fds.push_back(p[0]);
    pids.push_back(pid);
  }
  std::string failure;
  for (int k = 0; k < w; ++k) {
    std::string data;
    char buf[65536];
    for (;;) {
      const ssize_t r = ::read(fds[static_cast<std::size_t>(k)], buf, sizeof buf);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) break;
      data.append(buf, static_cast<std::size_t>(r));
    }
    ::close(fds[static_cast<std::size_t>(k)]);
    int wstatus = 0;
    ::waitpid(pids[static_cast<std::size_t>(k)], &wstatus, 0);
    std::size_t pos = 0;
    for (int i = k; i < n; i += w) {
      std::uint64_t len = 0;
      if (pos + 1 + sizeof len > data.size()) {
        failure = "worker process " + std::to_string(k) + " died before finishing task " + std::to_string(i);
        break;
      }
      const char tag = data[pos];
      std::memcpy(&len, data.data() + pos + 1, sizeof len);
      pos += 1 + sizeof len;
      if (pos + len > data.size()) { failure = "truncated output from worker process " + std::to_string(k); break; }
      std::string r = data.substr(pos, len);
      pos += len;
      if (tag == 0) failure = "task " + std::to_string(i) + " failed: " + r;
      out[static_cast<std::size_t>(i)] = std::move(r);
    }
  }
  if (!failure.empty()) throw NumericalError(failure);
  return out;
}

std::string ipopt_status_name(int status) {
  using namespace Ipopt;
  switch (static_cast<ApplicationReturnStatus>(status)) {
    case Solve_Succeeded: return "Solve_Succeeded";
    case Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Diverging_Iterates: return "Diverging_Iterates";
    case User_Requested_Stop: return "User_Requested_Stop";
    case Feasible_Point_Found: return "Feasible_Point_Found";
    case Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Restoration_Failed: return "Restoration_Failed";
    case Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Invalid_Option: return "Invalid_Option";
    case Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Unrecoverable_Exception: return "Unrecoverable_Exception";
    case NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Insufficient_Memory: return "Insufficient_Memory";
    case Internal_Error: return "Internal_Error";
  }
  return "Unknown_Status_" + std::to_string(status);
}

std::string ipopt_status_message(int status) {
  using namespace Ipopt;
  switch (static_cast<ApplicationReturnStatus>(status)) {
    case Solve_Succeeded: return "Ipopt converged to a local optimum within its tolerance.";
    case Solved_To_Acceptable_Level:
      return "Ipopt stopped at a point that meets its relaxed (acceptable) tolerances, not the strict ones.";
    case Infeasible_Problem_Detected:
      return "Ipopt found the constraints locally infeasible (should not happen: the class is never empty); the point is not an optimum.";
    case Search_Direction_Becomes_Too_Small:
      return "Ipopt stopped because its search direction became too small to make progress; the point may not be an optimum.";
    case Diverging_Iterates: return "Ipopt's iterates diverged; the point is not an optimum.";
    case User_Requested_Stop: return "The search stopped Ipopt from its callback (e.g. on an interrupt); the point is not an optimum.";
    case Feasible_Point_Found: return "Ipopt found a feasible point only (square problem); the point is not an optimum.";
    case Maximum_Iterations_Exceeded:
      return "Ipopt reached its iteration limit (worst_case.max_iter) before converging; the point is not an optimum.";
    case Restoration_Failed: return "Ipopt's feasibility restoration phase failed; the point is not an optimum.";
    case Error_In_Step_Computation:
      return "Ipopt could not compute a step (singular or ill-conditioned KKT system); the point is not an optimum.";
    case Maximum_CpuTime_Exceeded:
      return "Ipopt reached its CPU-time limit (max_cpu_time) before converging; the point is not an optimum.";
    case Not_Enough_Degrees_Of_Freedom: return "Ipopt refused the problem: it has fewer degrees of freedom than constraints.";
    case Invalid_Problem_Definition: return "Ipopt refused the problem definition (bounds or structure).";
    case Invalid_Option: return "Ipopt refused an option setting.";
    case Invalid_Number_Detected:
      return "Ipopt stopped on a NaN or infinity in the objective or its gradient (the simulation failed there).";
    case Unrecoverable_Exception: return "Ipopt stopped on an unrecoverable internal exception.";
    case NonIpopt_Exception_Thrown: return "Ipopt stopped on an exception thrown by the evaluation code.";
    case Insufficient_Memory: return "Ipopt ran out of memory.";
    case Internal_Error: return "Ipopt stopped on an internal error.";
  }
  return "Ipopt returned an undocumented status " + std::to_string(status) + ".";
}

bool ipopt_status_succeeded(int status) {
  return status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
}

Problems validate_ipopt_options(const std::vector<std::pair<std::string, std::string>>& options, std::string_view prefix) {
  Problems out;
  if (options.empty()) return out;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = quiet_app();
  const std::string base = join_field(prefix, "ipopt");
  for (const auto& [k, v] : options)
    if (const std::string rule = set_user_option(*app, k, v); !rule.empty()) out.push_back({base + "." + k, v, rule});
  return out;
}

std::string random_search_verdict(double objective, double random_best, double sense) {
  if (!std::isfinite(objective) || !std::isfinite(random_best) || random_best == 0) return "";
  const double rel = sense * (objective - random_best) / std::abs(random_best);
  if (std::abs(rel) < kRandomSearchTie) return "tie";
  return rel > 0 ? "win" : "loss";
}

namespace {

template <typename... A>
std::string fmt_reason(const char* f, A... a) {
  char buf[320];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

// A better value in the search's sense (strict: ties keep the earlier, lower-index one).
bool better(double a, double b, double sense) { return sense * a > sense * b; }

}  // namespace

Problems WorstCaseParams::validate(std::string_view prefix) const {
  Problems out = disturbance_class.validate(join_field(prefix, "class"));
  const Problems more = objective.validate(prefix);
  out.insert(out.end(), more.begin(), more.end());
  check_range(out, join_field(prefix, "t0"), t0, 0.0, 1e6);
  check_range(out, join_field(prefix, "horizon"), horizon, 1e-3, 1e4);
  check_range(out, join_field(prefix, "dt"), dt, 1e-6, 1.0);
  if (screen < 0 || screen > 1000000) out.push_back({join_field(prefix, "screen"), std::to_string(screen), "must be in [0, 1000000]"});
  if (starts < 1 || starts > 10000) out.push_back({join_field(prefix, "starts"), std::to_string(starts), "must be in [1, 10000]"});
  if (jobs < 1 || jobs > 1024) out.push_back({join_field(prefix, "jobs"), std::to_string(jobs), "must be in [1, 1024]"});
  if (max_iter < 0 || max_iter > 100000) out.push_back({join_field(prefix, "max_iter"), std::to_string(max_iter), "must be in [0, 100000]"});
  check_range(out, join_field(prefix, "tol"), tol, 1e-14, 1.0);
  if (random_samples < -1) out.push_back({join_field(prefix, "random_samples"), std::to_string(random_samples), "must be >= -1"});
  check_range(out, join_field(prefix, "confirm_rtol"), confirm_rtol, 0.0, 1.0);
  check_range(out, join_field(prefix, "confirm_atol"), confirm_atol, 0.0, 1e6);
  const Problems ip = resim.validate(join_field(prefix, "resim"));
  out.insert(out.end(), ip.begin(), ip.end());
  if (resim.kind != model::IntegratorKind::kDopri5)
    out.push_back({join_field(prefix, "resim.kind"), std::string(model::to_string(resim.kind)),
                   "the confirmation run must use the error-controlled dopri5"});
  if (std::isfinite(horizon) && std::isfinite(dt) && dt > 0 && horizon / dt > 1e7)
    out.push_back({join_field(prefix, "dt"), format_value(dt), "horizon / dt must stay below 1e7 grid steps"});
  if (objective.after >= t0 + horizon)
    out.push_back({join_field(prefix, "after"), format_value(objective.after), "must lie before the end of the horizon"});
  const Problems opts = validate_ipopt_options(ipopt_options, prefix);
  out.insert(out.end(), opts.begin(), opts.end());
  return out;
}

Eigen::VectorXd repair(const DisturbanceClass& cls, Eigen::VectorXd z) {
  const auto& p = cls.params();
  for (int j = 0; j < 3; ++j) {
    const double D = p.bound[j], r = p.rate[j] * cls.knot_spacing();
    for (int i = 0; i < cls.knots(); ++i) {
      double& c = z[cls.knot_index(j, i)];
      c = std::clamp(c, -D, D);
      if (i > 0) {
        const double prev = z[cls.knot_index(j, i - 1)];
        c = std::clamp(c, std::max(-D, prev - r), std::min(D, prev + r));
      }
    }
    for (int s = 0; s < cls.num_steps(); ++s) {
      double& hgt = z[cls.step_index(s, j)];
      hgt = std::clamp(hgt, -p.step_height[j], p.step_height[j]);
    }
  }
  return z;
}

StartResult run_ipopt_start(Rk4Adjoint& adj, const Eigen::VectorXd& z0, int max_iter, double tol, int index,
                            std::string kind, const std::vector<std::pair<std::string, std::string>>& ipopt_options) {
  const auto wall0 = Clock::now();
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
    out.wall_s = seconds_since(wall0);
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
  const auto t_g = Clock::now();
  const auto ev0s = adj.evaluate(z0, true);
  out.grad_seconds += seconds_since(t_g);
  ++out.gradients;
  const double gmax = ev0s.gradient.size() ? ev0s.gradient.cwiseAbs().maxCoeff() : 0.0;
  const double obj_scale = gmax > 0 && std::isfinite(gmax) ? 1.0 / gmax : 1.0 / std::max(std::abs(ev0s.smooth), 1e-12);

  Ipopt::SmartPtr<WorstCaseNlp> nlp = new WorstCaseNlp(adj, z0, out);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = quiet_app();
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
  bad += apply_user_options(*app, ipopt_options);
  if (!bad.empty()) {
    out.status = "Invalid_Option";
    out.status_message = "Ipopt rejected option(s):" + bad;
    out.wall_s = seconds_since(wall0);
    return out;
  }
  if (const Ipopt::ApplicationReturnStatus init = app->Initialize(""); init != Ipopt::Solve_Succeeded) {
    out.status = ipopt_status_name(init);
    out.status_message = "Ipopt failed to initialise: " + ipopt_status_message(init);
    out.wall_s = seconds_since(wall0);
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
  out.wall_s = seconds_since(wall0);
  return out;
}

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
              const std::vector<std::pair<std::string, std::string>>& ipopt_options, std::string* message) {
  auto tell = [&](const std::string& m) { if (message) *message = m; };
  const double cmax = c.size() ? c.cwiseAbs().maxCoeff() : 0.0;
  if (!(cmax > 0) || !std::isfinite(cmax)) {  // a zero (or non-finite) gradient: nothing to climb
    status = cmax == 0 ? "ZERO_GRADIENT" : "NONFINITE_GRADIENT";
    tell(cmax == 0 ? "The gradient is zero: the objective does not depend on the disturbance here, nothing to climb."
                   : "The gradient is not finite.");
    return false;
  }
  Ipopt::SmartPtr<ClassLp> lp = new ClassLp(cls, c / cmax);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = quiet_app();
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
  bad += apply_user_options(*app, ipopt_options);  // the user's options apply to the LP solves too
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
                          std::string kind, const std::vector<std::pair<std::string, std::string>>& ipopt_options) {
  // Sequential linear programming (Frank–Wolfe with backtracking), for the sense s = ±1:
  //   at z_k: (peak objectives, PeakMethod::kTarget) aim Σ at the current peak (t*, j*, sign);
  //           g = s ∇Σ(z_k) by the adjoint; y = argmax_{y ∈ class} gᵀy (an LP, Ipopt);
  //           z_{k+1} = z_k + α (y − z_k) for the first α ∈ {1, ½, ¼, ⅛} with s Σ(z_{k+1}) > s Σ(z_k);
  //   stop when no α improves, when the gain is below tol·|Σ|, or after max_iter iterations.
  // With the target re-aimed at each iterate, E(z_{k+1}) ≥ Σ_target(z_{k+1}) > Σ_target(z_k) = E(z_k):
  // the true peak grows monotonically.
  const auto wall0 = Clock::now();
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
    const auto t0 = Clock::now();
    auto ev = adj.evaluate(z, grad);
    const double dt = seconds_since(t0);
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
    out.wall_s = seconds_since(wall0);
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
  out.wall_s = seconds_since(wall0);
  return out;
}

double objective_of_records(const ObjectiveParams& obj, const Vec3d& u_max, const std::vector<controllers::Record>& records) {
  std::vector<double> t;
  std::vector<Vec3d> r;
  t.reserve(records.size());
  r.reserve(records.size());
  for (const auto& rec : records) {
    t.push_back(rec.t);
    switch (obj.kind) {
      case ObjectiveKind::kPeakError:
      case ObjectiveKind::kIse: r.push_back(rec.x1 - rec.x1d); break;
      case ObjectiveKind::kPeakObserverError: r.push_back(rec.d - rec.dhat_obs); break;
      case ObjectiveKind::kTimeSaturated:
      case ObjectiveKind::kMinSaturationMargin: r.push_back(rec.u); break;
    }
  }
  return aggregate(obj, u_max, t, r, false).exact;
}

WorstCaseResult worst_case(const controllers::ClosedLoopParams& loop, const WorstCaseParams& p, const ProgressFn& progress) {
  throw_if_any(p.validate());
  const auto wall0 = Clock::now();
  auto say = [&](const std::string& s) { if (progress) progress(s); };
  WorstCaseResult res;
  res.kind = p.objective.kind;
  const double sense = objective_sense(p.objective.kind);
  const long m = steps_per_interval(p.horizon, p.disturbance_class.knots, p.dt);
  const double h = p.horizon / static_cast<double>(p.disturbance_class.knots - 1) / static_cast<double>(m);
  const DisturbanceClass cls(p.disturbance_class, p.t0, p.horizon, h);
  Rk4Adjoint adj(loop, cls, p.objective);  // validates the loop
  res.grid_h = h;
  res.grid_steps = adj.grid_steps();
  res.breaks_assumption1 = cls.breaks_assumption1();
  const std::string unit(objective_unit(p.objective.kind));

  // ---- screening: the best `starts` of `screen` class samples become the start points ----
  const auto ipopt0 = Clock::now();
  std::vector<long> start_samples;
  std::string first_screen_failure;
  if (p.screen > 0) {
    const int n = std::max(p.screen, p.starts);
    const int chunks = std::max(1, std::min(n, 4 * p.jobs));
    auto screen_task = [&](int c) {
      Writer w;
      Rk4Adjoint local(loop, cls, p.objective);
      for (long i = static_cast<long>(n) * c / chunks; i < static_cast<long>(n) * (c + 1) / chunks; ++i) {
        const auto ev = local.evaluate(class_sample(cls, p.seed, kStartStream, static_cast<std::uint64_t>(i)), false);
        w.l(i); w.l(ev.ok ? 1 : 0); w.d(ev.exact); w.s(ev.ok ? std::string() : ev.message);
      }
      return w.buf;
    };
    std::vector<std::pair<double, long>> ranked;  // (−sense·E, index): ascending = best first
    std::string screen_failure;
    for (const std::string& blob : process_map(chunks, p.jobs, screen_task)) {
      Reader rd{blob};
      while (rd.pos < blob.size()) {
        const long i = rd.l();
        const bool ok = rd.l() != 0;
        const double e = rd.d();
        const std::string why = rd.s();
        if (!(ok && std::isfinite(e)) && screen_failure.empty())
          screen_failure = "sample " + std::to_string(i) + ": " + (why.empty() ? "non-finite objective" : why);
        ++res.screen_simulations;
        if (ok && std::isfinite(e)) ranked.emplace_back(-sense * e, i);
      }
    }
    std::sort(ranked.begin(), ranked.end());
    for (std::size_t k = 0; k < ranked.size() && static_cast<int>(k) < p.starts; ++k) start_samples.push_back(ranked[k].second);
    if (ranked.empty()) first_screen_failure = screen_failure;
    char line[160];
    std::snprintf(line, sizeof line, "worst-case: screened %ld class samples, best %.6g %s", res.screen_simulations,
                  ranked.empty() ? std::nan("") : -sense * ranked.front().first, unit.c_str());
    say(line);
  } else {
    for (int s = 0; s < p.starts; ++s) start_samples.push_back(s);
  }
  const int n_starts = static_cast<int>(start_samples.size());
  auto start_task = [&](int s) {
    const long sample = start_samples[static_cast<std::size_t>(s)];
    // 1 % inside the class: an interior-point method starting on its bounds (bang-bang samples
    // sit on |d| = D and |ḋ| = ϑ) spends its first iterations being pushed off them
    const Eigen::VectorXd z0 = 0.99 * class_sample(cls, p.seed, kStartStream, static_cast<std::uint64_t>(sample));
    StartResult r = p.method == WorstCaseParams::Method::kSlp
                        ? run_slp_start(adj, z0, p.max_iter, p.tol, s, sample % 2 == 0 ? "bang_bang" : "random_walk",
                                        p.ipopt_options)
                        : run_ipopt_start(adj, z0, p.max_iter, p.tol, s, sample % 2 == 0 ? "bang_bang" : "random_walk",
                                          p.ipopt_options);
    r.sample = sample;
    char line[512];
    std::snprintf(line, sizeof line,
                  "worst-case: start %d (%s sample %ld): %s %.6g -> %.6g %s, %d iterations, %ld simulations, %ld gradients, %.1f s",
                  s, r.kind.c_str(), sample, std::string(to_string(p.objective.kind)).c_str(), r.start_exact, r.exact,
                  unit.c_str(), r.iterations, r.simulations, r.gradients, r.wall_s);
    say(std::string(line) + "; " + r.status + ": " + r.status_message);
    return encode(r);
  };
  for (const std::string& blob : process_map(n_starts, p.jobs, start_task)) res.starts.push_back(decode_start(blob));
  res.ipopt_wall_s = seconds_since(ipopt0);
  res.simulations = res.screen_simulations;
  for (const StartResult& s : res.starts) {
    res.simulations += s.simulations;
    res.gradients += s.gradients;
    res.iterations_total += s.iterations;
    res.sim_seconds += s.sim_seconds;
    res.grad_seconds += s.grad_seconds;
    if (s.ok && (res.winner < 0 || better(s.exact, res.starts[static_cast<std::size_t>(res.winner)].exact, sense)))
      res.winner = s.index;
    if (s.ok && s.succeeded) res.any_succeeded = true;
  }
  if (res.winner < 0) {
    res.ok = false;
    res.message = res.starts.empty() ? "no start point: every screened class sample failed to simulate (first: " +
                                           first_screen_failure + ")"
                                     : "no start produced a usable result (a feasible point with a finite objective):";
    for (const StartResult& s : res.starts)
      res.message += " [start " + std::to_string(s.index) + ": " + s.status + ": " + s.status_message + "]";
    res.wall_s = seconds_since(wall0);
    return res;
  }
  const StartResult& win = res.starts[static_cast<std::size_t>(res.winner)];
  res.ok = true;
  res.z = win.z;
  res.objective = win.exact;
  res.objective_smooth = win.smooth;
  res.start_objective = win.start_exact;
  res.ipopt_status = win.status;
  res.ipopt_status_message = win.status_message;
  res.iterations = win.iterations;
  res.progress = win.progress;

  // ---- confirmation with the error-controlled integrator, on the same grid ----
  {
    controllers::ClosedLoopParams l = loop;
    l.disturbance = cls.to_params(res.z);
    controllers::SimulationParams sp;
    sp.t0 = p.t0;
    sp.horizon = p.horizon;
    sp.output_dt = h;
    sp.integrator = p.resim;
    res.resim = controllers::simulate(l, sp);
    std::string why;
    if (!res.resim.ok) {
      res.resim_agrees = false;
      res.message = "re-simulation failed: " + res.resim.message;
      why = "the dopri5 re-simulation of the worst case failed (" + res.resim.message + ")";
    } else {
      res.objective_true = objective_of_records(p.objective, loop.plant.u_max, res.resim.records);
      const double diff = std::abs(res.objective_true - res.objective);
      const double allowed = p.confirm_rtol * std::abs(res.objective) + p.confirm_atol;
      res.resim_agrees = diff <= allowed;
      char line[320];
      std::snprintf(line, sizeof line, "re-simulated with dopri5: %.9g vs RK4 %.9g (|diff| %.2e, allowed %.2e = confirm_rtol %.3g x |E| + confirm_atol %.3g) — %s",
                    res.objective_true, res.objective, diff, allowed, p.confirm_rtol, p.confirm_atol,
                    res.resim_agrees ? "agrees" : "DISAGREES");
      res.message = line;
      if (!res.resim_agrees)
        why = fmt_reason("the dopri5 re-simulation (%.9g) disagrees with the optimiser's value (%.9g) by %.2e > %.2e", res.objective_true,
                         res.objective, diff, allowed);
    }
    if (!res.any_succeeded) {
      std::string st;
      for (const StartResult& s : res.starts) st += (st.empty() ? "" : ", ") + s.status;
      why += std::string(why.empty() ? "" : "; and ") + "no start succeeded (" + st +
             "): the worst case is the best point reached, not a local optimum, and may lie far below the true worst case";
    }
    res.confirmed = why.empty();
    res.inconclusive_reason = why;
    say(std::string("worst-case: ") + res.message + (res.confirmed ? " — confirmed" : " — INCONCLUSIVE: " + why));
  }

  // ---- random search with the same number of simulations, over the same class ----
  res.random_search_best = std::numeric_limits<double>::quiet_NaN();
  if (p.random_samples >= 0) {
    const auto rs0 = Clock::now();
    const long n = p.random_samples > 0 ? p.random_samples : res.simulations;
    const int chunks = std::max(1, std::min<int>(static_cast<int>(n), 8 * p.jobs));
    auto chunk_task = [&](int c) {
      const long a = n * c / chunks, b = n * (c + 1) / chunks;
      long best_i = -1, done = 0;
      double best = 0;
      Rk4Adjoint local(loop, cls, p.objective);
      for (long i = a; i < b; ++i) {
        const auto ev = local.evaluate(class_sample(cls, p.seed, kRandomStream, static_cast<std::uint64_t>(i)), false);
        ++done;
        if (ev.ok && (best_i < 0 || better(ev.exact, best, sense))) { best = ev.exact; best_i = i; }
      }
      Writer w;
      w.l(best_i); w.d(best); w.l(done);
      return w.buf;
    };
    long best_i = -1;
    double best = 0;
    for (const std::string& blob : process_map(chunks, p.jobs, chunk_task)) {
      Reader rd{blob};
      const long i = rd.l();
      const double v = rd.d();
      res.random_search_simulations += rd.l();
      if (i >= 0 && (best_i < 0 || better(v, best, sense))) { best = v; best_i = i; }
    }
    if (best_i >= 0) {
      res.random_search_best = best;
      res.random_search_z = class_sample(cls, p.seed, kRandomStream, static_cast<std::uint64_t>(best_i));
    }
    res.random_wall_s = seconds_since(rs0);
    char line[256];
    std::snprintf(line, sizeof line, "worst-case: random search, %ld simulations: best %.6g %s (Ipopt: %.6g %s), %.1f s",
                  res.random_search_simulations, res.random_search_best, unit.c_str(), res.objective, unit.c_str(),
                  res.random_wall_s);
    say(line);
  }
  res.wall_s = seconds_since(wall0);
  return res;
}

}  // namespace quadcert::analysis
