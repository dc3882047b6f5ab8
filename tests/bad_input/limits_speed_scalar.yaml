# expect: limits.speed: expected a list of 2 numbers [min, max], found 40
# at: 11:10
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
limits:
  speed: 40
