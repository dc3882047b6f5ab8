# expect: reference.xi: expected a number in (0, 1), found -0.5
# at: 11:7
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
reference:
  xi: -0.5
