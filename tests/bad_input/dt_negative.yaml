# expect: dt: expected a number > 0, found -0.2
# at: 10:5
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
dt: -0.2
