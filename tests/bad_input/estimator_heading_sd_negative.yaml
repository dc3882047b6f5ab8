# expect: estimator.heading_noise_sd_deg: expected a number >= 0, found -2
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
  heading_noise_sd_deg: -2
