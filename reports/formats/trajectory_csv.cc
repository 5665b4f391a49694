#include "reports/formats/trajectory_csv.h"

#include <fmt/format.h>

#include "reports/formats/csv_number.h"

namespace quadcert::reports {

const char* const kTrajectoryColumns =
    "t,phi,theta,psi,p,q,r,phi_d,theta_d,psi_d,u_p,u_q,u_r,u1_p,u1_q,u1_r,d_p,d_q,d_r,dhat_p,dhat_q,dhat_r,"
    "lambda1_phi,lambda1_theta,lambda1_psi,lambda2_p,lambda2_q,lambda2_r";

std::string trajectory_csv(const std::vector<controllers::Record>& records, std::size_t stride) {
  if (stride == 0) stride = 1;
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "{}", kTrajectoryColumns);
  fmt::format_to(std::back_inserter(b),
                 ",e1_phi,e1_theta,e1_psi,e2_p,e2_q,e2_r,x2d_p,x2d_q,x2d_r,xhat2_p,xhat2_q,xhat2_r,"
                 "dhat_obs_p,dhat_obs_q,dhat_obs_r\n");
  auto v3 = [&](const Vec3d& v) {
    for (int k = 0; k < 3; ++k) {
      b.push_back(',');
      append_csv_number(b, v[k]);
    }
  };
  for (std::size_t i = 0; i < records.size(); i += stride) {
    const auto& r = records[i];
    append_csv_number(b, r.t);
    v3(r.x1); v3(r.x2); v3(r.x1d); v3(r.u); v3(r.u1); v3(r.d); v3(r.dhat); v3(r.lambda1); v3(r.lambda2);
    v3(r.e1); v3(r.e2); v3(r.x2d); v3(r.xhat2); v3(r.dhat_obs);
    b.push_back('\n');
  }
  return fmt::to_string(b);
}

}  // namespace quadcert::reports
