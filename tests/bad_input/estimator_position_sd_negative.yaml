# expect: estimator.position_noise_sd: expected a number >= 0, found -0.1
# at: 12:22
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
estimator:
  kind: kalman
  position_noise_sd: -0.1
