# expect: invalid YAML: illegal flow end
# at: 4:36
duration: 10
leader: {speed: 40, position: [0, 0}
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
