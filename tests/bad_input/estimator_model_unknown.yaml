# expect: estimator.model: expected one of coordinated_turn, constant_velocity, found "singer"
# at: 12:10
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
estimator:
  kind: kalman
  model: singer
