# expect: limits.speed_step: expected a number > 0, found -0.5
# at: 11:15
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
limits:
  speed_step: -0.5
