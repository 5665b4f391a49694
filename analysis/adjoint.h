// The discretised worst-case objective and its exact gradient by the discrete adjoint of
// fixed-step RK4 (ANALYSIS.md §C).
//
// Discretisation (the simulation inside the optimiser): the classical RK4 scheme on the grid
// t_k = t0 + k h, k = 0..K, h = Δt/m (the knots lie on the grid, so no step straddles a kink of d):
//   Y1 = x_k,            K1 = f(t_k,       Y1, d(t_k))
//   Y2 = x_k + h/2 K1,   K2 = f(t_k + h/2, Y2, d(t_k + h/2))
//   Y3 = x_k + h/2 K2,   K3 = f(t_k + h/2, Y3, d(t_k + h/2))
//   Y4 = x_k + h K3,     K4 = f(t_k + h,   Y4, d(t_k + h))
//   x_{k+1} = x_k + h/6 (K1 + 2 K2 + 2 K3 + K4)
// with f = controllers::closed_loop_rhs and d = Σ basis · z (DisturbanceClass). The objective
// Σ(r_0, …, r_K) (analysis/worst_case_objective.h) reads r_k = r(x_k, d(t_k)).
//
// Discrete adjoint (exact gradient of this discrete map, up to round-off): with a = ∂Σ/∂x_{k+1},
//   ā4 = h/6 a,               μ4 = ā4ᵀ ∂f/∂x(Y4)
//   ā3 = h/3 a + h μ4,        μ3 = ā3ᵀ ∂f/∂x(Y3)
//   ā2 = h/3 a + h/2 μ3,      μ2 = ā2ᵀ ∂f/∂x(Y2)
//   ā1 = h/6 a + h/2 μ2,      μ1 = ā1ᵀ ∂f/∂x(Y1)
//   ∂Σ/∂x_k = a + μ1 + μ2 + μ3 + μ4 + (∂Σ/∂r_k) ∂r_k/∂x_k
//   ∂Σ/∂z  += Σ_i ā_iᵀ ∂f/∂d(Y_i) ∂d(t_i)/∂z + (∂Σ/∂r_k) ∂r_k/∂d ∂d(t_k)/∂z
//   ∂Σ/∂J_p += Σ_i ā_iᵀ ∂f/∂J_p(Y_i)   (the plant's inertia, optional; only the ẋ2 rows depend on
//              it: analysis/plant_inertia_sensitivity.h; r does not depend on J_p, nor does x_0)
//   ∂Σ/∂ψ_j = a ∂Σ/∂x1_j(t0)   (the initial attitude, optional: the adjoint left at k = 0)
// The products ā_iᵀ ∂f/∂(x, d) and (∂Σ/∂r_k) ∂r_k/∂(x, d) are vector–Jacobian products of the
// same templated closed_loop_rhs the simulator runs, one per stage, by
//  - VjpMethod::kHand (chosen by the default kAuto for every law but ccfntsm): the hand-derived
//    adjoint of closed_loop_rhs, operation by operation (analysis/closed_loop_vjp.h) — the
//    cheapest: one gradient (forward run included) costs ≈ 2.2 simulations (docs/PERFORMANCE.md,
//    "Worst case"); the two AD methods below are its cross-checks;
//  - VjpMethod::kReverse (kAuto's fallback, ccfntsm): reverse-mode AD — a tape of one evaluation
//    of the RHS with the scalar rev::Var (analysis/reverse_ad.h), seeded with ā_i, swept backwards
//    once. Its cost does not grow with the number of state slots, but recording ~300 nodes per
//    stage makes one gradient ≈ 6–9 simulations;
//  - VjpMethod::kForward: forward-mode AD (Eigen's AutoDiffScalar; one direction per state slot the
//    loop uses — 18 for fdoacm — plus the 3 disturbance channels), the first method, kept as the
//    cross-check of both (tests/analysis/adjoint_test.cc).
// All three differentiate the code, not the equations: non-smooth terms take the derivative of the
// branch taken (docs/worst_case.md: sat → 0/1, sign → 0, |·|^α and √|·| at 0 → 0).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/disturbance_class.h"
#include "analysis/reverse_ad.h"
#include "analysis/worst_case_objective.h"
#include "controllers/closed_loop.h"

namespace quadcert::analysis {

/// One evaluation of the discretised objective.
struct DiscreteEvaluation {
  bool ok = false;       ///< false: the RK4 run failed (non-finite state, Euler singularity)
  std::string message;   ///< why (empty when ok)
  double exact = 0.0;    ///< E of the objective on the grid (analysis/worst_case_objective.h)
  double smooth = 0.0;   ///< Σ, the smoothed value the optimiser sees
  long argmax = -1;      ///< grid index where the peak/margin is attained (−1: integrals)
  Eigen::VectorXd gradient;  ///< ∂Σ/∂z (empty unless requested)
  /// ∂Σ/∂J_p, the plant's inertia (zero unless requested with Rk4Adjoint::set_inertia_gradient)
  Vec3d inertia_gradient = Vec3d::Zero();
};

/// How the stage vector–Jacobian products are computed (see the file comment).
enum class VjpMethod {
  kAuto,     ///< kHand where closed_loop_vjp_supported (every law but ccfntsm), else kReverse (default)
  kHand,     ///< the hand-derived product of analysis/closed_loop_vjp.h
  kReverse,  ///< the reverse-mode AD tape of analysis/reverse_ad.h
  kForward,  ///< forward-mode AD (Eigen AutoDiffScalar), the first method
};

/// The RK4-discretised closed loop under a member z of a DisturbanceClass, with its adjoint.
/// Not thread-safe (keeps the last trajectory); make one per thread.
class Rk4Adjoint {
 public:
  /// `loop.disturbance` is ignored (z replaces it). The grid is cls.grid_h() from cls.t0().
  Rk4Adjoint(controllers::ClosedLoopParams loop, DisturbanceClass cls, ObjectiveParams obj);

