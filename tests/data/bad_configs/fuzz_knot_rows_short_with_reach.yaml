# found by the config fuzzer: a knots disturbance with fewer rows than knot times, and a reach
# section that reads its class off the file's disturbance (it used to evaluate the short rows)
name: bad
plant:
  J: [0.004021, 0.004021, 0.006564]
  u_max: [0.5, 0.5, 0.5]
runs:
  - {controller: fdoacm}
disturbance:
  kind: knots
  knot_times: [0, 1, 2]
  knot_values:
    - [0, 0, 0]
reach:
  run: fdoacm
  horizon: 2
