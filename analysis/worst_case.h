// Worst-case disturbance search (ANALYSIS.md §C, issue 5): inside the Assumption-1 class of
// analysis/disturbance_class.h, find the disturbance that maximises (or, for margins, minimises)
// an objective of analysis/worst_case_objective.h.
//
// Method: Ipopt (limited-memory Hessian, MUMPS) on the RK4-discretised objective with its exact
// gradient from the discrete adjoint (analysis/adjoint.h); multi-start from random feasible and
// bang-bang-at-the-rate-limit members of the class, starts run in parallel by forked worker
// processes (MUMPS is not thread-safe); the result is independent of the number of workers.
// The winner is re-simulated with the error-controlled integrator (Dormand–Prince 5(4), tight
// tolerance) and its objective confirmed; a random search with the same number of simulations
// over the same class is the baseline.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <utility>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "analysis/adjoint.h"
#include "analysis/disturbance_class.h"
#include "analysis/worst_case_objective.h"
#include "controllers/simulation.h"

namespace quadcert::analysis {

struct WorstCaseParams {
  /// The disturbance class searched.
  DisturbanceClassParams disturbance_class;
  /// What is maximised (minimised for min_saturation_margin).
  ObjectiveParams objective;
  /// Start of the horizon, s.
  double t0 = 0.0;
  /// Horizon T, s.
  double horizon = 10.0;
  /// Largest RK4 step of the discretised simulation inside the optimiser, s (the step used is
  /// the largest h ≤ dt that divides the knot spacing).
  double dt = 1e-3;
  /// Number of Ipopt starts.
  int starts = 4;
  /// Screening: this many members of the class (even indices bang-bang, odd indices random
  /// walks) are simulated first, and Ipopt starts from the `starts` best of them (0: no
  /// screening; start s is then sample s itself). The screening simulations count in
  /// `simulations`, so the random-search baseline gets the same budget.
  int screen = 32;
  /// Worker processes running starts (and random-search samples) in parallel; ≥ 1.
  int jobs = 1;
  /// Seed of every random choice (starts, random search).
  std::uint64_t seed = 1;
  /// How each start climbs (see worst_case.cc):
  ///  - kSlp (default): sequential linear programming — at z, Ipopt solves the LP
  ///    max ∇Σ(z)ᵀ y over the class (exactly, no simulation), then a backtracking step
  ///    z ← z + α (y − z), α ∈ {1, ½, ¼, ⅛}, accepted when Σ grows (Frank–Wolfe). Its iterates
  ///    jump to vertices of the class (bang-bang at the rate limit), where worst cases of a
  ///    nearly linear loop lie.
  ///  - kNlp: Ipopt on the whole NLP (L-BFGS Hessian), one simulation per Ipopt iteration; its
  ///    interior-point iterates approach those vertices only as the barrier parameter shrinks.
  enum class Method { kSlp, kNlp };
  Method method = Method::kSlp;
  /// Ipopt max_iter per start (kNlp), or SLP iterations per start (kSlp).
  int max_iter = 60;
  /// Ipopt tol (on the scaled problem: the objective is scaled to ≈ 1 at the start point).
  double tol = 1e-6;
  /// Extra Ipopt options, name → value text. validate() checks each against Ipopt's own option
  /// registry (known name, the registered type, range or list of settings; see
  /// validate_ipopt_options()). Each is applied, with the type Ipopt registered for it, after the
  /// built-in options of EVERY Ipopt solve of the search: the whole NLP of a start (kNlp) and each
  /// LP over the class (kSlp).
  std::vector<std::pair<std::string, std::string>> ipopt_options;
  /// Random-search samples (0: as many as the simulations Ipopt used; −1: no random search).
  long random_samples = 0;
  /// Relative and absolute tolerance of the confirmation |E_true − E_rk4| ≤ rtol·|E_rk4| + atol
  /// (E_true: dopri5 re-simulation of the winner; E_rk4: the optimiser's value). The result is
  /// `confirmed` only when this holds AND at least one start succeeded (Ipopt Solve_Succeeded /
  /// Solved_To_Acceptable_Level, or SLP_CONVERGED); otherwise it is inconclusive.
  double confirm_rtol = 1e-3;
  double confirm_atol = 1e-9;
  /// The error-controlled integrator of the confirmation run (kind must be dopri5).
  model::IntegratorParams resim{model::IntegratorKind::kDopri5, 1e-10, 1e-12, 1e-5, 0.01, 20'000'000};

