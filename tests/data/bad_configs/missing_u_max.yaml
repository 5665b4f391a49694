name: bad
plant:
  J: [0.004021, 0.004021, 0.006564]
runs:
  - {controller: fdoacm}
