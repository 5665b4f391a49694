#include "proofs_numeric/certify_scope.h"

#include <fmt/format.h>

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
  for (int j = 0; j < 3; ++j) {
    const double need = loop.plant.J[j] * (D[j] + xdd[j] + bmax[j]);
    Check c{"S.authority", kChannel[j], "sound", need, loop.plant.u_max[j] - need, need <= loop.plant.u_max[j],
            false, "Theorem 1 and 2, premise: the torque limit (9)",
            fmt::format("J·(D + max|ẍ1d| + max|B(x2)|) = {}·({} + {} + {}) = {} N·m vs u_max = {} N·m{}",
                        g4(loop.plant.J[j]), g4(D[j]), g4(xdd[j]), g4(bmax[j]), g4(need), g4(loop.plant.u_max[j]),
                        need <= loop.plant.u_max[j] ? ""
                                                   : ": the torque limit cannot reject the worst disturbance of "
                                                     "the class — no gains can certify this loop"),
            R"(J_j(D_j+\max|\ddot x_{1d,j}|+\max|B_j(x_2)|)\le u_{j,\max})"};
    c.evidence = c.holds ? "simulated" : "refuted";
    out.push_back(c);
  }
  return mx;
}

namespace {
void scope_row(std::vector<Check>& out, const std::string& id, const std::string& what,
               const std::vector<std::string>& runs) {
  Check c{id, "all", "sound", static_cast<double>(runs.size()), std::numeric_limits<double>::quiet_NaN(),
          runs.empty(), false, "Theorem 1 and 2, scope", "", ""};
  c.evidence = runs.empty() ? "computed" : "not_applicable";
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
