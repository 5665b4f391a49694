# Scenario 1 of Zhang, Li, Zhang (2024), Section 4: FACM vs NDI with the disturbance known,
# a large maneuver with tight torque limits (0.03, 0.03, 0.005) N·m so that both saturate.
# Symbols are the paper's; units: rad, rad/s, N·m, kg·m², s; disturbances in rad/s².
name: paper_s1
title: "Scenario 1: FACM vs NDI, disturbance known, torque limits (0.03, 0.03, 0.005) N·m"

plant:
  J: [0.004021, 0.004021, 0.006564]   # inertia diag(Jx, Jy, Jz), kg·m²; the input matrix is G = J⁻¹ (MODEL.md §2)
  u_max: [0.03, 0.03, 0.005]          # u_j,max of the saturation (9), N·m (Section 4, Scenario 1)
  cos_theta_min: 1.0e-6               # stop when |cos θ| falls below this (A(x1) singular)

reference:                            # desired attitude, Section 4
  scale: 1.0                          # factor on amplitudes (maneuver margins scale this)
  channels:
    - {kind: sinusoid, amplitude: 0.32, omega: 1.3, phase: 1.5707963267948966, offset: 0.3}  # φd = 0.32 sin(1.3t + 0.5π) + 0.3
    - {kind: sinusoid, amplitude: 0.32, omega: 1.3, phase: 0.0, offset: 0.5}                 # θd = 0.32 sin(1.3t) + 0.5
    - {kind: constant, offset: 0.0}                                                          # ψd = 0

disturbance:
  # [choice] (MODEL.md §7): Scenario 1 gives no disturbance; d = 0. (Table 1 would exceed the roll
  # authority: 8 rad/s² × 0.004021 kg·m² > 0.03 N·m.) "known" feedforward of 0 is then exact.
  kind: zero
  scale: 1.0

controller:                           # gains of (12)–(16), diagonal [p, q, r]
  C1: [3.75, 3.75, 3.75]
  C2: [1, 1, 1]
  C3: [15, 15, 15]
  C4: [1, 1, 1]
  K1: [5, 5, 5]
  K2: [1, 1, 1]
  K3: [2, 2, 2]
  K4: [0.1, 0.1, 0.1]
  b1: [0.05, 0.05, 0.05]
  m: 99                               # α = m/n ≈ 0.961
  n: 103
  aux_sign: error                     # |λ|^α sign(e) as printed in (12)–(13); "self" = sig^α(λ) ([choice])
  guard_eps: 1.0e-9                   # ε of the analytic ẋ2d: d/de |e|^α at max(|e|, ε)
  command_filter: {enabled: false, omega: 100.0, zeta: 0.9}   # 2nd-order filter for x2d ([choice], off)

observer:                             # FDO (30)–(31)
  A1: [100, 100, 100]
  A2: [300, 300, 300]
  k: [100, 100, 100]
  sqrt_in_dhat: false                 # (31) as printed for the attitude FDO

ccfntsm:                              # CCFNTSM baseline of [46], reconstructed (MODEL.md §6)
  beta1: [1.0, 1.0, 1.0]
  beta2: [0.15, 0.15, 0.15]
  gamma1: [2.0, 2.0, 2.0]             # γ1 > γ2
  gamma2: [1.5, 1.5, 1.5]             # 1 < γ2 < 2
  k1: [12.0, 12.0, 12.0]             # tuned so the loop settles in about 1 s on Scenario 2 (as the paper reports)
  k2: [6.0, 6.0, 6.0]
  rho: 0.5                            # 0 < ρ < 1
  l1: 1.5                             # super-twisting constants (standard)
  l2: 1.1
  L: [400, 400, 400]                  # bound on |ḋ| used by the observer, rad/s³

initial:
  x1: [0.0, 0.0, 0.3]                 # Θ0, rad
  x2: [0.0, 0.0, 0.0]
  lambda1: [0, 0, 0]
  lambda2: [0, 0, 0]
  dhat: [0, 0, 0]                     # d̂(0); x̂2(0) defaults to x2(0)

simulation:
  horizon: 10.0                       # s (the figures' span)
  output_dt: 0.001                    # s
  integrator: {kind: dopri5, rtol: 1.0e-8, atol: 1.0e-10, dt: 1.0e-4, max_step: 0.01}
  sampled: {enabled: false, rate_hz: 1000}   # sampled-data control with zero-order hold

metrics:
  settle_band: 0.01                   # rad: a channel has settled once |x1 − x1d| stays below this
  observer_after: 1.0                 # s: observer errors are measured from this time on

runs:                                 # the loops of Fig. 4–6: both use the known disturbance
  - {controller: facm, dhat: known, label: "FACM"}
  - {controller: ndi, dhat: known, label: "NDI"}
