# expect: estimator.acceleration_density: expected a number > 0, found 0
# at: 12:25
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
estimator:
  kind: kalman
  acceleration_density: 0
