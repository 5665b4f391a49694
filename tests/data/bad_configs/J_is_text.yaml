name: bad
plant:
  J: heavy
  u_max: [0.5, 0.5, 0.5]
runs:
  - {controller: fdoacm}
