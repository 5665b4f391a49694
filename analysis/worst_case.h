// Worst-case disturbance search (ANALYSIS.md §C, issue 5): inside the Assumption-1 class of
// analysis/disturbance_class.h, find the disturbance that maximises (or, for margins, minimises)
// an objective of analysis/worst_case_objective.h.
//
// Method: Ipopt (limited-memory Hessian, MUMPS) on the RK4-discretised objective with its exact
// gradient from the discrete adjoint (analysis/adjoint.h); multi-start from the best of a screen of
// random, bang-bang-at-the-rate-limit and structured members of the class (ramps, triangle and
// trapezoid waves, sinusoids) plus the best member of a derivative-free global stage
// (analysis/worst_case_global.h); starts run in parallel by forked worker processes (MUMPS is not
// thread-safe); the result is independent of the number of workers.
// The winner is re-simulated with the error-controlled integrator (Dormand–Prince 5(4), tight
// tolerance) and its objective confirmed; a random search with the same number of simulations
// over the same class is the baseline.
//
// The pieces, one concept per file (issue 10): analysis/class_samples.h (screen and random
// members of the class), analysis/worst_case_slp.h and analysis/worst_case_nlp.h (the two local
// methods, each one start → StartResult of analysis/worst_case_start.h), analysis/ipopt_options.h
// (user Ipopt options as input), common/process_pool.h + common/wire.h (the forked workers).
// This file holds the top-level search that strings them together.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <utility>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "analysis/adjoint.h"
#include "analysis/class_samples.h"
#include "analysis/ipopt_options.h"
#include "common/process_pool.h"
#include "analysis/worst_case_nlp.h"
#include "analysis/worst_case_slp.h"
#include "analysis/worst_case_global.h"
#include "analysis/worst_case_start.h"
#include "analysis/class_from_file.h"
#include "analysis/disturbance_class.h"
#include "analysis/worst_case_objective.h"
#include "analysis/worst_case_params.h"
#include "controllers/simulation.h"

namespace quadcert::analysis {

/// The best objective value found in one family of disturbances (what the user reads to see where
/// the worst case lives).
struct FamilyBest {
  std::string family;   ///< bang_bang, random_walk, ramp, triangle, trapezoid, sine (screen); local_search; random_search
  long members = 0;     ///< members simulated
  double best = std::nan("");  ///< best E among them, in the search's sense (NaN: none usable)
  long best_sample = -1;       ///< its screen index (local_search: the winning start; random_search: −1)
};

struct WorstCaseResult {
  bool ok = false;             ///< false: no start produced a result (see message)
  /// The class searched (derived from the file where not given) and where each field came from.
  DisturbanceClassParams disturbance_class;
  ClassSources class_source;
  /// With inertia_rel > 0: the plant's inertia of the winner, kg·m², its factor J_p / J, and per
  /// axis whether it lies on a bound of the box (|θ_j| ≥ 1 − 1e-9).
  Vec3d worst_inertia = Vec3d::Zero(), worst_inertia_factor = Vec3d::Ones();
  std::array<bool, 3> inertia_at_bound{false, false, false};
  /// With attitude_box > 0: the winner's initial attitude x1(t0), rad, and which axes sit on a bound.
  Vec3d worst_initial_attitude = Vec3d::Zero();
  std::array<bool, 3> attitude_at_bound{false, false, false};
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
  long global_simulations = 0; ///< of which the global stage
  long gradients = 0;          ///< adjoint sweeps, all starts
  double sim_seconds = 0, grad_seconds = 0;  ///< summed over starts
  std::vector<double> progress;  ///< the winner's Σ per iteration
  std::vector<StartResult> starts;
  /// Best value per family, screen families first, then local_search and random_search.
  std::vector<FamilyBest> families;
  /// "local optimum" unless two independent strategies agree: the local search (from the screen)
  /// and random search tie within kRandomSearchTie — then "two strategies agree". Even then the
  /// value is a lower bound of the supremum over the class (nothing here is proved).
  std::string optimality;
  bool strategies_agree = false;
  /// WorstCaseParams::threshold: the value compared and whether it is exceeded.
  double threshold_value = std::nan("");
  bool threshold_exceeded = false;
  /// The parameter file's own disturbance (loop.disturbance, replaced by the class members in the
  /// search) over the horizon: its bound and rate (model::Disturbance::magnitude_bound /
  /// rate_bound) and whether it has steps (which break Assumption 1).
  Vec3d file_bound = Vec3d::Zero(), file_rate = Vec3d::Zero();
  int file_jumps = 0;
  /// Warnings for the user (torque authority, a class that does not cover the file's disturbance).
  std::vector<std::string> warnings;
  double random_search_best = 0;   ///< best E found by random search (NaN: not run)
  long random_search_simulations = 0;
  Eigen::VectorXd random_search_z;
  double grid_h = 0;
  long grid_steps = 0;
  bool breaks_assumption1 = false;
  double wall_s = 0, ipopt_wall_s = 0, random_wall_s = 0;
  controllers::SimulationResult resim;  ///< the confirmation run (records on the RK4 grid)
};

/// The optimiser's E against random search's best R (sense s = ±1): rel = s·(E − R)/|R|;
/// "tie" when |rel| < kRandomSearchTie, else "win" (rel > 0) or "loss"; "" when R is not finite
/// or zero. The JSON (`ipopt_vs_random_search`) and the HTML report use this one rule.
inline constexpr double kRandomSearchTie = 0.01;
std::string random_search_verdict(double objective, double random_best, double sense);

/// Torque authority of the class (issue 15): per axis j with J_j·D_j ≥ ū_j, a sentence saying
/// that a constant member of the class already needs all the torque there is (|u_j| ≤ ū_j can
/// then not cancel it: the S.authority condition of the certificate fails for this class).
std::vector<std::string> authority_warnings(const DisturbanceClassParams& cls, const Vec3d& J, const Vec3d& u_max);

/// Progress lines for stderr (may be empty).
using ProgressFn = std::function<void(const std::string&)>;

/// Runs the search for `loop` (its disturbance is replaced by members of the class). Throws
/// InputError for bad parameters; numerical trouble is reported in the result (ok = false).
WorstCaseResult worst_case(const controllers::ClosedLoopParams& loop, const WorstCaseParams& p,
                           const ProgressFn& progress = {});

/// The objective E of recorded signals (the same aggregation as the discretised objective).
double objective_of_records(const ObjectiveParams& obj, const Vec3d& u_max,
                            const std::vector<controllers::Record>& records);

}  // namespace quadcert::analysis
