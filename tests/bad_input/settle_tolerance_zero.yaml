# expect: metrics.settle_tolerance: expected a number > 0, found 0
# at: 11:21
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
metrics:
  settle_tolerance: 0
