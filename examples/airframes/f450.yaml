# A 1.4 kg F450-class quad-X (issue 27's new-user case): the rotors give u_max = [1.75, 1.75,
# 0.175] N·m, a sinusoidal wind gust acts in N·m, the manoeuvre is a 0.3-rad roll step and a
# 1-rad yaw turn. Gains are per axis (faster roll/pitch, slower yaw for its 10x smaller authority).
# `quadcert certify examples/airframes/f450.yaml` states what the certificate guarantees in
# radians of attitude error on its first lines: Theorem 1's residual is about 0.9 rad (92x the
# 0.01-rad settle band) while the simulated error stays inside the band. It is NOT CERTIFIED
# today because this realistic start lies inside the residual sets, so the time rows are vacuous:
# the verdict hinges on the start, not on the gains (issue 27, open).
name: f450
title: "F450 quad-X, 1.4 kg: roll step and yaw turn in a sinusoidal gust"

plant:
  J: [0.0155, 0.0155, 0.029]          # kg·m² (Jz ≈ Jx + Jy: a planar quad-X)
  u_max: [1.75, 1.75, 0.175]          # N·m: 4 × 7.5 N rotors on 0.225 m arms; yaw from drag torque

reference:
  channels:
    - {kind: smooth_step, from: 0.0, to: 0.3, start: 1.0, duration: 0.5}   # φd: 0.3-rad roll step at 1 s
    - {kind: constant, offset: 0.0}                                        # θd = 0
    - {kind: smooth_step, from: 0.0, to: 1.0, start: 3.0, duration: 2.0}   # ψd: 1-rad yaw turn at 3 s

disturbance:                          # wind gust torque, N·m (converted with J⁻¹ at load)
  kind: sines
  units: torque
  sines:
    - {channel: p, amplitude: 0.12, omega: 2.0}
    - {channel: q, amplitude: 0.08, omega: 1.3, phase: 0.7}
    - {channel: r, amplitude: 0.01, omega: 0.9}

controller:                           # per axis [p, q, r]
  C1: [4.0, 4.0, 2.5]
  C2: [1, 1, 0.5]
  C3: [16, 16, 10]
  C4: [1, 1, 0.5]
  K1: [5, 5, 3]
  K2: [1, 1, 0.5]
  K3: [2, 2, 1]
  K4: [0.1, 0.1, 0.05]
  b1: [0.05, 0.05, 0.05]
  m: 99
  n: 103

observer:
  A1: [100, 100, 60]
  A2: [300, 300, 150]
  k: [100, 100, 60]

initial:
  x1: [0.05, -0.03, 0.0]              # rad: a realistic start, just off level
  x2: [0.0, 0.0, 0.0]

simulation:
  horizon: 8.0
  output_dt: 0.001
  integrator: {kind: dopri5, rtol: 1.0e-8, atol: 1.0e-10, dt: 1.0e-4, max_step: 0.01}

runs:
  - {controller: fdoacm, dhat: observer, label: "FDOACM"}
