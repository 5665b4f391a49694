// The sensitivity of the closed loop's vector field to the PLANT's inertia J_p (for the
// joint worst case over uncertain inertia, the controller and observer keeping the nominal J).
//
// Only the plant rows see J_p (MODEL.md eq. (2), the paper's (8), with controllers::PlantPerturbation):
//   f_{x_2} = B_{J_p}(x_2) + J_p^{-1}(k ∘ u_1) + d,
//   B_{J_p}(x_2) = ( (J_y − J_z)/J_x · q r,  (J_z − J_x)/J_y · p r,  (J_x − J_y)/J_z · p q ),
// where u_1 (the torque the plant receives) is computed by the controller from the nominal J and
// the state: it does not depend on J_p. Hence ∂f/∂J_p is zero in every other row, and
//   ∂f_{x2,x}/∂J = ( −(J_y − J_z)/J_x² q r − k_x u_x/J_x²,   q r/J_x,   −q r/J_x ),
//   ∂f_{x2,y}/∂J = ( −p r/J_y,   −(J_z − J_x)/J_y² p r − k_y u_y/J_y²,   p r/J_y ),
//   ∂f_{x2,z}/∂J = ( p q/J_z,   −p q/J_z,   −(J_x − J_y)/J_z² p q − k_z u_z/J_z² )
// (rows: the component of f, columns: ∂/∂J_x, ∂/∂J_y, ∂/∂J_z). Hand-derived; checked against
// central differences of controllers::plant_part (tests/analysis/plant_inertia_sensitivity_test.cc).
#pragma once

#include "model/math.h"

namespace quadcert::analysis {

/// wᵀ ∂f_{x2}/∂J_p at (x2, u1): the vector–Jacobian product of the plant rows with an adjoint w of
/// those rows (w = ā_{x2} in the discrete adjoint, analysis/adjoint.cc). Jp: the plant's inertia,
/// kg·m²; k: actuator effectiveness (PlantPerturbation::effectiveness); x2 = (p, q, r), rad/s;
/// u1: the applied torque, N·m. Returns ∂(wᵀ f_{x2})/∂J_{p,m}, m = x, y, z (1/(kg·m²) times w's unit).
Vec3d plant_inertia_vjp(const Vec3d& Jp, const Vec3d& k, const Vec3d& x2, const Vec3d& u1, const Vec3d& w);

}  // namespace quadcert::analysis
