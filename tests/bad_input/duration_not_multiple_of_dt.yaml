# expect: duration: expected a multiple of dt = 0.2, found 10.1 (50.5 steps)
# at: 3:11
duration: 10.1
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