  Problems validate(std::string_view prefix = "worst_case") const;
};

/// One Ipopt start.
struct StartResult {
  int index = 0;
  std::string kind;        ///< "bang_bang" or "random_walk"
  long sample = 0;         ///< index of the class sample it started from
  bool ok = false;         ///< usable: a feasible point with a finite objective came back
  bool succeeded = false;  ///< Ipopt Solve_Succeeded / Solved_To_Acceptable_Level (kNlp), SLP_CONVERGED (kSlp)
  std::string status;      ///< raw: Ipopt's ApplicationReturnStatus name (kNlp), SLP_* (kSlp), or why it failed
  std::string status_message;  ///< the same as a sentence
  int iterations = 0;
  long simulations = 0;    ///< forward RK4 runs
  long gradients = 0;      ///< adjoint sweeps
  double start_exact = 0;  ///< E at the start point
  double exact = 0;        ///< E at the final point (RK4 grid)
  double smooth = 0;       ///< Σ at the final point
  double sim_seconds = 0;  ///< time in forward runs
  double grad_seconds = 0; ///< time in adjoint sweeps
  double wall_s = 0;
  Eigen::VectorXd z;       ///< the final point (feasible)
  std::vector<double> progress;  ///< Σ per Ipopt iteration (objective units)
  double target_time = std::nan("");  ///< PeakMethod::kTarget: the start's peak time t_{k*}, s (NaN: softmax)
  int target_channel = -1;      ///< and its channel j* (−1: softmax)
};

struct WorstCaseResult {
  bool ok = false;             ///< false: no start produced a result (see message)
  bool confirmed = false;      ///< resim_agrees && any_succeeded (else: inconclusive)
  bool resim_agrees = false;   ///< the dopri5 re-simulation agrees with E within confirm_rtol/atol
  bool any_succeeded = false;  ///< at least one start succeeded (StartResult::succeeded)
  std::string inconclusive_reason;  ///< why not confirmed ("" when confirmed)
  std::string message;
  ObjectiveKind kind = ObjectiveKind::kPeakError;
  double objective = 0;        ///< E of the winner on the RK4 grid
  double objective_smooth = 0; ///< Σ of the winner
  double objective_true = 0;   ///< E of the winner re-simulated with dopri5
  double start_objective = 0;  ///< E at the winner's start point
  Eigen::VectorXd z;           ///< the winner
  int winner = -1;             ///< its start index
  std::string ipopt_status;    ///< the winner's (raw)
  std::string ipopt_status_message;  ///< the winner's, as a sentence
  int iterations = 0;          ///< the winner's
  int iterations_total = 0;    ///< all starts
  long simulations = 0;        ///< forward RK4 runs: screening + all starts
  long screen_simulations = 0; ///< of which screening
  long gradients = 0;          ///< adjoint sweeps, all starts
  double sim_seconds = 0, grad_seconds = 0;  ///< summed over starts
  std::vector<double> progress;  ///< the winner's Σ per iteration
  std::vector<StartResult> starts;
  double random_search_best = 0;   ///< best E found by random search (NaN: not run)
  long random_search_simulations = 0;
  Eigen::VectorXd random_search_z;
  double grid_h = 0;
  long grid_steps = 0;
  bool breaks_assumption1 = false;
  double wall_s = 0, ipopt_wall_s = 0, random_wall_s = 0;
  controllers::SimulationResult resim;  ///< the confirmation run (records on the RK4 grid)
};

/// Ipopt's ApplicationReturnStatus (IpReturnCodes_inc.h) by its enum name, e.g. "Solve_Succeeded".
std::string ipopt_status_name(int status);
/// The same as a sentence, saying what it means for the worst case found.
std::string ipopt_status_message(int status);
/// True for Solve_Succeeded and Solved_To_Acceptable_Level.
bool ipopt_status_succeeded(int status);

/// Checks user Ipopt options as user input, before any run, against the registry of an
/// Ipopt::IpoptApplication created without console output (nothing is printed): the name must be
/// a registered option, the value must have its registered type (integer / number / string) and
/// lie in its registered range or list, and the Set*Value call on that application must accept
/// it. Refused as well: the options of Ipopt's "Output" category (quadcert suppresses Ipopt's
/// console, and `output_file` would write outside the atomic output directory), max_iter and tol
/// (worst_case.max_iter / worst_case.tol set them), linear_solver other than mumps (the only one
/// in Debian's Ipopt), hessian_approximation other than limited-memory (no exact Hessian of the
/// NLP is provided). Each problem is named `<prefix>.ipopt.<name>` with the value and the rule.
Problems validate_ipopt_options(const std::vector<std::pair<std::string, std::string>>& options,
                                std::string_view prefix = "worst_case");

/// The optimiser's E against random search's best R (sense s = ±1): rel = s·(E − R)/|R|;
/// "tie" when |rel| < kRandomSearchTie, else "win" (rel > 0) or "loss"; "" when R is not finite
/// or zero. The JSON (`ipopt_vs_random_search`) and the HTML report use this one rule.
inline constexpr double kRandomSearchTie = 0.01;
std::string random_search_verdict(double objective, double random_best, double sense);

/// Progress lines for stderr (may be empty).
using ProgressFn = std::function<void(const std::string&)>;

/// Runs the search for `loop` (its disturbance is replaced by members of the class). Throws
/// InputError for bad parameters; numerical trouble is reported in the result (ok = false).
WorstCaseResult worst_case(const controllers::ClosedLoopParams& loop, const WorstCaseParams& p,
                           const ProgressFn& progress = {});

/// The objective E of recorded signals (the same aggregation as the discretised objective).
double objective_of_records(const ObjectiveParams& obj, const Vec3d& u_max,
                            const std::vector<controllers::Record>& records);

/// One Ipopt start from z0 (exposed for tests). `index` only labels the result.
StartResult run_ipopt_start(Rk4Adjoint& adj, const Eigen::VectorXd& z0, int max_iter, double tol, int index,
                            std::string kind,
                            const std::vector<std::pair<std::string, std::string>>& ipopt_options = {});

/// Runs task(0..n−1) and returns the results in index order. With jobs > 1 the tasks run in
/// min(jobs, n) forked worker processes (worker w takes w, w + jobs, …): Ipopt 3.11's MUMPS (Debian
/// 12) is not thread-safe, processes are. Each result depends only on its index, so the output does
/// not depend on `jobs`. A task that throws, or a worker that dies, makes it throw NumericalError
/// naming the task. Call it while no other thread of the process runs (fork()).
std::vector<std::string> process_map(int n, int jobs, const std::function<std::string(int)>& task);

/// One SLP start from z0 (WorstCaseParams::Method::kSlp; exposed for tests).
StartResult run_slp_start(Rk4Adjoint& adj, const Eigen::VectorXd& z0, int max_iter, double tol, int index,
                          std::string kind, const std::vector<std::pair<std::string, std::string>>& ipopt_options = {});

/// max_y cᵀy over the class (|c_{j,i}| ≤ D_j, |c_{j,i+1} − c_{j,i}| ≤ ϑ_j Δt, |H| ≤ H̄), solved by
/// Ipopt as an LP (the user's ipopt_options applied after the built-in LP options). Returns false
/// when Ipopt does not report success.
/// `status`: Ipopt's ApplicationReturnStatus name (or ZERO_GRADIENT / NONFINITE_GRADIENT /
/// Invalid_Option); `message` (optional): the same as a sentence.
bool class_lp(const DisturbanceClass& cls, const Eigen::VectorXd& c, Eigen::VectorXd& y, std::string& status,
              const std::vector<std::pair<std::string, std::string>>& ipopt_options = {}, std::string* message = nullptr);

/// Makes z feasible: knots clamped into [−D, D] and, channel by channel from the first knot,
/// into [c_{i−1} − ϑΔt, c_{i−1} + ϑΔt]; step heights clamped. Identity on feasible points.
Eigen::VectorXd repair(const DisturbanceClass& cls, Eigen::VectorXd z);

}  // namespace quadcert::analysis
