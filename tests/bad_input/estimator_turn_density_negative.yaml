# expect: estimator.turn_acceleration_density: expected a number > 0, found -1e-3
# at: 12:30
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
estimator:
  kind: kalman
  turn_acceleration_density: -1e-3
