# expect: dt: expected a number > 0, found 0
# at: 4:5
duration: 10
dt: 0
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
