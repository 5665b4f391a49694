name: bad
plant: {J: [0.004, 0.004, 0.006], u_max: 0.5}
observer: {A1: 100, A2: 300, k: 100}
initial: {x1: [0, 0, 0.3], x2: [0, 0, 0]}
disturbance: {kind: zero}
runs: [{controller: fdoacm}]
