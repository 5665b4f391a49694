name: bad
plant:
  J: [0.004, -1, 0.006]
  u_max: .nan
  cos_theta_min: 2
controller:
  m: 4
  n: 3
  K9: 1
  C1: 1
  C2: 1
  C3: 1
  C4: 1
  K1: 1
  K2: 1
  K3: 1
  K4: 1
  b1: 1
reference: {channels: [{kind: constant}, {kind: constant}, {kind: constant}]}
disturbance: {kind: zero}
initial: {x1: 0, x2: 0}
runs:
  - {controller: fdoacm, dhat: zero}
  - {controller: lqr}
simulation:
  horizon: 0
