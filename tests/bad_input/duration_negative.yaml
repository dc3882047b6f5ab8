# expect: duration: expected a number > 0, found -5
# at: 3:11
duration: -5
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
