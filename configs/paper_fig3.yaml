# Fig. 3 of Zhang, Li, Zhang (2024): the FDO (46) against the homogeneous observer of their
# reference [31] (47), both observing the scalar plant of [31]'s Example 1 (MODEL.md §6).
# The attitude sections below are those of Scenario 2 (required by the schema; the Fig. 3 job
# uses only `fig3:`).
name: paper_fig3
title: "Fig. 3: FDO (46) vs the homogeneous observer of [31] on the scalar plant x' = -x + d(t)"

plant:
  J: [0.004021, 0.004021, 0.006564]
  u_max: [0.5, 0.5, 0.5]

runs:
  - {controller: fdoacm, dhat: observer, label: "FDOACM"}

fig3:
  x_coeff: -1.0        # plant x' = x_coeff·x + d ([choice]: the sign of x was lost; −1)
  x0: 0.0              # x(0) ([choice]: not given)
  d_sin: 2.0           # d(t) = 2 sin(t) + cos(2t) ([choice])
  d_sin_omega: 1.0
  d_cos: 1.0
  d_cos_omega: 2.0
  a1: 5.0              # FDO (46), Remark 2: a1 = 5, a2 = 20, k = 200
  a2: 20.0
  k: 200.0
  sqrt_in_dhat: false  # true: the printed (46) with |x − x̂|^{1/2} in the d̂ line
  tau: -0.1            # [31]: r_i = 1 + (i−1)τ
  c: [4, 6, 4, 1]      # [31]: c1..c4
  L: 5.0               # [31]: gain L
  B: 50.0              # [31]: Sat_B on the last line
  horizon: 10.0
  output_dt: 0.001
  integrator: {kind: dopri5, rtol: 1.0e-9, atol: 1.0e-11, dt: 1.0e-5, max_step: 0.01}
