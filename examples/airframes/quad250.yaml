# A 250 g racing-class quad-X (issue 27's second new-user case): small inertia, u_max from 4 × 2.5 N
# rotors on 0.08 m arms, a sinusoidal disturbance torque and a pitch step. `quadcert certify` states
# the guarantee in radians of attitude error on its first lines.
name: quad250
title: "250 g quad-X: pitch step in a sinusoidal disturbance torque"

plant:
  J: [0.00018, 0.00018, 0.00033]      # kg·m²
  u_max: [0.2, 0.2, 0.02]             # N·m

reference:
  channels:
    - {kind: constant, offset: 0.0}
    - {kind: smooth_step, from: 0.0, to: 0.4, start: 1.0, duration: 0.3}   # θd: 0.4-rad pitch step
    - {kind: constant, offset: 0.0}

disturbance:
  kind: sines
  units: torque
  sines:
    - {channel: p, amplitude: 0.004, omega: 3.0}
    - {channel: q, amplitude: 0.004, omega: 2.1, phase: 1.0}
    - {channel: r, amplitude: 0.0005, omega: 1.1}

controller:
  C1: [5.0, 5.0, 3.0]
  C2: [1, 1, 0.5]
  C3: [20, 20, 12]
  C4: [1, 1, 0.5]
  K1: [5, 5, 3]
  K2: [1, 1, 0.5]
  K3: [2, 2, 1]
  K4: [0.1, 0.1, 0.05]
  b1: [0.05, 0.05, 0.05]
  m: 99
  n: 103

observer:
  A1: [120, 120, 80]
  A2: [360, 360, 200]
  k: [120, 120, 80]

initial:
  x1: [0.02, 0.02, 0.0]
  x2: [0.0, 0.0, 0.0]

simulation:
  horizon: 6.0
  output_dt: 0.001
  integrator: {kind: dopri5, rtol: 1.0e-8, atol: 1.0e-10, dt: 1.0e-4, max_step: 0.01}

runs:
  - {controller: fdoacm, dhat: observer, label: "FDOACM"}
