name: bad
plant:
  J: [0.004021, 0.004021, 0.006564]
  u_max: [0.5, 0.5, 0.5]
controller: {C1: 3.75, C2: 1, C3: 15, C4: 1, K1: 5, K2: 1, K3: 2, K4: 0.1, b1: 0.05, m: 99, n: 103}
observer: {A1: 100, A2: 300, k: 100}
initial: {x1: [0, 0, 0.3], x2: [0, 0, 0]}
disturbance: {kind: zero}
runs: [{controller: fdoacm}]
sweep:
  params: ["controller.C1=9:1:3", "observer.k=normal(1,0)"]
  what: [metrics, speed]
  sampler: halton
  jobs: 0
