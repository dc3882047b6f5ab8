# expect: duration: expected a number > 0, found null
# at: 3:1
duration:
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
