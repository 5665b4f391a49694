name: bad
plant:
  J: 1
   u_max: 1
runs: [{controller: ndi}]
