name: bad
plant: {J: [0.004021, 0.004021, 0.006564], u_max: 0.5}
runs: [{controller: fdoacm}]
"": 1
controller: {"": 2, "": 3}
