name: bad
plant:
  J: -.Inf
  u_max: [0.5, 0.5, 0.5]
runs:
  - {controller: fdoacm}
