name: bad
plant:
  J: [0.004, -1, 0.006]
  u_max: .nan
  cos_theta_min: 2
controller:
  m: 4
  n: 3
  K9: 1
runs:
  - {controller: fdoacm, dhat: zero}
  - {controller: lqr}
simulation:
  horizon: 0
