# expect: limits.turn_rate_deg: expected [min, max] with min < max, found [5, -5]
# at: 11:18
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
limits:
  turn_rate_deg: [5, -5]
