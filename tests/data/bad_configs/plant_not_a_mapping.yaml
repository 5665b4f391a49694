name: bad
plant: 0.5
runs: [{controller: ndi}]
