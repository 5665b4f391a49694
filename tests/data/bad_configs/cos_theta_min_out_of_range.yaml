name: bad
plant:
  J: [0.004021, 0.004021, 0.006564]
  u_max: 0.5
  cos_theta_min: 0.9
runs:
  - {controller: fdoacm}
