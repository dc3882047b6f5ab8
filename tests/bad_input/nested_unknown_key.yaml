# expect: limits.speed_stp: expected a key of limits, found unknown key 'speed_stp'; did you mean 'speed_step'?
# at: 11:3
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
limits:
  speed_stp: 0.5
