// The settings of the worst-case disturbance search (analysis/worst_case.h): the `worst_case:`
// section of a parameter file (configs/worst_case_section.h reads it). Data only, so that the config
// layer can carry them.
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>

#include "analysis/class_from_file_params.h"
#include "analysis/disturbance_class_params.h"
#include "analysis/ipopt_options_params.h"
#include "analysis/worst_case_objective_params.h"
#include "common/errors.h"
#include "model/integrator_params.h"

namespace quadcert::analysis {

struct WorstCaseParams {
  /// The disturbance class searched (with class_from_file: the fields given explicitly).
  DisturbanceClassParams disturbance_class;
  /// Derive the fields of disturbance_class that class_given does not name from the loop's own
  /// disturbance over the horizon (analysis/class_from_file.h: its bound, rate and steps). The
  /// parameter-file loader sets it (the class follows the file, issue 15); false: the class is
  /// disturbance_class exactly as given.
  bool class_from_file = false;
  /// With class_from_file: which fields of disturbance_class were given, and by which key
  /// ("worst_case.class.D", "--knots", ...); "" = not given.
  ClassSources class_given;
  /// ρ: the joint worst case over uncertain inertia (issue 15) — the PLANT's inertia is a decision
  /// variable J_p,j ∈ [J_j(1 − ρ), J_j(1 + ρ)] per axis beside the disturbance (the controller and
  /// observer keep the file's J); sampled in the screen and random search, a box in the LP/NLP,
  /// differentiated by the adjoint. 0: the nominal plant only. In [0, 0.9]. worst_case.inertia.rel.
  double inertia_rel = 0.0;
  /// a: the initial attitude joins the search, x1(t0) ∈ x1_file(t0) ± a per axis, rad (0: the
  /// file's). In [0, 1]; refused with the command filter on. worst_case.initial_attitude.box.
  double attitude_box = 0.0;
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
  /// Also screen the structured members of the class (analysis/class_samples.h: ramps, triangle
  /// and trapezoid waves at the rate limit, sinusoids with A·ω = ϑ, all 8 sign patterns; 416
  /// simulations), so that the starts come from the best of a larger, diverse screen (issue 15).
  bool structured = true;
  /// The cheap global stage (analysis/worst_case_global.h): Nelder–Mead over the 3-parameter
  /// trapezoid family with the sign pattern of the best structured member, at most this many
  /// simulations; its best member becomes one more start (kind "global_stage"). 0: none. Needs the
  /// structured screen. Its simulations count in `simulations` (the random-search budget).
  int global_evals = 80;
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
  IpoptOptions ipopt_options;
  /// CI gate: the run fails (WorstCaseResult::threshold_exceeded; `quadcert worst-case` exits 1)
  /// when the worst case found is worse than this, in the search's sense (above it for maximised
  /// objectives, below it for min_saturation_margin); the worse of the RK4 and the dopri5 value
  /// counts. NaN: no gate. Unit of the objective.
  double threshold = std::nan("");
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

}  // namespace quadcert::analysis
