# expect: metrics.steady_window: expected a number > 0, found -20
# at: 11:18
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
metrics:
  steady_window: -20
