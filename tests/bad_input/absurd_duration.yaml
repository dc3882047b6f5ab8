# expect: duration: expected at most 10000000 steps of dt = 0.2, found 1e12 (5e+12 steps)
# at: 3:11
duration: 1e12
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
