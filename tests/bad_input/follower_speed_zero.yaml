# expect: follower.speed: expected a number > 0, found 0
# at: 8:10
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
  speed: 0
formation:
  target: [-50, -50]
