name: bad
plant:
  J: [0.004021, 0.004021, 0.006564]
  u_max: [0.5, 0.5, 0.5]
runs:
  - {controller: fdoacm}
kÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿkÿ: 1
controller:
  C1: 2
