// Actuator saturation, eq. (9): sat(u_j) = sign(u_j) min(|u_j|, u_j,max).
#pragma once

#include "model/math.h"

namespace quadcert::model {

/// sat(u) of (9), elementwise, N·m.
template <class S>
Vec3<S> saturate(const Vec3<S>& u, const Vec3d& u_max) {
  Vec3<S> out;
  for (int j = 0; j < 3; ++j) {
    const S lim(u_max[j]);
    out[j] = u[j] > lim ? lim : (u[j] < -lim ? -lim : u[j]);
  }
  return out;
}

/// True when channel j saturates (|u_j| > u_j,max).
inline bool is_saturated(double u, double u_max) { return u > u_max || u < -u_max; }

}  // namespace quadcert::model