  /// Σ and E at z; with `gradient` also ∂Σ/∂z by the discrete adjoint (one forward RK4 run,
  /// reused when z equals the previous call's z, plus one backward sweep).
  DiscreteEvaluation evaluate(const Eigen::VectorXd& z, bool gradient);

  /// Sets the β of the log-sum-exp (ObjectiveParams::beta) for the following evaluations.
  void set_beta(double beta) { obj_.beta = beta; }
  /// Aims the targeted peak objective (PeakMethod::kTarget) at grid index k, channel j, sign s
  /// (k < 0: no target, the softmax is used).
  void set_target(long k, int j, double s) {
    obj_.target_index = k;
    obj_.target_channel = j;
    obj_.target_sign = s;
  }
  /// The objective's signals r_k of the last forward run (empty when it failed).
  const std::vector<Vec3d>& signals() const { return r_; }
  /// The β given at construction (0: relative to each start, see ObjectiveParams::sharpness).
  double configured_beta() const { return configured_beta_; }

  const DisturbanceClass& disturbance_class() const { return cls_; }
  const ObjectiveParams& objective() const { return obj_; }
  const controllers::ClosedLoopParams& loop() const { return loop_; }
  long grid_steps() const { return K_; }
  /// The grid t_0..t_K.
  const std::vector<double>& times() const { return t_; }
  /// Forward RK4 runs so far.
  long simulations() const { return sims_; }
  /// Backward (adjoint) sweeps so far.
  long adjoints() const { return adjoints_; }
  /// The PLANT's inertia J_p, kg·m² (uncertain inertia): only the plant rows ẋ2 use it
  /// (PlantPerturbation::inertia_factor = J_p / J); the controller and observer keep the nominal
  /// loop().plant.J. Discards the cached forward run. With a class that has inertia variables
  /// (DisturbanceClass::has_inertia) every evaluation sets J_p from z instead, and ∂Σ/∂z includes
  /// ∂Σ/∂θ_j = ∂Σ/∂J_p,j · J_j ρ.
  void set_plant_inertia(const Vec3d& Jp) {
    loop_.perturbation.inertia_factor = Jp.cwiseQuotient(loop_.plant.J);
    have_forward_ = false;
  }
  Vec3d plant_inertia() const { return loop_.perturbation.plant_J(loop_.plant.J); }
  /// Also compute ∂Σ/∂J_p with every gradient (DiscreteEvaluation::inertia_gradient): the discrete
  /// adjoint's parameter term Σ_k Σ_i ā_iᵀ ∂f/∂J_p(Y_i) (analysis/plant_inertia_sensitivity.h).
  void set_inertia_gradient(bool on) { inertia_gradient_ = on; }
  /// Selects the vector–Jacobian products of the adjoint (default kAuto). kHand on a loop that
  /// closed_loop_vjp does not support (ccfntsm) throws std::invalid_argument.
  void set_vjp_method(VjpMethod m);
  VjpMethod vjp_method() const { return vjp_method_; }
  /// The method the products use (kAuto resolved).
  VjpMethod effective_vjp_method() const;

  /// ∂/∂x (24 slots), then ∂/∂d_p, ∂/∂d_q, ∂/∂d_r.
  using Der = Eigen::Matrix<double, controllers::kStateDim + 3, 1>;

 private:
  bool forward(const Eigen::VectorXd& z, std::string& message);
  void backward(const Eigen::VectorXd& z, const std::vector<Vec3d>& seed, Eigen::VectorXd& grad, Vec3d& grad_J) const;
  // abarᵀ ∂f/∂(x, d) (+ seedᵀ ∂r/∂(x, d)) at one stage
  Der vjp(const model::ReferenceSample& ref, const controllers::State& x, const Vec3d& d, const double* abar,
          const Vec3d* seed) const;

  controllers::ClosedLoopParams loop_;
  DisturbanceClass cls_;
  ObjectiveParams obj_;
  long K_;
  double h_;
  double configured_beta_;
  std::vector<int> active_;  // the state slots the loop uses (AD directions)
  std::vector<double> t_;
  std::vector<model::ReferenceSample> ref_grid_, ref_mid_;  // at t_k and t_k + h/2
  // last forward run
  Eigen::VectorXd z_last_;
  bool have_forward_ = false;
  std::string fail_message_;
  std::vector<controllers::State> x_, y2_, y3_, y4_;
  std::vector<Vec3d> r_;
  long sims_ = 0, adjoints_ = 0;
  VjpMethod vjp_method_ = VjpMethod::kAuto;
  bool inertia_gradient_ = false;
  Vec3d x1_file_ = Vec3d::Zero();  // the loop's own x1(t0) (attitude variables are offsets from it)
  mutable rev::Tape tape_;               // reused by every reverse product
  mutable std::vector<double> tape_adj_;
};

}  // namespace quadcert::analysis
