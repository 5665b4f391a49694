name: bad
plant:
  J: [[0.004], 0.004, 0.006]
  u_max: [0.5, 0.5, 0.5]
runs:
  - {controller: fdoacm}
