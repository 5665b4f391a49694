// The ARCH-COMP nonlinear-dynamics benchmark "Quadrotor (QUAD)" as a system of the tube engine
// (analysis/reach_engine.h): Beard's 12-state quadrotor (R. Beard, "Quadrotor Dynamics and Control",
// BYU 2008, eqs. (16)–(19)) with the benchmark's PD loops for height, roll and pitch,
//   F = m g − 10 (x3 − 1) + 3 x6,   τφ = −x7 − x10,   τθ = −x8 − x11,   τψ = 0,
// g = 9.81, M = 1, R = 0.1, l = 0.5, M_rotor = 0.1, m = M + 4 M_rotor, J_x = J_y = 2/5 M R² + 2 l² M_rotor,
// J_z = 2/5 M R² + 4 l² M_rotor (as in the public benchmark files of CORA and JuliaReach).
// States: x1, x2 inertial position, x3 altitude, x4–x6 body velocities, x7–x9 roll, pitch, yaw,
// x10–x12 body rates. Start: x1…x6 ∈ [−Δ, Δ], the rest 0 (Δ = 0.1, 0.4, 0.8). Specification on
// [0, 5] s: x3 < 1.4 always, x3 > 0.9 for t >= 1, x3 ∈ [0.98, 1.02] at t = 5.
#pragma once

#include <cmath>
#include <span>

namespace quadcert::analysis {

struct ArchQuad {
  static constexpr double g = 9.81, M = 1.0, R = 0.1, l = 0.5, Mrotor = 0.1;
  static constexpr double m = M + 4 * Mrotor;
  static constexpr double Jx = 0.4 * M * R * R + 2 * l * l * Mrotor, Jy = Jx, Jz = 0.4 * M * R * R + 4 * l * l * Mrotor;

  template <class S>
  void rhs(const S& /*t*/, std::span<const S> x, std::span<const S> /*w*/, std::span<S> dx) const {
    using std::cos;
    using std::sin;
    const S F = S(m * g) - S(10.0) * (x[2] - S(1.0)) + S(3.0) * x[5];
    const S tau_phi = -x[6] - x[9], tau_theta = -x[7] - x[10];
    const S s7 = sin(x[6]), c7 = cos(x[6]), s8 = sin(x[7]), c8 = cos(x[7]), s9 = sin(x[8]), c9 = cos(x[8]);
    const S psi_dot = (s7 / c8) * x[10] + (c7 / c8) * x[11];
    dx[0] = c9 * c8 * x[3] + (s7 * c9 * s8 - c7 * s9) * x[4] + (c7 * c9 * s8 + s7 * s9) * x[5];
    dx[1] = s9 * c8 * x[3] + (s7 * s9 * s8 + c7 * c9) * x[4] + (c7 * s9 * s8 - s7 * c9) * x[5];
    dx[2] = s8 * x[3] - s7 * c8 * x[4] - c7 * c8 * x[5];
    dx[3] = x[11] * x[4] - x[10] * x[5] - S(g) * s8;
    dx[4] = x[9] * x[5] - x[11] * x[3] + S(g) * s7 * c8;
    dx[5] = x[10] * x[3] - x[9] * x[4] + S(g) * c7 * c8 - F / S(m);
    dx[6] = x[9] + s8 * psi_dot;
    dx[7] = c7 * x[10] - s7 * x[11];
    dx[8] = psi_dot;
    dx[9] = S((Jy - Jz) / Jx) * x[10] * x[11] + tau_phi / S(Jx);
    dx[10] = S((Jz - Jx) / Jy) * x[9] * x[11] + tau_theta / S(Jy);
    dx[11] = S((Jx - Jy) / Jz) * x[9] * x[10];
  }
};

}  // namespace quadcert::analysis
