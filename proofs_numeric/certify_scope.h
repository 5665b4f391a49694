// The certificate rows about what the theorems assume and cover: S.authority (can the
// torque limit reject the declared disturbance class and follow the reference?) and the scope
// rows S.sampled_data, S.command_filter, S.other_law (a certified run outside the continuous
// FACM/FDOACM law of Theorems 1–2 is not covered and fails unless the policy excludes it).
#pragma once

#include <string>
#include <vector>

#include "controllers/closed_loop.h"
#include "controllers/simulation.h"
#include "model/disturbance.h"
#include "proofs_numeric/certificate.h"

namespace quadcert::proofs {

/// What S.authority took from the simulated runs, per channel (held fixed by its hint).
struct AuthorityMaxima {
  Vec3d xdd_max = Vec3d::Zero();  ///< max |ẍ1d| along the runs' times, rad/s²
  Vec3d b_max = Vec3d::Zero();    ///< max |B(x2)| along the runs, rad/s²
};

/// S.authority per channel: with ẋ2 = B(x2) + J⁻¹u1 + d (8), holding the rates needs
///   J_j\,(D_j + \max_t|\ddot x_{1d,j}| + \max|B_j(x_2)|) \le u_{j,\max}   (the limit (9)),
/// D_j = sup|d_j| over [t0, t0 + horizon] (analytic), ẍ1d analytic at the records' times, B(x2)
/// along the simulated runs (evidence simulated: x2 is the runs', not a proved set's).
AuthorityMaxima authority_rows(std::vector<Check>& out, const controllers::ClosedLoopParams& loop,
                               const model::Disturbance& dist, double t0, double horizon,
                               const std::vector<const std::vector<controllers::Record>*>& runs);

/// The scope rows, each naming the certified runs that use the feature (empty: the row holds):
/// sampled-data control, the command filter, and a file with only other laws (certify added a
/// FACM run).
void scope_rows(std::vector<Check>& out, const std::vector<std::string>& sampled_runs,
                const std::vector<std::string>& filter_runs, const std::vector<std::string>& other_law_runs);

}  // namespace quadcert::proofs
