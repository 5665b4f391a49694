name: bad
plant:
  J: [0.004021, 0.004021, 0.006564]
  u_max: [0.5, 0.5, 0.5]
runs:
  - {controller: fdoacm}
disturbance:
  kind: knots
  knot_times: [0, 1]
  knot_values: [[0, 0, 0], [1, .nan, 1]]
