# found by the config fuzzer: a flow sequence used as a mapping key inside a section that tune's
# default free list walks (yaml-cpp threw from as<std::string> on the key)
name: bad
plant:
  J: [0.004021, 0.004021, 0.006564]
  u_max: [0.5, 0.5, 0.5]
controller: {C1: 15, [0.004, 0.004, 0.006]: 1}
runs:
  - {controller: fdoacm}
tune: bad
