# expect: duration: expected a number > 0, found 0
# at: 3:11
duration: 0
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
