# expect: limits.turn_rate: expected [min, max] with min < max, found [0.1, 0.1]
# at: 11:14
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
limits:
  turn_rate: [0.1, 0.1]
