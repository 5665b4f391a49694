name: bad
plant:
  J: [0.001, 0.001, 0.01]
  u_max: [0.5, 0.5, 0.5]
runs:
  - {controller: fdoacm}
