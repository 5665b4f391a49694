name: bad
runs: [{controller: ndi}]
