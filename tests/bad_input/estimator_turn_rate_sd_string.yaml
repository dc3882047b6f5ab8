# expect: estimator.turn_rate_noise_sd: expected a number >= 0, found "small"
# at: 12:23
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
estimator:
  kind: kalman
  turn_rate_noise_sd: small
