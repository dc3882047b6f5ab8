# expect: limits.speed: expected [min, max] with min < max, found [45, 35]
# at: 11:10
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
limits:
  speed: [45, 35]
