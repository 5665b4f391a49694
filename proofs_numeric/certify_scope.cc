#include "proofs_numeric/certify_scope.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/plant.h"
#include "model/reference.h"
#include "proofs_numeric/certify_rows.h"

namespace quadcert::proofs {

using certify_rows::g4;

AuthorityMaxima authority_rows(std::vector<Check>& out, const controllers::ClosedLoopParams& loop,
                               const model::Disturbance& dist, double t0, double horizon,
                               const std::vector<const std::vector<controllers::Record>*>& runs) {
  const Vec3d D = dist.magnitude_bound(t0, t0 + horizon);
  AuthorityMaxima mx;
  for (const auto* recs : runs)
    for (const controllers::Record& r : *recs) {
      mx.xdd_max = mx.xdd_max.cwiseMax(model::evaluate(loop.reference, r.t).x1d_dd.cwiseAbs());
      mx.b_max = mx.b_max.cwiseMax(model::B(loop.plant.J, Vec3d(r.x2)).cwiseAbs());
    }
  const Vec3d& xdd = mx.xdd_max;
  const Vec3d& bmax = mx.b_max;
  // the runs' own commanded torque: S.authority can hold (e.g. 0.159 vs 0.175 N·m) while a run
  // commands 5.43 × u_max and is clipped for 89 ms, so the row's note states the peak and the clipping
  Vec3d peak = Vec3d::Zero(), clipped = Vec3d::Zero();
  for (const auto* recs : runs)
    for (std::size_t i = 0; i < recs->size(); ++i) {
      const controllers::Record& r = (*recs)[i];
      const double dt = i + 1 < recs->size() ? (*recs)[i + 1].t - r.t : 0.0;
      for (int j = 0; j < 3; ++j) {
        peak[j] = std::max(peak[j], std::abs(r.u[j]) / loop.plant.u_max[j]);
        if (std::abs(r.u[j]) > loop.plant.u_max[j]) clipped[j] += dt;
      }
    }
  for (int j = 0; j < 3; ++j) {
    const double need = loop.plant.J[j] * (D[j] + xdd[j] + bmax[j]);
    Check c{"S.authority", kChannel[j], CheckForm::kSound, need, loop.plant.u_max[j] - need, need <= loop.plant.u_max[j],
            false, "Theorem 1 and 2, premise: the torque limit (9)",
            fmt::format("J·(D + max|ẍ1d| + max|B(x2)|) = {}·({} + {} + {}) = {} N·m vs u_max = {} N·m{}",
                        g4(loop.plant.J[j]), g4(D[j]), g4(xdd[j]), g4(bmax[j]), g4(need), g4(loop.plant.u_max[j]),
                        need <= loop.plant.u_max[j] ? ""
                                                   : ": the torque limit cannot reject the worst disturbance of "
                                                     "the class — no gains can certify this loop"),
            R"(J_j(D_j+\max|\ddot x_{1d,j}|+\max|B_j(x_2)|)\le u_{j,\max})"};
    c.evidence = c.holds ? CheckEvidence::kSimulated : CheckEvidence::kRefuted;
    c.note += fmt::format("; a necessary condition (the torque that holds the reference against the class), not a "
                          "bound on the feedback's transients: the runs' own commanded |u| peaks at {}× u_max{}",
                          g4(peak[j]),
                          clipped[j] > 0 ? fmt::format(" and is clipped by (9) for {} s (the auxiliary system λ "
                                                       "absorbs the clipping; a reach: section's R.torque bounds "
                                                       "|u| for every disturbance of the class)",
                                                       g4(clipped[j]))
                                         : ", never clipped");
    out.push_back(c);
  }
  return mx;
}

namespace {
void scope_row(std::vector<Check>& out, const std::string& id, const std::string& what,
               const std::vector<std::string>& runs) {
  Check c{id, "all", CheckForm::kSound, static_cast<double>(runs.size()), std::numeric_limits<double>::quiet_NaN(),
          runs.empty(), false, "Theorem 1 and 2, scope", "", ""};
  c.evidence = runs.empty() ? CheckEvidence::kComputed : CheckEvidence::kNotApplicable;
  std::string names;
  for (const auto& n : runs) names += (names.empty() ? "" : ", ") + n;
  c.note = runs.empty() ? fmt::format("no run of the file uses {}", what)
                        : fmt::format("NOT COVERED: {} used by {} — no theorem of the paper covers it; exclude "
                                      "with -{} to certify the other runs only",
                                      what, names, id);
  out.push_back(c);
}
}  // namespace

void scope_rows(std::vector<Check>& out, const std::vector<std::string>& sampled_runs,
                const std::vector<std::string>& filter_runs, const std::vector<std::string>& other_law_runs) {
  scope_row(out, "S.sampled_data", "sampled-data control (simulation.sampled)", sampled_runs);
  scope_row(out, "S.command_filter", "the command filter (controller.command_filter)", filter_runs);
  scope_row(out, "S.other_law", "only laws other than FACM/FDOACM (NDI, CCFNTSM; certify added a FACM run)",
            other_law_runs);
}

}  // namespace quadcert::proofs
