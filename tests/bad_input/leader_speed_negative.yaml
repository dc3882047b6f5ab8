# expect: leader.speed: expected a number > 0, found -40
# at: 5:10
duration: 10
leader:
  speed: -40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
