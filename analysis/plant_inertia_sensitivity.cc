#include "analysis/plant_inertia_sensitivity.h"

namespace quadcert::analysis {

Vec3d plant_inertia_vjp(const Vec3d& Jp, const Vec3d& k, const Vec3d& x2, const Vec3d& u1, const Vec3d& w) {
  const double p = x2[0], q = x2[1], r = x2[2];
  const double Jx = Jp[0], Jy = Jp[1], Jz = Jp[2];
  const double qr = q * r, pr = p * r, pq = p * q;
  // the Jacobian M[row][col] = ∂f_{x2,row}/∂J_col of the file comment
  const double M[3][3] = {
      {-(Jy - Jz) / (Jx * Jx) * qr - k[0] * u1[0] / (Jx * Jx), qr / Jx, -qr / Jx},
      {-pr / Jy, -(Jz - Jx) / (Jy * Jy) * pr - k[1] * u1[1] / (Jy * Jy), pr / Jy},
      {pq / Jz, -pq / Jz, -(Jx - Jy) / (Jz * Jz) * pq - k[2] * u1[2] / (Jz * Jz)},
  };
  Vec3d g = Vec3d::Zero();
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) g[col] += w[row] * M[row][col];
  return g;
}

}  // namespace quadcert::analysis
