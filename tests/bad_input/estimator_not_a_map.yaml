# expect: estimator: expected a map, found
# at: 10:12
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
estimator: kalman
