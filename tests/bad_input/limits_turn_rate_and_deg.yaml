# expect: limits.turn_rate_deg: expected only one of limits.turn_rate and limits.turn_rate_deg, found both
# at: 12:18
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
limits:
  turn_rate: [-0.1, 0.1]
  turn_rate_deg: [-5, 5]
