# expect: duration: expected at most 10000000 steps of dt = 0.01, found 1000000 (100000000 steps)
# at: 4:11
dt: 0.01
duration: 1000000
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
