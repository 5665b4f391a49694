# A non-paper parameter file that certifies (issue 11): the Crazyflie 2.1 starter of
# `quadcert init --airframe crazyflie21` with a steady wind torque on all three axes.
# `quadcert certify configs/crazyflie21_wind.yaml` exits 0 under the default policy: Theorem 2
# (observer) proved by interval branch-and-bound, Theorem 1 only sampled (see the README).
# The starter itself (yaw wind 0) is NOT CERTIFIED: with d_r = 0 the yaw observer starts inside its
# residual level set, so T2s.time_bound_levels[r] certifies no convergence (vacuous, counted as
# failing). Every key is described in docs/CONFIG.md.
# Units: rad, rad/s, N·m, kg·m², s; disturbances in rad/s² unless disturbance.units: torque.
name: crazyflie21_wind
title: "Crazyflie 2.1 (27 g, quad-X) in a steady three-axis wind: NDI + FDO + anti-saturation"

plant:
  # J: Förster, "System Identification of the Crazyflie 2.0 Nano Quadrocopter", ETH Zürich 2015
  J: [1.395e-5, 1.436e-5, 2.173e-5]   # kg·m²
  # u_max at hover from configs/airframes/crazyflie21.yaml: roll/pitch (L/√2)·m g =
  # 0.046/√2 · 0.265 N = 8.6e-3 N·m; yaw c·m g = 0.005965 m · 0.265 N = 1.58e-3 N·m
  u_max: [0.0086, 0.0086, 0.0015]     # N·m

reference:                            # desired attitude [φd, θd, ψd] (the paper's, Section 4)
  channels:
    - {kind: sinusoid, amplitude: 0.32, omega: 1.3, phase: 1.5707963267948966, offset: 0.3}
    - {kind: sinusoid, amplitude: 0.32, omega: 1.3, phase: 0.0, offset: 0.5}
    - {kind: constant, offset: 0.0}
    # other kinds: {kind: smooth_step, from: 0, to: 0.3, start: 1, duration: 0.5}

disturbance:                          # d(t) of (2); other kinds: zero, knots, sines
  kind: constant                      # a steady wind torque
  units: torque                       # values in N·m (converted to rad/s² with J⁻¹ at load)
  constant: [2.0e-4, 2.0e-4, 1.0e-4]  # N·m: 2.3 % of the roll/pitch and 6.7 % of the yaw authority

controller:                           # gains of (12)–(16), diagonal [p, q, r] (the paper's)
  C1: [3.75, 3.75, 3.75]
  C2: [1, 1, 1]
  C3: [15, 15, 15]
  C4: [1, 1, 1]
  K1: [5, 5, 5]
  K2: [1, 1, 1]
  K3: [2, 2, 2]
  K4: [0.1, 0.1, 0.1]
  b1: [0.05, 0.05, 0.05]
  m: 99                               # α = m/n (odd m < n)
  n: 103

observer:                             # FDO (30)–(31)
  A1: [100, 100, 100]
  A2: [300, 300, 300]
  k: [100, 100, 100]

initial:
  x1: [0.0, 0.0, 0.3]                 # Θ(0), rad
  x2: [0.0, 0.0, 0.0]                 # Ω(0), rad/s

simulation:                           # numerical settings (defaults in docs/CONFIG.md)
  horizon: 10.0                       # s
  output_dt: 0.001                    # s
  integrator: {kind: dopri5, rtol: 1.0e-8, atol: 1.0e-10, dt: 1.0e-4, max_step: 0.01}

runs:
  - {controller: fdoacm, dhat: observer, label: "FDOACM"}
  - {controller: facm, dhat: zero, label: "FACM (no observer)"}

motors:                               # rotor layout (configs/airframes/crazyflie21.yaml)
  mixer: quad_x
  arm_length: 0.046                   # m
  yaw_coefficient: 0.005964552        # m
  thrust_min: 0.0                     # N per rotor
  thrust_max: 0.159166285             # N per rotor
  mass: 0.027                         # kg
  gravity: 9.81                       # m/s²
  source: "bitcraze/crazyflie-firmware power_distribution_quadrotor.c; Crazyflie 2.1 datasheet (27 g)"
