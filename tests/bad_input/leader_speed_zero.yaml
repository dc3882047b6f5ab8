# expect: leader.speed: expected a number > 0, found 0
# at: 5:10
duration: 10
leader:
  speed: 0
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
