# expect: duration: expected a multiple of dt = 20, found 10 (0.5 steps)
# at: 3:11
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
dt: 20
