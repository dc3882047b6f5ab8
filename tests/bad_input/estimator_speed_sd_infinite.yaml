# expect: estimator.speed_noise_sd: expected a finite number, found .inf
# at: 12:19
duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
estimator:
  kind: kalman
  speed_noise_sd: .inf
