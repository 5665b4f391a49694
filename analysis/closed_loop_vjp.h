// A hand-derived vector–Jacobian product of controllers::closed_loop_rhs: the stage
// product the discrete adjoint of RK4 needs (analysis/adjoint.h),
//   out = w̄ᵀ ∂f/∂(x, d)  (+ s̄ᵀ ∂r/∂(x, d) for the objective's signal r when seeded),
// for every law except ccfntsm — ndi, facm, fdoacm, with or without the command filter, any d̂
// source (known / zero / FDO), either AuxSign, and the plant perturbation of ClosedLoopParams.
//
// What it differentiates: the code of closed_loop_rhs as the simulator runs it, operation by
// operation, in reverse order (the adjoint of each assignment by hand, not of the equations):
//   e_1 = x_1 − x_{1d} − λ_1,  λ̇_1 (12),  w = ẋ_{1d} − C_1 e_1 − C_2 sig^α(e_1),
//   x_{2d} = A^{-1}(x_1) w,  ẋ_1 = A(x_1) x_2 (7),  ė_1 = ẋ_1 − ẋ_{1d} − λ̇_1,
//   ẇ = ẍ_{1d} − C_1 ė_1 − C_2 dsig(e_1) ė_1,  ẋ_{2d} = \dot{A^{-1}} w + A^{-1} ẇ   (14, MODEL.md §4)
//   (or the command filter's x_{2d,f}, ẋ_{2d,f} and its two rows),
//   e_2 = x_2 − x_{2d} − λ_2,  u = J∘(−B(x_2) − \hat d + ẋ_{2d} − C_3 e_2 − C_4 sig^α(e_2))   (16)
//   u_1 = sat(u) (9),  λ̇_2 (13),  FDO (30)–(31),  plant (7)–(8) with J_p and k.
// Non-smooth terms take the derivative of the branch the code takes, exactly as the AD scalars
// do (docs/worst_case.md): sat → 1 inside [−ū, ū] and 0 outside; sign → 0; sig^α, |·|^α∘sign and
// √|·| at exactly 0 → 0; the guarded dsig below ε → 0 (a constant there), above ε its derivative
// α(α−1)|e|^{α−2}·sign(e) as the code's α·|e|^α/|e| gives it.
// Cross-checked against the AD tape (analysis/reverse_ad.h) and forward-mode AutoDiff to
// round-off in tests/analysis/closed_loop_vjp_test.cc and tests/analysis/adjoint_test.cc.
//
// Why by hand: the AD tape records ~280 nodes per FDOACM stage and its sweep is a chain of
// dependent loads/stores (≈ 4.5 µs per stage against 0.8 µs for one double evaluation); this
// function recomputes the forward values once (the same transcendental calls as the RHS) and does
// the reverse pass in registers (docs/PERFORMANCE.md, "Worst case", item 5).
#pragma once

#include "analysis/worst_case_objective.h"
#include "controllers/closed_loop.h"

namespace quadcert::analysis {

/// Number of entries of closed_loop_vjp's output: ∂/∂x (kStateDim slots), then ∂/∂d_p, ∂/∂d_q, ∂/∂d_r.
inline constexpr int kVjpDim = controllers::kStateDim + 3;

/// True when closed_loop_vjp handles the loop `p` (every law but ccfntsm).
bool closed_loop_vjp_supported(const controllers::ClosedLoopParams& p);

/// out[0..24) = w̄ᵀ ∂f/∂x + s̄ᵀ ∂r/∂x, out[24..27) = w̄ᵀ ∂f/∂d + s̄ᵀ ∂r/∂d at (x, d), where
/// f = closed_loop_rhs(p, ref, ·, ·), w̄ = abar (kStateDim entries), r = objective_signal(kind, …)
/// and s̄ = *seed (no r term when seed is null). Slots neither f nor r reads get 0.
/// Precondition: closed_loop_vjp_supported(p) (asserted).
void closed_loop_vjp(const controllers::ClosedLoopParams& p, const model::ReferenceSample& ref, const double* x,
                     const Vec3d& d, const double* abar, const Vec3d* seed, ObjectiveKind kind, double* out);

}  // namespace quadcert::analysis
